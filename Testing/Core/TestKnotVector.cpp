// Exact B-spline identities: partition of unity, derivatives against finite differences,
// Greville abscissae, knot insertion invariance.
#include "spline/BSpline.h"

#include <gtest/gtest.h>

using namespace pillow;

namespace
{
KnotVector nonUniform(int p)
{
  KnotVector kv;
  kv.degree = p;
  kv.knots.assign(p + 1, 0.0);
  for (double t : { 0.1, 0.25, 0.25, 0.6, 0.9 })
    kv.knots.push_back(t);
  kv.knots.insert(kv.knots.end(), p + 1, 1.0);
  return kv;
}
} // namespace

TEST(KnotVector, PartitionOfUnityAndDerivativeSums)
{
  for (int p = 2; p <= 5; ++p)
  {
    const KnotVector kv = nonUniform(p);
    ASSERT_TRUE(kv.isValidClamped());
    for (int s = 0; s <= 200; ++s)
    {
      const double t = s / 200.0;
      const Eigen::MatrixXd N = kv.basisDerivs(kv.findSpan(t), t, 2);
      EXPECT_NEAR(N.row(0).sum(), 1.0, 1e-14);
      EXPECT_NEAR(N.row(1).sum(), 0.0, 1e-11);
      EXPECT_NEAR(N.row(2).sum(), 0.0, 1e-9);
      EXPECT_GE(N.row(0).minCoeff(), -1e-15);
    }
  }
}

TEST(KnotVector, DerivativesMatchFiniteDifferences)
{
  const int p = 3;
  const KnotVector kv = nonUniform(p);
  BSplineCurve c;
  c.basis = kv;
  c.coefs = Eigen::MatrixX3d::Random(kv.numBasis(), 3);
  const double h = 1e-6;
  for (double t : { 0.05, 0.2, 0.33, 0.5, 0.77, 0.95 })
  {
    const Eigen::MatrixX3d d = evaluateCurve(c, t, 2);
    const Eigen::RowVector3d fd1 =
      (evaluateCurve(c, t + h).row(0) - evaluateCurve(c, t - h).row(0)) / (2 * h);
    const Eigen::RowVector3d fd2 =
      (evaluateCurve(c, t + h, 1).row(1) - evaluateCurve(c, t - h, 1).row(1)) / (2 * h);
    EXPECT_LT((d.row(1) - fd1).norm(), 1e-6 * (1 + d.row(1).norm()));
    EXPECT_LT((d.row(2) - fd2).norm(), 1e-5 * (1 + d.row(2).norm()));
  }
}

TEST(KnotVector, GrevilleReproducesIdentity)
{
  const KnotVector kv = nonUniform(3);
  BSplineCurve c;
  c.basis = kv;
  c.coefs = Eigen::MatrixX3d::Zero(kv.numBasis(), 3);
  const auto g = kv.greville();
  for (int i = 0; i < kv.numBasis(); ++i)
    c.coefs(i, 0) = g[i];
  EXPECT_DOUBLE_EQ(g.front(), 0.0);
  EXPECT_DOUBLE_EQ(g.back(), 1.0);
  for (double t = 0; t <= 1.0; t += 0.01)
  {
    const Eigen::MatrixX3d d = evaluateCurve(c, t, 1);
    EXPECT_NEAR(d(0, 0), t, 1e-14);
    EXPECT_NEAR(d(1, 0), 1.0, 1e-12);
  }
}

TEST(KnotVector, KnotInsertionKeepsTheCurve)
{
  BSplineCurve c;
  c.basis = nonUniform(3);
  c.coefs = Eigen::MatrixX3d::Random(c.basis.numBasis(), 3);
  BSplineCurve r = c;
  for (double t : { 0.4, 0.25, 0.9, 0.9 })
    r.coefs = insertKnot(r.basis, r.coefs, t);
  EXPECT_EQ(r.basis.numBasis(), c.basis.numBasis() + 4);
  for (double t = 0; t <= 1.0; t += 0.005)
    EXPECT_LT((evaluateCurve(c, t) - evaluateCurve(r, t)).norm(), 1e-14);
}

TEST(KnotVector, FindSpanAtEnds)
{
  const KnotVector kv = KnotVector::uniformClamped(3, 7);
  EXPECT_EQ(kv.findSpan(0.0), 3);
  EXPECT_EQ(kv.findSpan(1.0), 6);
  EXPECT_EQ(kv.findSpan(0.25), 4);
  EXPECT_EQ(kv.knots.size(), 11u);
}
