// Exact Bézier extraction: a B-spline solid as its polynomial pieces in Bernstein form.
#pragma once

#include "spline/BSpline.h"

#include <vector>

namespace pillow
{

/// One polynomial piece of a solid: Bernstein control points over a parameter box.
struct BezierElement
{
  std::array<int, 3> element{};  // element index per direction
  std::array<int, 3> degree{};
  Eigen::Vector3d lo, hi;        // parameter box [lo, hi] of the piece
  ControlPoints coefs;           // (degree+1)^3 rows, index a + (p0+1)*(b + (p1+1)*c)
};

/// All elements of h, element index 0 fastest. Knots are inserted up to multiplicity equal to
/// the degree (Boehm), so the pieces reproduce h exactly.
std::vector<BezierElement> extractBezier(const BSplineSolid& h);

/// The point of a Bézier element at local coordinates s in [0,1]^3 (de Casteljau).
Eigen::Vector3d evaluateBezier(const BezierElement& e, const Eigen::Vector3d& s);

} // namespace pillow
