#include "parameterization/MeanValueMap.h"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <stdexcept>

namespace pillow
{

void meanValueMap(const Eigen::MatrixX3d& x, const std::vector<std::array<int, 3>>& triangles,
  const std::vector<char>& fixed, Eigen::MatrixX3d& u, const std::vector<double>* pull)
{
  std::vector<int> unknown(static_cast<size_t>(x.rows()), -1);
  int n = 0;
  for (const auto& tri : triangles)
    for (int v : tri)
      if (!fixed[v] && unknown[v] < 0)
        unknown[v] = n++;
  if (n == 0)
    return;

  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX3d rhs = Eigen::MatrixX3d::Zero(n, 3);
  for (const auto& tri : triangles)
    for (int c = 0; c < 3; ++c)
    {
      const int i = tri[c];
      if (unknown[i] < 0)
        continue;
      const Eigen::Vector3d a = x.row(tri[(c + 1) % 3]) - x.row(i);
      const Eigen::Vector3d b = x.row(tri[(c + 2) % 3]) - x.row(i);
      const double la = a.norm(), lb = b.norm();
      // tan(α/2) = |a × b| / (|a||b| + a·b), stable for small and obtuse angles.
      const double tanHalf = a.cross(b).norm() / (la * lb + a.dot(b));
      for (int s = 1; s <= 2; ++s)
      {
        const int j = tri[(c + s) % 3];
        const double w = tanHalf / (s == 1 ? la : lb) / (pull ? (*pull)[j] : 1.0);
        entries.emplace_back(unknown[i], unknown[i], w);
        if (unknown[j] >= 0)
          entries.emplace_back(unknown[i], unknown[j], -w);
        else
          rhs.row(unknown[i]) += w * u.row(j);
      }
    }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(a);
  if (lu.info() != Eigen::Success)
    throw std::runtime_error("mean-value map: singular system (a patch vertex without fixed boundary)");
  const Eigen::MatrixX3d sol = lu.solve(rhs);
  for (size_t v = 0; v < unknown.size(); ++v)
    if (unknown[v] >= 0)
      u.row(static_cast<Eigen::Index>(v)) = sol.row(unknown[v]);
}

} // namespace pillow
