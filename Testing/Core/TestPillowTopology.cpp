// The pillow control-net topology: 32 curves, 24 faces, shared control points counted exactly,
// and the point locator reproducing a piecewise-linear map.
#include "layout/PillowTopology.h"
#include "mesh/TetLocator.h"
#include "TestMeshes.h"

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
  const TetMesh m = test::unitCubeTetMesh(4);
  for (int t = 0; t < m.tets.rows(); ++t)
    ASSERT_NEAR(test::signedVolume(m.vertices, m, t), 1.0 / (64 * 6), 1e-15);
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

TEST(PillowLayout, EveryCubePointHasItsBlockAndComesBack)
{
  std::srand(7);
  for (int s = 0; s < 2000; ++s)
  {
    const Eigen::Vector3d x = (Eigen::Vector3d::Random() + Eigen::Vector3d::Ones()) / 2;
    const int b = blockOfCubePoint(x);
    const Eigen::Vector3d l = cubeToBlock(b, x);
    ASSERT_TRUE(l.allFinite());
    EXPECT_GE(l.minCoeff(), -1e-12);
    EXPECT_LE(l.maxCoeff(), 1 + 1e-12);
    EXPECT_LT((blockToCube(b, l) - x).norm(), 1e-13);
  }
  // Points on the sub-domain boundaries and the cube's centre.
  EXPECT_EQ(blockOfCubePoint(Eigen::Vector3d(0.5, 0.5, 0.5)), 0);
  EXPECT_EQ(blockOfCubePoint(Eigen::Vector3d(0.5, 0.5, 0.2)), 5);
  EXPECT_EQ(blockOfCubePoint(Eigen::Vector3d(0.9, 0.5, 0.5)), 2);
}
