// A tetrahedral mesh: vertex positions and tets as 4 vertex indices (positive orientation:
// (v1-v0)·((v2-v0)×(v3-v0)) > 0).
#pragma once

#include <Eigen/Dense>

namespace pillow
{

struct TetMesh
{
  Eigen::MatrixX3d vertices;
  Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor> tets;
};

/// A triangle surface: vertex positions and triangles (3 vertex indices).
struct TriMesh
{
  Eigen::MatrixX3d vertices;
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> triangles;
};

} // namespace pillow
