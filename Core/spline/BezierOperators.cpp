#include "spline/BezierOperators.h"

#include <algorithm>

namespace pillow
{

namespace
{
// Row k of the operator of span s: the blossom of the local piece at (lo^{p-k}, hi^k)
// (Ramshaw), evaluated by de Boor's algorithm with argument x_r on level r, applied to the
// unit coefficient vectors at once. It equals Borden's knot-insertion operator (both give the
// unique Bernstein form of the piece) and needs no global sweep, so each element stands alone.
Eigen::MatrixXd spanOperator(const KnotVector& kv, int s)
{
  const int p = kv.degree;
  const std::vector<double>& t = kv.knots;
  const double lo = t[s], hi = t[s + 1];
  Eigen::MatrixXd C(p + 1, p + 1);
  Eigen::MatrixXd d(p + 1, p + 1);
  for (int k = 0; k <= p; ++k)
  {
    d.setIdentity(); // row j: local coefficient j as a combination of the p+1 unknowns
    for (int r = 1; r <= p; ++r)
    {
      const double x = r <= p - k ? lo : hi;
      for (int j = p; j >= r; --j)
      {
        const double a = (x - t[s - p + j]) / (t[s + j + 1 - r] - t[s - p + j]);
        d.row(j) = (1.0 - a) * d.row(j - 1) + a * d.row(j);
      }
    }
    C.row(k) = d.row(p);
  }
  return C;
}
} // namespace

KnotExtraction bezierExtractionOperators(const KnotVector& kv)
{
  KnotExtraction out;
  out.degree = kv.degree;
  for (int s = kv.degree; s < kv.numBasis(); ++s)
    if (kv.knots[s + 1] > kv.knots[s])
    {
      out.span.push_back(s);
      out.C.push_back(spanOperator(kv, s));
    }
  return out;
}

Eigen::MatrixXd applyAlongDirection(const Eigen::MatrixXd& in, std::array<int, 3>& sizes, int dir,
  const Eigen::MatrixXd& T)
{
  // View the array as (lower, along, upper): lower = the contiguous block of the axes below dir.
  const int m = static_cast<int>(T.rows()), n = sizes[dir];
  const int lower = dir == 0 ? 1 : (dir == 1 ? sizes[0] : sizes[0] * sizes[1]);
  const int upper = dir == 2 ? 1 : (dir == 1 ? sizes[2] : sizes[1] * sizes[2]);
  const int nIn = lower * n * upper, nOut = lower * m * upper;
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(nOut, in.cols());
  // Raw loops, contiguous innermost: this runs for every element in the quality pass.
  for (Eigen::Index c = 0; c < in.cols(); ++c)
    for (int u = 0; u < upper; ++u)
    {
      const double* x = in.data() + c * nIn + u * lower * n;
      double* y = out.data() + c * nOut + u * lower * m;
      if (lower == 1) // along the contiguous axis: dot products
        for (int q = 0; q < m; ++q)
        {
          double sum = 0.0;
          for (int i = 0; i < n; ++i)
            sum += T(q, i) * x[i];
          y[q] = sum;
        }
      else
        for (int q = 0; q < m; ++q)
          for (int i = 0; i < n; ++i)
          {
            // B-spline tables are banded (p + 1 non-zeros a row: ScaledJacobianBarrier's
            // lattice): a zero adds nothing, and skipping it saves most of such a pass.
            const double t = T(q, i);
            if (t == 0)
              continue;
            for (int l = 0; l < lower; ++l)
              y[q * lower + l] += t * x[i * lower + l];
          }
    }
  sizes[dir] = m;
  return out;
}

SolidExtraction bezierExtractionOperators(const BSplineSolid& h)
{
  return { bezierExtractionOperators(h.basis[0]), bezierExtractionOperators(h.basis[1]),
    bezierExtractionOperators(h.basis[2]) };
}

BezierElement extractElement(const BSplineSolid& h, const SolidExtraction& ops,
  const std::array<int, 3>& element)
{
  const auto p = h.degrees();
  const int n0 = p[0] + 1, n1 = p[1] + 1, n2 = p[2] + 1;
  std::array<int, 3> first;
  BezierElement e;
  e.element = element;
  e.degree = p;
  for (int d = 0; d < 3; ++d)
  {
    const int s = ops[d].span[element[d]];
    first[d] = s - p[d];
    e.lo[d] = h.basis[d].knots[s];
    e.hi[d] = h.basis[d].knots[s + 1];
  }
  // (C2 ⊗ C1 ⊗ C0) applied one direction at a time: 3·(p+1)^4 multiply-adds per component.
  Eigen::MatrixXd local(n0 * n1 * n2, 3);
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i)
        local.row(i + n0 * (j + n1 * k)) =
          h.coefs.row(h.index(first[0] + i, first[1] + j, first[2] + k));
  std::array<int, 3> sizes = { n0, n1, n2 };
  for (int d = 0; d < 3; ++d)
    local = applyAlongDirection(local, sizes, d, ops[d].C[element[d]]);
  e.coefs = local;
  return e;
}

std::array<std::array<int, 2>, 3> elementsOfControlPoint(const SolidExtraction& ops,
  const std::array<int, 3>& ijk)
{
  std::array<std::array<int, 2>, 3> r;
  for (int d = 0; d < 3; ++d)
  {
    // Basis function i is active on the elements whose span s satisfies i <= s <= i + p.
    const std::vector<int>& sp = ops[d].span;
    const int i = ijk[d];
    r[d][0] = static_cast<int>(std::lower_bound(sp.begin(), sp.end(), i) - sp.begin());
    r[d][1] = static_cast<int>(std::upper_bound(sp.begin(), sp.end(), i + ops[d].degree) - sp.begin()) - 1;
  }
  return r;
}

} // namespace pillow
