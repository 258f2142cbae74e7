// TetGen (libtet 1.5) on a closed, repaired surface: a tet mesh whose boundary is exactly the
// input surface (switch Y: no Steiner points on the boundary), quality-refined.
//
//   TetMesh mesh;  std::string error;
//   bool ok = tetrahedralizeSurface(surface, options, mesh, error);
// The first surface.vertices.rows() vertices of the mesh are the surface's, in order.
#pragma once

#include "mesh/TetMesh.h"

#include <string>

namespace pillow
{

struct TetGenOptions
{
  double maxRadiusEdgeRatio = 1.5; // TetGen -q bound; <= 0: no quality refinement
  double minDihedralAngle = 0.0;   // degrees, TetGen -q.../angle; 0: TetGen's default
  double maxVolume = 0.0;          // TetGen -a bound; 0: automatic (automaticMaxVolume)
};

/// Volume bound: the enclosed volume over max(triangles / 4, 20000). Fine surfaces are
/// meshed by TetGen's quality grading from the fixed boundary (the bound only evens out the
/// deep inside); coarse ones (a 12-triangle cube) still get an inside fine enough to
/// parameterize (about 20000 tets or more).
double automaticMaxVolume(const TriMesh& surface);

/// TetGen's switch string for the options ("pYzQ" plus q and a).
std::string tetgenSwitches(const TetGenOptions& options, const TriMesh& surface);

/// Tetrahedralizes a closed, manifold, self-intersection-free surface. Tets come out
/// positively oriented (TetMesh.h). false and a one-line reason when TetGen fails.
bool tetrahedralizeSurface(
  const TriMesh& surface, const TetGenOptions& options, TetMesh& mesh, std::string& error);

} // namespace pillow
