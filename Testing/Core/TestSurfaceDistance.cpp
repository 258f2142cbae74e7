// Distance to a triangle surface (SurfaceDistance.h) and the two-sided boundary distance
// (BoundaryDistance.h): point–triangle distances in every Voronoi region of a known triangle,
// the tree against brute force, and the pillowed unit cube against the unit cube's surface,
// as it is and scaled by 1.01 about its centre (every point of the unit cube's boundary is
// then 0.005 inside the larger cube's, whose corners are 0.005·√3 from the unit cube), and the
// pipeline's bound from block coordinates slid along the outer faces (planar and warped).
#include "analysis/BoundaryDistance.h"
#include "io/GismoXml.h"
#include "layout/PillowLayout.h"
#include "mesh/SurfaceDistance.h"
#include "partition/PillowPartition.h"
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

// A parameter slid along [0, 1], a ↦ a + ε sin(πa): monotone for ε < 1/π, 0 and 1 kept, so
// faces, edges and corners stay on themselves. The fitted boundary's tangential slip against the
// parameters, which ‖H(u_i) − V_i‖ counts as distance.
double slid(double a, double eps)
{
  return a + eps * std::sin(M_PI * a);
}

// Slides the outer-face vertices' block coordinates a and b along the face.
void slideOuterParameters(PillowPartitionResult& p, double eps)
{
  test::forOuterVertices(p, [&](int b, Eigen::Index v) {
    for (int d = 0; d < 2; ++d)
      p.blocks[b].blockCoords(v, d) = slid(p.blocks[b].blockCoords(v, d), eps);
  });
}

// The bound without projection: max ‖H_b(u_i) − V_i‖ over the outer-face vertices.
double parameterBound(const MultiPatch& mp, const PillowPartitionResult& p)
{
  double out = 0;
  test::forOuterVertices(p, [&](int b, Eigen::Index v) {
    const Eigen::Vector3d h = evaluateSolid(mp.patches[b], p.blocks[b].blockCoords.row(v).transpose(), 0).x;
    out = std::max(out, (h - p.blocks[b].mesh.vertices.row(v).transpose()).norm());
  });
  return out;
}

// Bounding-box diagonal of the outer-face vertices, the scale of meshToSolidMax.
double outerDiagonal(const PillowPartitionResult& p)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  test::forOuterVertices(p, [&](int b, Eigen::Index v) {
    lo = lo.cwiseMin(p.blocks[b].mesh.vertices.row(v).transpose());
    hi = hi.cwiseMax(p.blocks[b].mesh.vertices.row(v).transpose());
  });
  return (hi - lo).norm();
}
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
  for (int c = 0; c < 3; ++c) // the farthest vertex: a corner of the grown cube
    EXPECT_NEAR(std::abs(d.meshToSolidAt[c] - 0.5), 0.505, 1e-12);
  // One solid over the whole cube: the unit cube's own trilinear map.
  const BSplineSolid identity = affineSolid(mp.patches[0].basis, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  const TwoSidedDistance single = singleBoundaryDistance(computeTopology({ identity }), grown, cube.vertices);
  EXPECT_NEAR(single.meshToSolidMax, kOffset * std::sqrt(3.0) / diag, 1e-12);
  EXPECT_NEAR(single.solidToMeshMax, kOffset / diag, 1e-12);
}

// The unit cube stretched to height 1 + lift (the top's vertices lift off the pillowed unit cube
// by `lift`, the sides' by less), block coordinates slid by up to 0.2 along the faces: projected
// back onto the planar faces, the bound is the exact distance, lift, where ‖H_b(u_i) − V_i‖ is
// at least the top centre's √(2·0.2² + lift²). The same for one solid over the cube (its
// trilinear identity map) with slid cube parameters.
TEST(SurfaceDistance, PillowBoundWithSlidParametersOnPlanarFaces)
{
  const MultiPatch mp = computeTopology(pillowedUnitCube());
  const double lift = 0.01;
  PillowPartitionResult p = test::syntheticPillowPartition(4,
    [&](const Eigen::Vector3d& c) { return Eigen::Vector3d(c[0], c[1], (1 + lift) * c[2]); });
  slideOuterParameters(p, 0.2);
  const double diag = std::sqrt(2.0 + (1 + lift) * (1 + lift));
  ASSERT_NEAR(outerDiagonal(p), diag, 1e-15);
  const TwoSidedDistance d = pillowBoundaryDistance(mp, p);
  EXPECT_NEAR(d.meshToSolidMax, lift / diag, 1e-12);
  EXPECT_GE(parameterBound(mp, p), std::sqrt(2 * 0.2 * 0.2 + lift * lift) - 1e-12);

  TetMesh box = test::unitCubeTetMesh(4);
  const Eigen::MatrixX3d cube = box.vertices;
  box.vertices.col(2) *= 1 + lift;
  const Eigen::MatrixX3d params = cube.unaryExpr([](double a) { return slid(a, 0.2); });
  const BSplineSolid identity = affineSolid(mp.patches[0].basis, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  const TwoSidedDistance single = singleBoundaryDistance(computeTopology({ identity }), box, params);
  EXPECT_NEAR(single.meshToSolidMax, lift / diag, 1e-12);
}

// The warped sample solids' outer faces, vertices `offset` off the face along its normal at
// their block coordinates (on the face's edges, on the face: there the neighbouring face may be
// closer than the offset), then slid: Gauss–Newton on the curved face finds the foot point back,
// the distance `offset`, to 1e-9 of the diagonal.
TEST(SurfaceDistance, PillowBoundWithSlidParametersOnWarpedFaces)
{
  const MultiPatch mp = readGismoXml(std::string(PILLOW_SOURCE_DIR) + "/Data/sample_solids.xml");
  ASSERT_EQ(mp.patches.size(), static_cast<size_t>(kPillowBlocks));
  const double offset = 0.003;
  PillowPartitionResult p = test::syntheticPillowPartition(4, [](const Eigen::Vector3d& c) { return c; });
  test::forOuterVertices(p, [&](int b, Eigen::Index v) {
    const double a = p.blocks[b].blockCoords(v, 0), c = p.blocks[b].blockCoords(v, 1);
    const Eigen::Matrix3d e = evaluateSurface(boundarySurface(mp.patches[b], 5), a, c);
    const bool inside = a > 0 && a < 1 && c > 0 && c < 1;
    p.blocks[b].mesh.vertices.row(v) = e.row(0) + (inside ? offset : 0.0) * e.row(1).cross(e.row(2)).normalized();
  });
  slideOuterParameters(p, 0.2);
  const double diag = outerDiagonal(p);
  const TwoSidedDistance d = pillowBoundaryDistance(mp, p);
  EXPECT_NEAR(d.meshToSolidMax, offset / diag, 1e-9);
  EXPECT_GT(parameterBound(mp, p) / diag, 10 * d.meshToSolidMax);
}

// The pillowed cube's corner (1, 1, 1) moved to (0.8, 0.8, 1.01), its parameters left at the
// corner (in the three frusta meeting there), every other vertex on the cube: the closest point
// (0.8, 0.8, 1) lies inside the top face, which the projection on the face x = 1 only reaches
// across its edge z = 1 (there it stops at (1, 0.8, 1), 0.2 away). The bound is the distance
// 0.01, ‖H_b(u_i) − V_i‖ = |(0.2, 0.2, 0.01)|.
TEST(SurfaceDistance, PillowBoundAcrossAFaceEdge)
{
  const MultiPatch mp = computeTopology(pillowedUnitCube());
  PillowPartitionResult p = test::syntheticPillowPartition(4, [](const Eigen::Vector3d& c) { return c; });
  const Eigen::Vector3d moved(0.8, 0.8, 1.01);
  test::forOuterVertices(p, [&](int b, Eigen::Index v) {
    if (p.blocks[b].mesh.vertices.row(v) == Eigen::RowVector3d(1, 1, 1))
      p.blocks[b].mesh.vertices.row(v) = moved.transpose();
  });
  const double diag = std::sqrt(2.0 + 1.01 * 1.01);
  ASSERT_NEAR(outerDiagonal(p), diag, 1e-15);
  std::vector<Eigen::VectorXd> perVertex;
  const TwoSidedDistance d = pillowBoundaryDistance(mp, p, &perVertex);
  EXPECT_NEAR(d.meshToSolidMax, 0.01 / diag, 1e-12);
  EXPECT_NEAR(parameterBound(mp, p), std::sqrt(0.2 * 0.2 + 0.2 * 0.2 + 0.01 * 0.01), 1e-12);
  // Where: the moved vertex, and on the solids' side their corner the mesh cut off.
  EXPECT_EQ(d.meshToSolidAt, moved);
  EXPECT_EQ(d.solidToMeshAt, Eigen::Vector3d(1, 1, 1));
  // Per vertex: 0.01 at the moved one in each of the three frusta that hold it, 0 on the rest of
  // the outer faces (on the cube, at their own parameters), NaN inside and in the core block.
  ASSERT_EQ(perVertex.size(), static_cast<size_t>(kPillowBlocks));
  int moves = 0, onFaces = 0;
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    const PillowSubVolume& block = p.blocks[b];
    ASSERT_EQ(perVertex[b].size(), block.mesh.vertices.rows());
    for (Eigen::Index v = 0; v < block.mesh.vertices.rows(); ++v)
    {
      const bool outer = b > 0 && block.blockCoords(v, 2) == 0.0;
      EXPECT_EQ(std::isnan(perVertex[b][v]), !outer) << "block " << b << " vertex " << v;
      if (!outer)
        continue;
      const bool isMoved = block.mesh.vertices.row(v) == moved.transpose();
      EXPECT_NEAR(perVertex[b][v], isMoved ? 0.01 : 0.0, 1e-12);
      moves += isMoved;
      ++onFaces;
    }
  }
  EXPECT_EQ(moves, 3);
  EXPECT_GT(onFaces, 6 * 16);
}
