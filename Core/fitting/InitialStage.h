// The first stage of the fitting chain (PillowFitting.h, paper §5.2): the initial solids
// sampled through the parameterization and, where they fail the validity condition, repaired,
// since the GFD needs a valid start.
#pragma once

#include "fitting/PillowFit.h"
#include "fitting/PillowFitOptions.h"
#include "partition/PillowPartitionTypes.h"

namespace pillow
{

/// §5.2: samples the initial solids; repairs those failing the validity condition (say how in
/// log). Throws std::runtime_error when no valid start can be found.
PillowFit pillowInitialSolids(const PillowPartitionResult& partition, const PillowFitOptions& options);

} // namespace pillow
