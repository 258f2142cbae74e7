// Initial solids (paper §5.2) on a synthetic partition of the pillowed unit cube: shared
// control points are identical across blocks and the samples follow the parameterization.
#include "fitting/InitialSolids.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

using namespace pillow;

namespace
{
// Each block meshed in its own parameters, placed by the exact block map.
PillowPartitionResult syntheticPartition(int n)
{
  return test::syntheticPillowPartition(n, [](const Eigen::Vector3d& c) { return c; });
}
} // namespace

TEST(InitialSolids, SampleTheParameterizationWithSharedGrids)
{
  const PillowTopology topo = buildPillowTopology({ 5, 6, 7, 4 }, 3);
  const std::vector<BSplineSolid> solids = initialSolids(topo, syntheticPartition(6));
  ASSERT_EQ(solids.size(), 7u);
  Eigen::MatrixX3d first = Eigen::MatrixX3d::Constant(topo.numGlobal, 3, std::nan(""));
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    ASSERT_TRUE(solids[b].isConsistent());
    const auto g0 = solids[b].basis[0].greville(), g1 = solids[b].basis[1].greville(),
               g2 = solids[b].basis[2].greville();
    const auto n = solids[b].sizes();
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
        {
          const int l = solids[b].index(i, j, k);
          const Eigen::RowVector3d x = solids[b].coefs.row(l);
          // The block map is trilinear and the mesh samples it exactly at its vertices:
          // piecewise-linear interpolation error is below h^2 = 1/36 times its small curvature.
          const Eigen::Vector3d exact = blockToCube(b, Eigen::Vector3d(g0[i], g1[j], g2[k]));
          EXPECT_LT((x.transpose() - exact).norm(), 2e-3);
          const int id = topo.globalId[b][l];
          if (std::isnan(first(id, 0)))
            first.row(id) = x;
          else
            EXPECT_EQ(first.row(id), x); // bit-identical on shared curves and faces
        }
  }
}
