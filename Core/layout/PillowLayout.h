// The pillow partition of the unit cube (paper §5.1, Fig. 3(b)): the core [1/3,2/3]^3 and six
// frusta joining the cube faces to the core faces. Each block has local coordinates in [0,1]^3,
// every block map right-handed.
//   block 0: the core, cube = 1/3 + local/3.
//   blocks 1..6: the frusta on the faces -X, +X, -Y, +Y, -Z, +Z. Local (a, b, c): c is the
//   pillow-layer direction (c = 0 on the cube face, c = 1 on the core face); (a, b) run along
//   the face axes (d+1, d+2) for a '-' face and (d+2, d+1) for a '+' face, d the face's axis.
//   The map is the blend (1-c)·Outer(a,b) + c·Inner(a,b) of the two squares.
#pragma once

#include "layout/BlockLayout.h"
#include "spline/BSpline.h"

#include <vector>

namespace pillow
{

constexpr int kPillowBlocks = 7;

/// Axis d (0..2) and side (0 for '-', 1 for '+') of frustum block 1..6.
inline int frustumAxis(int block) { return (block - 1) / 2; }
inline int frustumSide(int block) { return (block - 1) % 2; }

/// Cube axes carrying a frustum block's local a and b (the third local axis, c, is the
/// frustum's own axis).
std::array<int, 2> frustumFaceAxes(int block);

/// Cube parameters of the block's local coordinates.
Eigen::Vector3d blockToCube(int block, const Eigen::Vector3d& local);

/// Local coordinates of a cube point in a block (may fall outside [0,1]^3 if not in it).
Eigen::Vector3d cubeToBlock(int block, const Eigen::Vector3d& cube);

/// The block containing a cube point (the core, else the frustum whose local coordinates are
/// in range; ties go to the lowest block number).
int blockOfCubePoint(const Eigen::Vector3d& cube);

/// Control-point counts (u, v, w) of a block for the contract's grid M,N,K,L: the core is
/// M×N×K, a frustum takes the core's counts along its face axes and L along its layer.
std::array<int, 3> blockGridSizes(int block, const std::array<int, 4>& grid);

/// The pillow partition as a block layout: blockToCube as its map, direction classes x, y, z
/// (the cube axes) and 3 (across the pillow layer), each frustum's side c = 0 on the boundary.
BlockLayout pillowLayout();

/// The pillowed unit cube as 7 trilinear solids (exact images of the block maps).
std::vector<BSplineSolid> pillowedUnitCube();

} // namespace pillow
