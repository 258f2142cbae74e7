// A boundary labelled with the squares of a polycube (one square per frustum of its pillowed
// polycube, PillowedPolycube.h) as the map onto the polycube needs it (DomainBoundary.h): the
// corners, where three or more squares meet, placed at the polycube vertex their squares share;
// the chains, where two squares meet along a polycube edge, from corner to corner. What the
// labels leave out of place (squares meeting where the polycube's do not, a polycube vertex
// without its corner) is refused.
#pragma once

#include "layout/PillowedPolycube.h"
#include "mesh/TetMesh.h"
#include "segmentation/DomainBoundary.h"

#include <vector>

namespace pillow
{

/// surface: the boundary surface; squareOfTriangle: per triangle the polycube's boundary square,
/// numbered as its frusta (PillowedPolycube::frustumOf). Throws std::runtime_error with a
/// one-line message where the labels do not meet like the polycube's squares.
DomainBoundary polycubeDomainBoundary(const TriMesh& surface, const std::vector<int>& squareOfTriangle,
  const PillowedPolycube& polycube);

/// The lattice points at the four corners of boundary square s, counterclockwise seen from
/// outside.
std::array<Eigen::Vector3i, 4> squareCorners(const PillowedPolycube& polycube, int s);

} // namespace pillow
