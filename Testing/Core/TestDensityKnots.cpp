// Knots placed by the outer surface's area (DensityKnots.h): known answers for clusters, the
// uniform limit, bounded spans, area rather than vertex count, and a pillow topology and
// initial solids on such knots.
#include "DensityKnots.h"
#include "InitialSolids.h"
#include "PillowFitting.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

using namespace pillow;

namespace
{
std::vector<double> ones(size_t n) { return std::vector<double>(n, 1.0); }

void expectInterior(const KnotVector& kv, const std::vector<double>& interior, double tol)
{
  ASSERT_TRUE(kv.isValidClamped());
  ASSERT_EQ(kv.knots.size(), interior.size() + 2 * (kv.degree + 1));
  for (size_t j = 0; j < interior.size(); ++j)
    EXPECT_NEAR(kv.knots[kv.degree + 1 + j], interior[j], tol) << "knot " << j;
}
} // namespace

TEST(DensityKnots, ClusterGetsTheSpansOfItsMass)
{
  // Every sample at 0.25: its box [0.125, 0.375] holds the data half of the density
  // 0.5 x + 0.5 clamp((x - 0.125)/0.25, 0, 1), whose quarters end at 0.2, 0.3 and 0.5.
  const KnotVector kv = densityKnots(std::vector<double>(50, 0.25), ones(50), 7, 3, 0.5);
  expectInterior(kv, { 0.2, 0.3, 0.5 }, 1e-14);
}

TEST(DensityKnots, WeightsShareTheMass)
{
  // Boxes [0.125, 0.375] with 3/4 of the data mass and [0.625, 0.875] with 1/4: the density
  // 0.5 + 0.5 * (3 on the first box, 1 on the second) has its quarters end at 7/32, 11/32, 11/16.
  const KnotVector kv = densityKnots({ 0.25, 0.75 }, { 3, 1 }, 7, 3, 0.5);
  expectInterior(kv, { 7.0 / 32, 11.0 / 32, 11.0 / 16 }, 1e-14);
}

TEST(DensityKnots, UniformShareOneAndNoDataGiveUniformKnots)
{
  const KnotVector u = KnotVector::uniformClamped(3, 9);
  EXPECT_EQ(densityKnots({ 0.1, 0.1, 0.2 }, ones(3), 9, 3, 1.0).knots, u.knots);
  EXPECT_EQ(densityKnots({}, {}, 9, 3, 0.3).knots, u.knots);
  EXPECT_EQ(densityKnots({ 0.5 }, { 0.0 }, 9, 3, 0.3).knots, u.knots);
  EXPECT_THROW(densityKnots({ 0.5 }, ones(1), 9, 3, 0.0), std::invalid_argument);
  EXPECT_THROW(densityKnots({ 0.5 }, ones(2), 9, 3, 0.5), std::invalid_argument);
}

TEST(DensityKnots, EvenlySpreadDataGiveNearlyUniformKnots)
{
  std::vector<double> s;
  for (int i = 1; i < 1000; ++i)
    s.push_back(i / 1000.0);
  const KnotVector kv = densityKnots(s, ones(s.size()), 13, 3, 0.3);
  for (int j = 1; j < 10; ++j)
    EXPECT_NEAR(kv.knots[3 + j], j / 10.0, 2e-3);
  // Symmetric data, symmetric knots.
  for (int j = 1; j < 10; ++j)
    EXPECT_NEAR(kv.knots[3 + j] + kv.knots[3 + 10 - j], 1.0, 1e-12);
}

TEST(DensityKnots, SpansStayDistinctAndBoundedOnAPointMass)
{
  // The mass function's slope is at most a + (1 - a) * spans, so no span is thinner than
  // 1 / (spans (a + (1 - a) spans)) however the data cluster.
  const int spans = 10;
  const double a = 0.1;
  const KnotVector kv = densityKnots(std::vector<double>(1000, 0.6), ones(1000), spans + 3, 3, a);
  ASSERT_TRUE(kv.isValidClamped());
  for (int j = 0; j < spans; ++j)
    EXPECT_GE(kv.knots[4 + j] - kv.knots[3 + j], (1.0 / spans) / (a + (1 - a) * spans) - 1e-12);
}

TEST(DensityKnots, AxesTakeTheOuterFacesInnerVertices)
{
  PillowPartitionResult p = test::syntheticPillowPartition(6, [](const Eigen::Vector3d& c) { return c; });
  // Move every outer-face vertex off the face edges to (0.25, 0.25) (their areas stay); the
  // edges' vertices (at 0 or 1) must not count, so each axis gets the cluster's knots.
  test::forOuterVertices(p, [&](int b, Eigen::Index v) {
    auto s = p.blocks[b].blockCoords.row(v);
    if (s(0) > 0 && s(0) < 1 && s(1) > 0 && s(1) < 1)
      s(0) = s(1) = 0.25;
  });
  const auto axes = densityAxisKnots(p, { 7, 7, 7, 5 }, 3, 0.5);
  for (int a = 0; a < 3; ++a)
    expectInterior(axes[a], { 0.2, 0.3, 0.5 }, 1e-14);
}

TEST(DensityKnots, AxesFollowTheSurfaceAreaNotTheVertexCount)
{
  // The physical cube stretched threefold along x below x = 1/2: the outer faces carrying x
  // have 3/4 of their area there, on half of the vertices. With share 0.3 the density is
  // 0.3 + 0.7 * 1.5 below 1/2, so the middle knot of x lies near 0.5 / 1.35 = 0.37; y and z,
  // whose rows of vertices all carry the same area, keep it at 1/2.
  const PillowPartitionResult p = test::syntheticPillowPartition(6, [](const Eigen::Vector3d& c) {
    return Eigen::Vector3d(c[0] < 0.5 ? 3 * c[0] : 1.5 + (c[0] - 0.5), c[1], c[2]);
  });
  const auto axes = densityAxisKnots(p, { 7, 7, 7, 5 }, 3, 0.3);
  EXPECT_GT(axes[0].knots[5], 0.33);
  EXPECT_LT(axes[0].knots[5], 0.42);
  EXPECT_NEAR(axes[1].knots[5], 0.5, 1e-9);
  EXPECT_NEAR(axes[2].knots[5], 0.5, 1e-9);
}

TEST(DensityKnots, PillowTopologyOnThemIsConformingAndSamplesTheMap)
{
  const auto uniform = buildPillowTopology({ 7, 8, 9, 5 }, 3);
  const std::array<KnotVector, 4> knots = { KnotVector::clamped(3, { 0.1, 0.15, 0.6 }),
    KnotVector::clamped(3, { 0.3, 0.4, 0.5, 0.9 }), KnotVector::clamped(3, { 0.05, 0.2, 0.25, 0.7, 0.8 }),
    KnotVector::uniformClamped(3, 5) };
  const PillowTopology topo = buildPillowTopology(knots);
  EXPECT_EQ(topo.grid, uniform.grid);
  EXPECT_EQ(topo.numGlobal, uniform.numGlobal); // the same points are shared
  // A tensor B-spline reproduces a function linear in each variable from its values at the
  // Greville points, on any knots; the block maps are such (the frusta's bilinear), so these
  // control nets give the pillowed unit cube exactly.
  std::vector<BSplineSolid> solids(kPillowBlocks);
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    solids[b].basis = blockKnots(topo, b);
    const auto n = topo.sizes[b];
    const auto g0 = solids[b].basis[0].greville(), g1 = solids[b].basis[1].greville(),
               g2 = solids[b].basis[2].greville();
    solids[b].coefs.resize(n[0] * n[1] * n[2], 3);
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          solids[b].coefs.row(solids[b].index(i, j, k)) =
            blockToCube(b, Eigen::Vector3d(g0[i], g1[j], g2[k])).transpose();
  }
  std::srand(3);
  for (int b = 0; b < kPillowBlocks; ++b)
    for (int s = 0; s < 50; ++s)
    {
      const Eigen::Vector3d u = (Eigen::Vector3d::Random() + Eigen::Vector3d::Ones()) / 2;
      EXPECT_LT((evaluateSolid(solids[b], u, 0).x - blockToCube(b, u)).norm(), 1e-14);
    }
  // Later stages rebuild the topology from the solids, knots and all.
  const PillowTopology again = topologyOfSolids(solids);
  EXPECT_EQ(again.numGlobal, topo.numGlobal);
  for (int d = 0; d < 4; ++d)
    EXPECT_EQ(again.knots[d].knots, knots[d].knots);
  solids[3].basis[2] = KnotVector::uniformClamped(3, 5);
  solids[3].basis[2].knots[4] = 0.4;
  EXPECT_THROW(topologyOfSolids(solids), std::runtime_error);
}

TEST(DensityKnots, InitialSolidsOnThemShareTheirGrids)
{
  const PillowPartitionResult p =
    test::syntheticPillowPartition(6, [](const Eigen::Vector3d& c) { return c; });
  PillowFitOptions o;
  o.grid = { 7, 7, 7, 5 };
  o.knotUniformShare = 0.3;
  const PillowFit fit = pillowInitialSolids(p, o);
  EXPECT_NE(fit.topology.knots[0].knots, KnotVector::uniformClamped(3, 7).knots);
  Eigen::MatrixX3d first = Eigen::MatrixX3d::Constant(fit.topology.numGlobal, 3, std::nan(""));
  for (int b = 0; b < kPillowBlocks; ++b)
    for (Eigen::Index l = 0; l < fit.solids[b].coefs.rows(); ++l)
    {
      const int id = fit.topology.globalId[b][l];
      if (std::isnan(first(id, 0)))
        first.row(id) = fit.solids[b].coefs.row(l);
      else
        EXPECT_EQ(first.row(id), fit.solids[b].coefs.row(l)); // bit-identical where shared
    }
  EXPECT_NE(fit.log.find("knots by the outer surface's area (uniform share 0.3)"), std::string::npos);
}
