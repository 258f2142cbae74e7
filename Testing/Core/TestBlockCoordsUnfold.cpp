// The glue between adjacent pillow blocks (BlockCoordsUnfold.h): on every one of the 18
// interfaces it takes the neighbour's local coordinates to the same cube point, a rotation
// (det +1) putting the neighbour's cube on the far side of the face. And folds only a vertex
// sliding can repair: within a frustum's outer face, and along an edge three blocks share.
#include "parameterization/VolumeParameterization.h"
#include "partition/BlockCoordsUnfold.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace pillow;

namespace
{
// The ids of a synthetic partition's vertices: one per cube point, faces from the exact 0/1
// block coordinates.
std::array<BlockVertexIds, kPillowBlocks> vertexIds(const PillowPartitionResult& p)
{
  std::array<BlockVertexIds, kPillowBlocks> ids;
  std::map<std::array<long long, 3>, int> global;
  for (int b = 0; b < kPillowBlocks; ++b)
    for (Eigen::Index v = 0; v < p.blocks[b].blockCoords.rows(); ++v)
    {
      const Eigen::RowVector3d c = p.blocks[b].cubeCoords.row(v);
      const std::array<long long, 3> key = { std::llround(c[0] * 1e9), std::llround(c[1] * 1e9),
        std::llround(c[2] * 1e9) };
      ids[b].cutVertex.push_back(global.emplace(key, static_cast<int>(global.size())).first->second);
      unsigned faces = 0;
      for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side)
          if (p.blocks[b].blockCoords(v, axis) == side)
            faces |= 1u << (2 * axis + side);
      ids[b].faces.push_back(faces);
    }
  return ids;
}

void expectUnfoldedAndConsistent(const PillowPartitionResult& p)
{
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    EXPECT_EQ(p.blocks[b].foldedTets, 0) << b;
    EXPECT_EQ(countInvertedTets(p.blocks[b].blockCoords, p.blocks[b].mesh.tets), 0) << b;
    for (Eigen::Index v = 0; v < p.blocks[b].blockCoords.rows(); ++v)
      EXPECT_NEAR((p.blocks[b].cubeCoords.row(v).transpose() -
        blockToCube(b, p.blocks[b].blockCoords.row(v).transpose())).norm(), 0.0, 1e-15);
  }
}
} // namespace

TEST(BlockCoordsUnfold, GlueIsTheIdentityOnEveryInterface)
{
  int interfaces = 0;
  for (int a = 0; a < kPillowBlocks; ++a)
    for (int b = 0; b < kPillowBlocks; ++b)
    {
      if (a == b || (a > 0 && b > 0 && frustumAxis(a) == frustumAxis(b)))
        continue;
      interfaces += a < b;
      const InterfaceGlue g = interfaceGlue(a, b);
      EXPECT_NEAR(g.M.determinant(), 1.0, 1e-15) << a << " " << b;
      EXPECT_NEAR((g.M * g.M.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
      // Points of b's face on the interface: those of b's cube whose cube point lies in a too.
      int onFace = 0;
      for (int i = 0; i <= 4; ++i)
        for (int j = 0; j <= 4; ++j)
          for (int k = 0; k <= 4; ++k)
          {
            const Eigen::Vector3d y(i / 4.0, j / 4.0, k / 4.0);
            const Eigen::Vector3d x = blockToCube(b, y);
            const Eigen::Vector3d ya = cubeToBlock(a, x);
            const Eigen::Vector3d glued = g.M * y + g.t;
            const bool inA = (ya.array() >= -1e-12).all() && (ya.array() <= 1 + 1e-12).all();
            if (inA)
            {
              ++onFace;
              EXPECT_NEAR((glued - ya).norm(), 0.0, 1e-12) << a << " " << b;
            }
            else // b's cube beyond a's face: outside a's cube
              EXPECT_TRUE((glued.array() < -1e-12).any() || (glued.array() > 1 + 1e-12).any());
          }
      EXPECT_EQ(onFace, 25) << a << " " << b; // one face of b's 5x5x5 lattice
    }
  EXPECT_EQ(interfaces, 18);
}

TEST(BlockCoordsUnfold, SlidesAnOuterFaceVertexBackWithinItsFace)
{
  // A synthetic partition (every block the 4x4x4 grid of its own cube); in frustum 1 the
  // outer-face vertex (1/2, 1/2, 0) is moved past its neighbour (3/4, 1/2, 0) within the face.
  // Inner vertices alone cannot repair a triangle folded in the face; the vertex must slide.
  PillowPartitionResult p = test::syntheticPillowPartition(4, [](const Eigen::Vector3d& x) { return x; });
  std::array<BlockVertexIds, kPillowBlocks> ids = vertexIds(p);
  PillowSubVolume& f = p.blocks[1];
  Eigen::Index moved = -1;
  for (Eigen::Index v = 0; v < f.blockCoords.rows(); ++v)
    if (f.blockCoords.row(v) == Eigen::RowVector3d(0.5, 0.5, 0))
      moved = v;
  ASSERT_GE(moved, 0);
  const Eigen::MatrixX3d before = f.blockCoords;
  f.blockCoords.row(moved) << 0.8, 0.5, 0;
  f.cubeCoords.row(moved) = blockToCube(1, f.blockCoords.row(moved).transpose()).transpose();
  ASSERT_GT(countInvertedTets(f.blockCoords, f.mesh.tets), 0);
  std::vector<char> atFold(static_cast<size_t>(f.blockCoords.rows()), 0);
  for (Eigen::Index t = 0; t < f.mesh.tets.rows(); ++t)
    if (signedTetVolume(f.blockCoords, f.mesh.tets, t) <= 0)
      for (int k = 0; k < 4; ++k)
        atFold[f.mesh.tets(t, k)] = 1;

  unfoldBlockCoords(p.blocks, ids);
  expectUnfoldedAndConsistent(p);
  EXPECT_EQ(f.blockCoords(moved, 2), 0.0); // still exactly on the outer face
  EXPECT_GT(f.blockCoords(moved, 0), 0.25);
  EXPECT_LT(f.blockCoords(moved, 0), 0.75); // back between its neighbours
  // The other outer-face vertices stay: only those of folded tets may slide.
  int slid = 0;
  for (Eigen::Index v = 0; v < f.blockCoords.rows(); ++v)
    if (before(v, 2) == 0)
    {
      EXPECT_EQ(f.blockCoords(v, 2), 0.0);
      if (atFold[v])
        slid += v != moved && f.blockCoords.row(v) != before.row(v);
      else
        EXPECT_EQ(f.blockCoords.row(v), before.row(v)) << v;
    }
  EXPECT_LE(slid, 8); // the moved vertex's ring at most
}

TEST(BlockCoordsUnfold, SlidesAnInnerEdgeVertexBackAlongItsEdgeInAllThreeBlocks)
{
  // In the synthetic partition the vertex at depth 1/2 of a frustum edge from the cube corner
  // to the core corner (three frusta share it) is moved, in all three, past its neighbour at
  // depth 3/4. The triangles at the edge in both faces fold; no vertex off the edge can repair
  // them, and untangling keeps edge vertices fixed: it has to slide back along the edge.
  PillowPartitionResult p = test::syntheticPillowPartition(4, [](const Eigen::Vector3d& x) { return x; });
  std::array<BlockVertexIds, kPillowBlocks> ids = vertexIds(p);
  const Eigen::Vector3d from = blockToCube(1, Eigen::Vector3d(0, 0, 0.5));
  const Eigen::Vector3d to = blockToCube(1, Eigen::Vector3d(0, 0, 0.8));
  std::vector<std::pair<int, Eigen::Index>> moved;
  for (int b = 0; b < kPillowBlocks; ++b)
    for (Eigen::Index v = 0; v < p.blocks[b].cubeCoords.rows(); ++v)
      if ((p.blocks[b].cubeCoords.row(v).transpose() - from).norm() < 1e-12)
      {
        moved.emplace_back(b, v);
        p.blocks[b].cubeCoords.row(v) = to.transpose();
        p.blocks[b].blockCoords.row(v) = cubeToBlock(b, to).array().round().transpose(); // on its edge ...
        for (int axis = 0; axis < 3; ++axis)
          if (!(ids[b].faces[v] >> (2 * axis) & 3u)) // ... but along it
            p.blocks[b].blockCoords(v, axis) = cubeToBlock(b, to)[axis];
        EXPECT_GT(countInvertedTets(p.blocks[b].blockCoords, p.blocks[b].mesh.tets), 0) << b;
      }
  ASSERT_EQ(moved.size(), 3u);

  unfoldBlockCoords(p.blocks, ids);
  expectUnfoldedAndConsistent(p);
  const auto [b0, v0] = moved[0];
  const Eigen::RowVector3d cube = p.blocks[b0].cubeCoords.row(v0);
  const Eigen::Vector3d local = cubeToBlock(1, cube.transpose());
  EXPECT_NEAR(local[0], 0.0, 1e-15); // on the edge
  EXPECT_NEAR(local[1], 0.0, 1e-15);
  EXPECT_GT(local[2], 0.25); // back between its neighbours
  EXPECT_LT(local[2], 0.75);
  for (const auto& [b, v] : moved)
  {
    EXPECT_EQ(p.blocks[b].cubeCoords.row(v), cube) << b; // the same point in all three blocks
    int onFaces = 0; // exactly on two faces of each block: still on the edge
    for (int axis = 0; axis < 3; ++axis)
      onFaces += p.blocks[b].blockCoords(v, axis) == 0 || p.blocks[b].blockCoords(v, axis) == 1;
    EXPECT_EQ(onFaces, 2) << b;
  }
}
