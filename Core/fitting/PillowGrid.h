// The grid of the fitting chain (PillowFitting.h): its default from the mesh size, the matching
// control points of the `single` method's one solid, and the pillow topology read off solids.
#pragma once

#include "layout/PillowTopology.h"
#include "partition/PillowPartitionTypes.h"
#include "spline/BSpline.h"

#include <array>
#include <vector>

namespace pillow
{

/// A grid that meets the fitting-error target from the mesh size (vertices per block).
std::array<int, 4> defaultPillowGrid(const PillowPartitionResult& partition, int degree);

/// The same from a vertex count.
std::array<int, 4> defaultPillowGrid(Eigen::Index vertices, int degree);

/// Control points per direction of the `single` method's one solid for a pillow grid: as many
/// as the pillow solids have across the cube (core plus two layers), so both are compared at
/// the same resolution.
std::array<int, 3> singleSolidSizes(const std::array<int, 4>& grid);

/// The topology of solids produced by an earlier stage (grid and degree read off them).
PillowTopology topologyOfSolids(const std::vector<BSplineSolid>& solids);

} // namespace pillow
