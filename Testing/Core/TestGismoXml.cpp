// G+Smo XML I/O and multipatch topology: bit-exact round trips, the 18 interfaces and 6
// boundary sides of the pillowed cube with consistent direction maps, hand-written G+Smo files
// (id_index, interfaces with and without direction maps), precise rejections, a mutation
// fuzz test, and the bundled sample files.
#include "analysis/Quality.h"
#include "base/XmlTree.h"
#include "io/GismoXml.h"
#include "layout/PillowLayout.h"
#include "layout/PillowedPolycube.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

using namespace pillow;

namespace
{

std::string readText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool sameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Parameters (0/1 per direction) of corner q = qa + 2 qb of a side; see MultiPatch.cpp.
std::array<int, 3> cornerParams(int side, int qa, int qb)
{
  const int n = (side - 1) / 2;
  const std::array<int, 2> t = { n == 0 ? 1 : 0, n == 2 ? 1 : 2 };
  std::array<int, 3> c{};
  c[n] = (side - 1) % 2;
  c[t[0]] = qa;
  c[t[1]] = qb;
  return c;
}

Eigen::Vector3d cornerPoint(const BSplineSolid& h, const std::array<int, 3>& c)
{
  const auto n = h.sizes();
  return h.coefs.row(h.index(c[0] * (n[0] - 1), c[1] * (n[1] - 1), c[2] * (n[2] - 1))).transpose();
}

// The corner of the second patch that a corner of the first side maps to under the interface.
std::array<int, 3> mapCorner(const PatchInterface& f, const std::array<int, 3>& c)
{
  std::array<int, 3> out{};
  const int n1 = (f.first.side - 1) / 2;
  for (int d = 0; d < 3; ++d)
    out[f.dirMap[d]] = d == n1 ? (f.second.side - 1) % 2 : (f.dirOrientation[d] ? c[d] : 1 - c[d]);
  return out;
}

// Structural consistency of a parsed multipatch (what the parser promises on success).
void expectConsistent(const MultiPatch& mp)
{
  ASSERT_FALSE(mp.patches.empty());
  for (const auto& h : mp.patches)
    ASSERT_TRUE(h.isConsistent());
  std::set<std::pair<int, int>> used;
  const int np = static_cast<int>(mp.patches.size());
  auto use = [&](const PatchSide& s) {
    ASSERT_GE(s.patch, 0);
    ASSERT_LT(s.patch, np);
    ASSERT_GE(s.side, 1);
    ASSERT_LE(s.side, 6);
    ASSERT_TRUE(used.insert({ s.patch, s.side }).second);
  };
  for (const auto& f : mp.interfaces)
  {
    use(f.first);
    use(f.second);
    std::set<int> image(f.dirMap.begin(), f.dirMap.end());
    ASSERT_EQ(image.size(), 3u);
    ASSERT_EQ(f.dirMap[(f.first.side - 1) / 2], (f.second.side - 1) / 2);
  }
  for (const auto& b : mp.boundaries)
    use(b);
}

// The pillowed cube of degree (2, 2, 3) with a knot inserted, so that knots and coefficients
// are not all dyadic: a non-trivial yet small file for round trips and fuzzing.
MultiPatch refinedCube()
{
  std::vector<BSplineSolid> patches;
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    BSplineSolid h;
    const KnotVector q2 = KnotVector::uniformClamped(2, 3), c3 = KnotVector::uniformClamped(3, 4);
    h.basis = { q2, q2, c3 };
    const auto n = h.sizes();
    const auto g0 = h.basis[0].greville(), g2 = h.basis[2].greville();
    h.coefs.resize(n[0] * n[1] * n[2], 3);
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          h.coefs.row(h.index(i, j, k)) = blockToCube(b, Eigen::Vector3d(g0[i], g0[j], g2[k])).transpose();
    insertKnot(h, 0, 1.0 / 7.0);
    patches.push_back(std::move(h));
  }
  return computeTopology(std::move(patches));
}

// Data/sample_solids.xml: the pillowed unit cube as cubic solids with 6x6x6 control points —
// exact, since the block maps are multilinear and a tensor-product B-spline basis reproduces
// multilinear maps from their values at the Greville points — then the control points moved
// by the smooth bijection W(x) = (2x + 0.1 sin 2πy, 1.5y + 0.1 sin 2πz, z + 0.1 sin 2πx)
// (det DW = 3 + (0.2π)^3 cos·cos·cos >= 2.75).
std::vector<BSplineSolid> sampleSolidsUnwarped()
{
  std::vector<BSplineSolid> out;
  const KnotVector kv = KnotVector::uniformClamped(3, 6);
  const auto g = kv.greville();
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    BSplineSolid h;
    h.basis = { kv, kv, kv };
    h.coefs.resize(216, 3);
    for (int k = 0; k < 6; ++k)
      for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 6; ++i)
          h.coefs.row(h.index(i, j, k)) = blockToCube(b, Eigen::Vector3d(g[i], g[j], g[k])).transpose();
    out.push_back(std::move(h));
  }
  return out;
}

MultiPatch sampleSolids()
{
  std::vector<BSplineSolid> patches = sampleSolidsUnwarped();
  const double pi = 3.14159265358979323846;
  for (auto& h : patches)
    for (Eigen::Index i = 0; i < h.coefs.rows(); ++i)
    {
      const Eigen::RowVector3d x = h.coefs.row(i);
      h.coefs.row(i) = Eigen::RowVector3d(2.0 * x[0] + 0.1 * std::sin(2 * pi * x[1]),
        1.5 * x[1] + 0.1 * std::sin(2 * pi * x[2]), x[2] + 0.1 * std::sin(2 * pi * x[0]));
    }
  return computeTopology(std::move(patches));
}

// The same interfaces (sides, direction maps, orientations) and boundary sides, in order.
void expectSameTopology(const MultiPatch& back, const MultiPatch& mp)
{
  ASSERT_EQ(back.interfaces.size(), mp.interfaces.size());
  for (size_t i = 0; i < mp.interfaces.size(); ++i)
  {
    EXPECT_EQ(back.interfaces[i].first, mp.interfaces[i].first);
    EXPECT_EQ(back.interfaces[i].second, mp.interfaces[i].second);
    EXPECT_EQ(back.interfaces[i].dirMap, mp.interfaces[i].dirMap);
    EXPECT_EQ(back.interfaces[i].dirOrientation, mp.interfaces[i].dirOrientation);
  }
  EXPECT_EQ(back.boundaries, mp.boundaries);
}

// Compares a committed data file with what the code generates; on a mismatch writes the
// generated text next to the test binary (NAME.new) for review and regeneration.
void expectDataFileMatches(const std::string& relPath, const std::string& generated, bool exactText)
{
  const std::string path = std::string(PILLOW_SOURCE_DIR) + "/" + relPath;
  const std::string committed = readText(path);
  bool same = committed == generated;
  if (!same && !exactText && !committed.empty())
  {
    const MultiPatch a = parseGismoXml(committed), b = parseGismoXml(generated);
    same = a.patches.size() == b.patches.size();
    for (size_t p = 0; same && p < a.patches.size(); ++p)
      same = a.patches[p].coefs.rows() == b.patches[p].coefs.rows() &&
        (a.patches[p].coefs - b.patches[p].coefs).cwiseAbs().maxCoeff() <= 1e-12;
  }
  if (!same)
  {
    const std::string name = relPath.substr(relPath.rfind('/') + 1) + ".new";
    std::ofstream(name, std::ios::binary) << generated;
    ADD_FAILURE() << path << " differs from the generated file; new version written to " << name;
  }
}

} // namespace

TEST(GismoXml, RoundTripIsBitExact)
{
  MultiPatch mp = refinedCube();
  // Coefficients that stress the number format: non-dyadic, tiny, huge, subnormal, -0.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& h : mp.patches)
    for (Eigen::Index i = 0; i < h.coefs.rows(); ++i)
      h.coefs(i, 0) += 1e-3 * u(rng) / 3.0;
  mp.patches[0].coefs(0, 1) = -0.0;
  mp.patches[0].coefs(1, 1) = 4.9406564584124654e-324;
  mp.patches[0].coefs(2, 1) = 1.7976931348623157e308;
  mp.patches[0].coefs(3, 1) = -2.2250738585072014e-308;
  mp.patches[1].coefs(0, 2) = 0.1 + 0.2;

  const std::string text = formatGismoXml(mp);
  const MultiPatch back = parseGismoXml(text);
  ASSERT_EQ(back.patches.size(), mp.patches.size());
  size_t compared = 0;
  for (size_t p = 0; p < mp.patches.size(); ++p)
  {
    for (int d = 0; d < 3; ++d)
    {
      ASSERT_EQ(back.patches[p].basis[d].degree, mp.patches[p].basis[d].degree);
      ASSERT_EQ(back.patches[p].basis[d].knots.size(), mp.patches[p].basis[d].knots.size());
      for (size_t i = 0; i < mp.patches[p].basis[d].knots.size(); ++i, ++compared)
        EXPECT_TRUE(sameBits(back.patches[p].basis[d].knots[i], mp.patches[p].basis[d].knots[i]));
    }
    ASSERT_EQ(back.patches[p].coefs.rows(), mp.patches[p].coefs.rows());
    for (Eigen::Index i = 0; i < mp.patches[p].coefs.size(); ++i, ++compared)
      EXPECT_TRUE(sameBits(back.patches[p].coefs.data()[i], mp.patches[p].coefs.data()[i]));
  }
  EXPECT_EQ(compared, 7u * (7 + 6 + 8 + 4 * 3 * 4 * 3));
  EXPECT_TRUE(std::signbit(back.patches[0].coefs(0, 1)));
  expectSameTopology(back, mp);
  EXPECT_EQ(formatGismoXml(back), text);
}

TEST(GismoXml, PillowedCubeTopology)
{
  const MultiPatch mp = computeTopology(pillowedUnitCube());
  ASSERT_EQ(mp.interfaces.size(), 18u);
  ASSERT_EQ(mp.boundaries.size(), 6u);
  expectConsistent(mp);
  int coreFrustum = 0, frustumFrustum = 0;
  for (const PatchInterface& f : mp.interfaces)
  {
    EXPECT_TRUE(f.first.patch < f.second.patch ||
      (f.first.patch == f.second.patch && f.first.side < f.second.side));
    if (f.first.patch == 0)
    {
      ++coreFrustum;
      EXPECT_EQ(f.second.side, 6); // the frustum's core face c = 1
    }
    else
    {
      ++frustumFrustum;
      EXPECT_LE(f.first.side, 4); // frusta meet along their slanted sides
      EXPECT_LE(f.second.side, 4);
    }
    // G+Smo's normal convention: orientation true iff both sides at the same parameter end.
    const int n1 = (f.first.side - 1) / 2;
    EXPECT_EQ(f.dirOrientation[n1], (f.first.side - 1) % 2 == (f.second.side - 1) % 2);
    // The direction map carries every corner of the first side onto the same point.
    const BSplineSolid& a = mp.patches[f.first.patch];
    const BSplineSolid& b = mp.patches[f.second.patch];
    for (int q = 0; q < 4; ++q)
    {
      const auto c = cornerParams(f.first.side, q & 1, q >> 1);
      EXPECT_LT((cornerPoint(a, c) - cornerPoint(b, mapCorner(f, c))).norm(), 1e-15);
    }
  }
  EXPECT_EQ(coreFrustum, 6);
  EXPECT_EQ(frustumFrustum, 12);
  for (int b = 1; b <= 6; ++b)
    EXPECT_EQ(mp.boundaries[b - 1], (PatchSide{ b, 5 })); // the cube faces, c = 0
}

TEST(GismoXml, TopologyOfRotatedNeighbours)
{
  // Patch 1: the unit cube. Patch 0: [1,2]x[0,1]^2 with x = 1 + v, y = 1 - u, z = w
  // (right-handed): patch 1 east (u = 1) meets patch 0 south (v = 0); the first's v runs
  // against the second's u, w along w.
  BSplineSolid unit = affineSolid({ KnotVector::uniformClamped(1, 2), KnotVector::uniformClamped(1, 2),
                                    KnotVector::uniformClamped(1, 2) },
    Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  BSplineSolid rotated = unit;
  Eigen::Matrix3d A;
  A << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  rotated = affineSolid(unit.basis, A, Eigen::Vector3d(1, 1, 0));
  const MultiPatch mp = computeTopology({ rotated, unit });
  ASSERT_EQ(mp.interfaces.size(), 1u);
  EXPECT_EQ(mp.boundaries.size(), 10u);
  const PatchInterface& f = mp.interfaces[0];
  EXPECT_EQ(f.first, (PatchSide{ 0, 3 }));
  EXPECT_EQ(f.second, (PatchSide{ 1, 2 }));
  EXPECT_EQ(f.dirMap, (std::array<int, 3>{ 1, 0, 2 }));
  EXPECT_EQ(f.dirOrientation, (std::array<bool, 3>{ false, false, true }));
}

namespace
{
// Two hand-written G+Smo-style files, like G+Smo's filedata/volumes/fichera.xml: a comment
// before the XML declaration, patches by id_index (ids 5 then 3), tabs and CRLF, and the one
// interface given either without direction map or with one whose normal flags G+Smo ignores.
std::string handWritten(const std::string& interfaceLine)
{
  const char* basis = R"(  <Basis type="TensorBSplineBasis3">
   <Basis type="BSplineBasis" index="0"><KnotVector degree="1">0 0 1 1</KnotVector></Basis>
   <Basis type="BSplineBasis" index="1"><KnotVector degree="1">0  0	1 1 </KnotVector></Basis>
   <Basis index="2" type='BSplineBasis' >
    <KnotVector degree="1">
      0 0 1 1
    </KnotVector>
   </Basis>
  </Basis>
)";
  return std::string("<!-- two cubes &amp; a rotation -->\r\n<?xml version=\"1.0\" encoding=\"UTF-8\"?>\r\n"
                     "<xml>\r\n <Geometry type=\"TensorBSpline3\" id=\"3\">\n") +
    basis +
    "  <coefs geoDim=\"3\">0 0 0\n 1 0 0\n 0 1 0\n 1 1 0\n 0 0 1\n 1 0 1\n 0 1 1\n 1 1 1\n  </coefs>\n"
    " </Geometry>\n <Geometry type=\"TensorBSpline3\" id=\"5\">\n" +
    basis +
    "  <coefs geoDim=\"3\">\t1 1 0\r\n1 0 0\r\n2 1 0\r\n2 0 0\r\n1 1 1\r\n1 0 1\r\n2 1 1\r\n2 0 1 </coefs>\n"
    " </Geometry>\n <MultiPatch parDim=\"3\" id=\"9\">\n"
    "  <patches type=\"id_index\">5 3</patches>\n"
    "  <interfaces>\n   " + interfaceLine + "\n  </interfaces>\n"
    "  <boundary>3 1\n 3 3 3 4\n\t3 5 3 6\n 5 1 5 2 5 4 5 5 5 6</boundary>\n"
    " </MultiPatch>\n</xml>\n";
}
} // namespace

TEST(GismoXml, HandWrittenIdIndexFile)
{
  for (const std::string line : { "5 3 3 2", "3 2 5 3", "5 3 3 2 1 0 2 0 1 1" })
  {
    SCOPED_TRACE(line);
    const MultiPatch mp = parseGismoXml(handWritten(line));
    expectConsistent(mp);
    ASSERT_EQ(mp.patches.size(), 2u);
    EXPECT_EQ(mp.patches[0].coefs.row(1), Eigen::RowVector3d(1, 0, 0)); // id 5 comes first
    EXPECT_EQ(mp.patches[0].coefs.row(7), Eigen::RowVector3d(2, 0, 1));
    EXPECT_EQ(mp.patches[1].coefs.row(7), Eigen::RowVector3d(1, 1, 1));
    ASSERT_EQ(mp.interfaces.size(), 1u);
    ASSERT_EQ(mp.boundaries.size(), 10u);
    EXPECT_EQ(mp.boundaries[0], (PatchSide{ 1, 1 }));
    EXPECT_EQ(mp.boundaries[9], (PatchSide{ 0, 6 }));
    const PatchInterface& f = mp.interfaces[0];
    const bool fromSouth = f.first.patch == 0;
    EXPECT_EQ(f.first, fromSouth ? (PatchSide{ 0, 3 }) : (PatchSide{ 1, 2 }));
    // Patch 0's u runs against patch 1's v and the normals pair up; the map is its own inverse.
    EXPECT_EQ(f.dirMap, (std::array<int, 3>{ 1, 0, 2 }));
    EXPECT_EQ(f.dirOrientation, (std::array<bool, 3>{ false, false, true }));
  }
}

TEST(GismoXml, RejectsBadFilesWithOneClearMessage)
{
  const std::string good = formatGismoXml(computeTopology(pillowedUnitCube()));
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
    { replaced("0.66666666666666663 0.66666666666666663 0.66666666666666663\n  </coefs>", "  </coefs>"),
      "Geometry id 0: 21 numbers in <coefs>, the knot vectors need 2x2x2 control points" },
    { replaced(">0 0 1 1<", ">0 0.5 0 1 1<"), "knots decrease" },
    { replaced(">0 0 1 1<", ">0 0.5 1 1<"), "not clamped" },
    { replaced("degree=\"1\">0 0 1 1<", "degree=\"1\">0 0 1<"), "3 knots, degree 1 needs at least 4" },
    { replaced("0.33333333333333331", "nan"), "non-finite value 'nan'" },
    { replaced("0.33333333333333331", "-inf"), "non-finite value '-inf'" },
    { replaced("0.33333333333333331", "0.3x"), "'0.3x' is not a number" },
    { replaced("TensorBSpline3\" id=\"2\"", "TensorNurbs3\" id=\"2\""), "unknown geometry type \"TensorNurbs3\"" },
    { replaced("<coefs geoDim=\"3\">", "<coefz geoDim=\"3\">"), "end tag </coefs> does not match <coefz>" },
    { replaced("</coefs>", "</coefs><coefs geoDim=\"3\"></coefs>"), "Geometry id 0: more than one <coefs>" },
    { replaced("id_range\">0 6", "id_range\">0 7"), "range 0..7 does not fit the 7 geometries" },
    { replaced("id_range", "id_list"), "type=\"id_range\" or type=\"id_index\"" },
    { replaced("<boundary>\n1 5", "<boundary>\n1 9"), "side 9 (sides are 1..6)" },
    { replaced("<boundary>\n1 5", "<boundary>\n0 1"), "patch 0 side 1 is listed more than once" },
    { replaced("parDim=\"3\"", "parDim=\"2\""), "parDim must be 3" },
    { replaced("<xml>", "<gismo>"), "end tag </xml> does not match <gismo>" },
    { "<gismo/>", "root element is <gismo>, expected <xml>" },
    { good.substr(0, good.size() / 2), "unexpected end of document inside <" },
    { "", "no root element" },
    { "hello world", "text before the root element" },
    { std::string("\x89PNG\r\n\x1a\n", 8), "invalid UTF-8 byte 0x89" },
    { "<!DOCTYPE x [<!ENTITY a \"b\">]><xml/>", "DTD" },
    { "<xml><Geometry type=\"TensorBSpline3\" id=\"0\">&bogus;</Geometry></xml>", "unknown entity &bogus;" },
    { "<xml a=\"1\" a=\"2\"/>", "attribute 'a' given twice" },
    { "<xml><a></b></xml>", "end tag </b> does not match <a>" },
    { "<xml/>", "no <Geometry type=\"TensorBSpline3\"> in the file" },
    { std::string(200, '<'), "expected an element name" },
  };
  for (const auto& [text, expected] : cases)
  {
    try
    {
      parseGismoXml(text);
      ADD_FAILURE() << "accepted: expected '" << expected << "'";
    }
    catch (const std::runtime_error& e)
    {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind("line ", 0), 0u) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      EXPECT_NE(msg.find(expected), std::string::npos) << "message: " << msg << "\nexpected: " << expected;
    }
  }
  // Nesting beyond the depth limit fails cleanly instead of exhausting the stack.
  std::string deep;
  for (int i = 0; i < 100000; ++i)
    deep += "<a>";
  EXPECT_THROW(parseXml(deep), std::runtime_error);
}

TEST(GismoXml, XmlTreeDecodesEntitiesAndComments)
{
  const XmlElement root = parseXml("<?xml version=\"1.0\"?><r k='a&lt;b&#x41;&#66;\tc'>x&amp;y<!-- -- -->"
                                   "<![CDATA[<z>]]><c/>&quot;&apos;&gt;</r><!-- end -->");
  EXPECT_EQ(root.name, "r");
  ASSERT_NE(root.attribute("k"), nullptr);
  EXPECT_EQ(*root.attribute("k"), "a<bAB c");
  EXPECT_EQ(root.text, "x&y<z>\"'>");
  ASSERT_EQ(root.children.size(), 1u);
  EXPECT_EQ(root.children[0].name, "c");
  EXPECT_EQ(escapeXml("<a href=\"x\">&'"), "&lt;a href=&quot;x&quot;&gt;&amp;&apos;");
  try
  {
    parseXml("<r>\n\n<a>\n</r>");
    ADD_FAILURE();
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_STREQ(e.what(), "line 4: end tag </r> does not match <a> (opened on line 3)");
  }
}

TEST(GismoXml, MutatedFilesParseConsistentlyOrThrow)
{
  const std::string good = formatGismoXml(computeTopology(pillowedUnitCube()));
  std::vector<std::string> tags;
  for (size_t i = good.find('<'); i != std::string::npos; i = good.find('<', i + 1))
    tags.push_back(good.substr(i, good.find('>', i) - i + 1));
  std::mt19937 rng(2024);
  auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  const int mutants = 2400;
  int parsed = 0, rejected = 0;
  for (int m = 0; m < mutants; ++m)
  {
    std::string s = good;
    const int edits = 1 + static_cast<int>(pick(3));
    for (int e = 0; e < edits && !s.empty(); ++e)
      switch (m % 6)
      {
        case 0: s[pick(s.size())] = static_cast<char>(pick(256)); break;                  // byte flip
        case 1: s.resize(pick(s.size())); break;                                           // truncation
        case 2: { const size_t a = pick(s.size()); s.erase(a, 1 + pick(40)); break; }      // deletion
        case 3: s.insert(pick(s.size()), tags[pick(tags.size())]); break;                  // duplicated tag
        case 4: s[pick(s.size())] = "0123456789 -.e<>/\"="[pick(19)]; break;               // plausible byte
        default: { const size_t a = pick(s.size()); s.insert(a, s.substr(a, pick(200))); } // duplicated span
      }
    try
    {
      const MultiPatch mp = parseGismoXml(s);
      expectConsistent(mp);
      ++parsed;
    }
    catch (const std::runtime_error& e)
    {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
      ++rejected;
    }
  }
  EXPECT_EQ(parsed + rejected, mutants);
  EXPECT_GT(parsed, 50);   // harmless edits (digits inside numbers, spaces) still parse
  EXPECT_GT(rejected, 1000);
}

TEST(GismoXml, WriteRenamesAndReportsFailures)
{
  const MultiPatch mp = computeTopology(pillowedUnitCube());
  const std::string path = "gismo_write_test.xml";
  std::remove(path.c_str());
  writeGismoXml(mp, path);
  EXPECT_EQ(readText(path), formatGismoXml(mp));
  EXPECT_FALSE(std::ifstream(path + ".tmp").good());
  EXPECT_EQ(readGismoXml(path).patches.size(), 7u);
  std::remove(path.c_str());
  try
  {
    writeGismoXml(mp, "no/such/dir/out.xml");
    ADD_FAILURE();
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind("no/such/dir/out.xml: cannot write", 0), 0u) << e.what();
  }
  try
  {
    readGismoXml("no/such/file.xml");
    ADD_FAILURE();
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()), "no/such/file.xml: cannot open (No such file or directory)");
  }
  MultiPatch bad = mp;
  bad.patches[3].coefs(2, 1) = std::nan("");
  EXPECT_THROW(formatGismoXml(bad), std::runtime_error);
}

TEST(GismoXml, CommittedPillowedCubeFile)
{
  expectDataFileMatches("Testing/Data/pillowed_cube.xml", formatGismoXml(computeTopology(pillowedUnitCube())),
    true);
}

// A layout of more blocks in G+Smo's format: the pillowed L-shaped polycube's 17 trilinear blocks
// meet on its 44 inner faces, with its 14 outer squares as the boundary, and the file reads back
// with the same topology. Committed as Testing/Data/pillowed_lshape.xml, which G+Smo's own
// reader is given too (Testing/Python/test_gismo_client.py).
TEST(GismoXml, PillowedPolycubeTopology)
{
  const PillowedPolycube l = pillowPolycube({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } });
  const MultiPatch mp = computeTopology(layoutSolids(l.layout));
  ASSERT_EQ(mp.patches.size(), 17u);
  ASSERT_EQ(mp.interfaces.size(), 44u);
  ASSERT_EQ(mp.boundaries.size(), 14u);
  expectConsistent(mp);
  const MultiPatch back = parseGismoXml(formatGismoXml(mp));
  expectSameTopology(back, mp);
  EXPECT_NEAR(assessQuality(back.patches).volume, 3.0, 1e-12);
  expectDataFileMatches("Testing/Data/pillowed_lshape.xml", formatGismoXml(mp), true);
}

TEST(GismoXml, BundledSampleSolids)
{
  // Before the warp the cubic solids reproduce the trilinear block maps exactly.
  const auto unwarped = sampleSolidsUnwarped();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double err = 0;
  for (int b = 0; b < kPillowBlocks; ++b)
    for (int s = 0; s < 50; ++s)
    {
      const Eigen::Vector3d p(u(rng), u(rng), u(rng));
      err = std::max(err, (evaluateSolid(unwarped[b], p, 0).x - blockToCube(b, p)).norm());
    }
  EXPECT_LT(err, 4e-15);

  const MultiPatch mp = sampleSolids();
  const std::string text = formatGismoXml(mp);
  EXPECT_LT(text.size(), 200000u);
  expectDataFileMatches("Data/sample_solids.xml", text, false);
  const MultiPatch file = readGismoXml(std::string(PILLOW_SOURCE_DIR) + "/Data/sample_solids.xml");
  ASSERT_EQ(file.patches.size(), 7u);
  for (const auto& h : file.patches)
  {
    EXPECT_EQ(h.degrees(), (std::array<int, 3>{ 3, 3, 3 }));
    EXPECT_EQ(h.sizes(), (std::array<int, 3>{ 6, 6, 6 }));
  }
  EXPECT_EQ(file.interfaces.size(), 18u);
  EXPECT_EQ(file.boundaries.size(), 6u);
  const QualityReport q = assessQuality(file.patches);
  EXPECT_TRUE(q.certifiedPositive);
  EXPECT_EQ(q.uncertifiedElements, 0);
  EXPECT_GT(q.minScaledJacobian, 0.0);
}
