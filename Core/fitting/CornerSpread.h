// Corner spreading of the sampled pillow solids (beyond the paper, before the §5.2 repair). At
// an outer cube corner three frusta meet, and each can have det J > 0 there only if the three
// outer curves leaving the corner positively span the surface's tangent plane: every patch
// corner angle below 180°. An automatic segmentation of a smooth surface does not promise that
// (chains can leave a corner side by side). Where the widest angle between the curves' first
// control points exceeds maxGapDeg (or their cyclic order is not the cube's), the control
// points around the corner are turned about the surface normal, angle by angle (a piecewise
// linear warp of the three sectors onto 120° each), fading over `rings` grid rings.
//
//   CornerSpreadReport r = spreadCorners(topology, neighbours, X);  // X: global control points
#pragma once

#include "layout/PillowTopology.h"

#include <Eigen/Dense>

#include <vector>

namespace pillow
{

struct CornerSpreadReport
{
  int spread = 0;          // corners warped
  double maxGapBefore = 0; // widest angle between consecutive curves at any corner (degrees)
  double maxGapAfter = 0;
};

/// X: global control points (gatherGlobal); neighbours: grid neighbours of each global point.
CornerSpreadReport spreadCorners(const PillowTopology& topo, const std::vector<std::vector<int>>& neighbours,
  Eigen::MatrixX3d& X, double maxGapDeg = 150.0, int rings = 3);

} // namespace pillow
