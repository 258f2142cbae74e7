// Algorithm 1 on problems with known minimizers: unconstrained and constrained quadratics,
// fixed points, validity kept, determinism.
#include "fitting/GFD.h"
#include "validity/ConeValidity.h"
#include "validity/ObjectGrid.h"
#include "validity/ObjectPropositions.h"

#include <gtest/gtest.h>

using namespace pillow;

namespace
{
// E = Σ_i w_i ‖X_i − C_i‖² (an ill-conditioned separable quadratic), minimizer C.
struct Quadratic
{
  ControlPoints C;
  Eigen::VectorXd w;
  double operator()(const ControlPoints& X, ControlPoints* g) const
  {
    const ControlPoints r = X - C;
    if (g)
      *g += 2 * (r.array().colwise() * w.array()).matrix();
    return (r.rowwise().squaredNorm().array() * w.array()).sum();
  }
};
} // namespace

TEST(GFD, GradientDirectionReachesUnconstrainedMinimum)
{
  Quadratic q;
  q.C = ControlPoints::Random(10, 3);
  q.w = Eigen::VectorXd::LinSpaced(10, 1, 3);
  GFDProblem p;
  p.energy = q;
  p.characteristicLength = 1;
  GFDOptions o;
  o.direction = GFDDirection::Gradient;
  o.epsilon = 1e-14;
  o.maxIterations = 2000;
  const GFDResult r = minimizeGFD(p, ControlPoints::Zero(10, 3), o);
  EXPECT_TRUE(r.converged);
  EXPECT_LT((r.X - q.C).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT(r.energy, 1e-10 * r.initialEnergy);
}

TEST(GFD, PreconditionedStepIsExactForQuadraticsAndFixedPointsStay)
{
  Quadratic q;
  q.C = ControlPoints::Random(12, 3);
  q.w = Eigen::VectorXd::LinSpaced(12, 1, 1000);
  GFDProblem p;
  p.energy = q;
  const Eigen::VectorXd w = q.w;
  p.precondition = [w](const ControlPoints& r) { return ControlPoints(r.array().colwise() / (2 * w.array())); };
  p.fixed.assign(12, 0);
  p.fixed[3] = p.fixed[7] = 1;
  const ControlPoints X0 = ControlPoints::Random(12, 3);
  const GFDResult r = minimizeGFD(p, X0, GFDOptions{});
  for (int i = 0; i < 12; ++i)
    if (p.fixed[i])
      EXPECT_TRUE((r.X.row(i).array() == X0.row(i).array()).all()); // bit for bit
    else
      EXPECT_LT((r.X.row(i) - q.C.row(i)).norm(), 1e-12);
  EXPECT_LE(r.iterations, 2);
}

TEST(GFD, ValidityIsKeptAndRunsAreBitIdentical)
{
  // A cubic curve pulled towards a folded target (P_3 behind P_2): Prop. 1 must stay true.
  BSplineCurve c;
  c.basis = KnotVector::uniformClamped(3, 7);
  c.coefs.resize(7, 3);
  for (int i = 0; i < 7; ++i)
    c.coefs.row(i) << i, 0, 0;
  Quadratic q;
  q.C = c.coefs;
  q.C.row(3) << 1.0, 0.3, 0;
  q.w = Eigen::VectorXd::Ones(7);
  auto run = [&](GFDDirection dir) {
    ConeValidity v(7);
    v.addGridConditions(gridOf(c));
    GFDProblem p;
    p.energy = q;
    p.precondition = [](const ControlPoints& r) { return ControlPoints(0.5 * r); };
    p.fixed = { 1, 0, 0, 0, 0, 0, 1 };
    p.validity = &v;
    GFDOptions o;
    o.direction = dir;
    o.maxIterations = 300;
    return minimizeGFD(p, c.coefs, o);
  };
  for (GFDDirection dir : { GFDDirection::Gradient, GFDDirection::Preconditioned })
  {
    const GFDResult a = run(dir), b = run(dir);
    BSplineCurve out = c;
    out.coefs = a.X;
    EXPECT_TRUE(curveSatisfiesProp1(out));
    EXPECT_EQ(a.violatedConditions, 0);
    EXPECT_LT(a.energy, a.initialEnergy);
    EXPECT_GT(a.energy, 0.01); // the target itself is not reachable
    EXPECT_TRUE((a.X.array() == b.X.array()).all());
    EXPECT_EQ(a.iterations, b.iterations);
  }
}

namespace
{
// Forwards to a constraint and counts the per-point weight searches of Algorithm 1.
struct CountingValidity final : ValidityConstraint
{
  explicit CountingValidity(ValidityConstraint& v) : inner(v) {}
  bool trySetReference(const ControlPoints& X) override { return inner.trySetReference(X); }
  bool accepts(const ControlPoints& X) override { return inner.accepts(X); }
  int relaxViolated(const ControlPoints& X) override { return inner.relaxViolated(X); }
  bool acceptsMove(int i, const Eigen::Vector3d& p) override { return inner.acceptsMove(i, p); }
  int firstAcceptedWeight(int i, const Eigen::Vector3d& from, const Eigen::Vector3d& d,
    const std::vector<double>& weights) override
  {
    ++searches;
    return inner.firstAcceptedWeight(i, from, d, weights);
  }
  std::vector<char> pointsOfViolations(const ControlPoints& X) override { return inner.pointsOfViolations(X); }
  int countViolations(const ControlPoints& X) override { return inner.countViolations(X); }
  int numConditions() const override { return inner.numConditions(); }
  ValidityConstraint& inner;
  int searches = 0;
};
} // namespace

TEST(GFD, SearchingOnlyThePointsOfViolatedConditionsKeepsValidity)
{
  // A 41-point cubic curve pulled up by a smooth bump (a feasible move for every point) and, at
  // point 5, back behind point 4 (a fold): the full move breaks Prop. 1 on the spans of point 5
  // only. The paper searches τ_i for all 39 free points; the variant for the points of those
  // spans, and the result is as valid and fits the bump at least as well.
  const int n = 41;
  BSplineCurve c;
  c.basis = KnotVector::uniformClamped(3, n);
  c.coefs.setZero(n, 3);
  for (int i = 0; i < n; ++i)
    c.coefs(i, 0) = i;
  Quadratic q;
  q.C = c.coefs;
  for (int i = 0; i < n; ++i)
    q.C(i, 1) = 2 * std::sin(3.14159265358979 * i / (n - 1));
  q.C.row(5) << 3.5, 0.8, 0;
  q.w = Eigen::VectorXd::Ones(n);
  auto run = [&](GFDWeightSearch search, int& searches) {
    ConeValidity v(n);
    v.addGridConditions(gridOf(c));
    CountingValidity counted(v);
    GFDProblem p;
    p.energy = q;
    p.precondition = [](const ControlPoints& r) { return ControlPoints(0.5 * r); };
    p.fixed.assign(n, 0);
    p.fixed[0] = p.fixed[n - 1] = 1;
    p.validity = &counted;
    GFDOptions o;
    o.weightSearch = search;
    o.maxIterations = 1;
    const GFDResult r = minimizeGFD(p, c.coefs, o);
    searches = counted.searches;
    return r;
  };
  int paperSearches = 0, variantSearches = 0;
  const GFDResult paper = run(GFDWeightSearch::AllPoints, paperSearches);
  const GFDResult variant = run(GFDWeightSearch::ViolatingPoints, variantSearches);
  EXPECT_EQ(paperSearches, n - 2);
  EXPECT_GE(variantSearches, 1);
  EXPECT_LE(variantSearches, 8); // the points of the spans of point 5's fold
  for (const GFDResult* r : { &paper, &variant })
  {
    BSplineCurve out = c;
    out.coefs = r->X;
    EXPECT_TRUE(curveSatisfiesProp1(out));
    EXPECT_EQ(r->iterations, 1);
    EXPECT_LT(r->energy, r->initialEnergy);
  }
  EXPECT_LE(variant.energy, paper.energy * (1 + 1e-12));
}

TEST(Validity, PointsOfViolationsAreThoseOfTheBrokenSpans)
{
  // Cubic curve, 10 points; point 5 pulled back behind point 3: the spans holding the edges
  // (4,5) and (5,6) break Prop. 1. Their points are marked, the far end of the curve is not.
  BSplineCurve c;
  c.basis = KnotVector::uniformClamped(3, 10);
  c.coefs.setZero(10, 3);
  for (int i = 0; i < 10; ++i)
    c.coefs(i, 0) = i;
  ConeValidity v(10);
  v.addGridConditions(gridOf(c));
  ASSERT_TRUE(v.trySetReference(c.coefs));
  ControlPoints X = c.coefs;
  X.row(5) << 2.5, 0.2, 0;
  const std::vector<char> marked = v.pointsOfViolations(X);
  EXPECT_TRUE(marked[4] && marked[5] && marked[6]);
  EXPECT_FALSE(marked[0] || marked[9]);
  EXPECT_EQ(v.pointsOfViolations(c.coefs), std::vector<char>(10, 0));
}

namespace
{
// Accepts the points with x <= bound only (one condition per point).
struct HalfSpace final : ValidityConstraint
{
  double bound = 1;
  ControlPoints reference;
  bool holds(const ControlPoints& X) const { return (X.col(0).array() <= bound).all(); }
  bool trySetReference(const ControlPoints& X) override
  {
    if (!holds(X))
      return false;
    reference = X;
    return true;
  }
  bool accepts(const ControlPoints& X) override { return holds(X); }
  int relaxViolated(const ControlPoints& X) override
  {
    reference = X;
    return 0;
  }
  bool acceptsMove(int, const Eigen::Vector3d& p) override { return p.x() <= bound; }
  int countViolations(const ControlPoints& X) override
  {
    return static_cast<int>((X.col(0).array() > bound).count());
  }
  int numConditions() const override { return static_cast<int>(reference.rows()); }
};
} // namespace

TEST(GFD, HeldByValiditySaysTheConstraintStoppedTheDescent)
{
  Quadratic q;
  q.C = ControlPoints::Zero(2, 3);
  q.C.row(0) << 2, 0, 0; // beyond the bound x <= 1
  q.C.row(1) << 0.5, 1, 0; // inside it
  q.w = Eigen::VectorXd::Ones(2);
  GFDProblem p;
  p.energy = q;
  p.precondition = [](const ControlPoints& r) { return ControlPoints(0.5 * r); };
  HalfSpace h;
  p.validity = &h;
  GFDOptions o;
  o.epsilon = 1e-14;
  const GFDResult held = minimizeGFD(p, ControlPoints::Zero(2, 3), o);
  EXPECT_EQ(held.stopReason, "no feasible descent step");
  EXPECT_TRUE(held.heldByValidity);
  EXPECT_LE(held.X(0, 0), 1.0);
  EXPECT_GT(held.X(0, 0), 0.9);
  // The inner target alone: reached, nothing held.
  q.C.row(0) << 0.5, 0, 0;
  p.energy = q;
  const GFDResult free = minimizeGFD(p, ControlPoints::Zero(2, 3), o);
  EXPECT_FALSE(free.heldByValidity);
  EXPECT_LT((free.X - q.C).cwiseAbs().maxCoeff(), 1e-6);
  // Without a constraint nothing can hold it.
  p.validity = nullptr;
  q.C.row(0) << 2, 0, 0;
  p.energy = q;
  EXPECT_FALSE(minimizeGFD(p, ControlPoints::Zero(2, 3), o).heldByValidity);
}
