// B-spline curves, surfaces and solids (tensor products on clamped knot vectors) and their
// evaluation with derivatives. Control points are rows of an N×3 matrix, first index fastest.
#pragma once

#include "spline/KnotVector.h"

#include <array>

namespace pillow
{

using ControlPoints = Eigen::MatrixX3d;

struct BSplineCurve
{
  KnotVector basis;
  ControlPoints coefs; // basis.numBasis() rows
};

struct BSplineSurface
{
  std::array<KnotVector, 2> basis;
  ControlPoints coefs; // index i + n0*j

  std::array<int, 2> sizes() const { return { basis[0].numBasis(), basis[1].numBasis() }; }
  int index(int i, int j) const { return i + basis[0].numBasis() * j; }
};

struct BSplineSolid
{
  std::array<KnotVector, 3> basis;
  ControlPoints coefs; // index i + n0*(j + n1*k)

  std::array<int, 3> sizes() const
  {
    return { basis[0].numBasis(), basis[1].numBasis(), basis[2].numBasis() };
  }
  std::array<int, 3> degrees() const
  {
    return { basis[0].degree, basis[1].degree, basis[2].degree };
  }
  int index(int i, int j, int k) const
  {
    return i + basis[0].numBasis() * (j + basis[1].numBasis() * k);
  }
  int numCoefs() const { return static_cast<int>(coefs.rows()); }
  /// Knot vectors valid and the number of control points matching them.
  bool isConsistent() const;
};

/// Rows r = 0..nDerivs: the r-th derivative of the curve at t.
Eigen::MatrixX3d evaluateCurve(const BSplineCurve& c, double t, int nDerivs = 0);

/// Point and first partials (rows: S, S_u, S_v) of a surface at (u, v).
Eigen::Matrix3d evaluateSurface(const BSplineSurface& s, double u, double v);

/// Value and derivatives of a solid at one parameter.
struct SolidDerivatives
{
  Eigen::Vector3d x;
  Eigen::Matrix3d jacobian;                 // columns H_u, H_v, H_w
  std::array<Eigen::Vector3d, 6> second{}; // H_uu, H_vv, H_ww, H_uv, H_uw, H_vw (if asked)
};

/// H and its derivatives up to order nDerivs (0, 1 or 2) at uvw.
SolidDerivatives evaluateSolid(const BSplineSolid& h, const Eigen::Vector3d& uvw, int nDerivs = 1);

/// The solid with Greville control points of the identity map x = A·u + b on the given knots:
/// reproduces the affine map exactly (linear precision).
BSplineSolid affineSolid(const std::array<KnotVector, 3>& basis, const Eigen::Matrix3d& A,
  const Eigen::Vector3d& b);

/// Insert t once into direction dir of the solid (exact: the map is unchanged).
void insertKnot(BSplineSolid& h, int dir, double t);

/// The boundary surface of a solid on side 1..6 (G+Smo: west u=0, east u=1, south v=0,
/// north v=1, front w=0, back w=1), parameterized by the two remaining directions in order.
BSplineSurface boundarySurface(const BSplineSolid& h, int side);

} // namespace pillow
