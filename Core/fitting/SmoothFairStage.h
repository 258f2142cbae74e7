// The smoothness and fairness stage of the fitting chain (PillowFitting.h, paper §5.3.4): eq. 25
// across the 7 solids, the inner control points of every solid moving.
#pragma once

#include "fitting/PillowFit.h"
#include "fitting/PillowFitOptions.h"
#include "partition/PillowPartitionTypes.h"

namespace pillow
{

/// §5.3.4: min (1 − λf) E_smooth + λf E_fair (eq. 25; E_smooth over the Prop. 4 pairs of every
/// interface, E_fair of every solid) plus, beyond the paper, options.smoothFitWeight · E_fit of
/// every solid, the validity condition held; the solids' boundary control points stay.
void pillowSmoothFair(PillowFit& fit, const PillowPartitionResult& partition, const PillowFitOptions& options);

} // namespace pillow
