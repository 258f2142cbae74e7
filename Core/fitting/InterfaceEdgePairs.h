// The Prop. 4 edge pairs across the interfaces of several solids (paper §5.3.4, eq. 25's
// E_smooth), on the rows of their concatenated control points.
#pragma once

#include "fitting/FitEnergies.h"
#include "spline/MultiPatch.h"

#include <vector>

namespace pillow
{

/// Rows of the concatenated point array: solid s's local point l is row offset_s + l,
/// offset_s the number of points of the solids before s.
std::vector<ControlGrid> concatenatedGrids(const std::vector<BSplineSolid>& solids);

/// The Prop. 4 pairs across every interface of mp (rows as in concatenatedGrids): for each
/// control point of the shared face, the first patch's edge into the face and the second's
/// edge out of it. Throws std::invalid_argument for non-matching face grids.
std::vector<EdgePair> interfaceEdgePairs(const MultiPatch& mp);

} // namespace pillow
