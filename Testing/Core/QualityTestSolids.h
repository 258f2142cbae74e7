// Solids with known Jacobians shared by the extraction, certificate and quality tests.
#pragma once

#include "spline/BSpline.h"

#include <cmath>
#include <initializer_list>

namespace pillow::testing
{

/// Clamped knot vector of degree p on [lo, hi] with the given interior knots (as fractions).
inline KnotVector knotsWithInterior(int p, std::initializer_list<double> interior,
  double lo = 0.0, double hi = 1.0)
{
  KnotVector kv;
  kv.degree = p;
  kv.knots.assign(p + 1, lo);
  for (double t : interior)
    kv.knots.push_back(lo + t * (hi - lo));
  kv.knots.insert(kv.knots.end(), p + 1, hi);
  return kv;
}

/// Non-uniform knots with 4 elements, the joint at 0.4 doubled (C^{p-2}) when p >= 2.
inline KnotVector nonUniformKnots(int p)
{
  return p >= 2 ? knotsWithInterior(p, { 0.15, 0.4, 0.4, 0.7 }) : knotsWithInterior(p, { 0.15, 0.4, 0.7 });
}

/// A cubic solid of random control points on non-uniform knots (of the given degrees).
inline BSplineSolid randomSolid(const std::array<int, 3>& degree)
{
  BSplineSolid h;
  for (int d = 0; d < 3; ++d)
    h.basis[d] = nonUniformKnots(degree[d]);
  h.coefs = ControlPoints::Random(h.sizes()[0] * h.sizes()[1] * h.sizes()[2], 3);
  return h;
}

/// The identity on non-uniform cubic knots with control points moved by
/// a (sin(pi y), sin(pi z), sin(pi x)): the warped map's det J = 1 + (a pi)^3 cos cos cos > 0.
inline BSplineSolid warpedSolid(double a = 0.1)
{
  const KnotVector kv = knotsWithInterior(3, { 0.2, 0.45, 0.7 });
  BSplineSolid h = affineSolid({ kv, kv, kv }, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  const double pi = std::acos(-1.0);
  for (int i = 0; i < h.numCoefs(); ++i)
  {
    const Eigen::RowVector3d x = h.coefs.row(i);
    h.coefs.row(i) += a * Eigen::RowVector3d(std::sin(pi * x[1]), std::sin(pi * x[2]), std::sin(pi * x[0]));
  }
  return h;
}

/// The identity as a uniform cubic solid with 5^3 control points whose point (1, 2, 2), next to
/// the face u = 0, is pushed through that face to x = -1: det J < 0 near (0, 1/2, 1/2).
inline BSplineSolid foldedSolid()
{
  const KnotVector kv = KnotVector::uniformClamped(3, 5);
  BSplineSolid h = affineSolid({ kv, kv, kv }, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  h.coefs(h.index(1, 2, 2), 0) = -1.0;
  return h;
}

/// One Bézier element of degree (3, 1, 1): x = g(u), y = v, z = w with
/// g(u) = (u - 1/2)^3 / 3 + eps u, so det J = (u - 1/2)^2 + eps: positive for eps > 0, yet its
/// degree-8 Bernstein coefficients dip to eps - 1/28 at u = 1/2.
inline BSplineSolid quadraticJacobianSolid(double eps)
{
  BSplineSolid h;
  h.basis = { KnotVector::uniformClamped(3, 4), KnotVector::uniformClamped(1, 2),
    KnotVector::uniformClamped(1, 2) };
  // Bernstein coefficients of the cubic g = a0 + a1 u + a2 u^2 + a3 u^3.
  const double a0 = -1.0 / 24, a1 = 0.25 + eps, a2 = -0.5, a3 = 1.0 / 3;
  const double g[4] = { a0, a0 + a1 / 3, a0 + 2 * a1 / 3 + a2 / 3, a0 + a1 + a2 + a3 };
  h.coefs.resize(16, 3);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 4; ++i)
        h.coefs.row(h.index(i, j, k)) = Eigen::RowVector3d(g[i], j, k);
  return h;
}

} // namespace pillow::testing
