// Distance to a triangle surface (SurfaceDistance.h) and the two-sided boundary distance
// (BoundaryDistance.h): point–triangle distances in every Voronoi region of a known triangle,
// the tree against brute force, and the pillowed unit cube against the unit cube's surface,
// as it is and scaled by 1.01 about its centre (every point of the unit cube's boundary is
// then 0.005 inside the larger cube's, whose corners are 0.005·√3 from the unit cube).
#include "BoundaryDistance.h"
#include "PillowLayout.h"
#include "PillowPartition.h"
#include "SurfaceDistance.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace pillow;

namespace
{
// The unit cube's boundary, two triangles per face.
TriMesh unitCubeSurface()
{
  TriMesh s;
  s.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i)
    s.vertices.row(i) << (i & 1), ((i >> 1) & 1), ((i >> 2) & 1);
  s.triangles.resize(12, 3);
  s.triangles << 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3, // x = 0, x = 1
    0, 4, 5, 0, 5, 1, 2, 3, 7, 2, 7, 6,              // y = 0, y = 1
    0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5;              // z = 0, z = 1
  return s;
}

Eigen::MatrixX3d scaledAboutCentre(Eigen::MatrixX3d x, double factor)
{
  x = (x.array() - 0.5) * factor + 0.5;
  return x;
}

const double kOffset = 0.005; // half of the 1 % growth of the unit cube
} // namespace

TEST(SurfaceDistance, PointTriangleInEveryRegion)
{
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  const std::vector<std::pair<Eigen::Vector3d, double>> cases = {
    { { 0.2, 0.2, 0.5 }, 0.5 },                   // above the inside
    { { -1, -1, 0 }, std::sqrt(2.0) },            // corner a
    { { 2, -1, 0 }, std::sqrt(2.0) },             // corner b
    { { 0, 2, 0 }, 1.0 },                         // corner c
    { { 0.5, -1, 1 }, std::sqrt(2.0) },           // edge ab
    { { -2, 0.5, 0 }, 2.0 },                      // edge ac
    { { 1, 1, 0 }, std::sqrt(0.5) },              // edge bc
    { { 0.25, 0.25, 0 }, 0.0 },                   // in the triangle
  };
  for (const auto& [p, d] : cases)
    EXPECT_NEAR(pointTriangleDistance(p, a, b, c), d, 1e-15) << p.transpose();
  // A degenerate (collinear) triangle is its segment from (0,0,0) to (2,0,0).
  const Eigen::Vector3d far(2, 0, 0);
  EXPECT_NEAR(pointTriangleDistance({ 0.5, 1, 0 }, a, b, far), 1.0, 1e-15);
  EXPECT_NEAR(pointTriangleDistance({ 3, 0, 0 }, a, b, far), 1.0, 1e-15);
}

TEST(SurfaceDistance, TreeGivesTheBruteForceMinimum)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  TriMesh soup;
  soup.vertices.resize(600, 3);
  for (Eigen::Index i = 0; i < soup.vertices.rows(); ++i)
    soup.vertices.row(i) << u(rng), u(rng), u(rng);
  soup.triangles.resize(200, 3);
  for (int t = 0; t < 200; ++t)
    soup.triangles.row(t) << 3 * t, 3 * t + 1, 3 * t + 2;
  const SurfaceDistance tree(soup);
  for (int i = 0; i < 100; ++i)
  {
    const Eigen::Vector3d p(2 * u(rng), 2 * u(rng), 2 * u(rng));
    double brute = std::numeric_limits<double>::infinity();
    for (int t = 0; t < 200; ++t)
      brute = std::min(brute, pointTriangleDistance(p, soup.vertices.row(3 * t).transpose(),
        soup.vertices.row(3 * t + 1).transpose(), soup.vertices.row(3 * t + 2).transpose()));
    EXPECT_EQ(tree.distance(p), brute) << "point " << i;
  }
  EXPECT_TRUE(std::isinf(SurfaceDistance(TriMesh{}).distance(Eigen::Vector3d::Zero())));
}

TEST(SurfaceDistance, PillowedCubeAgainstTheCubeSurfaceIsZero)
{
  const MultiPatch mp = computeTopology(pillowedUnitCube());
  const TriMesh cube = unitCubeSurface();
  const TwoSidedDistance d = twoSidedBoundaryDistance(mp, cube, distancesToBoundary(mp, cube.vertices));
  EXPECT_NEAR(d.meshToSolidMax, 0.0, 1e-12);
  EXPECT_NEAR(d.solidToMeshMax, 0.0, 1e-12);
  EXPECT_NEAR(d.solidToMeshRms, 0.0, 1e-12);
}

TEST(SurfaceDistance, PillowedCubeAgainstTheCubeScaledBy1Percent)
{
  const MultiPatch mp = computeTopology(pillowedUnitCube());
  TriMesh grown = unitCubeSurface();
  grown.vertices = scaledAboutCentre(grown.vertices, 1.01);
  const TwoSidedDistance d = twoSidedBoundaryDistance(mp, grown, distancesToBoundary(mp, grown.vertices));
  const double diag = 1.01 * std::sqrt(3.0);
  EXPECT_NEAR(d.meshToSolidMax, kOffset * std::sqrt(3.0) / diag, 1e-12);
  EXPECT_NEAR(d.solidToMeshMax, kOffset / diag, 1e-12);
  EXPECT_NEAR(d.solidToMeshRms, kOffset / diag, 1e-12);
  EXPECT_DOUBLE_EQ(d.max(), d.meshToSolidMax);
}

// The pipeline's variant: the partition's outer triangles and the parametric bound
// ‖H_b(u_i) − V_i‖, exact here at the corners, where the 1 % growth moves a vertex farthest.
TEST(SurfaceDistance, PillowPartitionOfTheGrownCube)
{
  const MultiPatch mp = computeTopology(pillowedUnitCube());
  const TetMesh cube = test::unitCubeTetMesh(3);
  TetMesh grown = cube;
  grown.vertices = scaledAboutCentre(cube.vertices, 1.01);
  const double diag = 1.01 * std::sqrt(3.0);
  const TwoSidedDistance same = pillowBoundaryDistance(mp, partitionPillow(cube, cube.vertices));
  EXPECT_NEAR(same.max(), 0.0, 1e-12);
  const TwoSidedDistance d = pillowBoundaryDistance(mp, partitionPillow(grown, cube.vertices));
  EXPECT_NEAR(d.meshToSolidMax, kOffset * std::sqrt(3.0) / diag, 1e-12);
  EXPECT_NEAR(d.solidToMeshMax, kOffset / diag, 1e-12);
  EXPECT_NEAR(d.solidToMeshRms, kOffset / diag, 1e-12);
  // One solid over the whole cube: the unit cube's own trilinear map.
  const BSplineSolid identity = affineSolid(mp.patches[0].basis, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  const TwoSidedDistance single = singleBoundaryDistance(computeTopology({ identity }), grown, cube.vertices);
  EXPECT_NEAR(single.meshToSolidMax, kOffset * std::sqrt(3.0) / diag, 1e-12);
  EXPECT_NEAR(single.solidToMeshMax, kOffset / diag, 1e-12);
}
