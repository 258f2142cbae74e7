// Propositions 1-3 and the minimum cone on known answers; the fast Prop. 3 test against the
// exhaustive one; local re-checks of single moves against full checks.
#include "fitting/ElementUntangle.h"
#include "validity/CertifiedValidity.h"
#include "validity/ConeValidity.h"
#include "validity/MinimumCone.h"
#include "validity/ObjectGrid.h"
#include "validity/ObjectPropositions.h"
#include "validity/Propositions.h"

#include <gtest/gtest.h>
#include <cmath>
#include <random>

using namespace pillow;

namespace
{
const double kPi = 3.14159265358979323846;

BSplineSolid jitteredSolid(int n, double jitter, unsigned seed)
{
  const auto kv = KnotVector::uniformClamped(3, n);
  Eigen::Matrix3d A;
  A << 1.0, 0.2, 0.1, -0.1, 0.9, 0.2, 0.05, -0.1, 1.1;
  BSplineSolid h = affineSolid({ kv, kv, kv }, A, Eigen::Vector3d(0.3, -0.2, 0.1));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  const double step = 1.0 / (n - 1);
  for (Eigen::Index r = 0; r < h.coefs.rows(); ++r)
    h.coefs.row(r) += jitter * step * Eigen::RowVector3d(U(rng), U(rng), U(rng));
  return h;
}
} // namespace

TEST(MinimumCone, KnownCones)
{
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  const CircularCone c2 = minimumEnclosingCone({ x, y });
  EXPECT_NEAR(c2.halfAngle(), kPi / 4, 1e-14);
  EXPECT_NEAR((c2.axis - Eigen::Vector3d(1, 1, 0).normalized()).norm(), 0, 1e-14);
  const CircularCone c3 = minimumEnclosingCone({ x, y, z, Eigen::Vector3d(1, 1, 1).normalized() });
  EXPECT_NEAR(c3.cosHalfAngle, 1 / std::sqrt(3.0), 1e-14);
  EXPECT_NEAR(c3.aperture(), 2 * std::acos(1 / std::sqrt(3.0)), 1e-12);
  // Not in an open hemisphere: ±x.
  EXPECT_LE(minimumEnclosingCone({ x, -x, y }).cosHalfAngle, 0);
  std::vector<int> rays;
  EXPECT_FALSE(extremeRays({ x, y, z, -x - y - z }, rays));
  ASSERT_TRUE(extremeRays({ x, y, z, Eigen::Vector3d(1, 1, 1).normalized(),
                            Eigen::Vector3d(1, 1, 0).normalized() },
    rays));
  EXPECT_EQ(rays.size(), 3u); // the interior and edge vectors are not extreme
}

TEST(MinimumCone, MinimalAgainstBruteForce)
{
  std::mt19937 rng(7);
  std::normal_distribution<double> N(0, 1);
  for (int trial = 0; trial < 300; ++trial)
  {
    Vectors v;
    const int n = 2 + trial % 12;
    const Eigen::Vector3d centre = Eigen::Vector3d(N(rng), N(rng), N(rng)).normalized();
    for (int i = 0; i < n; ++i)
      v.push_back((centre + 0.4 * Eigen::Vector3d(N(rng), N(rng), N(rng))).normalized());
    const CircularCone c = minimumEnclosingCone(v);
    // Brute force: the best cone through 2 or 3 of the vectors that holds all of them.
    double best = -2;
    auto consider = [&](const Eigen::Vector3d& axis) {
      double m = 2;
      for (const auto& x : v)
        m = std::min(m, axis.dot(x));
      best = std::max(best, m);
    };
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
      {
        consider((v[a] + v[b]).normalized());
        for (int d = b + 1; d < n; ++d)
        {
          Eigen::Vector3d w = (v[b] - v[a]).cross(v[d] - v[a]).normalized();
          consider(w.dot(v[a]) > 0 ? w : Eigen::Vector3d(-w));
        }
      }
    if (best > 0.05) // the minimum cone is defined for vectors in an open hemisphere
      EXPECT_NEAR(c.cosHalfAngle, best, 1e-10) << "trial " << trial;
  }
}

TEST(Validity, Prop1StraightAndFoldedCurves)
{
  BSplineCurve c;
  c.basis = KnotVector::uniformClamped(3, 8);
  c.coefs.resize(8, 3);
  for (int i = 0; i < 8; ++i)
    c.coefs.row(i) << i, 0.1 * std::sin(i), 0;
  EXPECT_TRUE(curveSatisfiesProp1(c));
  c.coefs.row(4) = c.coefs.row(2); // folds back: T_3 opposes T_2
  EXPECT_FALSE(curveSatisfiesProp1(c));
  // Aperture = full opening angle: difference vectors 60° apart pass the paper's π/2, 100°
  // apart only the exact limit π.
  BSplineCurve k;
  k.basis = KnotVector::uniformClamped(2, 3);
  k.coefs.resize(3, 3);
  const double a60 = kPi / 3, a100 = 100 * kPi / 180;
  k.coefs << 0, 0, 0, 1, 0, 0, 1 + std::cos(a60), std::sin(a60), 0;
  EXPECT_TRUE(curveSatisfiesProp1(k, kPi / 2));
  k.coefs.row(2) << 1 + std::cos(a100), std::sin(a100), 0;
  EXPECT_FALSE(curveSatisfiesProp1(k, kPi / 2));
  EXPECT_TRUE(curveSatisfiesProp1(k, kPi));
}

TEST(Validity, Prop2RegularTrapezoidAndFoldedNets)
{
  BSplineSurface s;
  s.basis = { KnotVector::uniformClamped(3, 6), KnotVector::uniformClamped(3, 5) };
  s.coefs.resize(30, 3);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 6; ++i)
      s.coefs.row(s.index(i, j)) << i, j, 0.05 * i * j;
  EXPECT_TRUE(surfaceSatisfiesProp2(s, Prop2Test::Paper));
  EXPECT_TRUE(surfaceSatisfiesProp2(s, Prop2Test::NormalSide));
  BSplineSurface t = s; // trapezoid: v-lines fan out
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 6; ++i)
      t.coefs.row(t.index(i, j)) << (i - 2.5) * (1 + 0.2 * j), j, 0;
  EXPECT_FALSE(surfaceSatisfiesProp2(t, Prop2Test::Paper));
  EXPECT_TRUE(surfaceSatisfiesProp2(t, Prop2Test::NormalSide));
  BSplineSurface f = s;
  f.coefs.col(2).setZero();
  f.coefs.row(f.index(2, 2)) << 4.5, 2, 0; // past its u-neighbours in the plane: folded
  EXPECT_FALSE(surfaceSatisfiesProp2(f, Prop2Test::Paper));
  EXPECT_FALSE(surfaceSatisfiesProp2(f, Prop2Test::NormalSide));
}

TEST(Validity, Prop3AffineFoldedAndMirroredSolids)
{
  const BSplineSolid h = jitteredSolid(7, 0.0, 1);
  EXPECT_EQ(prop3Violations(h, Prop3Test::Fast), 0);
  EXPECT_EQ(prop3Violations(h, Prop3Test::Exhaustive), 0);
  BSplineSolid folded = h;
  folded.coefs.row(h.index(3, 3, 3)) = h.coefs.row(h.index(5, 3, 3)); // beyond its u-neighbour
  const int fast = prop3Violations(folded, Prop3Test::Fast);
  EXPECT_GT(fast, 0);
  EXPECT_EQ(fast, prop3Violations(folded, Prop3Test::Exhaustive));
  BSplineSolid mirrored = h;
  mirrored.coefs.col(0) *= -1; // det J < 0 everywhere
  EXPECT_EQ(prop3Violations(mirrored), 4 * 4 * 4);
}

TEST(Validity, Prop3FastAgreesWithExhaustiveOnRandomSubgrids)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0, 1);
  int valid = 0, invalid = 0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    const BSplineSolid h = jitteredSolid(4, 0.9 * U(rng), 100 + trial);
    ConeValidity exhaustive(64, { kHalfPi, Prop2Test::NormalSide, Prop3Test::Exhaustive });
    ConeValidity fast(64, { kHalfPi, Prop2Test::NormalSide, Prop3Test::Fast });
    exhaustive.addGridConditions(gridOf(h));
    fast.addGridConditions(gridOf(h));
    const bool e = exhaustive.countViolations(h.coefs) == 0;
    EXPECT_EQ(e, fast.countViolations(h.coefs) == 0) << "trial " << trial;
    (e ? valid : invalid)++;
  }
  EXPECT_GT(valid, 200);
  EXPECT_GT(invalid, 200);
}

TEST(Validity, LocalMoveTestMatchesFullCheck)
{
  for (Prop3Test test : { Prop3Test::Fast, Prop3Test::Exhaustive })
  {
    const BSplineSolid h = jitteredSolid(6, 0.1, 3);
    ConeValidity v(h.numCoefs(), { kHalfPi, Prop2Test::NormalSide, test });
    v.addGridConditions(gridOf(h));
    ASSERT_TRUE(v.trySetReference(h.coefs));
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> P(0, h.numCoefs() - 1);
    std::normal_distribution<double> N(0, 0.12);
    int accepted = 0, rejected = 0;
    for (int trial = 0; trial < 250; ++trial)
    {
      const int i = P(rng);
      const Eigen::Vector3d p = h.coefs.row(i).transpose() + Eigen::Vector3d(N(rng), N(rng), N(rng));
      ControlPoints X = h.coefs;
      X.row(i) = p.transpose();
      const bool full = v.countViolations(X) == 0;
      EXPECT_EQ(v.acceptsMove(i, p), full) << "trial " << trial;
      (full ? accepted : rejected)++;
    }
    EXPECT_GT(accepted, 50);
    EXPECT_GT(rejected, 50);
  }
}

TEST(Validity, CertifiedAcceptsAffineRejectsFolded)
{
  const BSplineSolid h = jitteredSolid(5, 0.0, 1);
  CertifiedValidity v({ h }, { gridOf(h) }, h.numCoefs(), 4);
  EXPECT_EQ(v.countViolations(h.coefs), 0);
  ASSERT_TRUE(v.trySetReference(h.coefs));
  const int c = h.index(2, 2, 2);
  const Eigen::Vector3d far = h.coefs.row(c).transpose() + Eigen::Vector3d(3, 0, 0);
  EXPECT_FALSE(v.acceptsMove(c, far));
  EXPECT_TRUE(v.acceptsMove(c, h.coefs.row(c).transpose() + Eigen::Vector3d(0.01, 0, 0)));
  ControlPoints X = h.coefs;
  X.row(c) = far.transpose();
  EXPECT_GT(v.countViolations(X), 0);
}

TEST(Validity, CertifiedPointsOfViolationsAreThoseOfTheFoldedElements)
{
  // Cubic, 7^3 points, 4^3 elements; point (1,1,1) pulled through its neighbours folds only
  // elements near that corner: the points marked are theirs, so the opposite corner's are not.
  const BSplineSolid h = jitteredSolid(7, 0.0, 1);
  CertifiedValidity v({ h }, { gridOf(h) }, h.numCoefs(), 4);
  ASSERT_TRUE(v.trySetReference(h.coefs));
  EXPECT_EQ(v.pointsOfViolations(h.coefs), std::vector<char>(h.numCoefs(), 0));
  ControlPoints X = h.coefs;
  X.row(h.index(1, 1, 1)) += Eigen::RowVector3d(3, 0, 0);
  const std::vector<char> marked = v.pointsOfViolations(X);
  EXPECT_TRUE(marked[h.index(1, 1, 1)] && marked[h.index(0, 0, 0)]);
  int count = 0;
  for (int k = 0; k < 7; ++k)
    for (int j = 0; j < 7; ++j)
      for (int i = 0; i < 7; ++i)
        if (marked[h.index(i, j, k)])
        {
          ++count;
          // An element holding point (1,1,1) has first index <= 1 per direction: points < 5.
          EXPECT_TRUE(i < 5 && j < 5 && k < 5) << i << " " << j << " " << k;
        }
  EXPECT_GE(count, 64); // at least one whole element's points
}

TEST(Validity, CertifiedLineSearchMatchesPointMovesOnAnyThreadCount)
{
  // firstAcceptedWeight interpolates det J along the line of a one-point move: it picks the
  // weight the one-by-one acceptsMove scan picks, and the answers do not depend on threads.
  const BSplineSolid h = jitteredSolid(5, 0.3, 7);
  CertifiedValidity one({ h }, { gridOf(h) }, h.numCoefs(), 4, 1), two({ h }, { gridOf(h) }, h.numCoefs(), 4, 2);
  ASSERT_TRUE(one.trySetReference(h.coefs));
  ASSERT_TRUE(two.trySetReference(h.coefs));
  std::vector<double> weights;
  for (int t = 20; t >= 1; --t)
    weights.push_back(t / 20.0);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> P(0, h.numCoefs() - 1);
  std::normal_distribution<double> N(0, 1);
  int full = 0, partial = 0, none = 0;
  for (int trial = 0; trial < 150; ++trial)
  {
    const int i = P(rng);
    const double size = trial % 2 ? 0.3 : 0.02; // small moves are certified by safe weights
    const Eigen::Vector3d from = h.coefs.row(i).transpose(), d = size * Eigen::Vector3d(N(rng), N(rng), N(rng));
    int scan = -1;
    for (size_t k = 0; k < weights.size() && scan < 0; ++k)
      if (one.acceptsMove(i, from + weights[k] * d))
        scan = static_cast<int>(k);
    EXPECT_EQ(one.firstAcceptedWeight(i, from, d, weights), scan) << "trial " << trial;
    EXPECT_EQ(two.firstAcceptedWeight(i, from, d, weights), scan) << "trial " << trial;
    (scan == 0 ? full : scan > 0 ? partial : none)++;
  }
  EXPECT_GT(full, 10);
  EXPECT_GT(partial, 10);
  // Many points at once (searched side by side on two threads): the answers one by one.
  std::vector<int> points, expected;
  ControlPoints D = ControlPoints::Zero(h.numCoefs(), 3);
  for (int i = 0; i < h.numCoefs(); i += 3)
  {
    points.push_back(i);
    D.row(i) = (i % 2 ? 0.3 : 0.02) * Eigen::RowVector3d(N(rng), N(rng), N(rng));
    expected.push_back(one.firstAcceptedWeight(i, h.coefs.row(i).transpose(), D.row(i).transpose(), weights));
  }
  EXPECT_GT(std::count_if(expected.begin(), expected.end(), [](int k) { return k > 0; }), 5);
  EXPECT_EQ(two.firstAcceptedWeights(points, h.coefs, D, weights), expected);
  EXPECT_EQ(one.firstAcceptedWeights(points, h.coefs, D, weights), expected);
  ControlPoints X = h.coefs;
  X.row(h.index(2, 2, 2)) += Eigen::RowVector3d(4, 0, 0);
  EXPECT_FALSE(one.accepts(X));
  EXPECT_EQ(one.countViolations(X), two.countViolations(X));
  EXPECT_GT(one.countViolations(X), 0);
}

TEST(Validity, DetJIsAffineInOnePointsPosition)
{
  // The move model of a point predicts the det J coefficients after any move of it exactly.
  const BSplineSolid h = jitteredSolid(5, 0.3, 3);
  CertifiedValidity v({ h }, { gridOf(h) }, h.numCoefs(), 4);
  ASSERT_TRUE(v.trySetReference(h.coefs));
  const int i = h.index(1, 2, 3);
  const CertifiedValidity::PointMoveModel m = v.pointMoveModel(i, 0.01);
  const Eigen::Vector3d d(0.4, -0.7, 0.25);
  ControlPoints X = h.coefs;
  X.row(i) += d.transpose();
  CertifiedValidity w({ h }, { gridOf(h) }, h.numCoefs(), 4);
  w.relaxViolated(X);
  const CertifiedValidity::PointMoveModel moved = w.pointMoveModel(i, 0.01);
  ASSERT_EQ(moved.value.size(), m.value.size());
  const Eigen::VectorXd predicted = m.value + m.gradient * d;
  EXPECT_LT((moved.value - predicted).cwiseAbs().maxCoeff(), 1e-9 * m.value.cwiseAbs().maxCoeff());
}

TEST(ElementUntangle, APulledInteriorPointComesBackAndTheBoundaryStays)
{
  // An affine solid with one inner control point pulled through its neighbours: the elements
  // around it fold. Untangling the inner points makes every element certified again without
  // touching the boundary control points.
  const BSplineSolid h = jitteredSolid(6, 0.0, 1);
  ControlPoints X = h.coefs;
  X.row(h.index(2, 3, 2)) += Eigen::RowVector3d(2.5, -1.0, 0.5);
  CertifiedValidity before({ h }, { gridOf(h) }, h.numCoefs(), 4);
  const int folded = before.relaxViolated(X);
  ASSERT_GT(folded, 0);
  std::vector<int> points;
  std::vector<double> steps;
  for (int k = 1; k < 5; ++k)
    for (int j = 1; j < 5; ++j)
      for (int i = 1; i < 5; ++i)
      {
        points.push_back(h.index(i, j, k));
        steps.push_back(0.25 / 5);
      }
  const ControlPoints start = X;
  EXPECT_EQ(untangleElements({ h }, { gridOf(h) }, points, steps, X), 0);
  CertifiedValidity after({ h }, { gridOf(h) }, h.numCoefs(), 4);
  EXPECT_EQ(after.relaxViolated(X), 0);
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i)
        if (i == 0 || j == 0 || k == 0 || i == 5 || j == 5 || k == 5)
          EXPECT_EQ(X.row(h.index(i, j, k)), start.row(h.index(i, j, k)));
  std::cout << "[untangle] " << folded << " folded elements of 27 certified again\n";
}
