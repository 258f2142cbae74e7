// The normal displacement of surfaces against a reference (NormalDisplacement.h): exact values
// for a plane moved within itself and off it, and the gradient and Hessian blocks on a curved
// surface against finite differences.
#include "fitting/NormalDisplacement.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

using namespace pillow;
using pillow::test::identityRows;

namespace
{
// x = A (u, v) + b on a uniform clamped net at the Greville abscissae (linear precision), then
// z += bend · (u − 1/2)² · 4 at the control points when bend != 0 (a curved surface).
BSplineSurface netSurface(int n0, int n1, double bend)
{
  BSplineSurface s;
  s.basis = { KnotVector::uniformClamped(3, n0), KnotVector::uniformClamped(3, n1) };
  const std::vector<double> gu = s.basis[0].greville(), gv = s.basis[1].greville();
  s.coefs.resize(n0 * n1, 3);
  for (int j = 0; j < n1; ++j)
    for (int i = 0; i < n0; ++i)
      s.coefs.row(s.index(i, j)) << 2 * gu[i] + 0.3 * gv[j], gv[j], 4 * bend * (gu[i] - 0.5) * (gu[i] - 0.5);
  return s;
}
} // namespace

TEST(NormalDisplacement, PlaneMovedWithinItselfCostsNothingAndOffItTheSquare)
{
  const BSplineSurface s = netSurface(6, 5, 0.0);
  const int n = static_cast<int>(s.coefs.rows());
  const NormalDisplacement e({ s }, { identityRows(n) }, n, 4);
  EXPECT_EQ(e.numSamples(), 4 * 3 * 4 * 2); // 3 × 2 spans, 4 × 4 Gauss points each
  EXPECT_NEAR(e.value(s.coefs, 1.0, nullptr), 0.0, 1e-24);

  // Any motion within the plane z = 0, even a non-rigid one, leaves every sample in it.
  ControlPoints slid = s.coefs;
  for (int i = 0; i < n; ++i)
    slid.row(i) += Eigen::RowVector3d(0.1 * std::sin(i), 0.05 * i, 0.0);
  EXPECT_NEAR(e.value(slid, 1.0, nullptr), 0.0, 1e-24);

  // A lift by δ along the normal moves every sample by δ (partition of unity).
  ControlPoints lifted = s.coefs;
  lifted.col(2).array() += 0.01;
  EXPECT_NEAR(e.value(lifted, 2.0, nullptr), 2.0 * e.numSamples() * 1e-4, 1e-15);
}

TEST(NormalDisplacement, GradientAndHessianBlocksMatchFiniteDifferences)
{
  const BSplineSurface s = netSurface(5, 6, 0.4);
  const int n = static_cast<int>(s.coefs.rows());
  // Two surfaces sharing the rows of one edge, as the outer faces of the frusta do.
  BSplineSurface t = s;
  t.coefs.col(1).array() -= 1.0;
  std::vector<int> rowsT(n);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 5; ++i)
      rowsT[s.index(i, j)] = j == 5 ? s.index(i, 0) : n + s.index(i, j);
  for (int i = 0; i < 5; ++i) // the shared edge: t's last row is s's first
    t.coefs.row(t.index(i, 5)) = s.coefs.row(s.index(i, 0));
  ControlPoints X0(2 * n, 3);
  X0.topRows(n) = s.coefs;
  X0.bottomRows(n) = t.coefs; // rows of t's last edge are unused in X0's second half
  for (int i = 0; i < 5; ++i)
    X0.row(n + t.index(i, 5)) = s.coefs.row(s.index(i, 0));
  const NormalDisplacement e({ s, t }, { identityRows(n), rowsT }, 2 * n, 3);

  ControlPoints X = X0;
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    X.row(i) += 0.02 * Eigen::RowVector3d(std::sin(3.0 * i), std::cos(2.0 * i), std::sin(1.0 + i));
  const double w = 0.7;
  ControlPoints g = ControlPoints::Zero(X.rows(), 3);
  e.value(X, w, &g);
  const std::vector<Eigen::Matrix3d> H = e.curvature(w);
  const double h = 1e-6;
  for (int row : { 0, 7, s.index(2, 0), n + 3 })
    for (int c = 0; c < 3; ++c)
    {
      ControlPoints P = X, M = X;
      P(row, c) += h;
      M(row, c) -= h;
      EXPECT_NEAR(g(row, c), (e.value(P, w, nullptr) - e.value(M, w, nullptr)) / (2 * h), 1e-7);
      ControlPoints gp = ControlPoints::Zero(X.rows(), 3), gm = gp;
      e.value(P, w, &gp);
      e.value(M, w, &gm);
      for (int r = 0; r < 3; ++r) // E is quadratic: the difference of gradients is exact
        EXPECT_NEAR(H[row](r, c), (gp(row, r) - gm(row, r)) / (2 * h), 1e-6);
    }
}
