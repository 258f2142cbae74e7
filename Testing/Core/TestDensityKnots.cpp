// Knots placed by the outer surface's area (DensityKnots.h): known answers for clusters, the
// uniform limit, bounded spans, area rather than vertex count, and a pillow topology and
// initial solids on such knots.
#include "fitting/DensityKnots.h"
#include "fitting/InitialSolids.h"
#include "fitting/PillowFitting.h"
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
  // The data density is at most spans, twice that within half a span of an end (a box and its
  // mirror), so no span is thinner than 1 / (spans (a + k (1 - a) spans)), k = 1 or 2; a point
  // mass at an end reaches the bound.
  const int spans = 10;
  const double a = 0.1;
  auto narrowest = [&](double at) {
    const KnotVector kv = densityKnots(std::vector<double>(1000, at), ones(1000), spans + 3, 3, a);
    EXPECT_TRUE(kv.isValidClamped());
    double w = 1;
    for (int j = 0; j < spans; ++j)
      w = std::min(w, kv.knots[4 + j] - kv.knots[3 + j]);
    return w;
  };
  EXPECT_GE(narrowest(0.6), 1.0 / (spans * (a + (1 - a) * spans)) - 1e-12);
  EXPECT_NEAR(narrowest(0.001), 1.0 / (spans * (a + 2 * (1 - a) * spans)), 1e-12);
  EXPECT_THROW(densityKnots({ 1.5 }, ones(1), 9, 3, 0.5), std::invalid_argument);
  EXPECT_THROW(densityKnots({ 0.5 }, { -1.0 }, 9, 3, 0.5), std::invalid_argument);
}

TEST(DensityKnots, AxesTakeEveryOuterFaceVertex)
{
  PillowPartitionResult p = test::syntheticPillowPartition(6, [](const Eigen::Vector3d& c) { return c; });
  // As placed, the evenly spread vertices give the uniform knots.
  const auto even = densityAxisKnots(p, { 7, 7, 7, 5 }, 3, 0.3);
  for (int a = 0; a < 3; ++a)
    expectInterior(even[a], { 0.25, 0.5, 0.75 }, 1e-14);
  // Every outer-face vertex moved to (0.25, 0.25) in its block (its triangles' areas stay):
  // each axis gets the cluster's knots.
  test::forOuterVertices(p, [&](int b, Eigen::Index v) {
    p.blocks[b].blockCoords(v, 0) = p.blocks[b].blockCoords(v, 1) = 0.25;
  });
  const auto axes = densityAxisKnots(p, { 7, 7, 7, 5 }, 3, 0.5);
  for (int a = 0; a < 3; ++a)
    expectInterior(axes[a], { 0.2, 0.3, 0.5 }, 1e-14);
}

namespace
{
// The physical cube stretched threefold along x below x = 1/2 (a grid line of the meshes).
Eigen::Vector3d stretched(const Eigen::Vector3d& c)
{
  return Eigen::Vector3d(c[0] < 0.5 ? 3 * c[0] : 1.5 + (c[0] - 0.5), c[1], c[2]);
}

PillowPartitionResult stretchedPartition()
{
  return test::syntheticPillowPartition(6, stretched);
}
} // namespace

TEST(DensityKnots, AxesFollowTheSurfaceAreaNotTheVertexCount)
{
  // The four faces carrying x have 3/4 of their area below 1/2, on half of the vertices. In a
  // triangulated grid each column of vertices gets half of the strips beside it, so along x
  // the columns x = j/6 weigh (1.5, 3, 3, 2, 1, 1, 0.5)/6. With share 0.3 and boxes of 1/4
  // (4 spans) the mass is x + 7/120 over [1/8, 5/24], 22x/15 - 7/120 over [3/8, 11/24] and
  // x + 49/360 over [13/24, 5/8]: knots 23/120, 67/176, 221/360 (0.25, 0.5, 0.75 by count).
  // y and z, whose rows all carry the same area, stay uniform.
  const auto axes = densityAxisKnots(stretchedPartition(), { 7, 7, 7, 5 }, 3, 0.3);
  expectInterior(axes[0], { 23.0 / 120, 67.0 / 176, 221.0 / 360 }, 1e-14);
  expectInterior(axes[1], { 0.25, 0.5, 0.75 }, 1e-14);
  expectInterior(axes[2], { 0.25, 0.5, 0.75 }, 1e-14);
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

TEST(DensityKnots, InitialSolidsSampleTheMapOnThem)
{
  const PillowPartitionResult p = stretchedPartition();
  PillowFitOptions o;
  o.grid = { 7, 7, 7, 5 };
  o.knotUniformShare = 0.3;
  const PillowFit fit = pillowInitialSolids(p, o);
  expectInterior(fit.topology.knots[0], { 23.0 / 120, 67.0 / 176, 221.0 / 360 }, 1e-14);
  expectInterior(fit.topology.knots[3], { 0.5 }, 0);
  EXPECT_EQ(fit.solids[0].basis[0].knots, fit.topology.knots[0].knots);
  // The core's block map is affine and the stretch is linear on each side of a grid line of its
  // mesh, so its control points are the map's values at the Greville points, exactly.
  const BSplineSolid& core = fit.solids[0];
  const auto g0 = core.basis[0].greville(), g1 = core.basis[1].greville(), g2 = core.basis[2].greville();
  for (int k = 0; k < 7; ++k)
    for (int j = 0; j < 7; ++j)
      for (int i = 0; i < 7; ++i)
      {
        const Eigen::Vector3d x = stretched(blockToCube(0, Eigen::Vector3d(g0[i], g1[j], g2[k])));
        EXPECT_LT((core.coefs.row(core.index(i, j, k)).transpose() - x).norm(), 1e-14);
      }
  EXPECT_NE(fit.log.find("knots by the outer surface's area (uniform share 0.3)"), std::string::npos);
}
