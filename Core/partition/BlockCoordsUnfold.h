// Unfolding the pillow blocks' local coordinates (BlockCoords). A frustum's block map is not
// affine, so a tet that is thin in the cube can fold in block coordinates. Folds inside a
// block are untangled there. Where a folded tet touches an interface, its repair has to move
// vertices of the interface, which belong to both blocks: the two blocks' maps agree on it, so
// a signed permutation plus shift (the glue) takes the neighbour's block cube to the far side
// of the interface, and the two are untangled together in that one chart, the interface's
// vertices sliding in it, vertices on block edges and other interfaces fixed.
#pragma once

#include "partition/PillowPartitionTypes.h"

namespace pillow
{

/// Per block: for each local vertex, its id in the cut mesh (one id per vertex shared between
/// blocks) and the block faces it lies on (bit 2·axis + side of the local coordinates).
struct BlockVertexIds
{
  std::vector<int> cutVertex;
  std::vector<unsigned> faces;
};

/// The glue x = M y + t from the local coordinates y of block b to the chart of the adjacent
/// block a: the identity on their interface (both block maps agree there), b's cube on the
/// far side of a's face. M is a rotation by a signed permutation, so M^T undoes it exactly.
struct InterfaceGlue
{
  Eigen::Matrix3d M;
  Eigen::Vector3d t;
};
InterfaceGlue interfaceGlue(int a, int b);

/// Untangles the tets folded in blockCoords, block by block and then across the 18 interfaces;
/// moved vertices get their cubeCoords from the new blockCoords. What no untangling repairs
/// has its inner edges split: blocks (and ids) may gain vertices and tets, never on a block
/// face. Sets each block's foldedTets to what stays folded.
void unfoldBlockCoords(std::vector<PillowSubVolume>& blocks,
  std::array<BlockVertexIds, kPillowBlocks>& ids);

} // namespace pillow
