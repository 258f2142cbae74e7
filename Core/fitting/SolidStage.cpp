#include "fitting/SolidStage.h"

#include "base/WorkerPool.h"
#include "fitting/EntityStages.h"
#include "fitting/InitialSolids.h"
#include "fitting/StageProblem.h"

#include <algorithm>
#include <atomic>
#include <numeric>
#include <stdexcept>
#include <string>

namespace pillow
{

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
  const int blocks = fit.topology.numBlocks();
  std::vector<ControlPoints> fitted(blocks);
  std::vector<std::vector<char>> fixed(blocks); // per block, its problem's fixed rows
  std::vector<int> iterations(blocks, 0);
  std::vector<std::string> errors(blocks);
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
          iterations[b] = solveStage(sp, X, validity.get(), gfdOptions(options, 1e-6)).iterations;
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
      reportProgress(options.progress, double(done) / which.size());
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
  for (int b = 0; b < topology.numBlocks(); ++b)
    if (std::any_of(topology.globalId[b].begin(), topology.globalId[b].end(),
          [&](int id) { return onFace[id] != 0; }))
      blocks.push_back(b);
  return blocks;
}
} // namespace

void pillowFitSolids(PillowFit& fit, const PillowPartitionResult& partition, const PillowFitOptions& options)
{
  const std::vector<int> held = options.surfaceRefit ? fit.surfaceStage.heldFaces : std::vector<int>{};
  const double split = held.empty() ? 1.0 : 0.5;
  std::vector<int> all(fit.topology.numBlocks());
  std::iota(all.begin(), all.end(), 0);
  const int iterations = fitBlocks(fit, partition, progressPart(options, 0, split), all);
  logLine(fit, "solids: " + std::to_string(all.size()) + " fitted, " + std::to_string(iterations) + " GFD iterations");
  if (held.empty())
    return;
  // The surfaces stage moved each face only as far as the sampled interior behind it stayed
  // valid; the fitted interior leaves it room. Taking that room can also lower the solids'
  // scaled Jacobian, so the refit is an option (Testing/MEASUREMENTS.md).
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

} // namespace pillow
