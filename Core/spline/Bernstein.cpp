#include "spline/Bernstein.h"

#include <algorithm>
#include <vector>

namespace pillow
{

namespace
{
int flat(const std::array<int, 3>& p, int a, int b, int c)
{
  return a + (p[0] + 1) * (b + (p[1] + 1) * c);
}

// de Casteljau on one row sequence, in place: returns the value; fills left/right if given.
void casteljau(Eigen::MatrixXd& q, double t, Eigen::MatrixXd* left, Eigen::MatrixXd* right)
{
  const int n = static_cast<int>(q.rows()) - 1;
  if (left)
    left->row(0) = q.row(0);
  if (right)
    right->row(n) = q.row(n);
  for (int r = 1; r <= n; ++r)
  {
    for (int i = 0; i + r <= n; ++i)
      q.row(i) = (1.0 - t) * q.row(i) + t * q.row(i + 1);
    if (left)
      left->row(r) = q.row(0);
    if (right)
      right->row(n - r) = q.row(n - r);
  }
}
} // namespace

Eigen::RowVectorXd evaluateBernstein3(const Eigen::MatrixXd& coefs, const std::array<int, 3>& p,
  const Eigen::Vector3d& s)
{
  const Eigen::Index dim = coefs.cols();
  Eigen::MatrixXd plane((p[1] + 1) * (p[2] + 1), dim);
  Eigen::MatrixXd line(p[0] + 1, dim);
  for (int c = 0; c <= p[2]; ++c)
    for (int b = 0; b <= p[1]; ++b)
    {
      for (int a = 0; a <= p[0]; ++a)
        line.row(a) = coefs.row(flat(p, a, b, c));
      casteljau(line, s[0], nullptr, nullptr);
      plane.row(b + (p[1] + 1) * c) = line.row(0);
    }
  Eigen::MatrixXd col(p[2] + 1, dim);
  Eigen::MatrixXd l2(p[1] + 1, dim);
  for (int c = 0; c <= p[2]; ++c)
  {
    for (int b = 0; b <= p[1]; ++b)
      l2.row(b) = plane.row(b + (p[1] + 1) * c);
    casteljau(l2, s[1], nullptr, nullptr);
    col.row(c) = l2.row(0);
  }
  casteljau(col, s[2], nullptr, nullptr);
  return col.row(0);
}

void subdivideBernstein3(const double* coefs, const std::array<int, 3>& p, int dir, double t, double* left,
  double* right, std::vector<double>& scratch)
{
  // casteljau's arithmetic on whole slabs: with the array viewed as (lower, along, upper), the
  // lines of one upper index are `lower` contiguous values per step along dir, so the inner
  // loop is contiguous (the certificate subdivides in its inner loop).
  const int n = p[dir];
  const int lower = dir == 0 ? 1 : (dir == 1 ? p[0] + 1 : (p[0] + 1) * (p[1] + 1));
  const int upper = (p[0] + 1) * (p[1] + 1) * (p[2] + 1) / (lower * (n + 1));
  // The copies are plain loops: along the first direction they are one value each, where a
  // library copy costs a call per value.
  auto copy = [lower](const double* from, double* to) {
    for (int m = 0; m < lower; ++m)
      to[m] = from[m];
  };
  std::vector<double>& q = scratch;
  q.resize(static_cast<size_t>(n + 1) * lower);
  for (int u = 0; u < upper; ++u)
  {
    const size_t base = static_cast<size_t>(u) * (n + 1) * lower;
    const double* in = coefs + base;
    double* l = left + base;
    double* r = right + base;
    std::copy(in, in + q.size(), q.begin());
    copy(q.data(), l);
    copy(q.data() + n * lower, r + n * lower);
    for (int k = 1; k <= n; ++k)
    {
      for (int i = 0; i + k <= n; ++i)
      {
        double* a = q.data() + i * lower;
        const double* b = a + lower;
        for (int m = 0; m < lower; ++m)
          a[m] = (1.0 - t) * a[m] + t * b[m];
      }
      copy(q.data(), l + k * lower);
      copy(q.data() + (n - k) * lower, r + (n - k) * lower);
    }
  }
}

Eigen::VectorXd multiplyBernstein3(const Eigen::VectorXd& a, const std::array<int, 3>& p,
  const Eigen::VectorXd& b, const std::array<int, 3>& q)
{
  // In the scaled basis C(n,i) t^i (1-t)^(n-i) a product is the plain convolution.
  auto binomials = [](const std::array<int, 3>& n) {
    std::array<std::vector<double>, 3> rows;
    for (int d = 0; d < 3; ++d)
    {
      rows[d].assign(n[d] + 1, 1.0);
      for (int k = 1; k <= n[d]; ++k)
        rows[d][k] = rows[d][k - 1] * (n[d] - k + 1) / k;
    }
    return rows;
  };
  const std::array<int, 3> n = { p[0] + q[0], p[1] + q[1], p[2] + q[2] };
  const auto bp = binomials(p), bq = binomials(q), bn = binomials(n);
  Eigen::VectorXd c = Eigen::VectorXd::Zero((n[0] + 1) * (n[1] + 1) * (n[2] + 1));
  for (int i2 = 0; i2 <= p[2]; ++i2)
    for (int i1 = 0; i1 <= p[1]; ++i1)
      for (int i0 = 0; i0 <= p[0]; ++i0)
      {
        const double ai = a[flat(p, i0, i1, i2)] * bp[0][i0] * bp[1][i1] * bp[2][i2];
        for (int j2 = 0; j2 <= q[2]; ++j2)
          for (int j1 = 0; j1 <= q[1]; ++j1)
          {
            double* row = c.data() + flat(n, i0, i1 + j1, i2 + j2);
            const double* bj = b.data() + flat(q, 0, j1, j2);
            const double w = ai * bq[1][j1] * bq[2][j2];
            for (int j0 = 0; j0 <= q[0]; ++j0)
              row[j0] += w * bq[0][j0] * bj[j0];
          }
      }
  for (int k2 = 0, k = 0; k2 <= n[2]; ++k2)
    for (int k1 = 0; k1 <= n[1]; ++k1)
      for (int k0 = 0; k0 <= n[0]; ++k0, ++k)
        c[k] /= bn[0][k0] * bn[1][k1] * bn[2][k2];
  return c;
}

std::array<double, 3> largestBernsteinDifferences(const double* x, const std::array<int, 3>& N, int order)
{
  // Along d the differences of one slab (fixed later indices) start at contiguous indices, all
  // but the last `order` layers of the slab, so each slab is one vectorized pass: this runs for
  // every piece of every certificate, in the validity checks' inner loops, where a scalar loop
  // would weigh on the whole solids stage.
  using Segment = Eigen::Map<const Eigen::ArrayXd>;
  std::array<double, 3> dmax{ 0, 0, 0 };
  const int total = (N[0] + 1) * (N[1] + 1) * (N[2] + 1);
  for (int d = 0; d < 3; ++d)
  {
    const int lower = d == 0 ? 1 : (d == 1 ? N[0] + 1 : (N[0] + 1) * (N[1] + 1));
    const int block = lower * (N[d] + 1), length = lower * (N[d] + 1 - order);
    if (length <= 0)
      continue;
    for (int base = 0; base < total; base += block)
    {
      const Segment x0(x + base, length), x1(x + base + lower, length);
      const double m = order == 2 ? (Segment(x + base + 2 * lower, length) - 2 * x1 + x0).abs().maxCoeff()
                                  : (x1 - x0).abs().maxCoeff();
      dmax[d] = std::max(dmax[d], m);
    }
  }
  return dmax;
}

std::pair<Eigen::MatrixXd, Eigen::MatrixXd> subdivideBernstein3(const Eigen::MatrixXd& coefs,
  const std::array<int, 3>& p, int dir, double t)
{
  Eigen::MatrixXd L(coefs.rows(), coefs.cols()), R(coefs.rows(), coefs.cols());
  std::vector<double> scratch;
  for (Eigen::Index col = 0; col < coefs.cols(); ++col)
    subdivideBernstein3(coefs.col(col).data(), p, dir, t, L.col(col).data(), R.col(col).data(), scratch);
  return { L, R };
}

} // namespace pillow
