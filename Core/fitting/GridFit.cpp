#include "fitting/GridFit.h"

#include "fitting/FitEnergies.h"
#include "fitting/LeastSquaresFit.h"

#include <stdexcept>

namespace pillow
{

double meanEdgeLength(const ControlGrid& grid, const ControlPoints& X)
{
  double sum = 0;
  int count = 0;
  for (int d = 0; d < grid.dim; ++d)
    for (const auto& e : gridEdges(grid, d))
    {
      sum += (X.row(e.second) - X.row(e.first)).norm();
      ++count;
    }
  return count > 0 && sum > 0 ? sum / count : 1.0;
}

GFDResult solveGridFit(const GridFitSetup& s)
{
  const int dim = static_cast<int>(s.bases.size());
  ControlGrid grid;
  grid.dim = dim;
  for (int d = 0; d < dim; ++d)
  {
    grid.sizes[d] = s.bases[d].numBasis();
    grid.degrees[d] = s.bases[d].degree;
  }
  if (s.initial.rows() != grid.numPoints() || !s.initial.allFinite())
    throw std::invalid_argument("fit: the initial control points do not match the knot vectors");
  if (s.lambda < 0 || s.mu < 0 || s.lambda + s.mu > 1)
    throw std::invalid_argument("fit: weights must satisfy λ, μ >= 0 and λ + μ <= 1");
  const FitTerm fit = makeFitTerm(s.bases, s.params, s.points);
  std::vector<EdgeList> edges;
  for (int d = 0; d < dim; ++d)
    edges.push_back(gridEdges(grid, d));
  const double wFit = 1 - s.lambda - s.mu, lambda = s.lambda, mu = s.mu;

  GFDProblem p;
  p.fixed = s.fixed;
  p.validity = s.validity;
  p.characteristicLength = meanEdgeLength(grid, s.initial);
  p.energy = [&fit, &edges, wFit, lambda, mu](const ControlPoints& X, ControlPoints* grad) {
    double e = fit.value(X, wFit, grad);
    for (size_t a = 0; a < edges.size(); ++a)
    {
      if (lambda > 0)
        e += coneSpreadEnergy(X, edges[a], lambda, grad);
      for (size_t b = a + 1; b < edges.size() && mu > 0; ++b)
        e += perpendicularityEnergy(X, edges[a], edges[b], mu, grad);
    }
    return e;
  };
  std::shared_ptr<FreePointSolver> solver;
  if (fit.A.rows() > 0 && wFit > 0)
  {
    // M: the Hessian of the E_fit part plus a little fairness (definite where data are sparse).
    const SparseMatrix K = FairnessOperator(s.bases).assemble();
    SparseMatrix M = leastSquaresHessian(fit, K, s.preconditionerFairness);
    M *= wFit;
    std::vector<char> fixed = s.fixed;
    fixed.resize(grid.numPoints(), 0);
    // Large grids: an inexact CG solve still gives a descent direction (CG from 0).
    solver = std::make_shared<FreePointSolver>(M, fixed, 4000, 1e-5, 100);
    if (solver->ok())
      p.precondition = [solver](const ControlPoints& r) { return ControlPoints(solver->solve(r)); };
  }
  return minimizeGFD(p, s.initial, s.gfd);
}

} // namespace pillow
