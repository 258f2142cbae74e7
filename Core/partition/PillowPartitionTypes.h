// The data of a partition into the blocks of a layout (BlockLayout.h; PillowPartition.h makes the
// pillow's 7): each block's tet mesh with its local and domain coordinates, in a header of its
// own so the steps of the cut need not include the cut.
#pragma once

#include "layout/PillowLayout.h"
#include "mesh/TetMesh.h"

#include <vector>

namespace pillow
{

struct PillowSubVolume
{
  TetMesh mesh;                // physical positions (cut vertices interpolated linearly)
  Eigen::MatrixX3d blockCoords; // per vertex: local coordinates in [0,1]^3 (PillowLayout.h),
                                // exactly 0 or 1 on the block's faces
  Eigen::MatrixX3d cubeCoords;  // per vertex: the domain parameterization (the cube's)
  int foldedTets = 0;           // tets inverted in blockCoords after unfoldBlockCoords (the
                                // non-affine frustum maps fold thin tets; few stay folded)
};

struct PillowPartitionResult
{
  // One per block of the layout, in its order: the pillow's 7 (PillowLayout.h) unless a layout
  // of more blocks sizes it.
  std::vector<PillowSubVolume> blocks = std::vector<PillowSubVolume>(kPillowBlocks);
  bool snappedCut = false; // vertices near the cut planes were snapped onto them (CutSnapping)
};

} // namespace pillow
