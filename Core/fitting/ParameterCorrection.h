// Parameter correction (Hoschek 1988), beyond the paper: the parameters of fitted data points
// move to their foot points on the fitted curve or surface, so that the next fit measures the
// distance to the shape rather than to the point at a fixed parameter. The mesh's face maps
// crowd features (a crease, a limb) into little parameter area; a fit at fixed parameters then
// spends its control points on where along the surface each vertex lands.
#pragma once

#include "spline/BSpline.h"

namespace pillow
{

/// Moves each row of params (N×1, in the curve's domain) to the foot point of the matching
/// row of points on the curve: Gauss–Newton from the current parameter, kept in the domain,
/// each step kept only if the point comes closer. Only where the foot point is within reach
/// of the point: farther, the curve does not represent the point (a feature it misses), and
/// its foot point is no better a parameter than the one it has. Returns how many moved.
int correctParameters(const BSplineCurve& curve, const Eigen::MatrixX3d& points,
  Eigen::MatrixXd& params, double reach);

/// The same for points at parameters params (N×2) of a surface.
int correctParameters(const BSplineSurface& surface, const Eigen::MatrixX3d& points,
  Eigen::MatrixXd& params, double reach);

} // namespace pillow
