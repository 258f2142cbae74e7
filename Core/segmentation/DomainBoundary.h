// What a volume map onto a domain bounded by axis-aligned squares needs of the boundary: the
// unit cube's six faces (paper §5.1, from a CubeSegmentation) or a pillowed polycube's boundary
// squares (PolycubeSegmentation.h). Per boundary triangle its square; per square the direction
// it faces (label 2·axis + side, as a cube patch's: -X +X -Y +Y -Z +Z) and the plane it lies in;
// the corners, boundary vertices at the squares' corners, with their domain points; the chains
// of boundary vertices along the edges where two squares meet, from corner to corner.
#pragma once

#include "segmentation/CubeSegmentationTypes.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace pillow
{

struct DomainBoundary
{
  std::vector<int> squareOfTriangle; // per triangle of the boundary surface
  std::vector<int> squareLabel;      // per square: 2 axis + side (0..5)
  std::vector<double> squarePlane;   // per square: its coordinate along its axis
  std::vector<int> cornerVertex;     // boundary-surface vertex ids
  std::vector<Eigen::Vector3d> cornerPoint; // ... and their domain points
  std::vector<std::vector<int>> chains;     // boundary-surface vertex ids, corner to corner
  std::vector<std::array<int, 2>> chainCorners; // per chain: its first and last corner
  double volume = 1;                 // of the domain
};

/// The unit cube's: patch p the square of label p on the plane p%2, the 8 cube corners and the
/// 12 edge chains as the segmentation numbers them.
DomainBoundary cubeDomainBoundary(const CubeSegmentation& segmentation);

} // namespace pillow
