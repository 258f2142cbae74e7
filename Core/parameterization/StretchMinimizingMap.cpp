#include "parameterization/StretchMinimizingMap.h"

#include "parameterization/MeanValueMap.h"

#include <cmath>

namespace pillow
{
namespace
{

struct Stretch
{
  std::vector<double> ofVertex; // σ(v) per row of x (1 off the patch)
  double total = 0;             // sqrt(Σ A σ² / Σ A), relative to the isometric value
};

// L2 stretch of the map parameter plane -> surface per triangle (Sander et al.): with S_s, S_t
// the partial derivatives of the affine map from the triangle in (s, t) to the one in 3D,
// σ² = (|S_s|² + |S_t|²) / 2. A triangle of zero parameter area counts as stretched by a
// large factor rather than infinity, so the vertex average stays finite.
Stretch stretchOf(const Eigen::MatrixX3d& x, const std::vector<std::array<int, 3>>& triangles,
  int axis, const Eigen::MatrixX3d& u)
{
  const int a0 = (axis + 1) % 3, a1 = (axis + 2) % 3;
  std::vector<double> sum(static_cast<size_t>(x.rows()), 0.0), area(sum);
  double total = 0, area3 = 0, area2 = 0;
  for (const auto& tri : triangles)
  {
    const Eigen::Vector3d q0 = x.row(tri[0]), q1 = x.row(tri[1]), q2 = x.row(tri[2]);
    const double s0 = u(tri[0], a0), s1 = u(tri[1], a0), s2 = u(tri[2], a0);
    const double t0 = u(tri[0], a1), t1 = u(tri[1], a1), t2 = u(tri[2], a1);
    const double A2 = 0.5 * std::abs((s1 - s0) * (t2 - t0) - (s2 - s0) * (t1 - t0));
    const double A3 = 0.5 * (q1 - q0).cross(q2 - q0).norm();
    double sigma2 = 1e12 * A3; // degenerate in the plane
    if (A2 > 1e-300)
    {
      const Eigen::Vector3d Ss = (q0 * (t1 - t2) + q1 * (t2 - t0) + q2 * (t0 - t1)) / (2 * A2);
      const Eigen::Vector3d St = (q0 * (s2 - s1) + q1 * (s0 - s2) + q2 * (s1 - s0)) / (2 * A2);
      sigma2 = 0.5 * (Ss.squaredNorm() + St.squaredNorm());
    }
    for (int v : tri)
    {
      sum[v] += A3 * sigma2;
      area[v] += A3;
    }
    total += A3 * sigma2;
    area3 += A3;
    area2 += A2;
  }
  Stretch out;
  out.ofVertex.assign(sum.size(), 1.0);
  for (size_t v = 0; v < sum.size(); ++v)
    if (area[v] > 0)
      out.ofVertex[v] = std::sqrt(sum[v] / area[v]);
  // An isometry up to scale has σ² = area3 / area2 everywhere.
  out.total = area3 > 0 ? std::sqrt(total / area3 * area2 / area3) : 1.0;
  return out;
}

} // namespace

StretchMinimizingReport stretchMinimizingMap(const Eigen::MatrixX3d& x,
  const std::vector<std::array<int, 3>>& triangles, const std::vector<char>& fixed, int axis,
  int maxRounds, Eigen::MatrixX3d& u)
{
  meanValueMap(x, triangles, fixed, u);
  StretchMinimizingReport report;
  Stretch s = stretchOf(x, triangles, axis, u);
  report.stretchBefore = report.stretchAfter = s.total;
  std::vector<double> pull(s.ofVertex);
  for (int round = 0; round < maxRounds; ++round)
  {
    Eigen::MatrixX3d trial = u;
    meanValueMap(x, triangles, fixed, trial, &pull);
    const Stretch next = stretchOf(x, triangles, axis, trial);
    if (!(next.total < report.stretchAfter))
      break;
    u.swap(trial);
    report.stretchAfter = next.total;
    report.rounds = round + 1;
    // Yoshizawa et al.: the new weights are the old ones divided by the new stretch.
    for (size_t v = 0; v < pull.size(); ++v)
      pull[v] *= next.ofVertex[v];
  }
  return report;
}

} // namespace pillow
