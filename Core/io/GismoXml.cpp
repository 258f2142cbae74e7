#include "io/GismoXml.h"

#include "base/XmlTree.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace pillow
{

namespace
{

[[noreturn]] void fail(int line, const std::string& what)
{
  throw std::runtime_error("line " + std::to_string(line) + ": " + what);
}

bool isSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::vector<std::string_view> splitWhitespace(std::string_view text)
{
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < text.size())
  {
    while (i < text.size() && isSpace(text[i]))
      ++i;
    const size_t b = i;
    while (i < text.size() && !isSpace(text[i]))
      ++i;
    if (i > b)
      out.push_back(text.substr(b, i - b));
  }
  return out;
}

// Numbers use std::from_chars / std::to_chars: locale-independent and exact both ways.
double toDouble(std::string_view tok, int line, const std::string& where)
{
  double v = 0;
  const char* b = tok.data();
  const char* e = tok.data() + tok.size();
  if (b != e && *b == '+')
    ++b;
  const auto r = std::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e)
    fail(line, where + ": '" + std::string(tok) + "' is not a number");
  if (!std::isfinite(v))
    fail(line, where + ": non-finite value '" + std::string(tok) + "'");
  return v;
}

int toInt(std::string_view tok, int line, const std::string& where)
{
  long long v = 0;
  const char* b = tok.data();
  const char* e = tok.data() + tok.size();
  if (b != e && *b == '+')
    ++b;
  const auto r = std::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e || v < -1000000000LL || v > 1000000000LL)
    fail(line, where + ": '" + std::string(tok) + "' is not an integer in range");
  return static_cast<int>(v);
}

// What a file may hold, so that reading it and checking its solids take bounded memory and
// time: the certified checks of an element cost about degree^6 (degree 24: seconds, 40: a
// minute per element); knots within ±1e50 and intervals of at least 1e-50, so that parameter
// spans and the derivatives over them stay finite (coefficients too large for det J make it
// non-finite, which no certificate accepts). The document: at most 1 GB and a million elements
// (a hundred thousand patches).
constexpr int maxDegree = 10;
constexpr double maxMagnitude = 1e50;
constexpr double minInterval = 1e-50;
const XmlLimits gismoLimits{ std::size_t(1) << 30, 64, 1000000 };

std::string shortNumber(double v)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

double boundedDouble(std::string_view tok, int line, const std::string& where)
{
  const double v = toDouble(tok, line, where);
  if (std::abs(v) > maxMagnitude)
    fail(line, where + ": " + shortNumber(v) + " is beyond ±" + shortNumber(maxMagnitude) +
        " (its parameter spans would overflow)");
  return v;
}

int intAttribute(const XmlElement& el, const char* key)
{
  const std::string* v = el.attribute(key);
  if (!v)
    fail(el.line, "<" + el.name + "> has no attribute '" + key + "'");
  return toInt(*v, el.line, std::string("attribute ") + key + " of <" + el.name + ">");
}

const XmlElement& onlyChild(const XmlElement& el, const std::string& name, const std::string& ctx)
{
  const auto c = el.childrenNamed(name);
  if (c.empty())
    fail(el.line, ctx + ": missing <" + name + ">");
  if (c.size() > 1)
    fail(c[1]->line, ctx + ": more than one <" + name + ">");
  return *c.front();
}

void expectType(const XmlElement& el, const char* type, const std::string& ctx)
{
  const std::string* t = el.attribute("type");
  if (!t)
    fail(el.line, ctx + ": <" + el.name + "> has no attribute 'type'");
  if (*t != type)
    fail(el.line, ctx + ": unsupported <" + el.name + " type=\"" + *t + "\"> (expected " + type + ")");
}

KnotVector readKnotVector(const XmlElement& kvEl, const std::string& ctx)
{
  KnotVector kv;
  kv.degree = intAttribute(kvEl, "degree");
  if (kv.degree < 1 || kv.degree > maxDegree)
    fail(kvEl.line, ctx + ": degree " + std::to_string(kv.degree) + " (must be 1.." + std::to_string(maxDegree) + ")");
  for (std::string_view tok : splitWhitespace(kvEl.text))
    kv.knots.push_back(boundedDouble(tok, kvEl.line, ctx));
  const int p = kv.degree;
  if (static_cast<long long>(kv.knots.size()) < 2LL * (p + 1))
    fail(kvEl.line, ctx + ": " + std::to_string(kv.knots.size()) + " knots, degree " +
        std::to_string(p) + " needs at least " + std::to_string(2 * (p + 1)));
  for (size_t i = 1; i < kv.knots.size(); ++i)
    if (kv.knots[i] < kv.knots[i - 1])
      fail(kvEl.line, ctx + ": knots decrease (knot " + std::to_string(i) + ")");
  if (!(kv.back() > kv.front()))
    fail(kvEl.line, ctx + ": empty parameter interval");
  for (size_t i = 1; i < kv.knots.size(); ++i)
    if (kv.knots[i] > kv.knots[i - 1] && kv.knots[i] - kv.knots[i - 1] < minInterval)
      fail(kvEl.line, ctx + ": knot interval " + shortNumber(kv.knots[i] - kv.knots[i - 1]) + " shorter than " +
          shortNumber(minInterval) + " (derivatives over it would overflow)");
  for (int i = 0; i <= p; ++i)
    if (kv.knots[i] != kv.knots.front() || kv.knots[kv.knots.size() - 1 - i] != kv.knots.back())
      fail(kvEl.line, ctx + ": knot vector not clamped (first and last knots must repeat degree+1 times)");
  if (!kv.isValidClamped())
    fail(kvEl.line, ctx + ": an interior knot repeats more than degree times");
  return kv;
}

BSplineSolid readGeometry(const XmlElement& g, const std::string& ctx)
{
  expectType(g, "TensorBSpline3", ctx);
  const XmlElement& tensor = onlyChild(g, "Basis", ctx);
  expectType(tensor, "TensorBSplineBasis3", ctx);
  const auto bases = tensor.childrenNamed("Basis");
  if (bases.size() != 3)
    fail(tensor.line, ctx + ": <Basis type=\"TensorBSplineBasis3\"> has " +
        std::to_string(bases.size()) + " <Basis> children, expected 3");
  BSplineSolid h;
  std::array<bool, 3> seen{ false, false, false };
  for (int k = 0; k < 3; ++k)
  {
    const XmlElement& b = *bases[k];
    const int d = b.attribute("index") ? intAttribute(b, "index") : k;
    if (d < 0 || d > 2 || seen[d])
      fail(b.line, ctx + ": basis index " + std::to_string(d) + " invalid or repeated");
    seen[d] = true;
    const std::string bctx = ctx + ", direction " + std::to_string(d);
    expectType(b, "BSplineBasis", bctx);
    h.basis[d] = readKnotVector(onlyChild(b, "KnotVector", bctx), bctx);
  }
  const XmlElement& coefs = onlyChild(g, "coefs", ctx);
  if (const std::string* dim = coefs.attribute("geoDim"))
    if (*dim != "3")
      fail(coefs.line, ctx + ": geoDim=\"" + *dim + "\" (only 3 is supported)");
  const auto tok = splitWhitespace(coefs.text);
  const auto n = h.sizes();
  // In double, so absurd knot counts cannot overflow; exact far beyond any real file size.
  const double expected = 3.0 * n[0] * n[1] * n[2];
  if (static_cast<double>(tok.size()) != expected)
  {
    char count[32];
    std::snprintf(count, sizeof count, "%.0f", expected);
    fail(coefs.line, ctx + ": " + std::to_string(tok.size()) + " numbers in <coefs>, the knot vectors need " +
        std::to_string(n[0]) + "x" + std::to_string(n[1]) + "x" + std::to_string(n[2]) +
        " control points of 3 coordinates = " + count);
  }
  h.coefs.resize(static_cast<Eigen::Index>(tok.size() / 3), 3);
  for (size_t i = 0; i < tok.size(); ++i)
    h.coefs(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)) =
      toDouble(tok[i], coefs.line, ctx + ", <coefs>");
  return h;
}

// The same interface seen from its second side (G+Smo's boundaryInterface::getInverse).
PatchInterface inverse(const PatchInterface& f)
{
  PatchInterface r;
  r.first = f.second;
  r.second = f.first;
  for (int i = 0; i < 3; ++i)
  {
    r.dirMap[f.dirMap[i]] = i;
    r.dirOrientation[f.dirMap[i]] = f.dirOrientation[i];
  }
  return r;
}

// Lines of G+Smo's <interfaces>: "patch side patch side" optionally followed by the direction
// map and orientation flags (3 + 3 numbers). Without them the map comes from the geometry.
void readInterfaces(const XmlElement& el, const std::map<int, int>& index, const MultiPatch& mp,
  std::vector<PatchInterface>& out)
{
  std::vector<PatchInterface> computed;
  std::istringstream lines(el.text);
  std::string lineText;
  for (int lineNo = el.line; std::getline(lines, lineText); ++lineNo)
  {
    const auto tok = splitWhitespace(lineText);
    if (tok.empty())
      continue;
    const bool withMap = tok.size() % 10 == 0;
    if (!withMap && tok.size() != 4)
      fail(lineNo, "<interfaces>: " + std::to_string(tok.size()) +
          " numbers on a line, expected 4 (patch side patch side) or 10 (with direction map and orientation)");
    for (size_t g = 0; g < tok.size(); g += withMap ? 10 : 4)
    {
      PatchInterface f;
      int v[10];
      for (size_t k = 0; k < (withMap ? 10u : 4u); ++k)
        v[k] = toInt(tok[g + k], lineNo, "<interfaces>");
      for (int k : { 0, 2 })
      {
        const auto it = index.find(v[k]);
        if (it == index.end())
          fail(lineNo, "<interfaces>: patch id " + std::to_string(v[k]) + " is not in <patches>");
        v[k] = it->second;
        if (v[k + 1] < 1 || v[k + 1] > 6)
          fail(lineNo, "<interfaces>: side " + std::to_string(v[k + 1]) + " (sides are 1..6)");
      }
      f.first = { v[0], v[1] };
      f.second = { v[2], v[3] };
      const int n1 = (v[1] - 1) / 2, n2 = (v[3] - 1) / 2;
      if (withMap)
      {
        for (int d = 0; d < 3; ++d)
        {
          if (v[4 + d] < 0 || v[4 + d] > 2 || (v[7 + d] != 0 && v[7 + d] != 1))
            fail(lineNo, "<interfaces>: direction map entries must be 0..2 and orientation flags 0 or 1");
          f.dirMap[d] = v[4 + d];
          f.dirOrientation[d] = v[7 + d] == 1;
        }
        // As G+Smo's boundaryInterface: the normal entries follow from the two sides.
        f.dirMap[n1] = n2;
        f.dirOrientation[n1] = (v[1] - 1) % 2 == (v[3] - 1) % 2;
        std::array<bool, 3> hit{ false, false, false };
        for (int d = 0; d < 3; ++d)
          hit[f.dirMap[d]] = true;
        if (!hit[0] || !hit[1] || !hit[2])
          fail(lineNo, "<interfaces>: the direction map is not a permutation of 0 1 2");
      }
      else
      {
        if (computed.empty())
          computed = computeTopology(mp.patches).interfaces;
        bool found = false;
        for (const PatchInterface& c : computed)
        {
          if (c.first == f.first && c.second == f.second)
            f = c, found = true;
          else if (c.first == f.second && c.second == f.first)
            f = inverse(c), found = true;
        }
        if (!found)
          fail(lineNo, "<interfaces>: the corners of patch " + std::to_string(f.first.patch) +
              " side " + std::to_string(f.first.side) + " and patch " + std::to_string(f.second.patch) +
              " side " + std::to_string(f.second.side) + " do not coincide; give the direction map");
      }
      out.push_back(f);
    }
  }
}

void readBoundary(const XmlElement& el, const std::map<int, int>& index, std::vector<PatchSide>& out)
{
  const auto tok = splitWhitespace(el.text);
  if (tok.size() % 2 != 0)
    fail(el.line, "<boundary>: odd count of numbers, expected pairs 'patch side'");
  for (size_t i = 0; i < tok.size(); i += 2)
  {
    const int id = toInt(tok[i], el.line, "<boundary>");
    const int side = toInt(tok[i + 1], el.line, "<boundary>");
    const auto it = index.find(id);
    if (it == index.end())
      fail(el.line, "<boundary>: patch id " + std::to_string(id) + " is not in <patches>");
    if (side < 1 || side > 6)
      fail(el.line, "<boundary>: side " + std::to_string(side) + " (sides are 1..6)");
    out.push_back({ it->second, side });
  }
}

// Every patch side is listed at most once, in an interface or as a boundary side.
void checkSidesUnique(const MultiPatch& mp, int line)
{
  std::set<std::pair<int, int>> used;
  auto use = [&](const PatchSide& s) {
    if (!used.insert({ s.patch, s.side }).second)
      fail(line, "<MultiPatch>: patch " + std::to_string(s.patch) + " side " + std::to_string(s.side) +
          " is listed more than once in <interfaces>/<boundary>");
  };
  for (const auto& f : mp.interfaces)
  {
    use(f.first);
    use(f.second);
  }
  for (const auto& b : mp.boundaries)
    use(b);
}

MultiPatch readMultiPatch(const XmlElement& mpEl, const std::map<int, const XmlElement*>& geometries)
{
  const std::string ctx = "<MultiPatch>";
  if (intAttribute(mpEl, "parDim") != 3)
    fail(mpEl.line, ctx + ": parDim must be 3 (B-spline solids)");
  const XmlElement& patchesEl = onlyChild(mpEl, "patches", ctx);
  const std::string* type = patchesEl.attribute("type");
  const auto tok = splitWhitespace(patchesEl.text);
  std::vector<int> ids;
  if (type && *type == "id_range")
  {
    if (tok.size() != 2)
      fail(patchesEl.line, "<patches type=\"id_range\">: expected two numbers 'first last'");
    const int first = toInt(tok[0], patchesEl.line, "<patches>");
    const int last = toInt(tok[1], patchesEl.line, "<patches>");
    if (last < first || static_cast<long long>(last) - first >= static_cast<long long>(geometries.size()))
      fail(patchesEl.line, "<patches type=\"id_range\">: range " + std::to_string(first) + ".." +
          std::to_string(last) + " does not fit the " + std::to_string(geometries.size()) + " geometries");
    for (int id = first; id <= last; ++id)
      ids.push_back(id);
  }
  else if (type && *type == "id_index")
  {
    for (std::string_view t : tok)
      ids.push_back(toInt(t, patchesEl.line, "<patches>"));
  }
  else
    fail(patchesEl.line, "<patches> needs type=\"id_range\" or type=\"id_index\"");
  if (ids.empty())
    fail(patchesEl.line, "<patches>: no patches listed");

  MultiPatch mp;
  std::map<int, int> index;
  for (int id : ids)
  {
    const auto g = geometries.find(id);
    if (g == geometries.end())
      fail(patchesEl.line, "<patches>: no <Geometry> with id " + std::to_string(id));
    if (!index.emplace(id, static_cast<int>(mp.patches.size())).second)
      fail(patchesEl.line, "<patches>: id " + std::to_string(id) + " listed twice");
    mp.patches.push_back(readGeometry(*g->second, "Geometry id " + std::to_string(id)));
  }
  for (const XmlElement* el : mpEl.childrenNamed("interfaces"))
    readInterfaces(*el, index, mp, mp.interfaces);
  for (const XmlElement* el : mpEl.childrenNamed("boundary"))
    readBoundary(*el, index, mp.boundaries);
  for (const auto& f : mp.interfaces)
    if (f.first == f.second)
      fail(mpEl.line, ctx + ": an interface glues patch " + std::to_string(f.first.patch) + " side " +
          std::to_string(f.first.side) + " to itself");
  checkSidesUnique(mp, mpEl.line);
  return mp;
}

void appendNumber(std::string& out, double v)
{
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  out.append(buf, r.ptr);
}

} // namespace

MultiPatch parseGismoXml(const std::string& text)
{
  const XmlElement root = parseXml(text, gismoLimits);
  if (root.name != "xml")
    fail(root.line, "root element is <" + root.name + ">, expected <xml> (G+Smo XML)");
  std::map<int, const XmlElement*> geometries;
  std::vector<const XmlElement*> inOrder;
  for (const XmlElement* g : root.childrenNamed("Geometry"))
  {
    const std::string* t = g->attribute("type");
    if (!t)
      fail(g->line, "<Geometry> has no attribute 'type'");
    if (*t != "TensorBSpline3")
      fail(g->line, "unknown geometry type \"" + *t + "\" (only TensorBSpline3 solids are supported)");
    inOrder.push_back(g);
    if (g->attribute("id") && !geometries.emplace(intAttribute(*g, "id"), g).second)
      fail(g->line, "two <Geometry> elements with id " + *g->attribute("id"));
  }
  if (inOrder.empty())
    fail(root.line, "no <Geometry type=\"TensorBSpline3\"> in the file");
  const auto multi = root.childrenNamed("MultiPatch");
  if (multi.size() > 1)
    fail(multi[1]->line, "more than one <MultiPatch>");
  if (multi.size() == 1)
    return readMultiPatch(*multi.front(), geometries);
  // Bare geometries (no <MultiPatch>): all of them in file order, topology from the corners.
  std::vector<BSplineSolid> patches;
  for (const XmlElement* g : inOrder)
    patches.push_back(readGeometry(*g, "Geometry " + std::to_string(patches.size())));
  return computeTopology(std::move(patches));
}

MultiPatch readGismoXml(const std::string& path)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in)
    throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  // Its size before reading it: an oversized file is refused without its bytes in memory.
  const std::streamoff size = in.tellg();
  if (size < 0 || static_cast<std::size_t>(size) > gismoLimits.maxBytes)
    throw std::runtime_error(path + ": " + (size < 0 ? std::string("cannot tell its size") :
        std::to_string(size) + " bytes, more than the " + std::to_string(gismoLimits.maxBytes) +
        " a solids file may have"));
  std::string text(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  in.read(text.data(), size);
  if (in.gcount() != size)
    throw std::runtime_error(path + ": read error");
  try
  {
    return parseGismoXml(text);
  }
  catch (const std::runtime_error& e)
  {
    throw std::runtime_error(path + ": " + e.what());
  }
}

std::string formatGismoXml(const MultiPatch& mp)
{
  const int np = static_cast<int>(mp.patches.size());
  if (np == 0)
    throw std::runtime_error("no patches to write");
  for (int p = 0; p < np; ++p)
    if (!mp.patches[p].isConsistent())
      throw std::runtime_error("patch " + std::to_string(p) +
        ": invalid knot vectors, coefficient count or non-finite coefficients");
  auto checkSide = [np](const PatchSide& s) {
    if (s.patch < 0 || s.patch >= np || s.side < 1 || s.side > 6)
      throw std::runtime_error("topology refers to patch " + std::to_string(s.patch) + " side " +
        std::to_string(s.side) + ", which does not exist");
  };
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<xml>\n";
  for (int p = 0; p < np; ++p)
  {
    const BSplineSolid& h = mp.patches[p];
    out += " <Geometry type=\"TensorBSpline3\" id=\"" + std::to_string(p) + "\">\n";
    out += "  <Basis type=\"TensorBSplineBasis3\">\n";
    for (int d = 0; d < 3; ++d)
    {
      out += "   <Basis type=\"BSplineBasis\" index=\"" + std::to_string(d) + "\">\n";
      out += "    <KnotVector degree=\"" + std::to_string(h.basis[d].degree) + "\">";
      for (size_t i = 0; i < h.basis[d].knots.size(); ++i)
      {
        if (i)
          out += ' ';
        appendNumber(out, h.basis[d].knots[i]);
      }
      out += "</KnotVector>\n   </Basis>\n";
    }
    out += "  </Basis>\n  <coefs geoDim=\"3\">\n";
    for (Eigen::Index i = 0; i < h.coefs.rows(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        if (c)
          out += ' ';
        appendNumber(out, h.coefs(i, c));
      }
      out += '\n';
    }
    out += "  </coefs>\n </Geometry>\n";
  }
  out += " <MultiPatch parDim=\"3\" id=\"" + std::to_string(np) + "\">\n";
  out += "  <patches type=\"id_range\">0 " + std::to_string(np - 1) + "</patches>\n";
  if (!mp.interfaces.empty())
  {
    out += "  <interfaces>\n";
    for (const PatchInterface& f : mp.interfaces)
    {
      checkSide(f.first);
      checkSide(f.second);
      out += std::to_string(f.first.patch) + ' ' + std::to_string(f.first.side) + ' ' +
        std::to_string(f.second.patch) + ' ' + std::to_string(f.second.side);
      for (int d = 0; d < 3; ++d)
        out += ' ' + std::to_string(f.dirMap[d]);
      for (int d = 0; d < 3; ++d)
        out += f.dirOrientation[d] ? " 1" : " 0";
      out += '\n';
    }
    out += "  </interfaces>\n";
  }
  if (!mp.boundaries.empty())
  {
    out += "  <boundary>\n";
    for (const PatchSide& b : mp.boundaries)
    {
      checkSide(b);
      out += std::to_string(b.patch) + ' ' + std::to_string(b.side) + '\n';
    }
    out += "  </boundary>\n";
  }
  out += " </MultiPatch>\n</xml>\n";
  return out;
}

void writeGismoXml(const MultiPatch& mp, const std::string& path)
{
  const std::string text = formatGismoXml(mp);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out)
    {
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": write failed (disk full?)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
  {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename the temporary file (" + why + ")");
  }
}

} // namespace pillow
