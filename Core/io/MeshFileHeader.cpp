#include "io/MeshFileHeader.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace pillow
{

namespace
{

// VTK's own files nest about six levels deep (VTKFile, grid, Piece, PointData, DataArray,
// InformationKey); its parser recurses per level.
constexpr int maxXmlDepth = 32;
constexpr std::size_t maxHeaderBytes = 1 << 16; // .ply and .vtk headers: a few hundred bytes

std::string count(double v)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.0f", v);
  return text;
}

[[noreturn]] void tooMany(double n, const char* what, double bytes)
{
  throw std::runtime_error("declares " + count(n) + " " + what + ", more than its " + count(bytes) +
    " bytes can hold (truncated, or not a mesh)");
}

std::string lowerExtension(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

double number(const std::string& text, const std::string& what)
{
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 18)
    throw std::runtime_error(what + " '" + text + "' is not a count");
  return std::stod(text);
}

// The value of attribute key in a start tag's text, or "".
std::string attribute(const std::string& tag, const std::string& key)
{
  for (std::size_t at = tag.find(key + "="); at != std::string::npos; at = tag.find(key + "=", at + 1))
  {
    if (at > 0 && !std::isspace(static_cast<unsigned char>(tag[at - 1])))
      continue;
    const std::size_t open = at + key.size() + 1;
    if (open >= tag.size() || (tag[open] != '"' && tag[open] != '\''))
      continue;
    const std::size_t close = tag.find(tag[open], open + 1);
    return close == std::string::npos ? "" : tag.substr(open + 1, close - open - 1);
  }
  return "";
}

// VTK XML, streamed: markup nesting, no DTD, the pieces' counts; stops at the appended data
// (raw bytes). Character data (inline arrays) is skipped; XML that is merely malformed (cut
// off, tags not matching) is left to VTK's parser, which says where in one line.
MeshFileCounts vtkXmlCounts(std::istream& in, double bytes)
{
  enum State { Text, Tag, Comment, Cdata, Instruction };
  State state = Text;
  std::string tag;
  char quote = 0, before = 0, last = 0; // the two characters before this one
  int depth = 0;
  bool compressed = false, appended = false;
  MeshFileCounts counts;
  std::vector<char> chunk(1 << 20);
  while (in && !appended)
  {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    for (std::streamsize i = 0; i < in.gcount() && !appended; ++i)
    {
      const char c = chunk[static_cast<std::size_t>(i)];
      const char b2 = before, b1 = last;
      before = last, last = c;
      if (state == Text)
      {
        if (c == '<')
          state = Tag, tag.clear(), quote = 0;
        continue;
      }
      if (state != Tag)
      {
        if (c == '>' && (state == Instruction ? b1 == '?' : b1 == b2 && b1 == (state == Comment ? '-' : ']')))
          state = Text;
        continue;
      }
      // Inside a tag: its text up to '>' outside quotes (attributes of VTK tags are short).
      if (quote)
        quote = c == quote ? 0 : quote;
      else if (c == '"' || c == '\'')
        quote = c;
      else if (c == '>')
      {
        state = Text;
        if (tag.empty() || tag[0] == '/')
        {
          depth = std::max(0, depth - 1); // malformed XML is VTK's parser's to report
          continue;
        }
        if (tag.back() != '/' && ++depth > maxXmlDepth)
          throw std::runtime_error("XML nested deeper than " + std::to_string(maxXmlDepth) + " levels");
        const std::string name = tag.substr(0, tag.find_first_of(" \t\r\n/"));
        if (name == "VTKFile")
          compressed = !attribute(tag, "compressor").empty();
        else if (name == "Piece")
        {
          counts.known = true;
          const std::string points = attribute(tag, "NumberOfPoints");
          counts.points += points.empty() ? 0 : number(points, "NumberOfPoints");
          for (const char* cells : { "NumberOfCells", "NumberOfPolys", "NumberOfStrips", "NumberOfLines", "NumberOfVerts" })
          {
            const std::string n = attribute(tag, cells);
            counts.cells += n.empty() ? 0 : number(n, cells);
          }
        }
        else if (name == "AppendedData")
          appended = true; // raw bytes follow
        continue;
      }
      if (tag.size() > maxHeaderBytes)
        throw std::runtime_error("XML tag longer than " + std::to_string(maxHeaderBytes) + " bytes");
      tag += c;
      if (tag == "!--")
        state = Comment, last = 0;
      else if (tag == "![CDATA[")
        state = Cdata, last = 0;
      else if (tag == "?")
        state = Instruction, last = 0;
      else if (tag == "!DOCTYPE")
        throw std::runtime_error("XML document type declarations (DTD, entities) are not read");
    }
  }
  // Uncompressed, a point takes at least 6 bytes (ascii "0 0 0 "), a cell 2 (an offset).
  if (!compressed && 6 * counts.points > bytes)
    tooMany(counts.points, "points", bytes);
  if (!compressed && 6 * counts.points + 2 * counts.cells > bytes)
    tooMany(counts.cells, "cells", bytes);
  return counts;
}

std::string readHeaderLine(std::istream& in, const char* format)
{
  std::string line;
  if (!std::getline(in, line) || line.size() > maxHeaderBytes)
    throw std::runtime_error(std::string(format) + " header cut off");
  if (!line.empty() && line.back() == '\r')
    line.pop_back();
  return line;
}

// Legacy VTK: the POINTS line (the first after DATASET) and, in ASCII, the cells' lines.
MeshFileCounts legacyCounts(std::istream& in, double bytes)
{
  if (readHeaderLine(in, "VTK").rfind("# vtk DataFile", 0) != 0)
    throw std::runtime_error("not a VTK legacy file (no '# vtk DataFile' line)");
  readHeaderLine(in, "VTK"); // title
  const bool ascii = readHeaderLine(in, "VTK").rfind("ASCII", 0) == 0;
  MeshFileCounts counts;
  double need = 0;
  std::string line;
  while (std::getline(in, line))
  {
    if (line.empty() || !std::isupper(static_cast<unsigned char>(line[0])))
      continue; // a line of numbers
    std::istringstream words(line);
    std::string key, n, size;
    words >> key >> n >> size;
    if (key == "POINTS")
    {
      counts.known = true;
      counts.points = number(n, "POINTS");
      if ((need += counts.points * (ascii ? 6 : 12)) > bytes)
        tooMany(counts.points, "points", bytes);
      if (!ascii)
        break; // binary data follows
    }
    else if (key == "CELLS" || key == "POLYGONS" || key == "TRIANGLE_STRIPS")
    {
      const double cells = number(n, key);
      counts.cells += cells;
      if ((need += 2 * (size.empty() ? cells : number(size, key + " size"))) > bytes)
        tooMany(cells, "cells", bytes);
    }
  }
  return counts;
}

// PLY: each element's count times the fewest bytes one can take (ascii: 2 a property).
MeshFileCounts plyCounts(std::istream& in, double bytes)
{
  static const std::map<std::string, int> sizes = { { "char", 1 }, { "uchar", 1 }, { "int8", 1 },
    { "uint8", 1 }, { "short", 2 }, { "ushort", 2 }, { "int16", 2 }, { "uint16", 2 }, { "int", 4 },
    { "uint", 4 }, { "int32", 4 }, { "uint32", 4 }, { "float", 4 }, { "float32", 4 }, { "double", 8 },
    { "float64", 8 } };
  if (readHeaderLine(in, "PLY") != "ply")
    throw std::runtime_error("not a PLY file (no 'ply' line)");
  bool ascii = true;
  std::vector<std::pair<std::string, double>> elements; // name, count
  std::vector<double> least;                            // bytes per element at least
  MeshFileCounts counts;
  counts.known = true;
  for (std::size_t headerBytes = 0;;)
  {
    const std::string line = readHeaderLine(in, "PLY");
    if ((headerBytes += line.size() + 1) > maxHeaderBytes)
      throw std::runtime_error("PLY header longer than " + std::to_string(maxHeaderBytes) + " bytes");
    std::istringstream words(line);
    std::string key, a, b, c;
    words >> key >> a >> b >> c;
    if (key == "end_header")
      break;
    if (key == "format")
      ascii = a == "ascii";
    else if (key == "element")
      elements.emplace_back(a, number(b, "element " + a)), least.push_back(0);
    else if (key == "property" && !least.empty())
    {
      const bool list = a == "list";
      const auto type = sizes.find(list ? b : a);
      if (type == sizes.end())
        throw std::runtime_error("PLY property type '" + (list ? b : a) + "' unknown");
      least.back() += ascii ? 2 : type->second;
    }
  }
  double need = 0;
  for (std::size_t e = 0; e < elements.size(); ++e)
  {
    need += elements[e].second * least[e];
    if (elements[e].first == "vertex")
      counts.points = elements[e].second;
    else if (elements[e].first == "face")
      counts.cells = elements[e].second;
    if (need > bytes)
      tooMany(elements[e].second, elements[e].first == "vertex" ? "vertices" : (elements[e].first + "s").c_str(), bytes);
  }
  return counts;
}

} // namespace

MeshFileCounts readMeshFileCounts(const std::string& path)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in)
    throw std::runtime_error("cannot open the file");
  const double bytes = static_cast<double>(in.tellg());
  in.seekg(0);
  const std::string ext = lowerExtension(path);
  if (ext == ".vtu" || ext == ".vtp")
    return vtkXmlCounts(in, bytes);
  if (ext == ".vtk")
    return legacyCounts(in, bytes);
  if (ext == ".ply")
    return plyCounts(in, bytes);
  return {};
}

std::string meshFileShortfall(const std::string& path, RunSize run)
{
  try
  {
    const MeshFileCounts counts = readMeshFileCounts(path);
    run.vertices = counts.points;
    run.tets = counts.cells;
    return runMemoryShortfall(run);
  }
  catch (const std::runtime_error& e)
  {
    return e.what();
  }
}

} // namespace pillow
