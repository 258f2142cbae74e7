// The fitting chain (paper §5.2-5.3) on a synthetic partition of a warped pillowed cube: every
// stage keeps the 7 solids certified valid and conforming, and fitting brings the solids onto
// the data.
#include "analysis/FitMetrics.h"
#include "analysis/Quality.h"
#include "fitting/PillowFitting.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <set>

using namespace pillow;

namespace
{
Eigen::Vector3d warp(const Eigen::Vector3d& x)
{
  return Eigen::Vector3d(x[0] + 0.08 * std::sin(M_PI * x[1]), x[1] + 0.06 * std::sin(M_PI * x[2]),
    x[2] + 0.05 * std::sin(M_PI * x[0]) * x[1]);
}

PillowPartitionResult warpedPartition(int n)
{
  return test::syntheticPillowPartition(n, warp);
}

double rms(const PillowFit& fit, const PillowPartitionResult& p)
{
  return pillowFittingError(fit.solids, p).rmsRel;
}

PillowFitOptions coarseOptions()
{
  PillowFitOptions o;
  o.grid = { 5, 5, 5, 4 };
  o.maxIterations = 40;
  return o;
}

/// Certified, of volume close to 1 (the warp keeps it), 7 patches with 18 interfaces.
void expectSound(const std::vector<BSplineSolid>& solids, const char* stage)
{
  const QualityReport q = assessQuality(solids);
  EXPECT_TRUE(q.certifiedPositive) << stage;
  EXPECT_NEAR(q.volume, 1.0, 0.05) << stage;
  const MultiPatch mp = computeTopology(solids);
  EXPECT_EQ(mp.interfaces.size(), 18u) << stage;
  EXPECT_EQ(mp.boundaries.size(), 6u) << stage;
}
} // namespace

TEST(PillowFitting, EveryStageKeepsTheSolidsCertifiedAndConforming)
{
  const PillowPartitionResult p = warpedPartition(8);
  const PillowFitOptions o = coarseOptions();
  PillowFit fit = pillowInitialSolids(p, o);
  const double e0 = rms(fit, p);
  auto check = [&](const char* stage) { expectSound(fit.solids, stage); };
  check("initial");
  pillowFitCurves(fit, p, o);
  check("curves");
  pillowFitSurfaces(fit, p, o);
  check("surfaces");
  pillowFitSolids(fit, p, o);
  check("solids");
  const double e3 = rms(fit, p);
  EXPECT_LT(e3, e0);
  EXPECT_LT(e3, 0.01);
  const KinkStats before = g1Kinks(computeTopology(fit.solids));
  pillowSmoothFair(fit, p, o);
  check("smooth");
  const KinkStats after = g1Kinks(computeTopology(fit.solids));
  EXPECT_LE(after.meanDeg, before.meanDeg + 1e-9);
  std::cout << "rms initial " << e0 << " solids " << e3 << " smooth " << rms(fit, p) << "; kink mean "
            << before.meanDeg << " -> " << after.meanDeg << "\n"
            << fit.log;
}

// TBSFit's SurfaceRefit (beyond the paper): the faces the surfaces stage's validity held are
// fitted again after the 7 solids, then the solids holding their inner control points; the
// others stay bit-identical, and the solids stay certified and conforming.
TEST(PillowFitting, SurfaceRefitFitsTheHeldFacesAgainAndOnlyTheirSolids)
{
  const PillowPartitionResult p = warpedPartition(8);
  PillowFitOptions o = coarseOptions();
  PillowFit fit = pillowInitialSolids(p, o);
  pillowFitCurves(fit, p, o);
  PillowFitOptions surfaces = o; // settings unlike the defaults the record starts from
  surfaces.parameterCorrection = 1;
  surfaces.correctionReach = 0.01;
  surfaces.weights.lambdaS = 3e-4;
  pillowFitSurfaces(fit, p, surfaces);
  EXPECT_EQ(fit.surfaceStage.parameterCorrection, 1);
  EXPECT_EQ(fit.surfaceStage.correctionReach, 0.01);
  EXPECT_EQ(fit.surfaceStage.lambdaS, 3e-4);
  EXPECT_EQ(fit.surfaceStage.muS, o.weights.muS);
  for (int f : fit.surfaceStage.heldFaces)
    EXPECT_TRUE(f >= 0 && f < static_cast<int>(fit.topology.faces.size()));
  // Whatever the warp held, hand the refit one outer face (of block 1) as held.
  int outer = -1;
  for (size_t f = 0; f < fit.topology.faces.size() && outer < 0; ++f)
    if (fit.topology.faces[f].outer && fit.topology.faces[f].block == 1)
      outer = static_cast<int>(f);
  ASSERT_GE(outer, 0);
  fit.surfaceStage.heldFaces = { outer };

  PillowFit once = fit, refit = fit;
  pillowFitSolids(once, p, o);
  o.surfaceRefit = true;
  pillowFitSolids(refit, p, o);
  EXPECT_NE(refit.log.find("surfaces held by the sampled interior, fitted again: 1 fitted"), std::string::npos)
    << refit.log;
  EXPECT_NE(refit.log.find("solids: the 1 holding them fitted again"), std::string::npos) << refit.log;
  EXPECT_EQ(once.log.find("fitted again"), std::string::npos);
  for (int b = 0; b < kPillowBlocks; ++b)
    if (b != 1)
      EXPECT_EQ(refit.solids[b].coefs, once.solids[b].coefs) << "block " << b;
  EXPECT_NE(refit.solids[1].coefs, once.solids[1].coefs);
  expectSound(refit.solids, "refit");
  // The face starts from where the first pass left it: its block fits the data within 1%.
  EXPECT_LE(rms(refit, p), rms(once, p) * 1.01);
  std::cout << "rms one pass " << rms(once, p) << ", with the refit " << rms(refit, p) << "\n";
}

// The fits of curves and faces run side by side where they share no Bézier element: an element
// holds p + 1 consecutive control points per direction, so faces p + 1 or more rows apart are
// independent, and a frustum's outer and inner faces become so with a layer of p + 2 points.
TEST(PillowFitting, EntitiesWaitOnlyForThoseSharingAnElement)
{
  auto innerFaceOfLayer = [](const PillowTopology& t, int outer) {
    // The earlier faces the outer face of block 1 waits for that are faces of the core block.
    int core = 0;
    const auto after = earlierSharingElements(t, t.faces);
    for (int f : after[outer])
      core += t.faces[f].block == 0;
    return core;
  };
  for (int layer : { 4, 5 })
  {
    const PillowTopology t = buildPillowTopology({ 8, 8, 8, layer }, 3);
    const auto after = earlierSharingElements(t, t.faces);
    ASSERT_EQ(after.size(), 24u);
    // The core's faces: x = 0, x = 1 (7 rows apart) independent, y = 0 waits for both.
    ASSERT_EQ(t.faces[0].block, 0);
    EXPECT_TRUE(after[0].empty());
    EXPECT_TRUE(after[1].empty());
    EXPECT_EQ(after[2], (std::vector<int>{ 0, 1 }));
    int outer = -1;
    for (size_t f = 0; f < t.faces.size() && outer < 0; ++f)
      if (t.faces[f].outer && t.faces[f].block == 1)
        outer = static_cast<int>(f);
    ASSERT_GE(outer, 0);
    EXPECT_EQ(innerFaceOfLayer(t, outer), layer == 4 ? 1 : 0) << "layer " << layer;
    // The four curves of the core along x: parallel, 7 rows apart, independent.
    const auto curves = earlierSharingElements(t, t.curves);
    EXPECT_TRUE(curves[1].empty() && curves[2].empty() && curves[3].empty());
  }
}

// On uniform knots the elements of a block are its windows of p + 1 consecutive control points
// per direction: each entity waits for exactly the earlier ones with an inner point in one of
// its elements.
TEST(PillowFitting, EntitiesWaitForExactlyThoseSharingAnElement)
{
  const PillowTopology t = buildPillowTopology({ 7, 4, 6, 4 }, 3); // faces 3 rows apart share elements
  for (const auto* entities : { &t.faces, &t.curves })
  {
    std::vector<int> owner(t.numGlobal, -1);
    for (size_t e = 0; e < entities->size(); ++e)
    {
      const PillowEntity& en = (*entities)[e];
      for (int j = 0; j < en.sizes[1]; ++j)
        for (int i = 0; i < en.sizes[0]; ++i)
          if (i > 0 && i + 1 < en.sizes[0] && (en.free.size() == 1 || (j > 0 && j + 1 < en.sizes[1])))
            owner[en.globalIds[i + en.sizes[0] * j]] = static_cast<int>(e);
    }
    std::vector<std::set<int>> expected(entities->size());
    for (int b = 0; b < kPillowBlocks; ++b)
    {
      const auto& n = t.sizes[b];
      for (int c = 0; c + 3 < n[2]; ++c)
        for (int bb = 0; bb + 3 < n[1]; ++bb)
          for (int a = 0; a + 3 < n[0]; ++a)
          {
            std::set<int> in; // entities with an inner point in element (a, bb, c)
            for (int k = c; k <= c + 3; ++k)
              for (int j = bb; j <= bb + 3; ++j)
                for (int i = a; i <= a + 3; ++i)
                  if (const int o = owner[t.globalId[b][i + n[0] * (j + n[1] * k)]]; o >= 0)
                    in.insert(o);
            for (int x : in)
              for (int y : in)
                if (x < y)
                  expected[y].insert(x);
          }
    }
    const auto after = earlierSharingElements(t, *entities);
    ASSERT_EQ(after.size(), entities->size());
    for (size_t e = 0; e < after.size(); ++e)
      EXPECT_EQ(after[e], std::vector<int>(expected[e].begin(), expected[e].end())) << "entity " << e;
  }
}

// The same solids, bit for bit, whether the fits run on one worker or side by side on two.
TEST(PillowFitting, TheSolidsDoNotDependOnTheWorkers)
{
  const PillowPartitionResult p = warpedPartition(8);
  std::vector<std::vector<BSplineSolid>> results;
  for (int threads : { 1, 2 })
  {
    PillowFitOptions o = coarseOptions();
    o.grid = { 8, 8, 8, 5 };
    o.threads = threads;
    PillowFit fit = pillowInitialSolids(p, o);
    pillowFitCurves(fit, p, o);
    pillowFitSurfaces(fit, p, o);
    pillowFitSolids(fit, p, o);
    results.push_back(fit.solids);
  }
  for (int b = 0; b < kPillowBlocks; ++b)
    EXPECT_EQ(results[0][b].coefs, results[1][b].coefs) << "block " << b;
  expectSound(results[1], "two workers");
}
