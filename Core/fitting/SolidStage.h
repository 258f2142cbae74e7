// The solids stage of the fitting chain (PillowFitting.h, paper §5.3.3): eq. 24 on each of the
// 7 solids, their boundary curves and faces fixed.
#pragma once

#include "fitting/PillowFit.h"
#include "fitting/PillowFitOptions.h"
#include "partition/PillowPartitionTypes.h"

namespace pillow
{

/// §5.3.3: the 7 solids, side by side. With options.surfaceRefit, fits the faces the surfaces
/// stage's validity held (fit.surfaceStage) again after them (the surfaces stage's λs, μs and
/// parameter correction, from the map's parameters; options' validity and iterations), then
/// the solids holding their inner points, and records the faces still held.
void pillowFitSolids(PillowFit& fit, const PillowPartitionResult& partition, const PillowFitOptions& options);

} // namespace pillow
