// Sparse least squares for the E_fit term (eqs. 18, 22, E^c_fit) with fixed control points and
// a small fairness regularization: the normal equations ((2/(N L²)) AᵀA + (2μ/L²) K) on the
// free points, factorized once (Eigen SimplicialLDLT). Used for `--method single` (one solid
// over the whole cube, no validity constraint) and as the GFD's preconditioner (GFD.h), whose
// first step then heads for the least-squares solution wherever validity allows.
#pragma once

#include "fitting/FitEnergies.h"
#include "spline/BSpline.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <memory>

namespace pillow
{

/// Solves M_ff y_f = r_f for a symmetric positive definite M restricted to the free points
/// (fixed[i] != 0 marks a fixed point); y is 0 on fixed rows. Up to directLimit unknowns in the
/// largest set of free points coupled through M_ff by SimplicialLDLT; beyond, the fill of a 3-D
/// tensor grid's factor grows like n^{5/3} and conjugate gradients (Jacobi preconditioned,
/// relative residual cgTolerance) are used. The fill stays inside each coupled set, so
/// independent sets (eq. 25: the inner points of the 7 solids) count one by one.
class FreePointSolver
{
public:
  FreePointSolver(const SparseMatrix& M, const std::vector<char>& fixed, int directLimit = 4000,
    double cgTolerance = 1e-10, int cgMaxIterations = 2000);
  /// False when M_ff is not positive definite (singular system).
  bool ok() const { return ok_; }
  Eigen::MatrixX3d solve(const Eigen::MatrixX3d& rhs) const;

private:
  std::vector<int> freeIndex_; // point -> free unknown, -1 if fixed
  std::vector<int> freePoints_;
  std::shared_ptr<Eigen::SimplicialLDLT<SparseMatrix>> ldlt_;
  std::shared_ptr<SparseMatrix> Mff_; // the iterative solver keeps a reference to it
  std::shared_ptr<Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper>> cg_;
  bool ok_ = false;
};

/// Hessian of E_fit + fairness·E_fair/L² (the quadratic part of the fitting energies):
/// 2·fit.scale·AᵀA + 2·fairness·K/L², L the data's bounding-box diagonal.
SparseMatrix leastSquaresHessian(const FitTerm& fit, const SparseMatrix& K, double fairness);

/// min E_fit + fairness·E_fair/L² over the free points, fixed points kept at X0 (bit for bit).
/// Throws std::runtime_error when the system is singular (no data and no regularization).
ControlPoints leastSquaresFit(const FitTerm& fit, const SparseMatrix& K, double fairness,
  const ControlPoints& X0, const std::vector<char>& fixed);

struct LeastSquaresOptions
{
  double fairness = 1e-6; // μ: weight of E_fair/L² against the normalized E_fit
  int samplesPerSpan = 4; // trapezoidal rule of E_fair
};

/// `--method single`: the solid on `basis` fitting points at params (rows in [0,1]^3), no
/// fixed points and no validity constraint.
BSplineSolid fitSolidLeastSquares(const std::array<KnotVector, 3>& basis,
  const Eigen::MatrixX3d& params, const Eigen::MatrixX3d& points, const LeastSquaresOptions& options = {});

} // namespace pillow
