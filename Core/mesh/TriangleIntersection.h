// Self-intersections of a triangle surface: pairs of triangles that cross or touch, found
// with a uniform grid over the triangles' bounding boxes (near-linear in the triangle count).
// Touching counts as intersecting for triangles without a common vertex, since a mesher
// cannot recover either; triangles sharing one vertex intersect when an opposite edge of one
// meets the other; triangles sharing an edge are not tested (a fold shows up elsewhere).
#pragma once

#include "mesh/TetMesh.h"

#include <utility>
#include <vector>

namespace pillow
{

/// Whether triangles (p0,p1,p2) and (q0,q1,q2) without common vertices intersect (closed
/// triangles, coplanar overlaps included). Orientation tests in double precision.
bool trianglesIntersect(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
  const Eigen::Vector3d& p2, const Eigen::Vector3d& q0, const Eigen::Vector3d& q1,
  const Eigen::Vector3d& q2);

/// Whether the closed segment (s0,s1) meets the closed triangle (a,b,c) at a point where it
/// crosses the triangle's plane (segments lying in the plane: false).
bool segmentCrossesTriangle(const Eigen::Vector3d& s0, const Eigen::Vector3d& s1,
  const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// All intersecting pairs (i < j) of triangles of the surface, sorted.
std::vector<std::pair<int, int>> selfIntersections(const TriMesh& surface);

} // namespace pillow
