// The pillow partition (PillowPartition.h) of parameterized box-like tet meshes: exact block
// volumes in the cube, valid block coordinates, conforming interfaces, volume preserved.
#include "parameterization/VolumeParameterization.h"
#include "partition/PillowPartition.h"
#include "TestBoxMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

using namespace pillow;

namespace
{
double totalVolume(const Eigen::MatrixX3d& x, const TetMesh& m)
{
  double v = 0;
  for (Eigen::Index t = 0; t < m.tets.rows(); ++t)
    v += signedTetVolume(x, m.tets, t);
  return v;
}

using Point = std::array<double, 3>;
Point key(const Eigen::MatrixX3d& x, int v) { return { x(v, 0), x(v, 1), x(v, 2) }; }

// Every property the partition promises, on the partition of `mesh` with cube coordinates.
// maxFoldedShare: the share of tets left folded in block coordinates (unfoldBlockCoords).
void checkPartition(const TetMesh& mesh, const Eigen::MatrixX3d& cube, double tol, double maxFoldedShare,
  CutSnapping snapping = CutSnapping::WhereFolded)
{
  const PillowPartitionResult r = partitionPillow(mesh, cube, snapping);
  double physical = 0;
  int folded = 0, tets = 0;
  // Block faces by their corner points in cube coordinates (shared vertices are the same
  // numbers on both sides, being made once).
  std::map<std::array<Point, 3>, std::set<int>> faceBlocks;
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    const PillowSubVolume& sv = r.blocks[b];
    ASSERT_GT(sv.mesh.tets.rows(), 0) << "block " << b;
    ASSERT_EQ(sv.blockCoords.rows(), sv.mesh.vertices.rows());
    ASSERT_EQ(sv.cubeCoords.rows(), sv.mesh.vertices.rows());
    EXPECT_NEAR(totalVolume(sv.cubeCoords, sv.mesh), b == 0 ? 1.0 / 27.0 : 13.0 / 81.0, tol) << "block " << b;
    EXPECT_NEAR(totalVolume(sv.blockCoords, sv.mesh), 1.0, tol) << "block " << b;
    EXPECT_GE(sv.blockCoords.minCoeff(), 0.0);
    EXPECT_LE(sv.blockCoords.maxCoeff(), 1.0);
    physical += totalVolume(sv.mesh.vertices, sv.mesh);
    for (Eigen::Index t = 0; t < sv.mesh.tets.rows(); ++t)
    {
      folded += signedTetVolume(sv.blockCoords, sv.mesh.tets, t) <= 0;
      ASSERT_GT(signedTetVolume(sv.mesh.vertices, sv.mesh.tets, t), 0.0) << "block " << b << " tet " << t;
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (int k = 0; k < 4; ++k)
        centroid += sv.cubeCoords.row(sv.mesh.tets(t, k)).transpose() / 4.0;
      ASSERT_EQ(blockOfCubePoint(centroid), b);
      for (int skip = 0; skip < 4; ++skip)
      {
        std::array<Point, 3> f;
        for (int k = 0, n = 0; k < 4; ++k)
          if (k != skip)
            f[n++] = key(sv.cubeCoords, sv.mesh.tets(t, k));
        std::sort(f.begin(), f.end());
        faceBlocks[f].insert(b);
      }
    }
    EXPECT_EQ(folded, [&] { int f = 0; for (int c = 0; c <= b; ++c) f += r.blocks[c].foldedTets; return f; }());
    tets += static_cast<int>(sv.mesh.tets.rows());
    // blockCoords are the block's local coordinates of the cube point (up to the snapping).
    for (Eigen::Index v = 0; v < sv.cubeCoords.rows(); ++v)
      EXPECT_LT((cubeToBlock(b, sv.cubeCoords.row(v).transpose()) - sv.blockCoords.row(v).transpose()).norm(), 1e-8);
  }
  EXPECT_LE(folded, maxFoldedShare * tets) << folded << " of " << tets << " tets folded";
  EXPECT_NEAR(physical, totalVolume(mesh.vertices, mesh), 1e-9 * totalVolume(mesh.vertices, mesh));

  std::set<std::pair<int, int>> adjacent;
  for (const auto& [f, blocks] : faceBlocks)
  {
    EXPECT_LE(blocks.size(), 2u);
    if (blocks.size() == 2)
      adjacent.insert({ *blocks.begin(), *blocks.rbegin() });
  }
  EXPECT_EQ(adjacent.size(), 18u);
  for (int b = 1; b < kPillowBlocks; ++b)
    EXPECT_TRUE(adjacent.count({ 0, b })) << "core and frustum " << b;
  // Opposite frusta never touch.
  for (int b = 1; b < kPillowBlocks; b += 2)
    EXPECT_FALSE(adjacent.count({ b, b + 1 }));
}

VolumeParameterization parameterizeBox(const TetMesh& mesh, int n)
{
  const TetBoundary boundary = boundaryOfTetMesh(mesh);
  return parameterizeVolume(mesh, boundary, test::referenceCubeSegmentation(boundary, test::unitCubeTetMesh(n).vertices));
}
} // namespace

TEST(PillowPartition, UnitCubeAlignedGrid)
{
  // n = 3: the core faces are grid planes (vertices exactly on them), the diagonal planes cut.
  const TetMesh cube = test::unitCubeTetMesh(3);
  const VolumeParameterization p = parameterizeBox(cube, 3);
  ASSERT_LT((p.cubeCoords - cube.vertices).cwiseAbs().maxCoeff(), 1e-9);
  checkPartition(p.mesh, p.cubeCoords, 1e-12, 0.0);
}

TEST(PillowPartition, UnitCubeCutGrid)
{
  // n = 4: every pillow face cuts through tets.
  const TetMesh cube = test::unitCubeTetMesh(4);
  const VolumeParameterization p = parameterizeBox(cube, 4);
  ASSERT_LT((p.cubeCoords - cube.vertices).cwiseAbs().maxCoeff(), 1e-9);
  checkPartition(p.mesh, p.cubeCoords, 1e-12, 0.0);
  // The physical blocks of the cube are the pillow blocks themselves.
  const PillowPartitionResult r = partitionPillow(p.mesh, p.cubeCoords);
  for (int b = 0; b < kPillowBlocks; ++b)
    EXPECT_NEAR(totalVolume(r.blocks[b].mesh.vertices, r.blocks[b].mesh), b == 0 ? 1.0 / 27.0 : 13.0 / 81.0, 1e-12);
}

TEST(PillowPartition, WarpedCube)
{
  const VolumeParameterization p = parameterizeBox(test::warpedCubeTetMesh(7), 7);
  ASSERT_EQ(p.untangle.invertedAfter, 0);
  checkPartition(p.mesh, p.cubeCoords, 1e-12, 0.0);
}

TEST(PillowPartition, Ellipsoid)
{
  const VolumeParameterization p = parameterizeBox(test::ellipsoidTetMesh(8), 8);
  ASSERT_EQ(p.untangle.invertedAfter, 0);
  checkPartition(p.mesh, p.cubeCoords, 1e-12, 0.0);
}

// The worst tet shape in cube coordinates over the blocks: volume over the cube of the
// longest edge (a regular tet: 0.118).
double worstCubeShape(const PillowPartitionResult& r)
{
  double worst = HUGE_VAL;
  for (const PillowSubVolume& sv : r.blocks)
    for (Eigen::Index t = 0; t < sv.mesh.tets.rows(); ++t)
    {
      double longest = 0;
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
          longest = std::max(longest, (sv.cubeCoords.row(sv.mesh.tets(t, i)) - sv.cubeCoords.row(sv.mesh.tets(t, j))).norm());
      worst = std::min(worst, signedTetVolume(sv.cubeCoords, sv.mesh.tets, t) / std::pow(longest, 3));
    }
  return worst;
}

TEST(PillowPartition, SnappingToTheCutPlanesLeavesNoSliver)
{
  // The grid vertex at the middle of the core face x = 1/3, moved 1e-5 into the core: the
  // cut along the core face passes that close and makes slivers, unless the vertex is snapped
  // back onto the plane; the partition keeps every property either way.
  const int n = 6;
  const TetMesh cube = test::unitCubeTetMesh(n);
  Eigen::MatrixX3d x = cube.vertices;
  const int v = 2 + (n + 1) * (3 + (n + 1) * 3); // grid point (2,3,3)/6
  ASSERT_LT((x.row(v) - Eigen::RowVector3d(1.0 / 3, 0.5, 0.5)).norm(), 1e-12);
  x(v, 0) += 1e-5;
  const double exact = worstCubeShape(partitionPillow(cube, cube.vertices, CutSnapping::Never));
  const PillowPartitionResult plain = partitionPillow(cube, x, CutSnapping::Never);
  const PillowPartitionResult snapped = partitionPillow(cube, x, CutSnapping::Always);
  EXPECT_FALSE(plain.snappedCut);
  EXPECT_TRUE(snapped.snappedCut);
  EXPECT_LT(worstCubeShape(plain), 1e-3 * exact);
  EXPECT_NEAR(worstCubeShape(snapped), exact, 1e-9);
  checkPartition(cube, x, 1e-12, 0.0, CutSnapping::Always);
  // Only the snapped vertex's cube coordinates changed: the pieces are the exact grid's.
  for (int b = 0; b < kPillowBlocks; ++b)
    EXPECT_EQ(snapped.blocks[b].mesh.tets.rows(), partitionPillow(cube, cube.vertices, CutSnapping::Never).blocks[b].mesh.tets.rows());
}

TEST(PillowPartition, RejectsAFoldedParameterization)
{
  const TetMesh cube = test::unitCubeTetMesh(2);
  Eigen::MatrixX3d x = cube.vertices;
  x.row(13) = Eigen::RowVector3d(2, 2, 2); // the centre pushed out of the cube: tets fold
  EXPECT_THROW(partitionPillow(cube, x), std::runtime_error);
}
