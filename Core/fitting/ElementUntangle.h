// Untangling of the Bézier elements a sampled start leaves without det J > 0 (beyond the
// paper's §5.2 repair, which smooths the control net). det J is affine in the position of one
// control point (the terms with its move twice vanish), so for each point the exact change of
// every det J Bernstein coefficient around it is known from three probes: the point moves
// where the squared shortfall of those coefficients below a small margin drops most, and only
// if every element certified before stays certified (CertifiedValidity).
//
//   int left = untangleElements(solids, grids, points, steps, X);
#pragma once

#include "spline/BSpline.h"
#include "spline/ControlGrid.h"

#include <vector>

namespace pillow
{

/// solids: the knot vectors (solid s has its control points at the rows grids[s] of X);
/// points: the rows that may move, with steps: the longest move of each per sweep (a local
/// length). X is moved in place. Returns the number of elements still not certified
/// positive (certifyDepth subdivisions).
int untangleElements(const std::vector<BSplineSolid>& solids, const std::vector<ControlGrid>& grids,
  const std::vector<int>& points, const std::vector<double>& steps, ControlPoints& X,
  int sweeps = 30, int certifyDepth = 4);

} // namespace pillow
