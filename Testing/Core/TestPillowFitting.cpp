// The fitting chain (paper §5.2-5.3) on a synthetic partition of a warped pillowed cube: every
// stage keeps the 7 solids certified valid and conforming, and fitting brings the solids onto
// the data.
#include "FitMetrics.h"
#include "PillowFitting.h"
#include "Quality.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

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
} // namespace

TEST(PillowFitting, EveryStageKeepsTheSolidsCertifiedAndConforming)
{
  const PillowPartitionResult p = warpedPartition(8);
  PillowFitOptions o;
  o.grid = { 5, 5, 5, 4 };
  o.maxIterations = 40;
  PillowFit fit = pillowInitialSolids(p, o);
  const double e0 = rms(fit, p);
  auto check = [&](const char* stage) {
    const QualityReport q = assessQuality(fit.solids);
    EXPECT_TRUE(q.certifiedPositive) << stage;
    EXPECT_NEAR(q.volume, 1.0, 0.05) << stage; // the warp keeps the volume close to 1
    const MultiPatch mp = computeTopology(fit.solids);
    EXPECT_EQ(mp.interfaces.size(), 18u) << stage;
    EXPECT_EQ(mp.boundaries.size(), 6u) << stage;
  };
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
