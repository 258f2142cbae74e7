// Algorithm 1 on problems with known minimizers: unconstrained and constrained quadratics,
// fixed points, validity kept, determinism.
#include "GFD.h"
#include "Validity.h"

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
