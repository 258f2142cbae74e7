#include "spline/BSpline.h"

namespace pillow
{

bool BSplineSolid::isConsistent() const
{
  for (const auto& b : basis)
    if (!b.isValidClamped())
      return false;
  const auto n = sizes();
  return coefs.rows() == static_cast<Eigen::Index>(n[0]) * n[1] * n[2] && coefs.allFinite();
}

Eigen::MatrixX3d evaluateCurve(const BSplineCurve& c, double t, int nDerivs)
{
  const int p = c.basis.degree;
  const int s = c.basis.findSpan(t);
  const Eigen::MatrixXd N = c.basis.basisDerivs(s, t, nDerivs);
  return N * c.coefs.middleRows(s - p, p + 1);
}

Eigen::Matrix3d evaluateSurface(const BSplineSurface& srf, double u, double v)
{
  const int pu = srf.basis[0].degree, pv = srf.basis[1].degree;
  const int su = srf.basis[0].findSpan(u), sv = srf.basis[1].findSpan(v);
  const Eigen::MatrixXd Nu = srf.basis[0].basisDerivs(su, u, 1);
  const Eigen::MatrixXd Nv = srf.basis[1].basisDerivs(sv, v, 1);
  Eigen::Matrix3d out = Eigen::Matrix3d::Zero();
  for (int b = 0; b <= pv; ++b)
    for (int a = 0; a <= pu; ++a)
    {
      const Eigen::RowVector3d P = srf.coefs.row(srf.index(su - pu + a, sv - pv + b));
      out.row(0) += Nu(0, a) * Nv(0, b) * P;
      out.row(1) += Nu(1, a) * Nv(0, b) * P;
      out.row(2) += Nu(0, a) * Nv(1, b) * P;
    }
  return out;
}

SolidDerivatives evaluateSolid(const BSplineSolid& h, const Eigen::Vector3d& uvw, int nDerivs)
{
  std::array<int, 3> span, p = h.degrees();
  std::array<Eigen::MatrixXd, 3> N;
  for (int d = 0; d < 3; ++d)
  {
    span[d] = h.basis[d].findSpan(uvw[d]);
    N[d] = h.basis[d].basisDerivs(span[d], uvw[d], nDerivs);
  }
  // Derivative orders per direction for x, the 3 first and the 6 second partials.
  static const int orders[10][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    { 2, 0, 0 }, { 0, 2, 0 }, { 0, 0, 2 }, { 1, 1, 0 }, { 1, 0, 1 }, { 0, 1, 1 } };
  const int nTerms = nDerivs >= 2 ? 10 : (nDerivs == 1 ? 4 : 1);
  std::array<Eigen::Vector3d, 10> acc;
  for (auto& a : acc)
    a.setZero();
  for (int c = 0; c <= p[2]; ++c)
    for (int b = 0; b <= p[1]; ++b)
      for (int a = 0; a <= p[0]; ++a)
      {
        const Eigen::Vector3d P =
          h.coefs.row(h.index(span[0] - p[0] + a, span[1] - p[1] + b, span[2] - p[2] + c));
        for (int t = 0; t < nTerms; ++t)
        {
          const int* o = orders[t];
          if (o[0] > p[0] || o[1] > p[1] || o[2] > p[2])
            continue;
          acc[t] += N[0](o[0], a) * N[1](o[1], b) * N[2](o[2], c) * P;
        }
      }
  SolidDerivatives r;
  r.x = acc[0];
  for (int d = 0; d < 3; ++d)
    r.jacobian.col(d) = acc[1 + d];
  for (int t = 0; t < 6; ++t)
    r.second[t] = acc[4 + t];
  return r;
}

BSplineSolid affineSolid(const std::array<KnotVector, 3>& basis, const Eigen::Matrix3d& A,
  const Eigen::Vector3d& b)
{
  BSplineSolid h;
  h.basis = basis;
  const auto n = h.sizes();
  std::array<std::vector<double>, 3> g = { basis[0].greville(), basis[1].greville(),
    basis[2].greville() };
  h.coefs.resize(static_cast<Eigen::Index>(n[0]) * n[1] * n[2], 3);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        h.coefs.row(h.index(i, j, k)) = (A * Eigen::Vector3d(g[0][i], g[1][j], g[2][k]) + b);
  return h;
}

void insertKnot(BSplineSolid& h, int dir, double t)
{
  const auto n = h.sizes();
  const int a = (dir + 1) % 3, b = (dir + 2) % 3;
  std::array<int, 3> m = n;
  m[dir] += 1;
  KnotVector kv;
  ControlPoints out(static_cast<Eigen::Index>(m[0]) * m[1] * m[2], 3);
  for (int jb = 0; jb < n[b]; ++jb)
    for (int ja = 0; ja < n[a]; ++ja)
    {
      Eigen::MatrixXd line(n[dir], 3);
      std::array<int, 3> ijk;
      ijk[a] = ja;
      ijk[b] = jb;
      for (int i = 0; i < n[dir]; ++i)
      {
        ijk[dir] = i;
        line.row(i) = h.coefs.row(h.index(ijk[0], ijk[1], ijk[2]));
      }
      kv = h.basis[dir];
      const Eigen::MatrixXd q = insertKnot(kv, line, t);
      for (int i = 0; i < m[dir]; ++i)
      {
        ijk[dir] = i;
        out.row(ijk[0] + m[0] * (ijk[1] + m[1] * ijk[2])) = q.row(i);
      }
    }
  h.basis[dir] = kv;
  h.coefs = out;
}

BSplineSurface boundarySurface(const BSplineSolid& h, int side)
{
  const int dir = (side - 1) / 2;
  const bool upper = (side - 1) % 2 == 1;
  const int a = dir == 0 ? 1 : 0, b = dir == 2 ? 1 : 2;
  const auto n = h.sizes();
  BSplineSurface s;
  s.basis = { h.basis[a], h.basis[b] };
  s.coefs.resize(static_cast<Eigen::Index>(n[a]) * n[b], 3);
  std::array<int, 3> ijk;
  ijk[dir] = upper ? n[dir] - 1 : 0;
  for (int jb = 0; jb < n[b]; ++jb)
    for (int ja = 0; ja < n[a]; ++ja)
    {
      ijk[a] = ja;
      ijk[b] = jb;
      s.coefs.row(ja + n[a] * jb) = h.coefs.row(h.index(ijk[0], ijk[1], ijk[2]));
    }
  return s;
}

} // namespace pillow
