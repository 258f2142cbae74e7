// Point location in a tet mesh given in some coordinates (e.g. a block's parameter space), and
// barycentric interpolation of per-vertex values there: how a parameter point is mapped back
// to the solid through the piecewise-linear parameterization.
#pragma once

#include "mesh/TetMesh.h"

#include <vector>

namespace pillow
{

class TetLocator
{
public:
  /// coords: per-vertex coordinates the tets are located in; tets: the mesh's tets.
  TetLocator(const Eigen::MatrixX3d& coords,
    const Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>& tets);

  /// The tet containing x and its barycentric coordinates; a point outside every tet gets the
  /// nearest tet found in its neighbourhood with clamped, renormalized barycentrics.
  int locate(const Eigen::Vector3d& x, Eigen::Vector4d& bary) const;

  /// Values (rows, one per vertex) interpolated at x.
  Eigen::RowVectorXd interpolate(const Eigen::MatrixXd& values, const Eigen::Vector3d& x) const;

private:
  Eigen::Vector4d barycentric(int tet, const Eigen::Vector3d& x) const;
  int cellOf(const Eigen::Vector3d& x, int axis) const;

  const Eigen::MatrixX3d& coords_;
  const Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>& tets_;
  Eigen::Vector3d lo_, hi_;
  int res_ = 1;
  std::vector<int> cellStart_, cellTets_; // CSR buckets of tets per grid cell
};

} // namespace pillow
