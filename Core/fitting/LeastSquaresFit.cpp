#include "fitting/LeastSquaresFit.h"

#include "base/UnionFind.h"

#include <algorithm>
#include <stdexcept>

namespace pillow
{

namespace
{
// Unknowns of the largest set of rows coupled (directly or through others) by non-zeros of M.
int largestCoupledSet(const SparseMatrix& M)
{
  UnionFind sets(static_cast<int>(M.rows()));
  for (int c = 0; c < M.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(M, c); it; ++it)
      sets.unite(static_cast<int>(it.row()), c);
  int count = 0;
  const std::vector<int> label = sets.labels(count);
  std::vector<int> size(count, 0);
  for (int l : label)
    ++size[l];
  return size.empty() ? 0 : *std::max_element(size.begin(), size.end());
}
} // namespace

FreePointSolver::FreePointSolver(const SparseMatrix& M, const std::vector<char>& fixed,
  int directLimit, double cgTolerance, int cgMaxIterations)
{
  const int n = static_cast<int>(M.rows());
  if (M.cols() != n || static_cast<int>(fixed.size()) != n)
    throw std::invalid_argument("FreePointSolver: square matrix and one flag per point needed");
  freeIndex_.assign(n, -1);
  for (int i = 0; i < n; ++i)
    if (!fixed[i])
    {
      freeIndex_[i] = static_cast<int>(freePoints_.size());
      freePoints_.push_back(i);
    }
  const int nf = static_cast<int>(freePoints_.size());
  SparseMatrix Mff(nf, nf);
  Mff.reserve(M.nonZeros());
  for (int c : freePoints_)
  {
    Mff.startVec(freeIndex_[c]);
    // Free rows keep their order (the index map is increasing).
    for (SparseMatrix::InnerIterator it(M, c); it; ++it)
      if (freeIndex_[it.row()] >= 0)
        Mff.insertBack(freeIndex_[it.row()], freeIndex_[c]) = it.value();
  }
  Mff.finalize();
  if (nf == 0)
  {
    ok_ = true;
    return;
  }
  if (largestCoupledSet(Mff) <= directLimit)
  {
    ldlt_ = std::make_shared<Eigen::SimplicialLDLT<SparseMatrix>>(Mff);
    ok_ = ldlt_->info() == Eigen::Success && (ldlt_->vectorD().array() > 0).all();
    return;
  }
  ok_ = (Mff.diagonal().array() > 0).all();
  Mff_ = std::make_shared<SparseMatrix>(std::move(Mff));
  cg_ = std::make_shared<Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper>>();
  cg_->setTolerance(cgTolerance);
  cg_->setMaxIterations(cgMaxIterations);
  cg_->compute(*Mff_);
}

Eigen::MatrixX3d FreePointSolver::solve(const Eigen::MatrixX3d& rhs) const
{
  Eigen::MatrixX3d y = Eigen::MatrixX3d::Zero(rhs.rows(), 3);
  if (freePoints_.empty())
    return y;
  Eigen::MatrixXd r(freePoints_.size(), 3);
  for (size_t q = 0; q < freePoints_.size(); ++q)
    r.row(q) = rhs.row(freePoints_[q]);
  Eigen::MatrixXd s(r.rows(), 3);
  if (ldlt_)
    s = ldlt_->solve(r);
  else
    for (int c = 0; c < 3; ++c)
      s.col(c) = cg_->solve(r.col(c));
  for (size_t q = 0; q < freePoints_.size(); ++q)
    y.row(freePoints_[q]) = s.row(q);
  return y;
}

SparseMatrix leastSquaresHessian(const FitTerm& fit, const SparseMatrix& K, double fairness)
{
  const double L = boundingBoxDiagonal(fit.V);
  const double invL2 = L > 0 ? 1.0 / (L * L) : 1.0;
  SparseMatrix H = fit.AtA * (2 * fit.scale);
  if (fairness > 0)
    H += K * (2 * fairness * invL2);
  return H;
}

ControlPoints leastSquaresFit(const FitTerm& fit, const SparseMatrix& K, double fairness,
  const ControlPoints& X0, const std::vector<char>& fixed)
{
  const SparseMatrix H = leastSquaresHessian(fit, K, fairness);
  if (H.rows() != X0.rows())
    throw std::invalid_argument("leastSquaresFit: matrix and control points differ in size");
  FreePointSolver solver(H, fixed);
  if (!solver.ok())
    throw std::runtime_error("least-squares fit: singular normal equations (too few data points "
                             "for the control grid; raise the fairness weight)");
  // The energy is quadratic: one Newton step from X0 is its exact minimizer.
  ControlPoints g = ControlPoints::Zero(X0.rows(), 3);
  fit.value(X0, 1.0, &g);
  if (fairness > 0)
  {
    const double L = boundingBoxDiagonal(fit.V);
    g += (2 * fairness / (L > 0 ? L * L : 1.0)) * (K * X0);
  }
  return X0 - solver.solve(g);
}

BSplineSolid fitSolidLeastSquares(const std::array<KnotVector, 3>& basis,
  const Eigen::MatrixX3d& params, const Eigen::MatrixX3d& points, const LeastSquaresOptions& options)
{
  BSplineSolid h;
  h.basis = basis;
  const std::vector<KnotVector> b(basis.begin(), basis.end());
  const FitTerm fit = makeFitTerm(b, params, points);
  const SparseMatrix K = FairnessOperator(b, options.samplesPerSpan).assemble();
  const ControlPoints X0 = ControlPoints::Zero(K.rows(), 3);
  h.coefs = leastSquaresFit(fit, K, options.fairness, X0, std::vector<char>(K.rows(), 0));
  return h;
}

} // namespace pillow
