// The fitting error over a partition (FitMetrics.h): per-vertex distances on the pillowed unit
// cube, exact and shifted, and the RMS and max they give.
#include "analysis/FitMetrics.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

using namespace pillow;

TEST(FitMetrics, PerVertexErrorOfThePillowedCubeAndOfItsShift)
{
  const PillowPartitionResult p = test::syntheticPillowPartition(4, [](const Eigen::Vector3d& c) { return c; });
  std::vector<BSplineSolid> solids = pillowedUnitCube();
  std::vector<Eigen::VectorXd> perVertex;
  const FitError exact = pillowFittingError(solids, p, &perVertex);
  ASSERT_EQ(perVertex.size(), 7u);
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    ASSERT_EQ(perVertex[b].size(), p.blocks[b].mesh.vertices.rows());
    EXPECT_LT(perVertex[b].maxCoeff(), 1e-15);
  }
  EXPECT_LT(exact.maxRel, 1e-15);
  // Shifted by 0.1 along x, every vertex is 0.1 off: RMS and max are 0.1 over the unit cube's
  // diagonal.
  for (BSplineSolid& h : solids)
    h.coefs.col(0).array() += 0.1;
  const FitError shifted = pillowFittingError(solids, p, &perVertex);
  for (int b = 0; b < kPillowBlocks; ++b)
    for (Eigen::Index v = 0; v < perVertex[b].size(); ++v)
      EXPECT_NEAR(perVertex[b][v], 0.1, 1e-15);
  EXPECT_NEAR(shifted.rmsRel, 0.1 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(shifted.maxRel, 0.1 / std::sqrt(3.0), 1e-15);
}
