// Boundary curve fitting (paper §5.3.1, eq. 16):
//   min (1 − λc) E^c_fit + λc E^c_val  s.t. Prop. 1, compatibility (Prop. 2 with the fitted
//   curves of the same surface at a shared end point), P_0 and P_m fixed.
#pragma once

#include "fitting/GFD.h"
#include "spline/BSpline.h"

namespace pillow
{

/// A fitted neighbour curve sharing an end point of the curve being fitted (Fig. 6(a)): the
/// curve's d difference vectors at that point and the neighbour's must satisfy Prop. 2.
struct CurveCompatibility
{
  bool atEnd = false;   // the shared point is P_m (else P_0)
  bool reversed = false; // the surface's parameter along this curve runs from P_m to P_0
  Vectors neighbour;    // the neighbour's unit difference vectors at the shared point, in the
                        // surface's orientation of the other direction
};

struct CurveFitOptions
{
  double lambdaC = 1e-4;
  double maxAperture = kHalfPi;               // Prop. 1
  Prop2Test compatibility = Prop2Test::NormalSide;
  GFDOptions gfd = [] { GFDOptions o; o.epsilon = 1e-4; return o; }();
  double preconditionerFairness = 1e-6;
};

struct CurveFitResult
{
  BSplineCurve curve;
  GFDResult report;
};

/// Fits points (parameters t in the knot range) starting from a valid initial curve; its end
/// control points stay fixed (they are the data's end points V_0, V_Mc in the paper).
CurveFitResult fitCurve(const BSplineCurve& initial, const Eigen::VectorXd& t,
  const Eigen::MatrixX3d& points, const std::vector<CurveCompatibility>& compatibility = {},
  const CurveFitOptions& options = {});

} // namespace pillow
