#include "mesh/TetLocator.h"

#include <algorithm>
#include <cmath>

namespace pillow
{

TetLocator::TetLocator(const Eigen::MatrixX3d& coords,
  const Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>& tets)
  : coords_(coords)
  , tets_(tets)
{
  lo_ = coords.colwise().minCoeff().transpose();
  hi_ = coords.colwise().maxCoeff().transpose();
  const Eigen::Vector3d pad = 1e-9 * (hi_ - lo_).cwiseMax(1e-300);
  lo_ -= pad;
  hi_ += pad;
  // About two tets per cell keeps the buckets short.
  res_ = std::max(1, static_cast<int>(std::cbrt(std::max<double>(1.0, tets.rows() / 2.0))));
  const int nCells = res_ * res_ * res_;
  std::vector<int> count(nCells + 1, 0);
  auto forCells = [&](int t, auto&& f) {
    Eigen::Vector3d a = coords.row(tets(t, 0)).transpose(), b = a;
    for (int c = 1; c < 4; ++c)
    {
      a = a.cwiseMin(coords.row(tets(t, c)).transpose());
      b = b.cwiseMax(coords.row(tets(t, c)).transpose());
    }
    for (int k = cellOf(a, 2); k <= cellOf(b, 2); ++k)
      for (int j = cellOf(a, 1); j <= cellOf(b, 1); ++j)
        for (int i = cellOf(a, 0); i <= cellOf(b, 0); ++i)
          f(i + res_ * (j + res_ * k));
  };
  for (int t = 0; t < tets.rows(); ++t)
    forCells(t, [&](int c) { ++count[c + 1]; });
  for (int c = 0; c < nCells; ++c)
    count[c + 1] += count[c];
  cellStart_ = count;
  cellTets_.resize(count[nCells]);
  std::vector<int> fill(count.begin(), count.end() - 1);
  for (int t = 0; t < tets.rows(); ++t)
    forCells(t, [&](int c) { cellTets_[fill[c]++] = t; });
}

int TetLocator::cellOf(const Eigen::Vector3d& x, int axis) const
{
  const double s = (x[axis] - lo_[axis]) / (hi_[axis] - lo_[axis]);
  return std::clamp(static_cast<int>(s * res_), 0, res_ - 1);
}

Eigen::Vector4d TetLocator::barycentric(int t, const Eigen::Vector3d& x) const
{
  const Eigen::Vector3d p0 = coords_.row(tets_(t, 0)).transpose();
  Eigen::Matrix3d M;
  for (int c = 0; c < 3; ++c)
    M.col(c) = coords_.row(tets_(t, c + 1)).transpose() - p0;
  const Eigen::Vector3d l = M.partialPivLu().solve(x - p0);
  return Eigen::Vector4d(1.0 - l.sum(), l[0], l[1], l[2]);
}

int TetLocator::locate(const Eigen::Vector3d& x, Eigen::Vector4d& bary) const
{
  int best = -1;
  double bestMin = -1e300;
  const int ci = cellOf(x, 0), cj = cellOf(x, 1), ck = cellOf(x, 2);
  // The point's own cell holds its tet when it lies inside the mesh; points just outside (or in
  // a cell no tet overlaps) take the best tet of a widening neighbourhood.
  for (int ring = 0; ring < res_; ++ring)
  {
    for (int k = std::max(0, ck - ring); k <= std::min(res_ - 1, ck + ring); ++k)
      for (int j = std::max(0, cj - ring); j <= std::min(res_ - 1, cj + ring); ++j)
        for (int i = std::max(0, ci - ring); i <= std::min(res_ - 1, ci + ring); ++i)
        {
          const int c = i + res_ * (j + res_ * k);
          for (int e = cellStart_[c]; e < cellStart_[c + 1]; ++e)
          {
            const int t = cellTets_[e];
            const Eigen::Vector4d b = barycentric(t, x);
            const double m = b.minCoeff();
            if (m > bestMin)
            {
              bestMin = m;
              best = t;
              bary = b;
            }
          }
        }
    if (bestMin >= -1e-12 || (best >= 0 && ring >= 1))
      break;
  }
  if (best >= 0 && bestMin < 0)
  {
    bary = bary.cwiseMax(0.0);
    bary /= bary.sum();
  }
  return best;
}

Eigen::RowVectorXd TetLocator::interpolate(const Eigen::MatrixXd& values, const Eigen::Vector3d& x) const
{
  Eigen::Vector4d b;
  const int t = locate(x, b);
  Eigen::RowVectorXd out = Eigen::RowVectorXd::Zero(values.cols());
  for (int c = 0; c < 4; ++c)
    out += b[c] * values.row(tets_(t, c));
  return out;
}

} // namespace pillow
