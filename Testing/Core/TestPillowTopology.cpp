// The pillow control-net topology: 32 curves, 24 faces, shared control points counted exactly,
// and the point locator reproducing a piecewise-linear map.
#include "PillowTopology.h"
#include "TetLocator.h"

#include <gtest/gtest.h>

#include <set>

using namespace pillow;

TEST(PillowTopology, CountsCurvesFacesAndSharedPoints)
{
  const std::array<int, 4> grid{ 6, 7, 8, 5 };
  const PillowTopology t = buildPillowTopology(grid, 3);
  EXPECT_EQ(t.curves.size(), 32u);
  EXPECT_EQ(t.faces.size(), 24u);
  int outerFaces = 0, outerCurves = 0;
  for (const auto& f : t.faces)
    outerFaces += f.outer;
  for (const auto& c : t.curves)
    outerCurves += c.outer;
  EXPECT_EQ(outerFaces, 6);
  EXPECT_EQ(outerCurves, 12);
  // Distinct points: the core, plus each frustum's non-core layers, minus the points of the 12
  // diagonal faces (shared by two frusta), plus back the 8 connecting edges' points (three
  // frusta, three diagonal faces each).
  const int M = 6, N = 7, K = 8, L = 5;
  EXPECT_EQ(t.numGlobal, M * N * K + 2 * (N * K + M * K + M * N) * (L - 1) -
      4 * (M + N + K) * (L - 1) + 8 * (L - 1));
  std::set<int> all;
  for (int b = 0; b < kPillowBlocks; ++b)
    all.insert(t.globalId[b].begin(), t.globalId[b].end());
  EXPECT_EQ(static_cast<int>(all.size()), t.numGlobal);
}

TEST(PillowTopology, RejectsGridsTooSmallForTheDegree)
{
  EXPECT_THROW(buildPillowTopology({ 3, 6, 6, 6 }, 3), std::invalid_argument);
}

TEST(TetLocator, ReproducesAPiecewiseLinearMap)
{
  // A 4x4x4 grid of cubes split into 6 tets each, mapped by an affine map.
  const int n = 4;
  TetMesh m;
  m.vertices.resize((n + 1) * (n + 1) * (n + 1), 3);
  auto vid = [&](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        m.vertices.row(vid(i, j, k)) = Eigen::RowVector3d(i, j, k) / n;
  std::vector<std::array<int, 4>> tets;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const int c[8] = { vid(i, j, k), vid(i + 1, j, k), vid(i, j + 1, k), vid(i + 1, j + 1, k),
          vid(i, j, k + 1), vid(i + 1, j, k + 1), vid(i, j + 1, k + 1), vid(i + 1, j + 1, k + 1) };
        const int path[6][2] = { { 1, 3 }, { 3, 2 }, { 2, 6 }, { 6, 4 }, { 4, 5 }, { 5, 1 } };
        for (auto& p : path)
          tets.push_back({ c[0], c[p[0]], c[p[1]], c[7] });
      }
  m.tets.resize(tets.size(), 4);
  for (size_t t = 0; t < tets.size(); ++t)
    for (int c = 0; c < 4; ++c)
      m.tets(t, c) = tets[t][c];
  Eigen::Matrix3d A;
  A << 2, 0.3, 0, -0.1, 1, 0.2, 0, 0.4, 3;
  const Eigen::MatrixXd phys = (m.vertices * A.transpose()).rowwise() + Eigen::RowVector3d(1, 2, 3);
  TetLocator loc(m.vertices, m.tets);
  for (int s = 0; s < 200; ++s)
  {
    const Eigen::Vector3d u = (Eigen::Vector3d::Random() + Eigen::Vector3d::Ones()) / 2;
    const Eigen::RowVectorXd x = loc.interpolate(phys, u);
    EXPECT_LT((x.transpose() - (A * u + Eigen::Vector3d(1, 2, 3))).norm(), 1e-12);
  }
  // Corners and faces of the domain are found exactly too.
  const Eigen::RowVectorXd c = loc.interpolate(phys, Eigen::Vector3d(1, 1, 1));
  EXPECT_LT((c.transpose() - (A * Eigen::Vector3d(1, 1, 1) + Eigen::Vector3d(1, 2, 3))).norm(), 1e-12);
}
