// Files made to hurt a reader: counts far beyond the bytes, deep nesting, entity tricks (the
// billion laughs, external entities), huge and tiny numbers, oversized files and truncation.
// The G+Smo reader and the mesh files' header check refuse each with one line, before any
// memory is taken for what the file claims.
#include "io/GismoXml.h"
#include "io/MeshFileHeader.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

using namespace pillow;

namespace
{

const std::string kTet = "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
                         "0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points><Cells>"
                         "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray>"
                         "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4</DataArray>"
                         "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray></Cells>";

std::string vtu(const std::string& piece, const std::string& body = kTet, const std::string& prolog = "")
{
  return "<?xml version=\"1.0\"?>\n" + prolog + "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\">"
    "<UnstructuredGrid><Piece " + piece + ">" + body + "</Piece></UnstructuredGrid></VTKFile>\n";
}

// The billion laughs: ten entities, each ten of the one before (10^9 "lol"s from 1 kB).
std::string laughs()
{
  std::string dtd = "<!DOCTYPE lolz [<!ENTITY lol0 \"lol\">";
  for (int i = 1; i < 10; ++i)
  {
    dtd += "<!ENTITY lol" + std::to_string(i) + " \"";
    for (int k = 0; k < 10; ++k)
      dtd += "&lol" + std::to_string(i - 1) + ";";
    dtd += "\">";
  }
  return dtd + "]>";
}

const std::string kExternal = "<!DOCTYPE x [<!ENTITY e SYSTEM \"file:///etc/passwd\">]>";

std::string written(const std::string& name, const std::string& text)
{
  const std::string path = "hostile_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The one-line message readMeshFileCounts throws for the file, or "" where it accepts it.
std::string meshRefusal(const std::string& name, const std::string& text)
{
  const std::string path = written(name, text);
  std::string message;
  try
  {
    readMeshFileCounts(path);
  }
  catch (const std::runtime_error& e)
  {
    message = e.what();
  }
  std::remove(path.c_str());
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  return message;
}

std::string gismoRefusal(const std::string& text)
{
  try
  {
    parseGismoXml(text);
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e.what();
  }
  return "";
}

// One cube patch in G+Smo's format, of the given degree, knots and first coefficient.
std::string gismoCube(int degree, const std::string& knots, const std::string& first = "0")
{
  std::string basis;
  for (int d = 0; d < 3; ++d)
    basis += "<Basis type=\"BSplineBasis\" index=\"" + std::to_string(d) + "\"><KnotVector degree=\"" +
      std::to_string(degree) + "\">" + knots + "</KnotVector></Basis>";
  std::string coefs;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        coefs += (coefs.empty() ? first : " " + std::to_string(i)) + " " + std::to_string(j) + " " + std::to_string(k);
  return "<xml><Geometry type=\"TensorBSpline3\" id=\"0\"><Basis type=\"TensorBSplineBasis3\">" + basis +
    "</Basis><coefs geoDim=\"3\">" + coefs + "</coefs></Geometry></xml>";
}

} // namespace

TEST(HostileFiles, MeshHeadersThatClaimMoreThanTheFileHolds)
{
  // A tet as VTK writes it: its counts, nothing refused.
  const std::string good = written("tet.vtu", vtu("NumberOfPoints=\"4\" NumberOfCells=\"1\""));
  const MeshFileCounts c = readMeshFileCounts(good);
  EXPECT_TRUE(c.known);
  EXPECT_EQ(c.points, 4);
  EXPECT_EQ(c.cells, 1);
  std::remove(good.c_str());

  EXPECT_NE(meshRefusal("points.vtu", vtu("NumberOfPoints=\"1000000000\" NumberOfCells=\"1\""))
              .find("declares 1000000000 points, more than its "), std::string::npos);
  EXPECT_NE(meshRefusal("cells.vtu", vtu("NumberOfPoints=\"4\" NumberOfCells=\"1500000000\"")).find("bytes can hold"),
    std::string::npos);
  EXPECT_NE(meshRefusal("count.vtu", vtu("NumberOfPoints=\"99999999999999999999\" NumberOfCells=\"1\""))
              .find("NumberOfPoints '99999999999999999999' is not a count"), std::string::npos);
  // Compressed arrays may hold many points in few bytes: counts only (the memory check's).
  const std::string zipped = written("zipped.vtu", std::regex_replace(vtu("NumberOfPoints=\"1000000000\" NumberOfCells=\"1\""),
    std::regex("version=\"1.0\">"), "version=\"1.0\" compressor=\"vtkZLibDataCompressor\">"));
  EXPECT_EQ(readMeshFileCounts(zipped).points, 1e9);
  std::remove(zipped.c_str());
  // Raw appended data ('<' and '>' among its bytes) is not markup.
  std::string appended = vtu("NumberOfPoints=\"4\" NumberOfCells=\"1\"", "");
  appended.insert(appended.rfind("</VTKFile>"), "<AppendedData encoding=\"raw\">_<<</>>><a>" + std::string(64, '\0'));
  const std::string raw = written("raw.vtu", appended.substr(0, appended.rfind("</VTKFile>")));
  EXPECT_EQ(readMeshFileCounts(raw).points, 4);
  std::remove(raw.c_str());

  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_NE(meshRefusal("vertices.ply", ply + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").find("declares 4000000000 vertices"),
    std::string::npos);
  EXPECT_NE(meshRefusal("cut.ply", ply.substr(0, 47)).find("PLY header cut off"), std::string::npos);
  EXPECT_NE(meshRefusal("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n")
              .find("PLY property type 'quad' unknown"), std::string::npos);
  EXPECT_NE(meshRefusal("points.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                                      "POINTS 2000000000 float\n0 0 0 1 0 0 0 1 0\n")
              .find("declares 2000000000 points"), std::string::npos);
  EXPECT_NE(meshRefusal("cells.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                                     "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1500000000 7500000000\n4 0 1 2 3\n")
              .find("bytes can hold"), std::string::npos);
}

TEST(HostileFiles, MeshMarkupTricks)
{
  std::string deep;
  for (int i = 0; i < 200000; ++i)
    deep += "<a>";
  EXPECT_NE(meshRefusal("deep.vtu", vtu("NumberOfPoints=\"4\" NumberOfCells=\"1\"", deep)).find("nested deeper than 32"),
    std::string::npos);
  for (const std::string& prolog : { laughs(), kExternal })
    EXPECT_NE(meshRefusal("dtd.vtu", vtu("NumberOfPoints=\"4\" NumberOfCells=\"1\"", kTet, prolog))
                .find("document type declarations"), std::string::npos);
  // Merely malformed XML is VTK's parser's to report (it names the line and column).
  const std::string good = vtu("NumberOfPoints=\"4\" NumberOfCells=\"1\"");
  EXPECT_EQ(meshRefusal("cut.vtu", good.substr(0, good.size() / 2)), "");
  EXPECT_EQ(meshRefusal("unmatched.vtu", "</VTKFile>" + good), "");
  // Comments and CDATA may hold anything, a '>' too.
  EXPECT_EQ(meshRefusal("comment.vtu", vtu("NumberOfPoints=\"4\" NumberOfCells=\"1\"", "<!-- <a> > -->" + kTet +
                                         "<![CDATA[<b>>]]>")), "");
}

TEST(HostileFiles, GismoEntityTricksAndNesting)
{
  const std::string cube = gismoCube(1, "0 0 1 1");
  ASSERT_EQ(gismoRefusal(cube), "");
  EXPECT_NE(gismoRefusal(laughs() + cube).find("document type declarations (DTD) are not supported"), std::string::npos);
  EXPECT_NE(gismoRefusal(kExternal + cube).find("DTD"), std::string::npos);
  EXPECT_NE(gismoRefusal("<xml>&e;</xml>").find("unknown entity &e;"), std::string::npos);
  std::string deep = "<xml>";
  for (int i = 0; i < 100000; ++i)
    deep += "<a>";
  EXPECT_NE(gismoRefusal(deep).find("nested deeper than 64 levels"), std::string::npos);
  // A million elements and one: refused at the limit, not after building them all.
  std::string many = "<xml>";
  for (int i = 0; i < 1000001; ++i)
    many += "<a/>";
  EXPECT_NE(gismoRefusal(many + "</xml>").find("more than 1000000 elements"), std::string::npos);
  EXPECT_NE(gismoRefusal(cube.substr(0, cube.find("</coefs>"))).find("unexpected end of document inside <coefs>"),
    std::string::npos);
}

TEST(HostileFiles, GismoNumbersACheckCannotTake)
{
  // Coefficients of any finite size are read (a round trip is exact); det J overflows for
  // huge ones, and the quality check then certifies nothing. Knots are bounded.
  EXPECT_EQ(gismoRefusal(gismoCube(1, "0 0 1 1", "1e308")), "");
  EXPECT_NE(gismoRefusal(gismoCube(1, "0 0 1 1", "1e999")).find("'1e999' is not a number"), std::string::npos);
  EXPECT_NE(gismoRefusal(gismoCube(1, "-1e300 -1e300 1e300 1e300")).find("-1e+300 is beyond ±1e+50"), std::string::npos);
  EXPECT_NE(gismoRefusal(gismoCube(1, "0 0 1e-320 1e-320")).find("shorter than 1e-50"),
    std::string::npos);
  EXPECT_NE(gismoRefusal(gismoCube(24, "0 0 1 1")).find("degree 24 (must be 1..10)"), std::string::npos);
  EXPECT_NE(gismoRefusal(gismoCube(1000000000, "0 0 1 1")).find("degree 1000000000 (must be 1..10)"), std::string::npos);
}

TEST(HostileFiles, OversizedGismoFileIsRefusedUnread)
{
  // Two gigabytes that take no disk (a sparse file): refused by its size, not read.
  const std::string path = "hostile_huge.xml";
  std::ofstream(path) << "<xml>";
  std::filesystem::resize_file(path, std::uintmax_t(2) << 30);
  try
  {
    readGismoXml(path);
    ADD_FAILURE();
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()), path + ": 2147483648 bytes, more than the 1073741824 a solids file may have");
  }
  std::remove(path.c_str());
}
