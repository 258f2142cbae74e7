// The data each fitting problem fits (paper §5.3): the sub-volume vertices lying on a block
// curve (eq. 13), inside a block face (eq. 18) or inside a block (eq. 22), with their
// parameters read off the block coordinates of the partition.
#pragma once

#include "layout/PillowTopology.h"
#include "partition/PillowPartition.h"

namespace pillow
{

struct FitData
{
  Eigen::MatrixX3d points; // data points V
  Eigen::MatrixXd params;  // one row per point: parameters in the entity's free directions
};

/// Vertices on the curve (both other block coordinates at the curve's sides), parameter along it.
FitData curveData(const PillowEntity& curve, const PillowPartitionResult& partition);

/// Inner vertices of the face (on the face, not on its boundary curves), parameters in it.
FitData faceData(const PillowEntity& face, const PillowPartitionResult& partition);

/// Inner vertices of the block (on none of its faces), their block coordinates.
FitData solidData(int block, const PillowPartitionResult& partition);

} // namespace pillow
