// Initial solids (paper §5.2): each block's control grid sampled through the parameterization.
#pragma once

#include "layout/PillowTopology.h"
#include "partition/PillowPartition.h"

#include <vector>

namespace pillow
{

/// Control point (i,j,k) of block b = the physical point at block parameters (Greville
/// abscissae g_i, g_j, g_k), found in the block's tet mesh by point location and barycentric
/// interpolation. A point shared by several blocks is sampled once, from the first block that
/// has it, so shared curves and faces get one control grid.
std::vector<BSplineSolid> initialSolids(const PillowTopology& topo,
  const PillowPartitionResult& partition);

/// Writes the positions of global control points (rows indexed by global id) into the blocks.
void scatterGlobal(const PillowTopology& topo, const Eigen::MatrixX3d& global,
  std::vector<BSplineSolid>& solids);

/// Positions of the global control points, each read from the first block that has it.
Eigen::MatrixX3d gatherGlobal(const PillowTopology& topo, const std::vector<BSplineSolid>& solids);

} // namespace pillow
