// The four fitting problems (eqs. 16, 20, 24, 25) and `--method single` on data sampled from
// known B-splines: reproduction, validity kept where least squares breaks it, fixed points,
// determinism.
#include "fitting/CurveFit.h"
#include "fitting/LeastSquaresFit.h"
#include "fitting/SmoothFair.h"
#include "fitting/SolidFit.h"
#include "fitting/SurfaceFit.h"

#include "validity/CertifiedJacobian.h"

#include <gtest/gtest.h>
#include <cmath>
#include <random>

using namespace pillow;

namespace
{
// A valid cubic solid: a smooth, mild deformation of an affine map.
BSplineSolid knownSolid(int n)
{
  const auto kv = KnotVector::uniformClamped(3, n);
  BSplineSolid h = affineSolid({ kv, kv, kv }, Eigen::Vector3d(2, 1.5, 1).asDiagonal(), Eigen::Vector3d::Zero());
  for (Eigen::Index r = 0; r < h.coefs.rows(); ++r)
  {
    const Eigen::Vector3d p = h.coefs.row(r).transpose();
    h.coefs.row(r) += 0.08 * Eigen::RowVector3d(std::sin(2 * p.y()), std::cos(1.5 * p.z()), std::sin(p.x()));
  }
  return h;
}

Eigen::MatrixX3d randomParams(int N, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  Eigen::MatrixX3d P(N, 3);
  for (int r = 0; r < N; ++r)
    P.row(r) << U(rng), U(rng), U(rng);
  return P;
}

Eigen::MatrixX3d sample(const BSplineSolid& h, const Eigen::MatrixX3d& uvw)
{
  Eigen::MatrixX3d V(uvw.rows(), 3);
  for (Eigen::Index r = 0; r < uvw.rows(); ++r)
    V.row(r) = evaluateSolid(h, uvw.row(r).transpose(), 0).x.transpose();
  return V;
}

BSplineSolid perturbInterior(const BSplineSolid& h, double amount, unsigned seed)
{
  BSplineSolid p = h;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  const ControlGrid g = gridOf(h);
  for (int k = 1; k + 1 < g.sizes[2]; ++k)
    for (int j = 1; j + 1 < g.sizes[1]; ++j)
      for (int i = 1; i + 1 < g.sizes[0]; ++i)
        p.coefs.row(g.local(i, j, k)) += amount * Eigen::RowVector3d(U(rng), U(rng), U(rng));
  return p;
}

bool boundaryUnchanged(const BSplineSolid& a, const BSplineSolid& b)
{
  const ControlGrid g = gridOf(a);
  for (int k = 0; k < g.sizes[2]; ++k)
    for (int j = 0; j < g.sizes[1]; ++j)
      for (int i = 0; i < g.sizes[0]; ++i)
        if (g.onBoundary(i, j, k) && !(a.coefs.row(g.local(i, j, k)).array() == b.coefs.row(g.local(i, j, k)).array()).all())
          return false;
  return true;
}
} // namespace

TEST(Fitting, SolidFitReproducesKnownSolid)
{
  const BSplineSolid truth = knownSolid(7);
  const Eigen::MatrixX3d uvw = randomParams(4000, 1);
  const Eigen::MatrixX3d V = sample(truth, uvw);
  const BSplineSolid start = perturbInterior(truth, 0.03, 2);
  ASSERT_EQ(prop3Violations(start), 0);
  SolidFitOptions o;
  o.lambdaH = o.muH = 0; // pure E_fit: the known solid is the minimizer
  o.preconditionerFairness = 1e-12;
  const SolidFitResult a = fitSolid(start, uvw, V, o);
  EXPECT_LT((a.solid.coefs - truth.coefs).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT(a.report.energy, 1e-14);
  EXPECT_EQ(prop3Violations(a.solid), 0);
  EXPECT_TRUE(boundaryUnchanged(start, a.solid));
  const SolidFitResult b = fitSolid(start, uvw, V, o);
  EXPECT_TRUE((a.solid.coefs.array() == b.solid.coefs.array()).all()); // deterministic
  // With the default weights the validity terms pull a little: still close and valid.
  SolidFitOptions defaults;
  defaults.gfd.maxIterations = 10;
  const SolidFitResult d = fitSolid(start, uvw, V, defaults);
  EXPECT_LT(d.report.energy, d.report.initialEnergy);
  EXPECT_EQ(d.report.violatedConditions, 0);
}

TEST(Fitting, SolidFitStaysValidWhereLeastSquaresFolds)
{
  // Data from a folded map x = u + 0.3 sin(2πu) (x_u < 0 around u = 1/2), fitted from the
  // valid identity-like solid with its boundary fixed.
  const auto kv = KnotVector::uniformClamped(3, 8);
  const BSplineSolid start = affineSolid({ kv, kv, kv }, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  const Eigen::MatrixX3d uvw = randomParams(5000, 3);
  Eigen::MatrixX3d V = uvw;
  const double twoPi = 6.283185307179586;
  for (Eigen::Index r = 0; r < V.rows(); ++r)
    V(r, 0) = uvw(r, 0) + 0.3 * std::sin(twoPi * uvw(r, 0));
  const std::vector<KnotVector> b = { kv, kv, kv };
  const FitTerm fit = makeFitTerm(b, uvw, V);
  const SparseMatrix K = FairnessOperator(b).assemble();
  std::vector<char> fixed(start.numCoefs());
  const ControlGrid g = gridOf(start);
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i)
        fixed[g.local(i, j, k)] = g.onBoundary(i, j, k);
  BSplineSolid lsq = start;
  lsq.coefs = leastSquaresFit(fit, K, 1e-6, start.coefs, fixed);
  EXPECT_GT(prop3Violations(lsq), 0); // unconstrained least squares folds
  for (ValidityMode mode : { ValidityMode::Paper, ValidityMode::Certified })
  {
    SolidFitOptions o;
    o.validity.mode = mode;
    o.validity.certifyDepth = 2;
    o.gfd.maxIterations = mode == ValidityMode::Paper ? 40 : 3; // certificates are costly
    const SolidFitResult r = fitSolid(start, uvw, V, o);
    EXPECT_LT(r.report.energy, (mode == ValidityMode::Paper ? 0.5 : 0.95) * r.report.initialEnergy);
    EXPECT_EQ(r.report.violatedConditions, 0);
    EXPECT_TRUE(boundaryUnchanged(start, r.solid));
    if (mode == ValidityMode::Paper)
      EXPECT_EQ(prop3Violations(r.solid, Prop3Test::Exhaustive), 0);
    for (const auto& c : certifySolid(r.solid, 4))
      if (mode == ValidityMode::Certified)
        EXPECT_EQ(c.sign, JacobianSign::Positive);
  }
}

TEST(Fitting, SingleMethodLeastSquaresReproducesCubicSolid)
{
  const BSplineSolid truth = knownSolid(6);
  const Eigen::MatrixX3d uvw = randomParams(3000, 4);
  LeastSquaresOptions o;
  o.fairness = 1e-12;
  const BSplineSolid h = fitSolidLeastSquares(truth.basis, uvw, sample(truth, uvw), o);
  EXPECT_LT((h.coefs - truth.coefs).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Fitting, CurveFitWithCompatibility)
{
  BSplineCurve truth;
  truth.basis = KnotVector::uniformClamped(3, 9);
  truth.coefs.resize(9, 3);
  for (int i = 0; i < 9; ++i)
    truth.coefs.row(i) << i, 0.3 * std::sin(0.6 * i), 0.1 * i;
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(200, 0, 1);
  Eigen::MatrixX3d V(200, 3);
  for (int r = 0; r < 200; ++r)
    V.row(r) = evaluateCurve(truth, t(r)).row(0);
  BSplineCurve start = truth;
  for (int i = 1; i < 8; ++i)
    start.coefs.row(i) = (truth.coefs.row(0) * (8 - i) + truth.coefs.row(8) * i) / 8.0; // straight
  CurveCompatibility at0;
  at0.neighbour = { Eigen::Vector3d::UnitY(), Eigen::Vector3d(0.1, 1, 0).normalized(), Eigen::Vector3d::UnitY() };
  CurveFitOptions o;
  o.lambdaC = 0;
  const CurveFitResult r = fitCurve(start, t, V, { at0 }, o);
  EXPECT_LT((r.curve.coefs - truth.coefs).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_TRUE(curveSatisfiesProp1(r.curve));
  EXPECT_EQ(r.report.violatedConditions, 0);
  EXPECT_TRUE((r.curve.coefs.row(0).array() == start.coefs.row(0).array()).all());
  EXPECT_TRUE((r.curve.coefs.row(8).array() == start.coefs.row(8).array()).all());
}

TEST(Fitting, SurfaceFitReproducesKnownSurface)
{
  BSplineSurface truth;
  truth.basis = { KnotVector::uniformClamped(3, 7), KnotVector::uniformClamped(3, 6) };
  truth.coefs.resize(42, 3);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 7; ++i)
      truth.coefs.row(truth.index(i, j)) << i, j + 0.1 * i, 0.2 * std::sin(0.5 * i + 0.3 * j);
  Eigen::MatrixX2d uv(900, 2);
  Eigen::MatrixX3d V(900, 3);
  for (int r = 0; r < 900; ++r)
  {
    uv.row(r) << (r % 30) / 29.0, (r / 30) / 29.0;
    V.row(r) = evaluateSurface(truth, uv(r, 0), uv(r, 1)).row(0);
  }
  BSplineSurface start = truth;
  for (int j = 1; j < 5; ++j)
    for (int i = 1; i < 6; ++i)
      start.coefs.row(start.index(i, j)) += Eigen::RowVector3d(0.05, -0.04, 0.1);
  ASSERT_TRUE(surfaceSatisfiesProp2(start));
  SurfaceCompatibility corner; // the solid's w-direction from two fitted neighbours
  corner.fixed[2] = { Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0.1, 0, 1).normalized() };
  SurfaceFitOptions o;
  o.lambdaS = o.muS = 0;
  const SurfaceFitResult r = fitSurface(start, uv, V, { corner }, o);
  EXPECT_LT((r.surface.coefs - truth.coefs).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_TRUE(surfaceSatisfiesProp2(r.surface));
  EXPECT_EQ(r.report.violatedConditions, 0);
}

TEST(Fitting, SmoothFairTwoSolidsKeepsValidityAndBoundaries)
{
  const auto kv = KnotVector::uniformClamped(3, 6);
  BSplineSolid a = affineSolid({ kv, kv, kv }, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  BSplineSolid b = affineSolid({ kv, kv, kv }, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 1));
  a = perturbInterior(a, 0.04, 8);
  b = perturbInterior(b, 0.04, 9);
  MultiPatch mp = computeTopology({ a, b });
  ASSERT_EQ(mp.interfaces.size(), 1u);
  const auto pairs = interfaceEdgePairs(mp);
  EXPECT_EQ(pairs.size(), 36u); // one per control point of the shared 6×6 face
  for (const auto& pr : pairs) // edges meet at the shared face point (same position)
  {
    const ControlPoints X = [&] { ControlPoints Y(432, 3); Y << a.coefs, b.coefs; return Y; }();
    EXPECT_EQ((X.row(pr.first.second) - X.row(pr.second.first)).norm(), 0);
  }
  const SmoothFairResult r = smoothAndFair({ a, b }, pairs);
  EXPECT_LT(r.report.energy, r.report.initialEnergy);
  EXPECT_EQ(r.report.violatedConditions, 0);
  EXPECT_EQ(prop3Violations(r.solids[0]), 0);
  EXPECT_EQ(prop3Violations(r.solids[1]), 0);
  EXPECT_TRUE(boundaryUnchanged(a, r.solids[0]));
  EXPECT_TRUE(boundaryUnchanged(b, r.solids[1]));
}
