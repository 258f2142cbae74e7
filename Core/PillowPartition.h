// The pillow partition of a parameterized tet mesh into 7 conforming sub-volumes (paper §5.1):
// the mesh is cut along the sub-domain boundaries of the cube (the core faces and the 12
// diagonal planes through v_i v_i^c v_j^c v_j), so every block is a tet mesh of its own and
// the interfaces between blocks are the same triangles on both sides.
#pragma once

#include "PillowLayout.h"
#include "TetMesh.h"

#include <array>
#include <string>
#include <vector>

namespace pillow
{

struct PillowSubVolume
{
  TetMesh mesh;                // physical positions (cut vertices interpolated linearly)
  Eigen::MatrixX3d blockCoords; // per vertex: local coordinates in [0,1]^3 (PillowLayout.h),
                                // exactly 0 or 1 on the block's faces
  Eigen::MatrixX3d cubeCoords;  // per vertex: the cube parameterization
};

struct PillowPartitionResult
{
  std::array<PillowSubVolume, kPillowBlocks> blocks;
};

/// Cuts mesh (with per-vertex cube parameters cubeCoords, a bijective map onto [0,1]^3) into
/// the 7 pillow blocks. Throws std::runtime_error with a one-line message on failure.
PillowPartitionResult partitionPillow(const TetMesh& mesh, const Eigen::MatrixX3d& cubeCoords);

} // namespace pillow
