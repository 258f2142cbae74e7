#include "segmentation/PrincipalFrame.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>

#include <cmath>

namespace pillow
{

namespace
{

// Relative gap below which two variances count as equal (symmetric shapes meshed finely).
constexpr double kEqualVariance = 1e-6;
// Third moments below this fraction of sigma^3 count as zero (mirror-symmetric shapes).
constexpr double kZeroSkew = 1e-6;

// Orthonormal basis of span(basis columns) as close to the world axes as possible: the world
// axes projected into the subspace, the longest projections first, Gram-Schmidt.
Eigen::MatrixXd snapToWorld(const Eigen::MatrixXd& basis)
{
  const int dim = static_cast<int>(basis.cols());
  const Eigen::Matrix3d projector = basis * basis.transpose();
  std::array<int, 3> order{ 0, 1, 2 };
  std::stable_sort(order.begin(), order.end(),
    [&](int a, int b) { return projector.col(a).norm() > projector.col(b).norm() + 1e-12; });
  Eigen::MatrixXd out(3, dim);
  int found = 0;
  for (int w = 0; w < 3 && found < dim; ++w)
  {
    Eigen::Vector3d v = projector.col(order[w]);
    for (int j = 0; j < found; ++j)
      v -= out.col(j).dot(v) * out.col(j);
    if (v.norm() > 1e-6)
      out.col(found++) = v.normalized();
  }
  return out;
}

} // namespace

PrincipalFrame principalFrame(const TriMesh& surface)
{
  const Eigen::Index nt = surface.triangles.rows();
  auto corner = [&](Eigen::Index t, int k) -> Eigen::Vector3d {
    return surface.vertices.row(surface.triangles(t, k)).transpose();
  };
  double area = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::VectorXd vertexArea = Eigen::VectorXd::Zero(surface.vertices.rows());
  for (Eigen::Index t = 0; t < nt; ++t)
  {
    const double at = 0.5 * (corner(t, 1) - corner(t, 0)).cross(corner(t, 2) - corner(t, 0)).norm();
    area += at;
    first += at * (corner(t, 0) + corner(t, 1) + corner(t, 2)) / 3.0;
    for (int k = 0; k < 3; ++k)
      vertexArea(surface.triangles(t, k)) += at / 3.0;
  }
  PrincipalFrame f;
  if (!(area > 0))
    return f;
  f.center = first / area;
  // Second moments about the centre, not E[x x^T] - c c^T: far from the origin that difference
  // cancels the variances away.
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (Eigen::Index t = 0; t < nt; ++t)
  {
    const Eigen::Vector3d a = corner(t, 0) - f.center, b = corner(t, 1) - f.center, c = corner(t, 2) - f.center;
    const double at = 0.5 * (b - a).cross(c - a).norm();
    const Eigen::Vector3d s = a + b + c;
    // Exact moments of the uniform measure on a triangle: E[x x^T] = (a a^T + b b^T + c c^T + s s^T) / 12.
    second += at * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose()) / 12.0;
  }
  const Eigen::Matrix3d cov = second / area;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  // Descending variances.
  Eigen::Vector3d lambda(eig.eigenvalues()(2), eig.eigenvalues()(1), eig.eigenvalues()(0));
  Eigen::Matrix3d axes;
  axes << eig.eigenvectors().col(2), eig.eigenvectors().col(1), eig.eigenvectors().col(0);

  // Clusters of equal variances: choose the basis within each one.
  const double scale = std::max(lambda(0), 1e-300);
  for (int i = 0; i < 3;)
  {
    int j = i + 1;
    while (j < 3 && lambda(j - 1) - lambda(j) <= kEqualVariance * scale)
      ++j;
    if (j - i > 1)
      axes.middleCols(i, j - i) = snapToWorld(axes.middleCols(i, j - i));
    i = j;
  }

  // Signs of the first two axes; the third follows from right-handedness.
  for (int i = 0; i < 2; ++i)
  {
    const Eigen::Vector3d e = axes.col(i);
    double m3 = 0;
    for (Eigen::Index v = 0; v < surface.vertices.rows(); ++v)
      m3 += vertexArea(v) * std::pow((surface.vertices.row(v).transpose() - f.center).dot(e), 3);
    m3 /= area;
    const double sigma = std::sqrt(std::max(lambda(i), 0.0));
    double sign;
    if (std::abs(m3) > kZeroSkew * sigma * sigma * sigma)
      sign = m3 > 0 ? 1 : -1;
    else
    {
      int w = 0;
      for (int k = 1; k < 3; ++k)
        if (std::abs(e(k)) > std::abs(e(w)) + 1e-9)
          w = k;
      sign = e(w) >= 0 ? 1 : -1;
    }
    axes.col(i) = sign * e;
  }
  axes.col(2) = axes.col(0).cross(axes.col(1)).normalized();
  f.axes = axes;
  f.variances = lambda;
  return f;
}

} // namespace pillow
