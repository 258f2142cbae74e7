// The data of a pillow partition (PillowPartition.h makes it): the 7 blocks' tet meshes with
// their local and cube coordinates, in a header of its own so the steps of the cut need not
// include the cut.
#pragma once

#include "layout/PillowLayout.h"
#include "mesh/TetMesh.h"

#include <array>

namespace pillow
{

struct PillowSubVolume
{
  TetMesh mesh;                // physical positions (cut vertices interpolated linearly)
  Eigen::MatrixX3d blockCoords; // per vertex: local coordinates in [0,1]^3 (PillowLayout.h),
                                // exactly 0 or 1 on the block's faces
  Eigen::MatrixX3d cubeCoords;  // per vertex: the cube parameterization
  int foldedTets = 0;           // tets inverted in blockCoords after unfoldBlockCoords (the
                                // non-affine frustum maps fold thin tets; few stay folded)
};

struct PillowPartitionResult
{
  std::array<PillowSubVolume, kPillowBlocks> blocks;
  bool snappedCut = false; // vertices near the cut planes were snapped onto them (CutSnapping)
};

} // namespace pillow
