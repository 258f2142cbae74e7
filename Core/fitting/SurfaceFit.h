// Boundary surface fitting (paper §5.3.2, eq. 20):
//   min (1 − λs − μs) E^s_fit + λs (E^s_u + E^s_v) + μs E^s_uv  s.t. Prop. 2, compatibility
//   (Prop. 3 on the corner sub-grids with the fitted surfaces of the same solid), boundary
//   control points fixed.
#pragma once

#include "fitting/GFD.h"
#include "spline/BSpline.h"

namespace pillow
{

/// Already fitted surfaces of the same solid at one corner of the surface (Fig. 6(b)): the
/// corner's (d_u+1)×(d_v+1) sub-control-polygon and theirs must satisfy Prop. 3.
struct SurfaceCompatibility
{
  int cornerU = 0, cornerV = 0;            // the corner: 0 at parameter start, 1 at the end
  std::array<int, 2> solidDirection{ 0, 1 }; // solid direction (0..2) of the surface's u and v
  std::array<bool, 2> reversed{ false, false }; // the solid's direction runs against u (v)
  std::array<Vectors, 3> fixed;             // per solid direction: the fitted surfaces' unit
                                            // difference vectors there, solid orientation
};

struct SurfaceFitOptions
{
  double lambdaS = 1e-4, muS = 1e-4;
  Prop2Test prop2 = Prop2Test::NormalSide;
  Prop3Test prop3 = Prop3Test::Fast;        // compatibility
  GFDOptions gfd = [] { GFDOptions o; o.epsilon = 1e-5; return o; }();
  double preconditionerFairness = 1e-6;
};

struct SurfaceFitResult
{
  BSplineSurface surface;
  GFDResult report;
};

/// Fits points at parameters uv (N×2) from a valid initial surface with fixed boundary.
SurfaceFitResult fitSurface(const BSplineSurface& initial, const Eigen::MatrixX2d& uv,
  const Eigen::MatrixX3d& points, const std::vector<SurfaceCompatibility>& compatibility = {},
  const SurfaceFitOptions& options = {});

} // namespace pillow
