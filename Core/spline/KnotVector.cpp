#include "spline/KnotVector.h"

#include <algorithm>
#include <cmath>

namespace pillow
{

int KnotVector::findSpan(double t) const
{
  const int n = numBasis();
  if (t >= knots[n])
  {
    int s = n - 1;
    while (s > degree && knots[s] == knots[s + 1])
      --s;
    return s;
  }
  if (t <= knots[degree])
    return degree;
  // Largest s with knots[s] <= t < knots[s+1].
  auto it = std::upper_bound(knots.begin() + degree, knots.begin() + n + 1, t);
  return static_cast<int>(it - knots.begin()) - 1;
}

Eigen::MatrixXd KnotVector::basisDerivs(int span, double t, int nDerivs) const
{
  const int p = degree;
  Eigen::MatrixXd ndu(p + 1, p + 1), a(2, p + 1), ders = Eigen::MatrixXd::Zero(nDerivs + 1, p + 1);
  std::vector<double> left(p + 1), right(p + 1);
  ndu(0, 0) = 1.0;
  for (int j = 1; j <= p; ++j)
  {
    left[j] = t - knots[span + 1 - j];
    right[j] = knots[span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r)
    {
      ndu(j, r) = right[r + 1] + left[j - r]; // lower triangle: knot differences
      const double temp = ndu(r, j - 1) / ndu(j, r);
      ndu(r, j) = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu(j, j) = saved;
  }
  for (int j = 0; j <= p; ++j)
    ders(0, j) = ndu(j, p);
  const int nd = std::min(nDerivs, p);
  for (int r = 0; r <= p; ++r)
  {
    int s1 = 0, s2 = 1;
    a(0, 0) = 1.0;
    for (int k = 1; k <= nd; ++k)
    {
      double d = 0.0;
      const int rk = r - k, pk = p - k;
      if (r >= k)
      {
        a(s2, 0) = a(s1, 0) / ndu(pk + 1, rk);
        d = a(s2, 0) * ndu(rk, pk);
      }
      const int j1 = (rk >= -1) ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j)
      {
        a(s2, j) = (a(s1, j) - a(s1, j - 1)) / ndu(pk + 1, rk + j);
        d += a(s2, j) * ndu(rk + j, pk);
      }
      if (r <= pk)
      {
        a(s2, k) = -a(s1, k - 1) / ndu(pk + 1, r);
        d += a(s2, k) * ndu(r, pk);
      }
      ders(k, r) = d;
      std::swap(s1, s2);
    }
  }
  double f = p;
  for (int k = 1; k <= nd; ++k)
  {
    ders.row(k) *= f;
    f *= (p - k);
  }
  return ders;
}

std::vector<double> KnotVector::greville() const
{
  std::vector<double> g(numBasis());
  for (int i = 0; i < numBasis(); ++i)
  {
    double s = 0.0;
    for (int k = 1; k <= degree; ++k)
      s += knots[i + k];
    g[i] = degree > 0 ? s / degree : 0.5 * (knots[i] + knots[i + 1]);
  }
  return g;
}

std::vector<double> KnotVector::breaks() const
{
  std::vector<double> b;
  for (int i = degree; i <= numBasis(); ++i)
    if (b.empty() || knots[i] > b.back())
      b.push_back(knots[i]);
  return b;
}

int KnotVector::multiplicity(double t) const
{
  return static_cast<int>(std::count(knots.begin(), knots.end(), t));
}

bool KnotVector::isValidClamped() const
{
  if (degree < 1 || numBasis() < degree + 1)
    return false;
  for (double k : knots)
    if (!std::isfinite(k))
      return false;
  for (size_t i = 1; i < knots.size(); ++i)
    if (knots[i] < knots[i - 1])
      return false;
  if (!(back() > front()))
    return false;
  for (int i = 0; i <= degree; ++i)
    if (knots[i] != knots[0] || knots[knots.size() - 1 - i] != knots.back())
      return false;
  for (size_t i = degree + 1; i + degree + 1 < knots.size(); ++i)
    if (multiplicity(knots[i]) > degree)
      return false;
  return true;
}

KnotVector KnotVector::uniformClamped(int degree, int nCoefs)
{
  const int nSpans = nCoefs - degree;
  std::vector<double> interior;
  for (int i = 1; i < nSpans; ++i)
    interior.push_back(static_cast<double>(i) / nSpans);
  return clamped(degree, interior);
}

KnotVector KnotVector::clamped(int degree, const std::vector<double>& interior)
{
  KnotVector kv;
  kv.degree = degree;
  kv.knots.assign(degree + 1, 0.0);
  kv.knots.insert(kv.knots.end(), interior.begin(), interior.end());
  kv.knots.insert(kv.knots.end(), degree + 1, 1.0);
  return kv;
}

Eigen::MatrixXd insertKnot(KnotVector& kv, const Eigen::MatrixXd& P, double t)
{
  const int p = kv.degree;
  const int k = kv.findSpan(t);
  const int n = kv.numBasis();
  Eigen::MatrixXd Q(n + 1, P.cols());
  for (int i = 0; i <= k - p; ++i)
    Q.row(i) = P.row(i);
  for (int i = k; i < n; ++i)
    Q.row(i + 1) = P.row(i);
  for (int i = k - p + 1; i <= k; ++i)
  {
    const double a = (t - kv.knots[i]) / (kv.knots[i + p] - kv.knots[i]);
    Q.row(i) = a * P.row(i) + (1.0 - a) * P.row(i - 1);
  }
  kv.knots.insert(kv.knots.begin() + k + 1, t);
  return Q;
}

} // namespace pillow
