// pillow-cli: plain C++ commands of the `pillow` script that need no ParaView.
//   pillow-cli check SOLIDS.xml [--mesh MESH]   prints the contract's `quality` JSON object.
//   pillow-cli fits MESH [--grid M,N,K,L] [--degree D] [--blocks B]   `run`'s check before it
//     reads MESH: silent where the file's header is sound and the run fits into memory.
// Bad input: one line "pillow: <file>: <problem>" on stderr and exit code 2.
#include "analysis/BoundaryDistance.h"
#include "analysis/Quality.h"
#include "base/JsonText.h"
#include "io/GismoXml.h"
#include "io/MeshFileHeader.h"
#ifdef PILLOW_CLI_MESH
#include "pillow_mesh_file.h"
#endif

#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>

namespace
{

const char* const kUsage = "usage: pillow check SOLIDS.xml [--mesh MESH | --analysis [--refinements N]]";

// The contract's fitting error ‖H(u_i) − V_i‖ needs every vertex's parameters u_i, which only
// `pillow run` knows; from a bare mesh, the boundary is what can be compared (interior
// vertices lie inside the solids, at distance 0).
const char* const kHelp =
  "usage: pillow check SOLIDS.xml [--mesh MESH | --analysis [--refinements N]]\n"
  "  Prints one JSON object: the quality of the G+Smo solids (min_scaled_jacobian: the least\n"
  "  value found, min_scaled_jacobian_lower: a certified bound below it, min_scaled_jacobian_at:\n"
  "  where (patch, element, uvw), min_scaled_jacobian_seconds: the time of that search;\n"
  "  avg_scaled_jacobian, low_sj_volume_ratio, certified_positive, uncertified_elements,\n"
  "  volume, ...).\n"
  "  --mesh MESH (.vtu .vtp .vtk .stl .ply .obj; a tet mesh or a closed surface) adds\n"
  "  fitting_error_rms_rel and fitting_error_max_rel: the RMS and max distance of the\n"
  "  mesh's boundary vertices to the closest point of the solids' outer boundary faces,\n"
  "  divided by the mesh's bounding-box diagonal, and fitting_error_points (their number);\n"
  "  and boundary_distance_rel {mesh_to_solid_max (the same max), solid_to_mesh_max and\n"
  "  solid_to_mesh_rms (samples of the solids' outer boundary to the mesh's boundary\n"
  "  triangles), max (the two-sided estimate)}, over the same diagonal; and\n"
  "  boundary_distance_at {mesh_to_solid, solid_to_mesh}: where each side's max is\n"
  "  reached (the mesh vertex, the sample of the solids' boundary; mesh coordinates).\n"
  "  --analysis instead solves a Poisson problem with a manufactured solution on the solids\n"
  "  with G+Smo's Python bindings (Tools/pillow_poisson.py) and prints per uniform refinement\n"
  "  (0..N, default 2) the DOFs, the relative L2 error and its convergence rate.\n";

int usage(const std::string& problem)
{
  std::cerr << "pillow: " << problem << " (" << kUsage << ")\n";
  return 2;
}

int fail(const std::string& path, const std::string& problem)
{
  std::cerr << "pillow: " << (problem.rfind(path + ": ", 0) == 0 ? problem : path + ": " + problem) << "\n";
  return 2;
}

// The one-line object `object` with `fields` ("\"a\":1,...") added at its end.
std::string withFields(std::string object, const std::string& fields)
{
  object.insert(object.size() - 1, "," + fields);
  return object;
}

std::string jsonPoint(const Eigen::Vector3d& x)
{
  return "[" + pillow::jsonNumber(x[0]) + "," + pillow::jsonNumber(x[1]) + "," + pillow::jsonNumber(x[2]) + "]";
}

// Both sides against the mesh's boundary surface; the mesh side by exact projection of its
// vertices (distancesToBoundary), which `run` replaces by a cheaper upper bound.
std::string meshDistanceFields(const pillow::MultiPatch& mp, const pillow::TriMesh& boundary)
{
  const Eigen::VectorXd d = pillow::distancesToBoundary(mp, boundary.vertices);
  const pillow::FitError e = pillow::relativeFitError(d, boundary.vertices);
  const pillow::TwoSidedDistance two = pillow::twoSidedBoundaryDistance(mp, boundary, d);
  return "\"fitting_error_rms_rel\":" + pillow::jsonNumber(e.rmsRel) +
    ",\"fitting_error_max_rel\":" + pillow::jsonNumber(e.maxRel) +
    ",\"fitting_error_points\":" + std::to_string(boundary.vertices.rows()) +
    ",\"boundary_distance_rel\":{\"mesh_to_solid_max\":" + pillow::jsonNumber(two.meshToSolidMax) +
    ",\"solid_to_mesh_max\":" + pillow::jsonNumber(two.solidToMeshMax) +
    ",\"solid_to_mesh_rms\":" + pillow::jsonNumber(two.solidToMeshRms) +
    ",\"max\":" + pillow::jsonNumber(two.max()) + "}" +
    ",\"boundary_distance_at\":{\"mesh_to_solid\":" + jsonPoint(two.meshToSolidAt) +
    ",\"solid_to_mesh\":" + jsonPoint(two.solidToMeshAt) + "}";
}

int check(int argc, char** argv)
{
  if (argc == 3 && (std::strcmp(argv[2], "--help") == 0 || std::strcmp(argv[2], "-h") == 0))
  {
    std::cout << kHelp;
    return 0;
  }
  if (argc < 3)
    return usage("check needs a solids file");
  const std::string path = argv[2];
  std::string mesh;
  for (int i = 3; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--mesh") == 0 && i + 1 < argc && mesh.empty())
      mesh = argv[++i];
    else
      return usage(std::string("check: unexpected argument '") + argv[i] + "'");
  }
  pillow::TriMesh boundary;
  if (!mesh.empty())
  {
#ifdef PILLOW_CLI_MESH
    std::string error;
    if (!pillow::readMeshBoundary(mesh, boundary, error))
      return fail(mesh, error);
#else
    return usage("check: --mesh needs the VTK readers (build with PILLOW_WITH_PARAVIEW=ON)");
#endif
  }
  try
  {
    const pillow::MultiPatch mp = pillow::readGismoXml(path);
    const pillow::QualityReport quality = pillow::assessQuality(mp.patches);
    std::string json = withFields(pillow::qualityJson(quality),
      "\"min_scaled_jacobian_seconds\":" + pillow::jsonNumber(quality.scaledJacobianSeconds));
    if (!mesh.empty())
      json = withFields(json, meshDistanceFields(mp, boundary));
    std::cout << json << "\n";
    return 0;
  }
  catch (const std::exception& e)
  {
    return fail(path, e.what());
  }
}

// `run`'s sizes against the memory (fitting/RunMemory.h) and the mesh file's header, before
// pvbatch reads it; the options as run checked them.
int fits(int argc, char** argv)
{
  if (argc < 3)
    return usage("fits needs a mesh file");
  pillow::RunSize run;
  for (int i = 3; i + 1 < argc; i += 2)
  {
    const std::string key = argv[i], value = argv[i + 1];
    std::array<int, 4>& g = run.grid;
    char end = 0;
    if (key == "--grid" && std::sscanf(value.c_str(), "%d,%d,%d,%d%c", &g[0], &g[1], &g[2], &g[3], &end) == 4)
      continue;
    if (key == "--degree" && std::sscanf(value.c_str(), "%d%c", &run.degree, &end) == 1)
      continue;
    if (key == "--blocks" && std::sscanf(value.c_str(), "%d%c", &run.blocks, &end) == 1)
      continue;
    return usage("fits: unexpected argument '" + key + " " + value + "'");
  }
  if (argc % 2 == 0)
    return usage(std::string("fits: unexpected argument '") + argv[argc - 1] + "'");
  const std::string problem = pillow::meshFileShortfall(argv[2], run);
  return problem.empty() ? 0 : fail(argv[2], problem);
}

} // namespace

int main(int argc, char** argv)
{
  if (argc >= 2 && std::strcmp(argv[1], "check") == 0)
    return check(argc, argv);
  if (argc >= 2 && std::strcmp(argv[1], "fits") == 0)
    return fits(argc, argv);
  return usage(argc < 2 ? "no command" : std::string("unknown command '") + argv[1] + "'");
}
