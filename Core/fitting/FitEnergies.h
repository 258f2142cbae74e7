// The energies of the fitting problems (paper §5.3, eqs. 16, 20, 24, 25), each with its exact
// gradient with respect to the control points (rows of X), for the GFD algorithm (GFD.h).
// Normalisation (beyond the paper, so that one set of weights fits every model): E_fit is
// divided by (number of points × L²), L the data's bounding-box diagonal (it is the squared
// relative RMS error); E_fair by L²; E_smooth is a mean over the interface pairs. The cone
// energies are already scale-free.
#pragma once

#include "spline/BSpline.h"
#include "spline/ControlGrid.h"
#include "spline/KnotVector.h"
#include "validity/EdgeList.h"

#include <Eigen/Sparse>
#include <vector>

namespace pillow
{

using SparseRows = Eigen::SparseMatrix<double, Eigen::RowMajor>;
using SparseMatrix = Eigen::SparseMatrix<double>;

/// Row j: the tensor-product basis functions at params.row(j) (one column per direction of
/// bases), columns indexed like the grid's local points i + n0*(j + n1*k).
SparseRows basisMatrix(const std::vector<KnotVector>& bases, const Eigen::MatrixXd& params);

/// AᵀA of basisMatrix(bases, params), accumulated point by point into the grid's band
/// (|i − i'| <= degree per direction): O(N·((p+1)^3)²), no sparse-sparse product.
SparseMatrix basisGramMatrix(const std::vector<KnotVector>& bases, const Eigen::MatrixXd& params);

/// Diagonal of the bounding box of the rows of P (0 for fewer than one row).
double boundingBoxDiagonal(const Eigen::MatrixX3d& P);

/// E_fit = Σ_j ‖(A X)_j − V_j‖² · scale, scale = 1 / (N L²): eq. 18, 22 and E^c_fit.
struct FitTerm
{
  SparseRows A;
  SparseMatrix AtA; // AᵀA (basisGramMatrix)
  Eigen::MatrixX3d V;
  double scale = 1;
  /// Value; adds weight·∇E_fit = weight·2·scale·Aᵀ(AX − V) to *grad when given.
  double value(const ControlPoints& X, double weight, ControlPoints* grad) const;
};
FitTerm makeFitTerm(const std::vector<KnotVector>& bases, const Eigen::MatrixXd& params,
  const Eigen::MatrixX3d& points);

/// (1/N) Σ_e (1 − T_e·T) = 1 − ‖Σ_e T_e‖/N over N edges, T the normalized sum of the unit
/// edge vectors T_e: E^c_val, E^s_u, E^s_v, E^h_u, E^h_v, E^h_w (eqs. 19, 23). Adds
/// weight·gradient to *grad when given. Zero-length edges contribute T_e = 0.
double coneSpreadEnergy(const ControlPoints& X, const EdgeList& edges, double weight,
  ControlPoints* grad);

/// (T^a·T^b)² with T^a, T^b the normalized sums over two edge sets: E^s_uv, E^h_uv, E^h_vw,
/// E^h_uw.
double perpendicularityEnergy(const ControlPoints& X, const EdgeList& a, const EdgeList& b,
  double weight, ControlPoints* grad);

/// One pair of Prop. 4: edge P_{ij,l} − P_{ij,l−1} of one solid and Q_{ij1} − Q_{ij0} of its
/// neighbour (rows of the shared point array), both pointing across the interface.
struct EdgePair
{
  std::pair<int, int> first, second;
};

/// E_smooth = (1/P) Σ_pairs (1 − T_1·T_2) (eq. 25, as a mean).
double smoothnessEnergy(const ControlPoints& X, const std::vector<EdgePair>& pairs, double weight,
  ControlPoints* grad);

/// The thin-plate fairness integral of a grid (eq. 25, E_fair) by the composite trapezoidal
/// rule: ∫ Σ_{a<=b} (2 - δ_ab) ‖∂²H/∂a∂b‖² = Σ_coords xᵀ K x. The tensor-product rule makes K a
/// sum of Kronecker products of 1-D matrices Σ_q w_q N^(r)(t_q) N^(r)(t_q)ᵀ, r = 0, 1, 2.
class FairnessOperator
{
public:
  /// samplesPerSpan: trapezoid sub-intervals per knot span (each span exactly, in its own
  /// polynomial piece).
  FairnessOperator(const std::vector<KnotVector>& bases, int samplesPerSpan = 4);
  int numPoints() const { return n_[0] * n_[1] * n_[2]; }
  /// K x for the local points' coordinates (rows of x), matrix-free.
  Eigen::MatrixX3d apply(const Eigen::MatrixX3d& x) const;
  /// The diagonal of K.
  Eigen::VectorXd diagonal() const;
  /// K assembled once as a sparse matrix (local point indices).
  SparseMatrix assemble() const;
  /// weight · Σ_coords xᵀKx; adds its gradient 2·weight·Kx to *grad when given.
  double value(const Eigen::MatrixX3d& x, double weight, Eigen::MatrixX3d* grad) const;

private:
  int dim_;
  std::array<int, 3> n_{ 1, 1, 1 };
  std::array<int, 3> p_{ 0, 0, 0 };
  std::array<std::array<Eigen::MatrixXd, 3>, 3> F_; // F_[direction][order]
  std::vector<std::pair<std::array<int, 3>, double>> terms_; // derivative orders, weight
};

} // namespace pillow
