// The glue between adjacent pillow blocks (BlockCoordsUnfold.h): on every one of the 18
// interfaces it takes the neighbour's local coordinates to the same cube point, a rotation
// (det +1) putting the neighbour's cube on the far side of the face. And a fold in a
// frustum's outer face, which only a vertex sliding within that face can repair.
#include "BlockCoordsUnfold.h"
#include "TestMeshes.h"
#include "VolumeParameterization.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace pillow;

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
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    EXPECT_EQ(p.blocks[b].foldedTets, 0) << b;
    EXPECT_EQ(countInvertedTets(p.blocks[b].blockCoords, p.blocks[b].mesh.tets), 0) << b;
    for (Eigen::Index v = 0; v < p.blocks[b].blockCoords.rows(); ++v)
      EXPECT_NEAR((p.blocks[b].cubeCoords.row(v).transpose() -
        blockToCube(b, p.blocks[b].blockCoords.row(v).transpose())).norm(), 0.0, 1e-15);
  }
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
