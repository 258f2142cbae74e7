// The pillow partition of a parameterized tet mesh into 7 conforming sub-volumes (paper §5.1):
// the mesh is cut along the sub-domain boundaries of the cube (the core faces and the 12
// diagonal planes through v_i v_i^c v_j^c v_j), so every block is a tet mesh of its own and
// the interfaces between blocks are the same triangles on both sides.
#pragma once

#include "layout/PillowLayout.h"
#include "mesh/TetMesh.h"
#include "partition/PillowPartitionTypes.h"

#include <array>
#include <string>
#include <vector>

namespace pillow
{

/// The pillow partition is the minimization diagram of seven affine functions of the cube
/// point x: L_0 = 1/3 (the core) and L_b = distance of x to the cube face of frustum b
/// (x_d or 1 - x_d); x lies in the block of the smallest.
double pillowEnvelopeFunction(int block, const Eigen::Vector3d& x);

/// Beyond the paper: vertices within a fifth of their shortest cube edge of a cut plane
/// moved onto it before the cut (their cube coordinates only), so the plane makes no sliver.
enum class CutSnapping
{
  Never,       // the cut as the cube map gives it (the paper's)
  WhereFolded, // ... and where its BlockCoords stay folded, snapped, if fewer stay folded
  Always
};

/// Cuts mesh (with per-vertex cube parameters cubeCoords, a bijective map onto [0,1]^3) into
/// the 7 pillow blocks. Throws std::runtime_error with a one-line message on failure.
PillowPartitionResult partitionPillow(const TetMesh& mesh, const Eigen::MatrixX3d& cubeCoords,
  CutSnapping snapping = CutSnapping::WhereFolded);

} // namespace pillow
