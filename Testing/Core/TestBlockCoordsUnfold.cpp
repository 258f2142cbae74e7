// The glue between adjacent pillow blocks (BlockCoordsUnfold.h): on every one of the 18
// interfaces it takes the neighbour's local coordinates to the same cube point, a rotation
// (det +1) putting the neighbour's cube on the far side of the face.
#include "BlockCoordsUnfold.h"

#include <gtest/gtest.h>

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
