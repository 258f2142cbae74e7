// The last repairs of the folds untangling leaves in BlockCoords (BlockCoordsUnfold.h), each
// for what the untangling of a region cannot reach.
#pragma once

#include "partition/BlockCoordsUnfold.h"

namespace pillow
{

/// What the untangler leaves folded are near-flat slivers (volume ~1e-7 of their neighbours'):
/// one of their own vertices, moving alone, is pushed across the plane of the opposite face,
/// a step along the volume gradient kept only if every tet round the vertex stays positive
/// (each is linear in the moved vertex, so the check is exact). Block b's vertices on a block
/// face stay.
void pushSlivers(int b, PillowSubVolume& sv, const BlockVertexIds& ids);

/// A vertex on a block edge, not a corner, lies in two or three blocks (the edge's), fixed in
/// every untangling: it can only move along the edge, and all its blocks with it. Where a
/// folded tet has one, a 1D search along the edge, between its neighbours there, puts it where
/// the fewest of the tets round it in all its blocks are folded and, of those, the worst shape
/// is best. It repairs what no other vertex can: a triangle folded in a face that ends at the
/// edge, folding the tets on both sides of the face; where it only improves the worst shape,
/// a sliding pass after it can finish the repair. Returns how many vertices moved.
int slideEdgeVertices(std::vector<PillowSubVolume>& blocks,
  const std::array<BlockVertexIds, kPillowBlocks>& ids);

/// The last resort for a tet still folded: a long tet over which the frustum map bends, e.g.
/// from the outer face to three nearly collinear vertices deep inside a long, thin part. Its
/// longest edge inside the block is split at the midpoint of the cube segment (physically the
/// midpoint too: the parameterization is linear on the edge), and the new vertex gets the
/// exact block map, so the pieces follow its bend. Edges on a block face are not split: the
/// neighbour shares them. sv and ids gain the new vertices (on no block face).
void splitFoldedTets(int b, PillowSubVolume& sv, BlockVertexIds& ids);

} // namespace pillow
