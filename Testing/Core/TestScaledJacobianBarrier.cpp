// The scaled-Jacobian barrier (beyond the paper): its gradient against finite differences, the
// solids' shares summed alike on any number of threads, and the quality pass of the pillow chain
// on solids with a pinched outer cube corner: min SJ rises back above the target, the result
// stays certified, the outer boundary (or, when it may move, the 8 cube corners) stays bit for
// bit, the same input gives the same output; held to the surface (SurfaceHold), the volume and
// the outer faces move less than with tangent-plane slides.
#include "analysis/Quality.h"
#include "fitting/InitialSolids.h"
#include "fitting/NormalDisplacement.h"
#include "fitting/PillowFitting.h"
#include "fitting/ScaledJacobianBarrier.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

using namespace pillow;

namespace
{
ControlGrid gridOfSolid(const BSplineSolid& h)
{
  ControlGrid g;
  g.sizes = h.sizes();
  g.degrees = h.degrees();
  return g;
}

Eigen::Vector3d warp(const Eigen::Vector3d& x)
{
  return Eigen::Vector3d(x[0] + 0.08 * std::sin(M_PI * x[1]), x[1] + 0.06 * std::sin(M_PI * x[2]),
    x[2] + 0.05 * std::sin(M_PI * x[0]) * x[1]);
}
} // namespace

TEST(ScaledJacobianBarrier, GradientMatchesFiniteDifferences)
{
  const KnotVector kv = KnotVector::uniformClamped(2, 4);
  BSplineSolid h = affineSolid({ kv, kv, kv }, Eigen::Vector3d(1, 2, 0.5).asDiagonal(), Eigen::Vector3d::Zero());
  for (int i = 0; i < h.numCoefs(); ++i) // a smooth, non-affine shear
    h.coefs.row(i) += 0.1 * Eigen::RowVector3d(std::sin(3.0 * i), std::cos(5.0 * i), std::sin(7.0 * i));
  ASSERT_TRUE(assessQuality({ h }).certifiedPositive);
  const ScaledJacobianBarrier barrier({ h }, { gridOfSolid(h) }, 1.0, 1); // every sample active
  EXPECT_EQ(barrier.numSamples(), 5 * 5 * 5);
  ControlPoints g = ControlPoints::Zero(h.numCoefs(), 3);
  const double E = barrier.value(h.coefs, 0.7, &g);
  EXPECT_GT(E, 0);
  const double step = 1e-6;
  for (int i : { 0, 13, 31, 63 })
    for (int c = 0; c < 3; ++c)
    {
      ControlPoints Xp = h.coefs, Xm = h.coefs;
      Xp(i, c) += step;
      Xm(i, c) -= step;
      const double fd = (barrier.value(Xp, 0.7, nullptr) - barrier.value(Xm, 0.7, nullptr)) / (2 * step);
      EXPECT_NEAR(g(i, c), fd, 1e-6 * std::max(1.0, std::abs(fd))) << "point " << i << " coordinate " << c;
    }
  // With one Gauss point (the midpoint) its samples are the element nodes {0, 1/2, 1}^3.
  double nodes = 1;
  for (int k = 0; k <= 4; ++k)
    for (int j = 0; j <= 4; ++j)
      for (int i = 0; i <= 4; ++i)
        nodes = std::min(nodes, scaledJacobian(evaluateSolid(h, Eigen::Vector3d(i, j, k) / 4.0).jacobian));
  EXPECT_NEAR(barrier.minimum(h.coefs), nodes, 1e-12);
  // Above the target the barrier is zero; an inverted sample makes it infinite.
  const ScaledJacobianBarrier low({ h }, { gridOfSolid(h) }, 1e-3, 1);
  EXPECT_EQ(low.value(h.coefs, 1.0, nullptr), 0.0);
  ControlPoints flat = h.coefs;
  flat.col(2).setZero();
  EXPECT_TRUE(std::isinf(barrier.value(flat, 1.0, nullptr)));
}

TEST(ScaledJacobianBarrier, SolidsSideBySideSumInSolidOrder)
{
  // Two copies of one solid on disjoint rows of one array: each solid's share is the single
  // solid's value bit for bit, on one thread or two.
  const KnotVector kv = KnotVector::uniformClamped(3, 5);
  BSplineSolid h = affineSolid({ kv, kv, kv }, Eigen::Vector3d(1, 0.5, 2).asDiagonal(), Eigen::Vector3d::Zero());
  for (int i = 0; i < h.numCoefs(); ++i)
    h.coefs.row(i) += 0.02 * Eigen::RowVector3d(std::sin(2.0 * i), std::cos(3.0 * i), std::sin(5.0 * i));
  ASSERT_TRUE(assessQuality({ h }).certifiedPositive);
  const int n = h.numCoefs();
  ControlGrid second = gridOfSolid(h);
  second.offset = n;
  ControlPoints X(2 * n, 3);
  X << h.coefs, h.coefs;
  const ScaledJacobianBarrier one({ h }, { gridOfSolid(h) }, 0.9, 4, 1);
  ControlPoints g1 = ControlPoints::Zero(n, 3);
  std::vector<Eigen::Matrix3d> c1;
  const double E1 = one.value(h.coefs, 0.5, &g1, &c1);
  ASSERT_GT(E1, 0);
  for (int threads : { 1, 2 })
  {
    const ScaledJacobianBarrier both({ h, h }, { gridOfSolid(h), second }, 0.9, 4, threads);
    ControlPoints g2 = ControlPoints::Zero(2 * n, 3);
    std::vector<Eigen::Matrix3d> c2;
    EXPECT_EQ(both.value(X, 0.5, &g2, &c2), 2 * E1) << threads << " threads";
    EXPECT_TRUE((g2.topRows(n).array() == g1.array()).all() && (g2.bottomRows(n).array() == g1.array()).all());
    for (int i = 0; i < n; ++i)
      EXPECT_TRUE((c2[i].array() == c1[i].array()).all() && (c2[n + i].array() == c1[i].array()).all());
    EXPECT_EQ(both.minimum(X), one.minimum(h.coefs));
  }
}

TEST(ScaledJacobianBarrier, GradientAfterAValueAtTheSamePointIsTheFreshOne)
{
  // value() keeps the last point's samples below the target: the gradient asked for at the point
  // just valued (as the GFD does after its line search) is bit for bit the one a fresh barrier
  // gives, and a call at another point is not answered from them.
  const KnotVector kv = KnotVector::uniformClamped(3, 5);
  BSplineSolid h = affineSolid({ kv, kv, kv }, Eigen::Vector3d(1, 0.5, 2).asDiagonal(), Eigen::Vector3d::Zero());
  for (int i = 0; i < h.numCoefs(); ++i)
    h.coefs.row(i) += 0.03 * Eigen::RowVector3d(std::sin(2.0 * i), std::cos(3.0 * i), std::sin(5.0 * i));
  ControlPoints Y = h.coefs;
  Y.row(40) += Eigen::RowVector3d(0.05, -0.04, 0.1);
  const int n = h.numCoefs();
  auto fresh = [&](const ControlPoints& X, ControlPoints& g, std::vector<Eigen::Matrix3d>& c) {
    const ScaledJacobianBarrier b({ h }, { gridOfSolid(h) }, 0.9);
    g = ControlPoints::Zero(n, 3);
    return b.value(X, 0.5, &g, &c);
  };
  const ScaledJacobianBarrier kept({ h }, { gridOfSolid(h) }, 0.9);
  for (const ControlPoints* X : { &h.coefs, &Y, &h.coefs })
  {
    ControlPoints g0, g1 = ControlPoints::Zero(n, 3);
    std::vector<Eigen::Matrix3d> c0, c1;
    const double E0 = fresh(*X, g0, c0);
    ASSERT_GT(E0, 0);
    EXPECT_EQ(kept.value(*X, 0.5, nullptr), E0);
    EXPECT_EQ(kept.value(*X, 0.5, &g1, &c1), E0);
    EXPECT_TRUE((g1.array() == g0.array()).all());
    for (int i = 0; i < n; ++i)
      EXPECT_TRUE((c1[i].array() == c0[i].array()).all()) << "point " << i;
  }
}

TEST(ScaledJacobianBarrier, RaisePassLiftsAPinchedPillowEdgeAndKeepsTheBoundary)
{
  const PillowPartitionResult p = test::syntheticPillowPartition(8, warp);
  PillowFitOptions o;
  o.grid = { 6, 6, 6, 4 };
  o.maxIterations = 100;
  // Uniform knots: the volume bounds below were measured on them (on the density knots the
  // held pass changes the volume by 2.7e-5, the tangent slides by 2.0e-5).
  o.knotUniformShare = 1;
  PillowFit fit = pillowInitialSolids(p, o);
  const double healthy = assessQuality(fit.solids).minScaledJacobian;
  // The failure mode of the real models: at an outer cube corner, the first control point of
  // the pillow edge (block 1, local (0,0,1)) turned down into the outer face's plane, as far as
  // the solids stay certified; the corner's scaled Jacobian is then near zero.
  const auto& ids = fit.topology.globalId[1];
  const auto n = fit.solids[1].sizes();
  auto id = [&](int i, int j, int k) { return ids[i + n[0] * (j + n[1] * k)]; };
  ControlPoints X = gatherGlobal(fit.topology, fit.solids);
  const Eigen::Vector3d c = X.row(id(0, 0, 0)), e = X.row(id(0, 0, 1));
  const Eigen::Vector3d normal =
    (X.row(id(1, 0, 0)) - X.row(id(0, 0, 0))).cross(X.row(id(0, 1, 0)) - X.row(id(0, 0, 0))).transpose().normalized();
  const Eigen::Vector3d edge = e - c, flat = edge - edge.dot(normal) * normal;
  double pinched = healthy;
  for (double f = 0.01; f < 1.0; f += 0.01)
  {
    ControlPoints Y = X;
    Y.row(id(0, 0, 1)) = (c + (1 - f) * edge + f * flat).transpose();
    std::vector<BSplineSolid> trial = fit.solids;
    scatterGlobal(fit.topology, Y, trial);
    const QualityReport q = assessQuality(trial);
    if (!q.certifiedPositive)
      break;
    fit.solids = trial;
    pinched = q.minScaledJacobian;
  }
  ASSERT_LT(pinched, 0.15);
  ASSERT_TRUE(assessQuality(fit.solids).certifiedPositive);

  // The paper's boundary: every outer control point stays bit for bit.
  o.jacobianMovesBoundary = false;
  PillowFit raised = fit, again = fit;
  pillowRaiseJacobian(raised, o);
  pillowRaiseJacobian(again, o);
  const QualityReport q = assessQuality(raised.solids);
  EXPECT_TRUE(q.certifiedPositive);
  EXPECT_GT(q.minScaledJacobian, 0.25); // the barrier balances the proximity just below its target
  std::cout << "min SJ healthy " << healthy << ", pinched " << pinched << ", raised " << q.minScaledJacobian
            << "\n" << raised.log;
  for (int b = 1; b < kPillowBlocks; ++b) // the outer faces of the frusta (w = 0)
  {
    const auto s = fit.solids[b].sizes();
    for (int v = 0; v < s[1]; ++v)
      for (int u = 0; u < s[0]; ++u)
      {
        const int k = fit.solids[b].index(u, v, 0);
        EXPECT_TRUE((raised.solids[b].coefs.row(k).array() == fit.solids[b].coefs.row(k).array()).all());
      }
  }
  for (int b = 0; b < kPillowBlocks; ++b) // deterministic: bit for bit
    EXPECT_TRUE((raised.solids[b].coefs.array() == again.solids[b].coefs.array()).all());
  // With the boundary moving too, the 8 outer cube corners still stay.
  o.jacobianMovesBoundary = true;
  PillowFit slid = fit;
  pillowRaiseJacobian(slid, o);
  const QualityReport qs = assessQuality(slid.solids);
  EXPECT_TRUE(qs.certifiedPositive);
  EXPECT_GT(qs.minScaledJacobian, 0.25);
  for (int b = 1; b < kPillowBlocks; ++b)
  {
    const auto s = fit.solids[b].sizes();
    for (int corner : { fit.solids[b].index(0, 0, 0), fit.solids[b].index(s[0] - 1, 0, 0),
           fit.solids[b].index(0, s[1] - 1, 0), fit.solids[b].index(s[0] - 1, s[1] - 1, 0) })
      EXPECT_TRUE((slid.solids[b].coefs.row(corner).array() == fit.solids[b].coefs.row(corner).array()).all());
  }
  // Held to the surface (the default weight), the volume changes less than when the outer
  // points slide in their tangent planes (SurfaceHold 0); held harder, the outer faces also
  // move off themselves less.
  auto raisedWith = [&](double hold) {
    PillowFitOptions w = o;
    w.jacobianSurfaceHold = hold;
    PillowFit r = fit;
    pillowRaiseJacobian(r, w);
    EXPECT_TRUE(assessQuality(r.solids).certifiedPositive);
    return r;
  };
  const PillowFit tangent = raisedWith(0), firm = raisedWith(100);
  auto offSurface = [&](const PillowFit& moved) {
    double e = 0;
    for (int b = 1; b < kPillowBlocks; ++b)
    {
      const BSplineSurface s0 = boundarySurface(fit.solids[b], 5);
      const int n = static_cast<int>(s0.coefs.rows());
      e += NormalDisplacement({ s0 }, { test::identityRows(n) }, n).value(
        boundarySurface(moved.solids[b], 5).coefs, 1.0, nullptr);
    }
    return e;
  };
  const double v0 = assessQuality(fit.solids).volume;
  auto volumeChange = [&](const PillowFit& moved) { return std::abs(assessQuality(moved.solids).volume - v0); };
  std::cout << "off the surface: held " << offSurface(slid) << ", firm " << offSurface(firm) << ", tangent "
            << offSurface(tangent) << "; volume change held " << volumeChange(slid) << ", firm "
            << volumeChange(firm) << ", tangent " << volumeChange(tangent) << "\n";
  EXPECT_LT(volumeChange(slid), 0.8 * volumeChange(tangent));
  EXPECT_LT(volumeChange(firm), 0.5 * volumeChange(tangent));
  EXPECT_LT(offSurface(firm), 0.5 * offSurface(tangent));
  EXPECT_GT(assessQuality(firm.solids).minScaledJacobian, 0.25);
  // Off, the pass leaves the solids untouched (the paper's result).
  PillowFit off = fit;
  o.jacobianTarget = 0;
  pillowRaiseJacobian(off, o);
  for (int b = 0; b < kPillowBlocks; ++b)
    EXPECT_TRUE((off.solids[b].coefs.array() == fit.solids[b].coefs.array()).all());
}
