#include "fitting/SmoothFairStage.h"

#include "fitting/InitialSolids.h"
#include "fitting/InterfaceEdgePairs.h"
#include "fitting/StageProblem.h"

#include <cmath>
#include <memory>
#include <string>

namespace pillow
{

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
  for (int b = 0; b < fit.topology.numBlocks(); ++b)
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
  for (int b = 0; b < fit.topology.numBlocks(); ++b)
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
  for (int b = 0; b < fit.topology.numBlocks() && options.smoothFitWeight > 0; ++b)
  {
    const std::vector<KnotVector> bases(fit.solids[b].basis.begin(), fit.solids[b].basis.end());
    addFitTerm(sp, fit, bases, solidData(b, partition), fit.topology.globalId[b], options.smoothFitWeight);
  }
  double len = 0;
  for (const ControlGrid& g : grids)
    for (int d = 0; d < 3; ++d)
      len += meanEdgeLength(X, gridEdges(g, d)) / 21.0;
  sp.length = len;
  reportProgress(options.progress, 0.1);
  const GFDResult r = solveStage(sp, X, validity.get(), gfdOptions(options, 1e-5));
  scatterGlobal(fit.topology, X, fit.solids);
  reportProgress(options.progress, 1.0);
  logLine(fit, "smooth/fair: " + std::to_string(r.iterations) + " GFD iterations, energy " +
    std::to_string(r.initialEnergy) + " -> " + std::to_string(r.energy) + " (" + r.stopReason + ")");
}

} // namespace pillow
