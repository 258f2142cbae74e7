#include "fitting/PillowFitting.h"

#include "analysis/Quality.h"
#include "base/DependentTasks.h"
#include "base/WorkerPool.h"
#include "fitting/CornerSpread.h"
#include "fitting/DensityKnots.h"
#include "fitting/ElementUntangle.h"
#include "fitting/FitEnergies.h"
#include "fitting/InitialSolids.h"
#include "fitting/LeastSquaresFit.h"
#include "fitting/NormalDisplacement.h"
#include "fitting/ParameterCorrection.h"
#include "fitting/PillowFitData.h"
#include "fitting/ScaledJacobianBarrier.h"
#include "fitting/SmoothFair.h"
#include "validity/SolidValidity.h"
#include "spline/BezierExtraction.h"
#include "validity/CertifiedJacobian.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

namespace pillow
{

// Every stage works on one array of the distinct control points of the 7 solids (rows = global
// ids of PillowTopology), so a curve or face shared by several solids is one set of rows and
// the solids stay conforming by construction.

namespace
{

constexpr double kLeastSquaresFairness = 1e-6;
constexpr int kCertifyDepth = 4;
// μ of the quality pass's proximity term (pillowRaiseJacobian): a mean squared move of one
// control-net edge costs as much as a mean barrier of μ.
constexpr double kJacobianProximity = 0.01;

// E_n of the quality pass (NormalDisplacement.h) on the solids' outer boundary as it is now:
// frustum b's outer face is its side w = 0, whose control points are the block's first layer.
std::shared_ptr<NormalDisplacement> outerSurfaceHold(const PillowFit& fit)
{
  std::vector<BSplineSurface> surfaces;
  std::vector<std::vector<int>> rows;
  for (int b = 1; b < kPillowBlocks; ++b)
  {
    surfaces.push_back(boundarySurface(fit.solids[b], 5));
    const auto& ids = fit.topology.globalId[b];
    rows.emplace_back(ids.begin(), ids.begin() + surfaces.back().coefs.rows());
  }
  return std::make_shared<NormalDisplacement>(surfaces, rows, fit.topology.numGlobal);
}

std::vector<ControlGrid> solidGrids(const PillowTopology& topo)
{
  std::vector<ControlGrid> grids(kPillowBlocks);
  for (int b = 0; b < kPillowBlocks; ++b)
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

// Columns of A (local points of a grid) renumbered to rows of the global point array.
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

EdgeList gridEdgesAlong(const ControlGrid& g, int dir) { return gridEdges(g, dir); }

double meanEdgeLength(const ControlPoints& X, const EdgeList& edges)
{
  double s = 0;
  for (const auto& e : edges)
    s += (X.row(e.second) - X.row(e.first)).norm();
  return edges.empty() ? 1.0 : s / edges.size();
}

std::vector<KnotVector> entityBases(const PillowFit& fit, const PillowEntity& e)
{
  std::vector<KnotVector> b;
  for (int d : e.free)
    b.push_back(fit.solids[e.block].basis[d]);
  return b;
}

GFDOptions gfdOptions(const PillowFitOptions& options, double epsilon)
{
  GFDOptions o;
  o.epsilon = epsilon;
  o.maxIterations = options.maxIterations;
  o.weightSearch = options.weightSearch;
  return o;
}

/// One fitting problem on the global array: free rows, energy terms, the validity constraint.
struct StageProblem
{
  std::vector<char> fixed;
  std::vector<std::function<double(const ControlPoints&, ControlPoints*)>> terms;
  SparseMatrix hessian; // quadratic part, for the preconditioner
  double length = 1;
};

GFDResult solve(StageProblem& sp, ControlPoints& X, ValidityConstraint* validity,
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

/// The validity constraint of the mode for moves of the global array: of every solid (its
/// elements checked by `threads` workers, 0: all cores), or of solid `only` alone (checked by
/// the calling thread only).
std::unique_ptr<ValidityConstraint> solidsConstraint(const PillowFit& fit,
  const PillowFitOptions& options, int only = -1, int threads = 0)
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

// The rows of the grid's inner points (off its boundary): what a fit of its entity moves.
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

void report(const std::function<void(double)>& progress, double f)
{
  if (progress)
    progress(f);
}

/// Uncertified elements of the solids (certified mode) / sub-grids failing Prop. 3 (paper).
int invalidCount(const PillowFit& fit, const PillowFitOptions& options, const ControlPoints& X)
{
  auto c = solidsConstraint(fit, options);
  return c->countViolations(X);
}

} // namespace

std::array<int, 4> defaultPillowGrid(const PillowPartitionResult& partition, int degree)
{
  Eigen::Index vertices = 0;
  for (const auto& b : partition.blocks)
    vertices += b.mesh.vertices.rows();
  return defaultPillowGrid(vertices, degree);
}

std::array<int, 3> singleSolidSizes(const std::array<int, 4>& grid)
{
  return { grid[0] + 2 * (grid[3] - 1), grid[1] + 2 * (grid[3] - 1), grid[2] + 2 * (grid[3] - 1) };
}

std::array<int, 4> defaultPillowGrid(Eigen::Index vertices, int degree)
{
  // Control points grow with the cube root of the data; the layer takes about half as many.
  const int core = std::clamp(static_cast<int>(std::lround(std::cbrt(double(vertices)) / 2.5)),
    std::max(degree + 1, 6), 14);
  const int layer = std::clamp(core / 2 + 1, degree + 1, 8);
  return { core, core, core, layer };
}

PillowTopology topologyOfSolids(const std::vector<BSplineSolid>& solids)
{
  if (solids.size() != static_cast<size_t>(kPillowBlocks))
    throw std::runtime_error("expected the 7 pillow solids, got " + std::to_string(solids.size()));
  const auto& core = solids[0].basis;
  PillowTopology topo;
  try
  {
    topo = buildPillowTopology({ core[0], core[1], core[2], solids[1].basis[2] });
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error(std::string("solids 0 and 1 do not fit the pillow layout: ") + e.what());
  }
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    const auto expected = blockKnots(topo, b);
    for (int d = 0; d < 3; ++d)
      if (solids[b].basis[d].degree != topo.degree || solids[b].basis[d].knots != expected[d].knots)
        throw std::runtime_error("solid " + std::to_string(b) + " does not fit the pillow layout of grid " +
          std::to_string(topo.grid[0]) + "," + std::to_string(topo.grid[1]) + "," +
          std::to_string(topo.grid[2]) + "," + std::to_string(topo.grid[3]) + " (its knot vectors differ)");
  }
  return topo;
}

// The 8 cube corners: the solids' corner vertices, interpolated points of the surface that no
// repair moves.
std::vector<char> cubeCornerMask(const PillowTopology& topo)
{
  std::vector<char> corner(topo.numGlobal, 0);
  for (const PillowEntity& c : topo.curves)
    if (c.outer)
      corner[c.globalIds.front()] = corner[c.globalIds.back()] = 1;
  return corner;
}

// The control points (global ids) of the elements without certified det J > 0 (element e of
// a direction uses points e..e+p).
std::set<int> failingElementPoints(const PillowFit& fit)
{
  const int p = fit.topology.degree;
  std::set<int> points;
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    const auto n = fit.topology.sizes[b];
    const std::vector<ElementCertificate> cert = certifySolid(fit.solids[b], kCertifyDepth);
    const int e0 = n[0] - p, e1 = n[1] - p;
    for (size_t e = 0; e < cert.size(); ++e)
    {
      if (cert[e].sign == JacobianSign::Positive)
        continue;
      const int ei = static_cast<int>(e) % e0, ej = (static_cast<int>(e) / e0) % e1,
                ek = static_cast<int>(e) / (e0 * e1);
      for (int c = ek; c <= ek + p; ++c)
        for (int bb = ej; bb <= ej + p; ++bb)
          for (int a = ei; a <= ei + p; ++a)
            points.insert(fit.topology.globalId[b][a + n[0] * (bb + n[1] * c)]);
    }
  }
  return points;
}

// §5.2 repair: relaxes the control points of the failing elements towards the mean of their
// grid neighbours (a local discrete harmonic smoothing that removes folds of the sampled net);
// outer-surface points join only when interior moves alone do not help. A round is kept only if
// it lowers the number of failing elements. Returns how many fail at the end; rounds: how many ran.
int smoothInvalidElements(PillowFit& fit, const PillowFitOptions& options,
  const std::vector<std::vector<int>>& neighbours, ControlPoints& X, int bad, int& rounds)
{
  std::vector<char> outer(fit.topology.numGlobal, 0), onCurve(fit.topology.numGlobal, 0);
  for (const PillowEntity& f : fit.topology.faces)
    if (f.outer)
      for (int id : f.globalIds)
        outer[id] = 1;
  const std::vector<char> blockCorner = cubeCornerMask(fit.topology);
  for (const PillowEntity& c : fit.topology.curves)
    for (int id : c.globalIds)
      onCurve[id] = 1; // curve points join the outer ones in the second phase
  int stalled = 0, ring = 0;
  rounds = 0;
  double relax = 0.5;
  bool moveOuter = false;
  for (; rounds < 200 && bad > 0; ++rounds)
  {
    std::set<int> active = failingElementPoints(fit);
    for (int r = 0; r < ring; ++r)
    {
      std::set<int> grown = active;
      for (int i : active)
        grown.insert(neighbours[i].begin(), neighbours[i].end());
      active.swap(grown);
    }
    ControlPoints Y = X;
    for (int i : active)
    {
      if (blockCorner[i] || ((onCurve[i] || outer[i]) && !moveOuter) || neighbours[i].empty())
        continue;
      Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
      for (int j : neighbours[i])
        mean += X.row(j);
      Y.row(i) = (1.0 - relax) * X.row(i) + relax * mean / neighbours[i].size();
    }
    std::vector<BSplineSolid> trial = fit.solids;
    scatterGlobal(fit.topology, Y, trial);
    PillowFit probe{ fit.topology, trial, {}, {} };
    const int now = invalidCount(probe, options, Y);
    if (now < bad)
    {
      X = Y;
      fit.solids = trial;
      bad = now;
      stalled = 0;
    }
    else
    {
      // Stalled: a gentler step, then a wider neighbourhood, then the boundary points too.
      ++stalled;
      relax = stalled % 2 ? 0.2 : 0.5;
      if (stalled % 2 == 0)
        ring = std::min(ring + 1, 3);
      if (stalled >= 8)
      {
        if (moveOuter)
          break;
        moveOuter = true;
        stalled = ring = 0;
      }
    }
  }
  return bad;
}

PillowFit pillowInitialSolids(const PillowPartitionResult& partition, const PillowFitOptions& options)
{
  PillowFit fit;
  std::array<int, 4> grid = options.grid;
  if (std::all_of(grid.begin(), grid.end(), [](int g) { return g == 0; }))
    grid = defaultPillowGrid(partition, options.degree);
  std::array<KnotVector, 4> knots = uniformPillowKnots(grid, options.degree);
  if (options.knotUniformShare < 1)
  {
    const auto axes = densityAxisKnots(partition, grid, options.degree, options.knotUniformShare);
    std::copy(axes.begin(), axes.end(), knots.begin());
  }
  fit.topology = buildPillowTopology(knots);
  fit.solids = initialSolids(fit.topology, partition);
  std::ostringstream s;
  s << "initial solids: grid " << grid[0] << "," << grid[1] << "," << grid[2] << "," << grid[3]
    << ", degree " << options.degree;
  if (options.knotUniformShare < 1)
    s << ", knots by the outer surface's area (uniform share " << options.knotUniformShare << ")";
  logLine(fit, s.str());

  // §5.2: the GFD needs a valid start. Where the sampled solids fail the validity condition,
  // they are repaired (smoothInvalidElements).
  ControlPoints X = gatherGlobal(fit.topology, fit.solids);
  int bad = invalidCount(fit, options, X);
  if (bad == 0)
  {
    logLine(fit, "initial solids valid");
    return fit;
  }
  const int before = bad;
  const auto grids = solidGrids(fit.topology);
  std::vector<std::vector<int>> neighbours(fit.topology.numGlobal);
  for (const ControlGrid& g : grids)
    for (int d = 0; d < 3; ++d)
      for (const auto& e : gridEdges(g, d))
      {
        neighbours[e.first].push_back(e.second);
        neighbours[e.second].push_back(e.first);
      }
  const std::vector<BSplineSolid> sampled = fit.solids;
  const ControlPoints sampledX = X;
  int rounds = 0;
  bad = smoothInvalidElements(fit, options, neighbours, X, bad, rounds);
  if (bad > 0 && options.spreadCorners)
  {
    // Beyond the paper: corners whose curves do not span the tangent plane, spread first,
    // then the same repair from there; the better of the two is kept.
    ControlPoints Y = sampledX;
    const CornerSpreadReport spread = spreadCorners(fit.topology, neighbours, Y);
    PillowFit trial{ fit.topology, sampled, {}, {} };
    scatterGlobal(fit.topology, Y, trial.solids);
    int trialRounds = 0;
    const int left = spread.spread
      ? smoothInvalidElements(trial, options, neighbours, Y, invalidCount(trial, options, Y), trialRounds)
      : bad;
    std::ostringstream r;
    r.precision(1);
    r << std::fixed << "initial solids: widest angle between the curves at an outer corner "
      << spread.maxGapBefore * 180 / M_PI << "°; " << spread.spread << " corners spread (to "
      << spread.maxGapAfter * 180 / M_PI << "°): " << left << " invalid after repair, against "
      << bad << " without";
    logLine(fit, r.str());
    if (left < bad)
    {
      fit.solids = trial.solids;
      rounds = trialRounds;
      bad = left;
    }
  }
  int untangled = 0;
  if (bad > 0 && options.validity == PillowValidity::Certified && options.untangleElements)
  {
    // The points of the failing elements and their grid neighbours, the cube corners kept;
    // each may move a quarter of its mean distance to its neighbours per sweep.
    X = gatherGlobal(fit.topology, fit.solids);
    std::set<int> active = failingElementPoints(fit);
    for (const int i : std::set<int>(active))
      active.insert(neighbours[i].begin(), neighbours[i].end());
    const std::vector<char> corner = cubeCornerMask(fit.topology);
    std::vector<int> points;
    std::vector<double> steps;
    for (const int i : active)
    {
      if (corner[i] || neighbours[i].empty())
        continue;
      double mean = 0;
      for (const int j : neighbours[i])
        mean += (X.row(j) - X.row(i)).norm();
      points.push_back(i);
      steps.push_back(0.25 * mean / neighbours[i].size());
    }
    const int left = untangleElements(fit.solids, solidGrids(fit.topology), points, steps, X);
    if (left < bad)
    {
      scatterGlobal(fit.topology, X, fit.solids);
      untangled = bad - left;
      bad = left;
    }
  }
  std::ostringstream r;
  r << "initial solids: " << before << " invalid "
    << (options.validity == PillowValidity::Certified ? "Bézier elements" : "sub-grids (Prop. 3)")
    << "; repaired by " << rounds << " rounds of grid smoothing";
  if (untangled > 0)
    r << " and " << untangled << " untangled on the det J model";
  r << ", " << bad << " left";
  logLine(fit, r.str());
  if (bad > 0)
  {
    // Where they are: the message should point at the place in the model.
    std::ostringstream where, first;
    first.precision(4);
    for (int b = 0; b < kPillowBlocks; ++b)
    {
      int n = 0, u = 0;
      const std::vector<ElementCertificate> cert = certifySolid(fit.solids[b], kCertifyDepth);
      const std::vector<BezierElement> elements = extractBezier(fit.solids[b]);
      for (size_t e = 0; e < cert.size(); ++e)
      {
        const ElementCertificate& c = cert[e];
        if (c.sign == JacobianSign::Positive)
          continue;
        if (first.tellp() == 0)
        {
          const Eigen::Vector3d x = evaluateBezier(elements[e], c.minPoint);
          first << ", the first in block " << b << " near (" << x(0) << ", " << x(1) << ", " << x(2) << ")";
        }
        ++n;
        u += c.sign == JacobianSign::Undecided;
      }
      where << (b ? ", " : "") << "block " << b << ": " << n << " (" << u << " undecided)";
    }
    logLine(fit, "initial solids: elements without det J > 0 per block: " + where.str());
    throw std::runtime_error("no valid initial solids: " + std::to_string(bad) +
      (options.validity == PillowValidity::Certified ? " Bézier elements without det J > 0"
                                                     : " sub-grids fail Proposition 3") +
      first.str() + " after repair (try a finer --grid or another PillowPartition RelocateCorners" +
      (options.validity == PillowValidity::Paper ? " or the certified validity)" : ")"));
  }
  return fit;
}

// Both an element and a sub-grid hold p + 1 consecutive control points per direction of one
// block, so two points can share one only within p of each other in every direction of a
// block. An entity's energy holds its own inner points and its fixed border only, so the fit
// of an entity sharing none with it neither reads nor moves what it depends on.
std::vector<std::vector<int>> earlierSharingElements(const PillowTopology& topo,
  const std::vector<PillowEntity>& entities)
{
  std::vector<int> owner(topo.numGlobal, -1); // the entity whose inner point a row is
  for (size_t e = 0; e < entities.size(); ++e)
    for (int row : innerRows(entityGrid(topo, entities[e])))
      owner[row] = static_cast<int>(e);
  const int p = topo.degree;
  std::vector<std::set<int>> shared(entities.size());
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    const auto& n = topo.sizes[b];
    auto ownerAt = [&](int i, int j, int k) {
      return owner[topo.globalId[b][i + n[0] * (j + n[1] * k)]];
    };
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
        {
          const int e = ownerAt(i, j, k);
          if (e < 0)
            continue;
          for (int kk = std::max(k - p, 0); kk <= std::min(k + p, n[2] - 1); ++kk)
            for (int jj = std::max(j - p, 0); jj <= std::min(j + p, n[1] - 1); ++jj)
              for (int ii = std::max(i - p, 0); ii <= std::min(i + p, n[0] - 1); ++ii)
              {
                const int o = ownerAt(ii, jj, kk);
                if (o >= 0 && o < e)
                  shared[e].insert(o);
              }
        }
  }
  std::vector<std::vector<int>> after;
  for (const auto& s : shared)
    after.emplace_back(s.begin(), s.end());
  return after;
}

namespace
{
/// Moves the data's parameters to their foot points on entity e as now in X (curve or face),
/// where those lie within reachShare of the data's extent (its bounding-box diagonal;
/// PillowFitOptions::correctionReach, whose README row has the measurements).
int correctEntityParameters(const PillowFit& fit, const PillowEntity& e, const ControlPoints& X,
  double reachShare, FitData& data)
{
  const double reach = reachShare * boundingBoxDiagonal(data.points);
  const std::vector<KnotVector> bases = entityBases(fit, e);
  ControlPoints P(static_cast<Eigen::Index>(e.globalIds.size()), 3);
  for (size_t i = 0; i < e.globalIds.size(); ++i)
    P.row(static_cast<Eigen::Index>(i)) = X.row(e.globalIds[i]);
  if (bases.size() == 1)
    return correctParameters(BSplineCurve{ bases[0], P }, data.points, data.params, reach);
  return correctParameters(BSplineSurface{ { bases[0], bases[1] }, P }, data.points, data.params, reach);
}

/// §5.3.1-5.3.2: the entities (curves or faces) one by one, each a GFD problem on its inner
/// control points; `terms` adds the stage's energy for the entity's data and sets the
/// characteristic length. With parameter correction, each entity is fitted again from its
/// result, its data's parameters moved to their foot points, as many rounds as asked. Returns
/// per entity whether the validity constraint held one of its fits (GFDResult::heldByValidity).
/// Beyond the paper, for speed: entities that share no element are fitted side by side, each
/// after the earlier ones it shares one with (earlierSharingElements), so the solids are those
/// of the fits in order, bit for bit, whatever the schedule.
std::vector<char> fitEntities(PillowFit& fit, const PillowFitOptions& options,
  const std::vector<PillowEntity>& entities, double epsilon, const char* name,
  const std::function<FitData(const PillowEntity&)>& dataOf,
  const std::function<void(StageProblem&, const ControlGrid&, const PillowEntity&, const FitData&,
    const ControlPoints&)>& terms)
{
  ControlPoints X = gatherGlobal(fit.topology, fit.solids);
  WorkerPool pool(options.threads);
  // One constraint per worker, its checks on that worker's thread: the entities keep both
  // cores busy, and a check's outcome depends on the configuration only.
  std::vector<std::unique_ptr<ValidityConstraint>> validity(pool.size());
  std::mutex mutex; // X and the counts
  int done = 0, iterations = 0, corrected = 0;
  std::vector<char> held(entities.size(), 0);
  runDependentTasks(pool, earlierSharingElements(fit.topology, entities), [&](int worker, int t) {
    const PillowEntity& e = entities[t];
    const ControlGrid g = entityGrid(fit.topology, e);
    if (!validity[worker])
      validity[worker] = solidsConstraint(fit, options, -1, pool.size() > 1 ? 1 : 0);
    ControlPoints Xt;
    {
      std::lock_guard<std::mutex> lock(mutex);
      Xt = X;
    }
    FitData data = dataOf(e);
    int its = 0, refits = 0;
    for (int round = 0; round <= options.parameterCorrection; ++round)
    {
      if (round > 0 && correctEntityParameters(fit, e, Xt, options.correctionReach, data) == 0)
        break;
      StageProblem sp = freeRows(fit, g);
      if (!anyFree(sp))
        break;
      terms(sp, g, e, data, Xt);
      if (sp.terms.empty())
        break;
      const GFDResult r = solve(sp, Xt, validity[worker].get(), gfdOptions(options, epsilon));
      its += r.iterations;
      held[t] |= r.heldByValidity;
      refits += round > 0;
    }
    std::lock_guard<std::mutex> lock(mutex);
    for (int row : innerRows(g))
      X.row(row) = Xt.row(row);
    iterations += its;
    corrected += refits;
    ++done;
    if (worker == 0) // progress observers run on the calling thread only
      report(options.progress, double(done) / entities.size());
  });
  scatterGlobal(fit.topology, X, fit.solids);
  logLine(fit, std::string(name) + ": " + std::to_string(entities.size()) + " fitted, " +
    std::to_string(iterations) + " GFD iterations" +
    (options.parameterCorrection > 0
        ? ", " + std::to_string(corrected) + " refits after parameter correction"
        : std::string()));
  return held;
}
} // namespace

void pillowFitCurves(PillowFit& fit, const PillowPartitionResult& partition, const PillowFitOptions& options)
{
  const double lc = options.weights.lambdaC;
  fitEntities(fit, options, fit.topology.curves, 1e-4, "curves",
    [&](const PillowEntity& c) { return curveData(c, partition); },
    [&](StageProblem& sp, const ControlGrid& g, const PillowEntity& c, const FitData& data,
      const ControlPoints& X) {
      addFitTerm(sp, fit, entityBases(fit, c), data, c.globalIds, 1.0 - lc);
      const EdgeList edges = gridEdgesAlong(g, 0);
      addCone(sp, edges, lc); // E^c_val (eq. 16)
      sp.length = meanEdgeLength(X, edges);
    });
}

namespace
{
/// Eq. 20 on the faces `which` (topology.faces indices), in their order; returns those the
/// validity constraint held.
std::vector<int> fitFaces(PillowFit& fit, const PillowPartitionResult& partition,
  const PillowFitOptions& options, const std::vector<int>& which, const char* name)
{
  std::vector<PillowEntity> faces;
  for (int f : which)
    faces.push_back(fit.topology.faces[f]);
  const double ls = options.weights.lambdaS, ms = options.weights.muS;
  const std::vector<char> held = fitEntities(fit, options, faces, 1e-5, name,
    [&](const PillowEntity& f) { return faceData(f, partition); },
    [&](StageProblem& sp, const ControlGrid& g, const PillowEntity& f, const FitData& data,
      const ControlPoints& X) {
      addFitTerm(sp, fit, entityBases(fit, f), data, f.globalIds, 1.0 - ls - ms);
      const EdgeList eu = gridEdgesAlong(g, 0), ev = gridEdgesAlong(g, 1);
      addCone(sp, eu, ls); // E^s_u, E^s_v, E^s_uv (eq. 20)
      addCone(sp, ev, ls);
      addPerpendicular(sp, eu, ev, ms);
      sp.length = 0.5 * (meanEdgeLength(X, eu) + meanEdgeLength(X, ev));
    });
  std::vector<int> heldFaces;
  for (size_t i = 0; i < which.size(); ++i)
    if (held[i])
      heldFaces.push_back(which[i]);
  return heldFaces;
}
} // namespace

void pillowFitSurfaces(PillowFit& fit, const PillowPartitionResult& partition, const PillowFitOptions& options)
{
  std::vector<int> all(fit.topology.faces.size());
  std::iota(all.begin(), all.end(), 0);
  SurfaceStageRecord& record = fit.surfaceStage;
  record.heldFaces = fitFaces(fit, partition, options, all, "surfaces");
  record.lambdaS = options.weights.lambdaS;
  record.muS = options.weights.muS;
  record.parameterCorrection = options.parameterCorrection;
  record.correctionReach = options.correctionReach;
}

namespace
{
/// Eq. 24 on the solids `which` (block indices), side by side; returns the GFD iterations.
int fitBlocks(PillowFit& fit, const PillowPartitionResult& partition, const PillowFitOptions& options,
  const std::vector<int>& which)
{
  const ControlPoints X0 = gatherGlobal(fit.topology, fit.solids);
  const double lh = options.weights.lambdaH, mh = options.weights.muH;
  const auto grids = solidGrids(fit.topology);
  // The problems are independent: each moves the inner points of its block only, whose
  // energy terms and elements are the block's own. So they run side by side, each with the
  // validity constraint of its own solid, and the result does not depend on the schedule.
  std::vector<ControlPoints> fitted(kPillowBlocks);
  std::vector<std::vector<char>> fixed(kPillowBlocks); // per block, its problem's fixed rows
  std::vector<int> iterations(kPillowBlocks, 0);
  std::vector<std::string> errors(kPillowBlocks);
  std::atomic<int> done{ 0 };
  WorkerPool pool(options.threads);
  pool.run(static_cast<int>(which.size()), [&](int worker, int task) {
    const int b = which[task];
    try
    {
      ControlPoints X = X0;
      StageProblem sp = freeRows(fit, grids[b]);
      fixed[b] = sp.fixed;
      if (anyFree(sp))
      {
        const std::vector<KnotVector> bases(fit.solids[b].basis.begin(), fit.solids[b].basis.end());
        addFitTerm(sp, fit, bases, solidData(b, partition), fit.topology.globalId[b], 1.0 - lh - mh);
        const EdgeList e[3] = { gridEdges(grids[b], 0), gridEdges(grids[b], 1), gridEdges(grids[b], 2) };
        for (const EdgeList& ed : e) // E^h_u, E^h_v, E^h_w (eq. 24)
          addCone(sp, ed, lh);
        addPerpendicular(sp, e[0], e[1], mh); // E^h_uv, E^h_vw, E^h_uw
        addPerpendicular(sp, e[1], e[2], mh);
        addPerpendicular(sp, e[0], e[2], mh);
        sp.length = (meanEdgeLength(X, e[0]) + meanEdgeLength(X, e[1]) + meanEdgeLength(X, e[2])) / 3;
        if (!sp.terms.empty())
        {
          auto validity = solidsConstraint(fit, options, b);
          iterations[b] = solve(sp, X, validity.get(), gfdOptions(options, 1e-6)).iterations;
        }
      }
      fitted[b] = std::move(X);
    }
    catch (const std::exception& ex)
    {
      errors[b] = ex.what();
    }
    ++done;
    if (worker == 0) // progress observers run on the calling thread only
      report(options.progress, double(done) / which.size());
  });
  for (const std::string& e : errors)
    if (!e.empty())
      throw std::runtime_error(e);
  ControlPoints X = X0;
  for (int b : which)
    for (Eigen::Index row = 0; row < X.rows(); ++row)
      if (!fixed[b][row])
        X.row(row) = fitted[b].row(row);
  scatterGlobal(fit.topology, X, fit.solids);
  return std::accumulate(iterations.begin(), iterations.end(), 0);
}

/// The blocks whose control nets hold an inner control point of one of the faces (the points
/// eq. 20 moves; the face's boundary curves stay).
std::vector<int> blocksOfFaces(const PillowTopology& topology, const std::vector<int>& faces)
{
  std::vector<char> onFace(topology.numGlobal, 0);
  for (int f : faces)
  {
    const PillowEntity& e = topology.faces[f];
    for (int v = 1; v + 1 < e.sizes[1]; ++v)
      for (int u = 1; u + 1 < e.sizes[0]; ++u)
        onFace[e.globalIds[u + e.sizes[0] * v]] = 1;
  }
  std::vector<int> blocks;
  for (int b = 0; b < kPillowBlocks; ++b)
    if (std::any_of(topology.globalId[b].begin(), topology.globalId[b].end(),
          [&](int id) { return onFace[id] != 0; }))
      blocks.push_back(b);
  return blocks;
}

/// Options scaled to report the progress of [from, to] of the stage.
PillowFitOptions progressPart(const PillowFitOptions& options, double from, double to)
{
  PillowFitOptions o = options;
  if (options.progress)
    o.progress = [p = options.progress, from, to](double f) { p(from + (to - from) * f); };
  return o;
}
} // namespace

void pillowFitSolids(PillowFit& fit, const PillowPartitionResult& partition, const PillowFitOptions& options)
{
  const std::vector<int> held = options.surfaceRefit ? fit.surfaceStage.heldFaces : std::vector<int>{};
  const double split = held.empty() ? 1.0 : 0.5;
  std::vector<int> all(kPillowBlocks);
  std::iota(all.begin(), all.end(), 0);
  const int iterations = fitBlocks(fit, partition, progressPart(options, 0, split), all);
  logLine(fit, "solids: 7 fitted, " + std::to_string(iterations) + " GFD iterations");
  if (held.empty())
    return;
  // The surfaces stage moved each face only as far as the sampled interior behind it stayed
  // valid; the fitted interior leaves it room (blub: boundary distance 2.82% -> 2.45%, min
  // scaled Jacobian 0.040 -> 0.046; but hand's and moai's minimum drop, MEASUREMENTS.md).
  PillowFitOptions o = progressPart(options, split, 0.75);
  const SurfaceStageRecord& record = fit.surfaceStage;
  o.weights.lambdaS = record.lambdaS;
  o.weights.muS = record.muS;
  o.parameterCorrection = record.parameterCorrection;
  o.correctionReach = record.correctionReach;
  fit.surfaceStage.heldFaces =
    fitFaces(fit, partition, o, held, "surfaces held by the sampled interior, fitted again");
  const std::vector<int> blocks = blocksOfFaces(fit.topology, held);
  const int again = fitBlocks(fit, partition, progressPart(options, 0.75, 1), blocks);
  logLine(fit, "solids: the " + std::to_string(blocks.size()) + " holding them fitted again, " +
    std::to_string(again) + " GFD iterations");
}

void pillowSmoothFair(PillowFit& fit, const PillowPartitionResult& partition, const PillowFitOptions& options)
{
  ControlPoints X = gatherGlobal(fit.topology, fit.solids);
  auto validity = solidsConstraint(fit, options);
  const double lf = options.weights.lambdaF;
  const auto grids = solidGrids(fit.topology);
  StageProblem sp;
  sp.fixed.assign(fit.topology.numGlobal, 1);
  for (const ControlGrid& g : grids)
    for (int k = 1; k + 1 < g.sizes[2]; ++k)
      for (int j = 1; j + 1 < g.sizes[1]; ++j)
        for (int i = 1; i + 1 < g.sizes[0]; ++i)
          sp.fixed[g.point(i, j, k)] = 0;
  // E_smooth (Prop. 4 pairs across every interface, rows of the concatenated solids mapped to
  // global rows) and E_fair of every solid (eq. 25).
  std::vector<int> concatToGlobal;
  for (int b = 0; b < kPillowBlocks; ++b)
    concatToGlobal.insert(concatToGlobal.end(), fit.topology.globalId[b].begin(), fit.topology.globalId[b].end());
  std::vector<EdgePair> pairs = interfaceEdgePairs(computeTopology(fit.solids));
  for (EdgePair& p : pairs)
  {
    p.first = { concatToGlobal[p.first.first], concatToGlobal[p.first.second] };
    p.second = { concatToGlobal[p.second.first], concatToGlobal[p.second.second] };
  }
  if (1.0 - lf > 0 && !pairs.empty())
    sp.terms.push_back([pairs, lf](const ControlPoints& Y, ControlPoints* g) {
      return smoothnessEnergy(Y, pairs, 1.0 - lf, g);
    });
  const double L2 = std::pow(boundingBoxDiagonal(X), 2);
  SparseMatrix K(fit.topology.numGlobal, fit.topology.numGlobal);
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    const std::vector<KnotVector> bases(fit.solids[b].basis.begin(), fit.solids[b].basis.end());
    K += toGlobalSquare(FairnessOperator(bases, 4).assemble(), fit.topology.globalId[b], fit.topology.numGlobal);
  }
  K *= lf / L2;
  auto Kp = std::make_shared<SparseMatrix>(K);
  sp.terms.push_back([Kp](const ControlPoints& Y, ControlPoints* g) {
    const ControlPoints KY = (*Kp) * Y;
    if (g)
      *g += 2.0 * KY;
    return (Y.array() * KY.array()).sum();
  });
  sp.hessian = 2.0 * K;
  for (int b = 0; b < kPillowBlocks && options.smoothFitWeight > 0; ++b)
  {
    const std::vector<KnotVector> bases(fit.solids[b].basis.begin(), fit.solids[b].basis.end());
    addFitTerm(sp, fit, bases, solidData(b, partition), fit.topology.globalId[b], options.smoothFitWeight);
  }
  double len = 0;
  for (const ControlGrid& g : grids)
    for (int d = 0; d < 3; ++d)
      len += meanEdgeLength(X, gridEdges(g, d)) / 21.0;
  sp.length = len;
  report(options.progress, 0.1);
  const GFDResult r = solve(sp, X, validity.get(), gfdOptions(options, 1e-5));
  scatterGlobal(fit.topology, X, fit.solids);
  report(options.progress, 1.0);
  logLine(fit, "smooth/fair: " + std::to_string(r.iterations) + " GFD iterations, energy " +
    std::to_string(r.initialEnergy) + " -> " + std::to_string(r.energy) + " (" + r.stopReason + ")");
}

void pillowRaiseJacobian(PillowFit& fit, const PillowFitOptions& options)
{
  if (!(options.jacobianTarget > 0))
    return;
  const auto start = std::chrono::steady_clock::now();
  ControlPoints X = gatherGlobal(fit.topology, fit.solids);
  auto validity = solidsConstraint(fit, options);
  const auto grids = solidGrids(fit.topology);
  StageProblem sp;
  sp.fixed = cubeCornerMask(fit.topology); // the 8 outer cube corners stay in any case
  for (const PillowEntity& f : fit.topology.faces)
    if (f.outer && !options.jacobianMovesBoundary)
      for (int id : f.globalIds)
        sp.fixed[id] = 1;
  auto barrier = std::make_shared<ScaledJacobianBarrier>(fit.solids, grids, options.jacobianTarget);
  const double weight = 1.0 / barrier->numSamples(); // a mean, like the normalized energies
  auto curvature = std::make_shared<std::vector<Eigen::Matrix3d>>();
  sp.terms.push_back([barrier, weight, curvature](const ControlPoints& Y, ControlPoints* g) {
    return barrier->value(Y, weight, g, g ? curvature.get() : nullptr);
  });
  GFDProblem p;
  p.fixed = sp.fixed;
  p.validity = validity.get();
  p.characteristicLength = 0;
  for (const ControlGrid& g : grids)
    for (int d = 0; d < 3; ++d)
      p.characteristicLength += meanEdgeLength(X, gridEdges(g, d)) / 21.0;
  // Proximity to the smooth stage's result, μ/(N h²) Σ‖X_i − X0_i‖² over the N free points (h
  // the mean control-net edge): the pass moves what the barrier asks for and leaves the rest.
  const double free = static_cast<double>(std::count(sp.fixed.begin(), sp.fixed.end(), 0));
  const double mu = kJacobianProximity / (std::max(free, 1.0) * std::pow(p.characteristicLength, 2));
  const ControlPoints X0 = X;
  sp.terms.push_back([X0, mu](const ControlPoints& Y, ControlPoints* g) {
    const ControlPoints R = Y - X0;
    if (g)
      *g += 2 * mu * R;
    return mu * R.squaredNorm();
  });
  // With the surface held (beyond the earlier pass), the outer points move freely and E_n keeps
  // the outer surface where SurfaceFit left it: κ/(S h²) Σ_s d_s² over its S samples, so a
  // normal shift of the whole boundary by one control-net edge h costs κ.
  std::shared_ptr<NormalDisplacement> hold;
  double holdMu = 0;
  if (options.jacobianSurfaceHold > 0 && options.jacobianMovesBoundary)
  {
    hold = outerSurfaceHold(fit);
    holdMu = options.jacobianSurfaceHold / (std::max(hold->numSamples(), 1) * std::pow(p.characteristicLength, 2));
    sp.terms.push_back([hold, holdMu](const ControlPoints& Y, ControlPoints* g) { return hold->value(Y, holdMu, g); });
  }
  const auto holdBlocks = std::make_shared<const std::vector<Eigen::Matrix3d>>(
    hold ? hold->curvature(holdMu) : std::vector<Eigen::Matrix3d>());
  // Else (SurfaceHold 0) the outer points slide in the surface: their gradients and directions
  // are projected into the tangent plane (normal of the first outer face that has them, from its
  // control net). Held or fixed, there is nothing to project and `normal` stays empty.
  std::vector<Eigen::Vector3d> normal;
  if (options.jacobianMovesBoundary && !hold)
    normal.assign(fit.topology.numGlobal, Eigen::Vector3d::Zero());
  for (const PillowEntity& f : fit.topology.faces)
    if (f.outer && !normal.empty())
    {
      const int n0 = f.sizes[0], n1 = f.sizes[1];
      auto at = [&](int a, int b) { return Eigen::Vector3d(X.row(f.globalIds[a + n0 * b])); };
      for (int b = 0; b < n1; ++b)
        for (int a = 0; a < n0; ++a)
        {
          Eigen::Vector3d& n = normal[f.globalIds[a + n0 * b]];
          if (n.squaredNorm() == 0)
            n = (at(std::min(a + 1, n0 - 1), b) - at(std::max(a - 1, 0), b))
                  .cross(at(a, std::min(b + 1, n1 - 1)) - at(a, std::max(b - 1, 0)))
                  .normalized();
        }
    }
  auto tangential = [normal](ControlPoints& M) {
    for (size_t i = 0; i < normal.size(); ++i)
      if (normal[i].squaredNorm() > 0)
      {
        const auto row = static_cast<Eigen::Index>(i);
        M.row(row) -= M.row(row).dot(normal[i].transpose()) * normal[i].transpose();
      }
  };
  p.energy = [&sp, tangential](const ControlPoints& Y, ControlPoints* grad) {
    double e = 0;
    for (const auto& t : sp.terms)
      e += t(Y, grad);
    if (grad)
      tangential(*grad);
    return e;
  };
  // Block-Jacobi preconditioner: per point the barrier's Gauss–Newton block (at the configuration
  // of the last gradient: GFD takes gradients only at accepted configurations, where it then asks
  // for the direction), the proximity's 2μ and E_n's constant Hessian block.
  p.precondition = [curvature, mu, tangential, holdBlocks](const ControlPoints& r) {
    ControlPoints d = ControlPoints::Zero(r.rows(), 3);
    for (Eigen::Index i = 0; i < r.rows(); ++i)
    {
      Eigen::Matrix3d M = Eigen::Matrix3d::Identity() * 2 * mu;
      if (static_cast<Eigen::Index>(curvature->size()) == r.rows())
        M += (*curvature)[i];
      if (static_cast<Eigen::Index>(holdBlocks->size()) == r.rows())
        M += (*holdBlocks)[i];
      d.row(i) = M.ldlt().solve(r.row(i).transpose()).transpose();
    }
    tangential(d);
    return d;
  };
  const double before = barrier->minimum(X);
  GFDOptions o = gfdOptions(options, 1e-4); // the worst samples are up after a few dozen iterations
  o.deltaD = 0.01;
  const GFDResult r = minimizeGFD(p, X, o);
  X = r.X;
  scatterGlobal(fit.topology, X, fit.solids);
  std::ostringstream s;
  s << "jacobian: min scaled Jacobian at " << barrier->numSamples() << " samples " << before << " -> "
    << barrier->minimum(X) << " (target " << options.jacobianTarget << "), " << r.iterations
    << " GFD iterations (" << r.stopReason << "), "
    << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s";
  logLine(fit, s.str());
}

} // namespace pillow
