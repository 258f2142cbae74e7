#include "fitting/StageProblem.h"

#include "fitting/LeastSquaresFit.h"
#include "validity/SolidValidity.h"

#include <algorithm>
#include <cmath>

namespace pillow
{

namespace
{
constexpr double kLeastSquaresFairness = 1e-6;
} // namespace

std::vector<ControlGrid> solidGrids(const PillowTopology& topo)
{
  std::vector<ControlGrid> grids(topo.numBlocks());
  for (int b = 0; b < topo.numBlocks(); ++b)
  {
    grids[b].dim = 3;
    grids[b].sizes = topo.sizes[b];
    grids[b].degrees = { topo.degree, topo.degree, topo.degree };
    grids[b].ids = topo.globalId[b];
  }
  return grids;
}

ControlGrid entityGrid(const PillowTopology& topo, const PillowEntity& e)
{
  ControlGrid g;
  g.dim = static_cast<int>(e.free.size());
  g.sizes = { e.sizes[0], e.sizes[1], 1 };
  g.degrees = { topo.degree, g.dim > 1 ? topo.degree : 0, 0 };
  g.ids = e.globalIds;
  return g;
}

SparseRows toGlobalColumns(const SparseRows& A, const std::vector<int>& ids, int numGlobal)
{
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(A.nonZeros());
  for (int r = 0; r < A.outerSize(); ++r)
    for (SparseRows::InnerIterator it(A, r); it; ++it)
      t.emplace_back(r, ids[it.col()], it.value());
  SparseRows G(A.rows(), numGlobal);
  G.setFromTriplets(t.begin(), t.end());
  return G;
}

SparseMatrix toGlobalSquare(const SparseMatrix& K, const std::vector<int>& ids, int numGlobal)
{
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(K.nonZeros());
  for (int c = 0; c < K.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(K, c); it; ++it)
      t.emplace_back(ids[it.row()], ids[c], it.value());
  SparseMatrix G(numGlobal, numGlobal);
  G.setFromTriplets(t.begin(), t.end());
  return G;
}

double meanEdgeLength(const ControlPoints& X, const EdgeList& edges)
{
  double s = 0;
  for (const auto& e : edges)
    s += (X.row(e.second) - X.row(e.first)).norm();
  return edges.empty() ? 1.0 : s / edges.size();
}

GFDOptions gfdOptions(const PillowFitOptions& options, double epsilon)
{
  GFDOptions o;
  o.epsilon = epsilon;
  o.maxIterations = options.maxIterations;
  o.weightSearch = options.weightSearch;
  return o;
}

GFDResult solveStage(StageProblem& sp, ControlPoints& X, ValidityConstraint* validity,
  const GFDOptions& o)
{
  GFDProblem p;
  p.fixed = sp.fixed;
  p.validity = validity;
  p.characteristicLength = sp.length;
  p.energy = [&sp](const ControlPoints& Y, ControlPoints* grad) {
    double e = 0;
    for (const auto& t : sp.terms)
      e += t(Y, grad);
    return e;
  };
  std::shared_ptr<FreePointSolver> solver;
  if (sp.hessian.nonZeros() > 0)
  {
    solver = std::make_shared<FreePointSolver>(sp.hessian, sp.fixed);
    if (solver->ok())
      p.precondition = [solver](const ControlPoints& r) { return solver->solve(r); };
  }
  GFDResult r = minimizeGFD(p, X, o);
  X = r.X;
  return r;
}

std::unique_ptr<ValidityConstraint> solidsConstraint(const PillowFit& fit,
  const PillowFitOptions& options, int only, int threads)
{
  SolidValiditySettings s;
  s.threads = threads;
  s.mode = options.validity == PillowValidity::Certified ? ValidityMode::Certified : ValidityMode::Paper;
  s.certifyDepth = kCertifyDepth;
  std::vector<ControlGrid> grids = solidGrids(fit.topology);
  if (only < 0)
    return solidValidity(fit.solids, grids, fit.topology.numGlobal, s);
  s.threads = 1;
  return solidValidity({ fit.solids[only] }, { grids[only] }, fit.topology.numGlobal, s);
}

void addFitTerm(StageProblem& sp, const PillowFit& fit, const std::vector<KnotVector>& bases,
  const FitData& data, const std::vector<int>& ids, double weight)
{
  if (data.points.rows() == 0 || weight <= 0)
    return;
  FitTerm local = makeFitTerm(bases, data.params, data.points);
  auto term = std::make_shared<FitTerm>();
  term->A = toGlobalColumns(local.A, ids, fit.topology.numGlobal);
  term->V = local.V;
  term->scale = local.scale * weight;
  sp.terms.push_back([term](const ControlPoints& X, ControlPoints* g) { return term->value(X, 1.0, g); });
  const SparseMatrix AtA = SparseMatrix(term->A.transpose()) * term->A;
  const SparseMatrix H = 2.0 * term->scale * AtA;
  sp.hessian = sp.hessian.nonZeros() ? SparseMatrix(sp.hessian + H) : H;
  // A little fairness keeps the preconditioner definite where data is sparse.
  FairnessOperator fair(bases, 2);
  const double L2 = std::pow(boundingBoxDiagonal(data.points), 2);
  const SparseMatrix K = toGlobalSquare(fair.assemble(), ids, fit.topology.numGlobal);
  sp.hessian += (2.0 * kLeastSquaresFairness / std::max(L2, 1e-300)) * K;
}

void addCone(StageProblem& sp, const EdgeList& edges, double weight)
{
  if (weight > 0 && !edges.empty())
    sp.terms.push_back([edges, weight](const ControlPoints& X, ControlPoints* g) {
      return coneSpreadEnergy(X, edges, weight, g);
    });
}

void addPerpendicular(StageProblem& sp, const EdgeList& a, const EdgeList& b, double weight)
{
  if (weight > 0 && !a.empty() && !b.empty())
    sp.terms.push_back([a, b, weight](const ControlPoints& X, ControlPoints* g) {
      return perpendicularityEnergy(X, a, b, weight, g);
    });
}

std::vector<int> innerRows(const ControlGrid& grid)
{
  std::vector<int> rows;
  for (int k = 0; k < grid.sizes[2]; ++k)
    for (int j = 0; j < grid.sizes[1]; ++j)
      for (int i = 0; i < grid.sizes[0]; ++i)
        if (!grid.onBoundary(i, j, k))
          rows.push_back(grid.point(i, j, k));
  return rows;
}

StageProblem freeRows(const PillowFit& fit, const ControlGrid& grid)
{
  StageProblem sp;
  sp.fixed.assign(fit.topology.numGlobal, 1);
  for (int row : innerRows(grid))
    sp.fixed[row] = 0;
  return sp;
}

bool anyFree(const StageProblem& sp)
{
  return std::find(sp.fixed.begin(), sp.fixed.end(), 0) != sp.fixed.end();
}

void logLine(PillowFit& fit, const std::string& line) { fit.log += line + "\n"; }

void reportProgress(const std::function<void(double)>& progress, double f)
{
  if (progress)
    progress(f);
}

std::vector<char> cubeCornerMask(const PillowTopology& topo)
{
  std::vector<char> corner(topo.numGlobal, 0);
  for (const PillowEntity& c : topo.curves)
    if (c.outer)
      corner[c.globalIds.front()] = corner[c.globalIds.back()] = 1;
  return corner;
}

} // namespace pillow
