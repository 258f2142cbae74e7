// Trivariate B-spline solid fitting (paper §5.3.3, eq. 24):
//   min (1 − λh − μh) E^h_fit + λh (E^h_u + E^h_v + E^h_w) + μh (E^h_uv + E^h_vw + E^h_uw)
//   s.t. Prop. 3 (or the certified det J > 0), boundary control points fixed.
#pragma once

#include "fitting/GFD.h"
#include "spline/BSpline.h"
#include "validity/SolidValidity.h"

namespace pillow
{

struct SolidFitOptions
{
  double lambdaH = 1e-4, muH = 1e-4;
  SolidValiditySettings validity;
  GFDOptions gfd = [] { GFDOptions o; o.epsilon = 1e-6; return o; }();
  double preconditionerFairness = 1e-6;
};

struct SolidFitResult
{
  BSplineSolid solid;
  GFDResult report;
};

/// Fits points at parameters uvw from a valid initial solid whose boundary control points
/// (its six faces) stay fixed.
SolidFitResult fitSolid(const BSplineSolid& initial, const Eigen::MatrixX3d& uvw,
  const Eigen::MatrixX3d& points, const SolidFitOptions& options = {});

} // namespace pillow
