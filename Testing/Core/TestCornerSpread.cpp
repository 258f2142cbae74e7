// Corner spreading on the pillowed unit cube: the exact cube's corners need nothing (the
// three edges project 120° apart about the diagonal); a curve turned into a 220° gap is
// turned back to 120° exactly, the corner and points beyond the fading rings stay.
#include "fitting/CornerSpread.h"
#include "layout/PillowTopology.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pillow;

namespace
{
// Global control points of the pillowed cube: each block's Greville grid through its exact
// block map; and each point's grid neighbours.
void pillowedCube(const PillowTopology& topo, Eigen::MatrixX3d& X, std::vector<std::vector<int>>& neighbours)
{
  X.resize(topo.numGlobal, 3);
  neighbours.assign(topo.numGlobal, {});
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    const auto knots = blockKnots(topo, b);
    const auto n = topo.sizes[b];
    std::array<std::vector<double>, 3> g;
    for (int d = 0; d < 3; ++d)
      g[d] = knots[d].greville();
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
        {
          const int id = topo.globalId[b][i + n[0] * (j + n[1] * k)];
          X.row(id) = blockToCube(b, Eigen::Vector3d(g[0][i], g[1][j], g[2][k])).transpose();
          const std::array<int, 3> at{ i, j, k };
          for (int d = 0; d < 3; ++d)
            if (at[d] + 1 < n[d])
            {
              std::array<int, 3> next = at;
              ++next[d];
              const int other = topo.globalId[b][next[0] + n[0] * (next[1] + n[1] * next[2])];
              neighbours[id].push_back(other);
              neighbours[other].push_back(id);
            }
        }
  }
}
} // namespace

TEST(CornerSpread, ThePillowedCubeNeedsNothingAndATurnedCurveComesBack)
{
  const PillowTopology topo = buildPillowTopology({ 6, 6, 6, 4 }, 3);
  Eigen::MatrixX3d X;
  std::vector<std::vector<int>> neighbours;
  pillowedCube(topo, X, neighbours);
  const double deg = 180.0 / 3.14159265358979323846;

  Eigen::MatrixX3d Y = X;
  const CornerSpreadReport none = spreadCorners(topo, neighbours, Y);
  EXPECT_EQ(none.spread, 0);
  EXPECT_NEAR(none.maxGapBefore * deg, 120.0, 1e-9);
  EXPECT_EQ(Y, X);

  // Corner (0,0,0): turn the first control point of its X-edge by 100° about the diagonal.
  int corner = -1, xNext = -1;
  for (int id = 0; id < topo.numGlobal; ++id)
    if (X.row(id).norm() == 0)
      corner = id;
  for (int id : neighbours[corner])
    if (X(id, 1) == 0 && X(id, 2) == 0)
      xNext = id;
  ASSERT_GE(corner, 0);
  ASSERT_GE(xNext, 0);
  const Eigen::Vector3d axis = -Eigen::Vector3d::Ones().normalized(); // outward normal
  Y.row(xNext) = (Eigen::AngleAxisd(100.0 / deg, axis) * X.row(xNext).transpose()).transpose();
  const CornerSpreadReport one = spreadCorners(topo, neighbours, Y);
  EXPECT_EQ(one.spread, 1);
  EXPECT_NEAR(one.maxGapBefore * deg, 220.0, 1e-9);
  EXPECT_NEAR(one.maxGapAfter * deg, 120.0, 1e-9);
  EXPECT_EQ(Y.row(corner), X.row(corner));
  // Points beyond the rings around the corner are untouched.
  for (int id = 0; id < topo.numGlobal; ++id)
    if (X.row(id).norm() > 0.75)
      EXPECT_EQ(Y.row(id), X.row(id));
}
