// The common form of the curve, surface and solid fitting problems (eqs. 16, 20, 24):
//   E = (1 − λ − μ) E_fit + λ Σ_dirs E_dir + μ Σ_{pairs of dirs} (T^a·T^b)²
// (E_dir: E^c_val / E^s_u,v / E^h_u,v,w; the μ-terms: E^s_uv / E^h_uv,vw,uw), minimized by the
// GFD algorithm with the least-squares Hessian as preconditioner.
#pragma once

#include "fitting/GFD.h"
#include "spline/KnotVector.h"

namespace pillow
{

struct GridFitSetup
{
  std::vector<KnotVector> bases; // 1, 2 or 3 directions
  ControlPoints initial;         // valid start, local index i + n0*(j + n1*k)
  Eigen::MatrixXd params;        // data parameters, one column per direction
  Eigen::MatrixX3d points;       // data points
  std::vector<char> fixed;       // per control point
  double lambda = 0, mu = 0;     // weights of the cone-spread and perpendicularity terms
  ValidityConstraint* validity = nullptr;
  GFDOptions gfd;
  double preconditionerFairness = 1e-6; // keeps the preconditioner definite where data are sparse
};

/// Assembles the energy and runs minimizeGFD from setup.initial.
GFDResult solveGridFit(const GridFitSetup& setup);

/// Mean length of the grid's edges (the GFD's characteristic length).
double meanEdgeLength(const ControlGrid& grid, const ControlPoints& X);

} // namespace pillow
