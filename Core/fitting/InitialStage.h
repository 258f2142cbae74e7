// The first stage of the fitting chain (PillowFitting.h, paper §5.2): the initial solids
// sampled through the parameterization and, where they fail the validity condition, repaired,
// since the GFD needs a valid start.
#pragma once

#include "fitting/PillowFit.h"
#include "fitting/PillowFitOptions.h"
#include "partition/PillowPartitionTypes.h"

namespace pillow
{

/// §5.2: samples the initial solids of the pillow (grid, degree and knots from options); repairs
/// those failing the validity condition (say how in log). Throws std::runtime_error when no
/// valid start can be found.
PillowFit pillowInitialSolids(const PillowPartitionResult& partition, const PillowFitOptions& options);

/// The same on the topology of any block layout (buildTopology), one partition block per layout
/// block; its knots are the topology's (options' grid, degree and knot placement are the
/// pillow's). The repair is the grid smoothing and the det J untangling: the corner spreading
/// knows only the cube's 8 corners. Throws std::invalid_argument where the block counts differ.
PillowFit initialSolidsOn(const PillowTopology& topology, const PillowPartitionResult& partition,
  const PillowFitOptions& options);

} // namespace pillow
