#include "fitting/EntityStages.h"

#include "base/DependentTasks.h"
#include "base/WorkerPool.h"
#include "fitting/InitialSolids.h"
#include "fitting/ParameterCorrection.h"
#include "fitting/StageProblem.h"

#include <algorithm>
#include <mutex>
#include <numeric>
#include <set>
#include <string>

namespace pillow
{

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
  for (int b = 0; b < topo.numBlocks(); ++b)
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
EdgeList gridEdgesAlong(const ControlGrid& g, int dir) { return gridEdges(g, dir); }

std::vector<KnotVector> entityBases(const PillowFit& fit, const PillowEntity& e)
{
  std::vector<KnotVector> b;
  for (int d : e.free)
    b.push_back(fit.solids[e.block].basis[d]);
  return b;
}

/// Moves the data's parameters to their foot points on entity e as now in X (curve or face),
/// where those lie within reachShare of the data's extent (its bounding-box diagonal;
/// PillowFitOptions::correctionReach says why).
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
      const GFDResult r = solveStage(sp, Xt, validity[worker].get(), gfdOptions(options, epsilon));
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
      reportProgress(options.progress, double(done) / entities.size());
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

} // namespace pillow
