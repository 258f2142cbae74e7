// The pillowed polycube: the block layout (BlockLayout.h) of a polycube domain, a union of unit
// cells, split by the pillow operation of paper §5.1 generalized from one cube to many. Every
// vertex of the polycube's boundary gets an inner copy; each cell becomes a core block on the
// copies of its boundary vertices, and each boundary square a frustum from the square (its side
// c = 0, on the boundary) to the square of its vertices' copies (c = 1). For the unit cube this
// is the 7-block pillow of PillowLayout.h (same blocks, order, axes and direction classes).
//
// A vertex's copy moves inward by the offset along every axis across which it lies on a boundary
// square, so convex corners, edges and faces keep a layer of equal thickness; by half of it
// across a concave edge, where the full offset would leave the cores meeting there a flat
// corner (two of its edges collinear, det J = 0). Blocks sharing a face share its four corners, so the layout is conforming; the
// blocks are trilinear maps of their eight corners and tile the polycube exactly.
#pragma once

#include "layout/BlockLayout.h"

#include <array>
#include <vector>

namespace pillow
{

/// The cells [i,i+1]×[j,j+1]×[k,k+1] of a polycube, as (i, j, k).
using PolycubeCells = std::vector<std::array<int, 3>>;

struct PillowedPolycube
{
  BlockLayout layout;
  // Per block, its eight corners in the domain (corner i + 2j + 4k at local (i, j, k)).
  std::vector<std::array<Eigen::Vector3d, 8>> corners;
  int cores = 0;                              // blocks 0..cores-1, one per cell in order
  std::vector<std::array<int, 2>> frustumOf; // per frustum (block cores + f): its cell, side 0..5
};

/// Blocks: the cores in the order of cells, then per cell its boundary squares' frusta in the
/// side order -X, +X, -Y, +Y, -Z, +Z (frustum axes as PillowLayout.h's). Direction classes are
/// numbered in order of first appearance over blocks and their axes. offset: the layer's
/// thickness in cell units, in (0, 1/2). Throws std::invalid_argument for no cells, a repeated
/// cell, or a vertex where the polycube is not a manifold (boundary squares facing both ways
/// along one axis).
PillowedPolycube pillowPolycube(const PolycubeCells& cells, double offset = 1.0 / 3);

} // namespace pillow
