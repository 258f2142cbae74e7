// The knot lines of a B-spline solid: its parameter lines along each direction at every pair
// of break values of the other two directions, i.e. the edges of its Bézier elements, each
// shared edge once, evaluated exactly (evaluateSolid) at a fixed number of points per edge.
#pragma once

#include "spline/BSpline.h"

#include <vector>

namespace pillow
{

/// One knot line: running in `direction` (0 = u, 1 = v, 2 = w) from front() to back() at the
/// break values with indices `breaks` of the other two directions (in increasing order).
/// `points` has (elements along direction) * (pointsPerEdge - 1) + 1 rows: element edge e runs
/// through rows e * (pointsPerEdge - 1) .. (e + 1) * (pointsPerEdge - 1).
struct KnotLine
{
  int direction = 0;
  std::array<int, 2> breaks{};
  Eigen::MatrixX3d points;
};

/// The knot lines of h, direction 0 first; within a direction, the first of the two other
/// directions' break indices fastest. pointsPerEdge >= 2 (std::invalid_argument otherwise).
std::vector<KnotLine> knotLines(const BSplineSolid& h, int pointsPerEdge);

} // namespace pillow
