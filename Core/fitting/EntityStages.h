// The curves and faces stages of the fitting chain (PillowFitting.h, paper §5.3.1-5.3.2): the
// 32 block curves (eq. 16) and the 24 block faces (eq. 20), each entity a GFD problem on its
// inner control points, fitted once and written into every solid that has it.
#pragma once

#include "fitting/PillowFit.h"
#include "fitting/PillowFitOptions.h"
#include "partition/PillowPartitionTypes.h"

#include <vector>

namespace pillow
{

/// Per entity of `entities` (curves or faces of topo, in their order of fitting), the earlier
/// ones whose inner control points share a Bézier element or a Prop. 3 sub-grid with its own:
/// the fits an entity's fit must wait for. Those sharing none are fitted side by side.
std::vector<std::vector<int>> earlierSharingElements(const PillowTopology& topo,
  const std::vector<PillowEntity>& entities);

/// §5.3.1: the curves, eq. 16 on each.
void pillowFitCurves(PillowFit& fit, const PillowPartitionResult& partition, const PillowFitOptions& options);

/// §5.3.2: the faces, eq. 20 on each; records the faces its validity held and its settings
/// (fit.surfaceStage), for pillowFitSolids' refit.
void pillowFitSurfaces(PillowFit& fit, const PillowPartitionResult& partition, const PillowFitOptions& options);

/// Eq. 20 on the faces `which` (topology.faces indices), in their order; returns those the
/// validity constraint held.
std::vector<int> fitFaces(PillowFit& fit, const PillowPartitionResult& partition,
  const PillowFitOptions& options, const std::vector<int>& which, const char* name);

} // namespace pillow
