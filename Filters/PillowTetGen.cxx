#include "PillowTetGen.h"

#include "mesh/MeshValidation.h"
#include "mesh/SurfaceRepair.h"

#include <tetgen.h>

#include <cmath>
#include <sstream>
#include <vector>

namespace pillow
{

namespace
{
// TetGen's exit codes (terminatetetgen in tetgen.h) as messages.
std::string tetgenError(int code)
{
  switch (code)
  {
    case 1:
      return "TetGen ran out of memory";
    case 2:
      return "TetGen hit an internal error";
    case 3:
      return "TetGen found a self-intersection of the surface";
    case 4:
      return "TetGen found a very small input feature (below its tolerance)";
    case 5:
      return "TetGen found two very close surface facets";
    case 10:
      return "TetGen found an input error";
    default:
      return "TetGen failed with code " + std::to_string(code);
  }
}
} // namespace

double automaticMaxVolume(const TriMesh& s)
{
  const double count = std::max(20000.0, static_cast<double>(s.triangles.rows()) / 4);
  return std::abs(enclosedVolume(s)) / count;
}

std::string tetgenSwitches(const TetGenOptions& o, const TriMesh& surface)
{
  std::ostringstream sw;
  sw.precision(6);
  sw << "pYzQ";
  if (o.maxRadiusEdgeRatio > 0)
  {
    sw << "q" << o.maxRadiusEdgeRatio;
    if (o.minDihedralAngle > 0)
      sw << "/" << o.minDihedralAngle;
  }
  sw << "a" << std::scientific << (o.maxVolume > 0 ? o.maxVolume : automaticMaxVolume(surface));
  return sw.str();
}

bool tetrahedralizeSurface(
  const TriMesh& surface, const TetGenOptions& options, TetMesh& mesh, std::string& error)
{
  tetgenio in, out; // tetgenio frees its arrays with delete[]
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(surface.vertices.rows());
  in.pointlist = new REAL[3 * in.numberofpoints];
  for (int i = 0; i < in.numberofpoints; ++i)
    for (int d = 0; d < 3; ++d)
      in.pointlist[3 * i + d] = surface.vertices(i, d);
  in.numberoffacets = static_cast<int>(surface.triangles.rows());
  in.facetlist = new tetgenio::facet[in.numberoffacets];
  for (int t = 0; t < in.numberoffacets; ++t)
  {
    tetgenio::facet& f = in.facetlist[t];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&f.polygonlist[0]);
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3];
    for (int c = 0; c < 3; ++c)
      f.polygonlist[0].vertexlist[c] = surface.triangles(t, c);
  }
  std::string switches = tetgenSwitches(options, surface);
  try
  {
    tetrahedralize(&switches[0], &in, &out);
  }
  catch (int code)
  {
    error = tetgenError(code) + " (switches " + switches + ")";
    return false;
  }
  if (out.numberoftetrahedra == 0 || out.numberofcorners < 4)
  {
    error = "TetGen produced no tetrahedra (switches " + switches + ")";
    return false;
  }
  mesh.vertices.resize(out.numberofpoints, 3);
  for (int i = 0; i < out.numberofpoints; ++i)
    for (int d = 0; d < 3; ++d)
      mesh.vertices(i, d) = out.pointlist[3 * i + d];
  mesh.tets.resize(out.numberoftetrahedra, 4);
  double volume = 0;
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    for (int k = 0; k < 4; ++k)
      mesh.tets(t, k) = out.tetrahedronlist[t * out.numberofcorners + k];
    volume += tetVolume(mesh, t);
  }
  // TetGen's orientation convention is the opposite of TetMesh.h's; flip by the total so a
  // mixed orientation would still show in validateTetMesh.
  if (volume < 0)
    mesh.tets.col(1).swap(mesh.tets.col(2));
  return true;
}

} // namespace pillow
