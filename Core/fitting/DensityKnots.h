// Beyond the paper (which uses uniform knots): knot vectors along the cube axes placed where
// the boundary surface is. The face maps crowd features (fingers, fins, ears) into small parts
// of their cube faces, where uniform knot spans are too wide to follow them.
#pragma once

#include "partition/PillowPartition.h"
#include "spline/KnotVector.h"

#include <array>

namespace pillow
{

/// Knot vectors of the cube axes x, y, z for grid[0..2] control points of degree `degree`:
/// the interior knots split [0,1] into spans of equal mass under the density
///   uniformShare * 1 + (1 - uniformShare) * (outer surface area per unit of the axis),
/// the area from the four outer faces that carry the axis, each outer-face vertex standing for
/// a third of its triangles' area. uniformShare in (0,1]; 1 gives the uniform knots. Axes
/// without such vertices stay uniform.
std::array<KnotVector, 3> densityAxisKnots(const PillowPartitionResult& partition,
  const std::array<int, 4>& grid, int degree, double uniformShare);

/// The same for one axis from parameter samples in [0,1] with weights >= 0 (all 0: uniform
/// knots); throws std::invalid_argument otherwise.
KnotVector densityKnots(const std::vector<double>& samples, const std::vector<double>& weights,
  int nCoefs, int degree, double uniformShare);

} // namespace pillow
