#include "fitting/InitialStage.h"

#include "fitting/CornerSpread.h"
#include "fitting/DensityKnots.h"
#include "fitting/ElementUntangle.h"
#include "fitting/InitialSolids.h"
#include "fitting/PillowGrid.h"
#include "fitting/StageProblem.h"
#include "spline/BezierExtraction.h"
#include "validity/CertifiedJacobian.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace pillow
{

namespace
{

/// Uncertified elements of the solids (certified mode) / sub-grids failing Prop. 3 (paper).
int invalidCount(const PillowFit& fit, const PillowFitOptions& options, const ControlPoints& X)
{
  auto c = solidsConstraint(fit, options);
  return c->countViolations(X);
}

// The control points (global ids) of the elements without certified det J > 0 (element e of
// a direction uses points e..e+p).
std::set<int> failingElementPoints(const PillowFit& fit)
{
  const int p = fit.topology.degree;
  std::set<int> points;
  for (int b = 0; b < fit.topology.numBlocks(); ++b)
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

// §5.2 on fit.topology, its log begun: samples the solids and repairs them where they fail the
// validity condition. cubeCorners: the topology is the pillow's, whose 8 cube corners the
// corner spreading knows (options.spreadCorners).
void sampleValidInitialSolids(PillowFit& fit, const PillowPartitionResult& partition,
  const PillowFitOptions& options, bool cubeCorners)
{
  fit.solids = initialSolids(fit.topology, partition);

  // §5.2: the GFD needs a valid start. Where the sampled solids fail the validity condition,
  // they are repaired (smoothInvalidElements).
  ControlPoints X = gatherGlobal(fit.topology, fit.solids);
  int bad = invalidCount(fit, options, X);
  if (bad == 0)
  {
    logLine(fit, "initial solids valid");
    return;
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
  if (bad > 0 && options.spreadCorners && cubeCorners)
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
    for (int b = 0; b < fit.topology.numBlocks(); ++b)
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
}

} // namespace

PillowFit initialSolidsOn(const PillowTopology& topology, const PillowPartitionResult& partition,
  const PillowFitOptions& options)
{
  if (static_cast<int>(partition.blocks.size()) != topology.numBlocks())
    throw std::invalid_argument("the partition has " + std::to_string(partition.blocks.size()) +
      " blocks, the layout " + std::to_string(topology.numBlocks()));
  PillowFit fit;
  fit.topology = topology;
  logLine(fit, "initial solids: " + std::to_string(topology.numBlocks()) + " blocks, " +
    std::to_string(topology.faces.size()) + " faces, " + std::to_string(topology.curves.size()) +
    " curves, degree " + std::to_string(topology.degree));
  sampleValidInitialSolids(fit, partition, options, false);
  return fit;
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
  std::ostringstream s;
  s << "initial solids: grid " << grid[0] << "," << grid[1] << "," << grid[2] << "," << grid[3]
    << ", degree " << options.degree;
  if (options.knotUniformShare < 1)
    s << ", knots by the outer surface's area (uniform share " << options.knotUniformShare << ")";
  logLine(fit, s.str());
  sampleValidInitialSolids(fit, partition, options, true);
  return fit;
}

} // namespace pillow
