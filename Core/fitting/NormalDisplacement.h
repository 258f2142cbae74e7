// Beyond the paper: how far surfaces move off where they were, along their normals. The quality
// pass (JacobianPass.h, pillowRaiseJacobian) slides the outer control points; straight moves
// in the tangent plane leave a curved surface outwards, and the volume grows with the surface's
// curvature (Testing/MEASUREMENTS.md).
// With S0 the reference surfaces and n0 their unit normals at the samples u_s (gauss points
// per span and direction),
//   E_n(X) = Σ_s ((S(u_s) − S0(u_s)) · n0_s)²,
// a quadratic in the control points, as S is linear in them: the moves within the surface cost
// nothing to first order, the moves off it (a bulge) what their square does.
#pragma once

#include "spline/BSpline.h"

#include <Eigen/Sparse>

#include <array>
#include <vector>

namespace pillow
{

class NormalDisplacement
{
public:
  /// surfaces: the reference surfaces; rows[f][l]: the row of the point array holding control
  /// point l of surface f (a row may be shared by several surfaces). numRows: rows of X.
  NormalDisplacement(const std::vector<BSplineSurface>& surfaces,
    const std::vector<std::vector<int>>& rows, int numRows, int gaussPoints = 4);

  /// weight · E_n(X); adds weight · ∇E_n to *grad when given.
  double value(const ControlPoints& X, double weight, ControlPoints* grad) const;
  /// weight times the 3×3 diagonal blocks of the Hessian, 2 Σ_s N_l(u_s)² n0_s n0_sᵀ, per row.
  std::vector<Eigen::Matrix3d> curvature(double weight) const;
  int numSamples() const { return static_cast<int>(offset_.size()); }

private:
  // (S(u_s) − S0(u_s)) · n0_s = Σ_c (B_c X)_s − offset_s.
  std::vector<Eigen::Matrix3d> blocks_; // Hessian blocks without the weight, per row
  std::array<Eigen::SparseMatrix<double, Eigen::RowMajor>, 3> B_;
  Eigen::VectorXd offset_;
};

} // namespace pillow
