// Stretch-minimizing reweighting of the mean-value map (StretchMinimizingMap.h): a plane maps
// onto itself untouched (an isometry has no stretch to remove), and a tall narrow bump on a
// square, which the mean-value map squeezes into a speck of the parameter square, gets a
// parameter area much closer to its share of the surface, with every triangle kept positive.
#include "parameterization/StretchMinimizingMap.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pillow;

namespace
{
struct GridPatch
{
  Eigen::MatrixX3d x;
  std::vector<std::array<int, 3>> triangles;
  std::vector<char> fixed;
  Eigen::MatrixX3d u; // the border at its (x, y), the rest zero; z = 0
};

// An n×n grid of the unit square lifted to z = height(x, y); the border is fixed at (x, y).
template <typename Height>
GridPatch gridPatch(int n, Height height)
{
  GridPatch p;
  const int m = n + 1;
  p.x.resize(m * m, 3);
  p.u = Eigen::MatrixX3d::Zero(m * m, 3);
  p.fixed.assign(static_cast<size_t>(m * m), 0);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i)
    {
      const int v = i + m * j;
      const double s = double(i) / n, t = double(j) / n;
      p.x.row(v) << s, t, height(s, t);
      if (i == 0 || j == 0 || i == n || j == n)
      {
        p.fixed[v] = 1;
        p.u.row(v) << s, t, 0;
      }
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const int a = i + m * j;
      p.triangles.push_back({ a, a + 1, a + m + 1 });
      p.triangles.push_back({ a, a + m + 1, a + m });
    }
  return p;
}

double signedArea(const Eigen::MatrixX3d& u, const std::array<int, 3>& t)
{
  const Eigen::Vector2d a = (u.row(t[1]) - u.row(t[0])).head<2>().transpose();
  const Eigen::Vector2d b = (u.row(t[2]) - u.row(t[0])).head<2>().transpose();
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}
} // namespace

TEST(StretchMinimizingMap, APlaneMapsOntoItself)
{
  GridPatch p = gridPatch(8, [](double, double) { return 0.0; });
  const StretchMinimizingReport r = stretchMinimizingMap(p.x, p.triangles, p.fixed, 2, 10, p.u);
  EXPECT_LT((p.u - p.x).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(r.stretchBefore, 1.0, 1e-12);
  EXPECT_EQ(r.rounds, 0); // nothing to lower
}

TEST(StretchMinimizingMap, SpreadsABumpTheMeanValueMapCrowds)
{
  // A Gaussian bump of height 1 and width 0.08 in the middle of the square.
  auto bump = [](double s, double t) {
    return std::exp(-(std::pow(s - 0.5, 2) + std::pow(t - 0.5, 2)) / (2 * 0.08 * 0.08));
  };
  const GridPatch p = gridPatch(40, bump);
  Eigen::MatrixX3d meanValue = p.u, stretched = p.u;
  stretchMinimizingMap(p.x, p.triangles, p.fixed, 2, 0, meanValue);
  const StretchMinimizingReport r = stretchMinimizingMap(p.x, p.triangles, p.fixed, 2, 10, stretched);
  EXPECT_GT(r.rounds, 0);
  EXPECT_LT(r.stretchAfter, 0.3 * r.stretchBefore); // measured 6.88 -> 1.59

  // The bump (z > 0.1) as a share of the surface area and of the parameter square.
  double area3 = 0, bump3 = 0, bumpMeanValue = 0, bumpStretched = 0;
  for (const auto& t : p.triangles)
  {
    ASSERT_GT(signedArea(stretched, t), 0.0);
    const double a = 0.5 * (p.x.row(t[1]) - p.x.row(t[0])).cross(p.x.row(t[2]) - p.x.row(t[0])).norm();
    area3 += a;
    if (p.x(t[0], 2) > 0.1 && p.x(t[1], 2) > 0.1 && p.x(t[2], 2) > 0.1)
    {
      bump3 += a;
      bumpMeanValue += signedArea(meanValue, t);
      bumpStretched += signedArea(stretched, t);
    }
  }
  const double share = bump3 / area3;
  EXPECT_GT(share, 0.3); // a bump worth spreading
  EXPECT_LT(bumpMeanValue, 0.35 * share); // measured 0.094 of the square for a share of 0.31
  EXPECT_NEAR(bumpStretched, share, 0.2 * share); // measured 0.34
}
