// The fitting energies: exact gradients against central finite differences, known values
// (thin-plate integrals of polynomials, affine maps), and the sparse basis matrices.
#include "fitting/FitEnergies.h"
#include "fitting/LeastSquaresFit.h"
#include "validity/ObjectGrid.h"

#include <gtest/gtest.h>
#include <functional>
#include <random>

using namespace pillow;

namespace
{
ControlPoints randomGrid(const ControlGrid& g, unsigned seed, double jitter)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  ControlPoints X(g.numPoints(), 3);
  for (int k = 0; k < g.sizes[2]; ++k)
    for (int j = 0; j < g.sizes[1]; ++j)
      for (int i = 0; i < g.sizes[0]; ++i)
        X.row(g.local(i, j, k)) =
          Eigen::RowVector3d(i, 1.2 * j + 0.3 * i, 0.8 * k + 0.1 * j) + jitter * Eigen::RowVector3d(U(rng), U(rng), U(rng));
  return X;
}

// Max relative deviation of the analytic gradient from central differences.
double gradientError(const std::function<double(const ControlPoints&, ControlPoints*)>& E,
  const ControlPoints& X)
{
  ControlPoints g = ControlPoints::Zero(X.rows(), 3);
  E(X, &g);
  const double h = 1e-6;
  double err = 0;
  for (Eigen::Index r = 0; r < X.rows(); ++r)
    for (int c = 0; c < 3; ++c)
    {
      ControlPoints a = X, b = X;
      a(r, c) += h;
      b(r, c) -= h;
      const double fd = (E(a, nullptr) - E(b, nullptr)) / (2 * h);
      err = std::max(err, std::abs(fd - g(r, c)));
    }
  return err / std::max(g.cwiseAbs().maxCoeff(), 1e-300);
}

ControlGrid solidGrid(int n0, int n1, int n2)
{
  ControlGrid g;
  g.sizes = { n0, n1, n2 };
  g.degrees = { 2, 2, 2 };
  return g;
}
} // namespace

TEST(FitEnergies, ConeSpreadAndPerpendicularityGradients)
{
  const ControlGrid g = solidGrid(4, 3, 3);
  const ControlPoints X = randomGrid(g, 1, 0.3);
  const EdgeList eu = gridEdges(g, 0), ev = gridEdges(g, 1);
  EXPECT_LT(gradientError([&](const ControlPoints& Y, ControlPoints* gr) {
    return coneSpreadEnergy(Y, eu, 0.7, gr);
  }, X), 1e-6);
  EXPECT_LT(gradientError([&](const ControlPoints& Y, ControlPoints* gr) {
    return perpendicularityEnergy(Y, eu, ev, 1.3, gr);
  }, X), 1e-6);
  // Known values: parallel edges have no spread; orthogonal directions no coupling.
  const ControlPoints straight = randomGrid(g, 1, 0.0);
  EXPECT_NEAR(coneSpreadEnergy(straight, eu, 1.0, nullptr), 0, 1e-15);
  const ControlGrid c = solidGrid(3, 3, 3);
  ControlPoints cube(27, 3);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        cube.row(c.local(i, j, k)) << i, j, k;
  EXPECT_NEAR(perpendicularityEnergy(cube, gridEdges(c, 0), gridEdges(c, 2), 1.0, nullptr), 0, 1e-30);
  // Two edges at 90°: E = 1 − |T_1 + T_2|/2 = 1 − √2/2.
  ControlPoints L(3, 3);
  L << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  EXPECT_NEAR(coneSpreadEnergy(L, { { 0, 1 }, { 0, 2 } }, 1.0, nullptr), 1 - std::sqrt(0.5), 1e-15);
}

TEST(FitEnergies, SmoothnessGradientAndValue)
{
  const ControlGrid g = solidGrid(3, 3, 3);
  const ControlPoints X = randomGrid(g, 2, 0.3);
  const std::vector<EdgePair> pairs = { { { 0, 1 }, { 1, 2 } }, { { 3, 4 }, { 4, 5 } }, { { 9, 18 }, { 18, 21 } } };
  EXPECT_LT(gradientError([&](const ControlPoints& Y, ControlPoints* gr) {
    return smoothnessEnergy(Y, pairs, 0.6, gr);
  }, X), 1e-6);
  ControlPoints line(3, 3);
  line << 0, 0, 0, 1, 0, 0, 3, 0, 0;
  EXPECT_NEAR(smoothnessEnergy(line, { { { 0, 1 }, { 1, 2 } } }, 1.0, nullptr), 0, 1e-15);
  line.row(2) << 1, 1, 0; // 90°
  EXPECT_NEAR(smoothnessEnergy(line, { { { 0, 1 }, { 1, 2 } } }, 1.0, nullptr), 1, 1e-15);
}

TEST(FitEnergies, FitTermGradientAndBasisMatrices)
{
  const std::vector<KnotVector> b = { KnotVector::uniformClamped(3, 5), KnotVector::uniformClamped(2, 4),
    KnotVector::uniformClamped(3, 4) };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0, 1);
  Eigen::MatrixXd params(200, 3);
  Eigen::MatrixX3d V(200, 3);
  for (int r = 0; r < 200; ++r)
  {
    params.row(r) << U(rng), U(rng), U(rng);
    V.row(r) << U(rng), 2 * U(rng), U(rng);
  }
  const FitTerm f = makeFitTerm(b, params, V);
  // Partition of unity per row; AᵀA accumulated in the band equals the sparse product.
  const Eigen::VectorXd rowSums = f.A * Eigen::VectorXd::Ones(f.A.cols());
  EXPECT_NEAR((rowSums.array() - 1).abs().maxCoeff(), 0, 1e-14);
  const SparseMatrix AtA = SparseMatrix(f.A.transpose()) * f.A;
  EXPECT_NEAR((Eigen::MatrixXd(AtA) - Eigen::MatrixXd(f.AtA)).cwiseAbs().maxCoeff(), 0, 1e-13);
  const ControlGrid g = solidGrid(5, 4, 4);
  const ControlPoints X = randomGrid(g, 4, 0.2) * 0.2;
  EXPECT_LT(gradientError([&](const ControlPoints& Y, ControlPoints* gr) { return f.value(Y, 0.8, gr); }, X), 1e-6);
}

TEST(FitEnergies, FairnessKnownIntegralsAndGradient)
{
  // H = (u², uv, 0) on a cubic surface: ∫ (H_uu² + 2 H_uv² + H_vv²) = 4 + 2 = 6 (constant
  // integrands: the trapezoidal rule is exact). Its control points: exact least squares.
  const std::vector<KnotVector> b = { KnotVector::uniformClamped(3, 6), KnotVector::uniformClamped(3, 5) };
  Eigen::MatrixXd uv(400, 2);
  Eigen::MatrixX3d V(400, 3);
  for (int r = 0; r < 400; ++r)
  {
    const double u = (r % 20) / 19.0, v = (r / 20) / 19.0;
    uv.row(r) << u, v;
    V.row(r) << u * u, u * v, 0;
  }
  const FitTerm f = makeFitTerm(b, uv, V);
  const FairnessOperator K(b, 4);
  const SparseMatrix Km = K.assemble();
  const ControlPoints X = leastSquaresFit(f, Km, 0.0, ControlPoints::Zero(30, 3), std::vector<char>(30, 0));
  EXPECT_NEAR(K.value(X, 1.0, nullptr), 6.0, 1e-9);
  // The assembled matrix, the matrix-free product and the diagonal agree.
  EXPECT_NEAR((Km * X - K.apply(X)).cwiseAbs().maxCoeff(), 0, 1e-10);
  EXPECT_NEAR((Eigen::VectorXd(Km.diagonal()) - K.diagonal()).cwiseAbs().maxCoeff(), 0, 1e-12);
  EXPECT_LT(gradientError([&](const ControlPoints& Y, ControlPoints* gr) { return K.value(Y, 0.3, gr); },
    randomGrid(gridOf(BSplineSurface{ { b[0], b[1] }, X }), 5, 0.3)), 1e-6);
  // Affine solids are perfectly fair.
  const auto kv = KnotVector::uniformClamped(3, 5);
  Eigen::Matrix3d A;
  A << 1, 0.3, 0, 0.2, 1, 0.1, 0, 0.4, 2;
  const BSplineSolid h = affineSolid({ kv, kv, kv }, A, Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR(FairnessOperator({ kv, kv, kv }).value(h.coefs, 1.0, nullptr), 0, 1e-10); // rounding only
}

TEST(FitEnergies, FreePointSolverFactorsIndependentSetsDirectly)
{
  // Two chains of 30 unknowns (tridiagonal, SPD), row 0 fixed: 59 free unknowns against a
  // direct limit of 40. Uncoupled, each chain is a set of its own and fits the limit: solved
  // exactly. One entry coupling them makes one set of 59: conjugate gradients, here stopped
  // after 2 iterations, far from the solution.
  auto chains = [](bool coupled) {
    std::vector<Eigen::Triplet<double>> t;
    for (int r = 0; r < 60; ++r)
    {
      t.emplace_back(r, r, 2.5);
      if (r % 30 != 29)
      {
        t.emplace_back(r, r + 1, -1.0);
        t.emplace_back(r + 1, r, -1.0);
      }
    }
    if (coupled)
    {
      t.emplace_back(29, 30, -0.5);
      t.emplace_back(30, 29, -0.5);
    }
    SparseMatrix M(60, 60);
    M.setFromTriplets(t.begin(), t.end());
    return M;
  };
  std::vector<char> fixed(60, 0);
  fixed[0] = 1;
  Eigen::MatrixX3d rhs(60, 3);
  for (int r = 0; r < 60; ++r)
    rhs.row(r) << 1.0, std::sin(r), r % 7;
  auto residual = [&](bool coupled) {
    const SparseMatrix M = chains(coupled);
    const FreePointSolver solver(M, fixed, 40, 1e-3, 2);
    EXPECT_TRUE(solver.ok());
    const Eigen::MatrixX3d y = solver.solve(rhs);
    EXPECT_EQ(y.row(0).norm(), 0.0); // the fixed row
    Eigen::MatrixX3d r = M * y - rhs;
    r.row(0).setZero();
    return r.cwiseAbs().maxCoeff();
  };
  EXPECT_LT(residual(false), 1e-12);
  EXPECT_GT(residual(true), 1e-2);
}
