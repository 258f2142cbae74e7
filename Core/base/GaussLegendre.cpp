#include "base/GaussLegendre.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace pillow
{

namespace
{
// P_n(x) and P_n'(x) by the three-term recurrence (x strictly inside (-1, 1)).
std::pair<double, double> legendre(int n, double x)
{
  double p0 = 1.0, p1 = x;
  for (int k = 2; k <= n; ++k)
  {
    const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  return { p1, n * (x * p1 - p0) / (x * x - 1.0) };
}
} // namespace

GaussRule gaussLegendre(int n)
{
  if (n < 1)
    throw std::invalid_argument("gaussLegendre: the number of points must be at least 1");
  GaussRule r;
  r.nodes.resize(n);
  r.weights.resize(n);
  const double pi = std::acos(-1.0);
  // Newton on P_n over [-1, 1] from Tricomi's initial guess; the roots are symmetric, so only
  // half are computed. Weights 2 / ((1 - x^2) P_n'(x)^2), halved for [0, 1].
  for (int i = 0; i < (n + 1) / 2; ++i)
  {
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    for (int it = 0; it < 100; ++it)
    {
      const auto [p, dp] = legendre(n, x);
      x -= p / dp;
      if (std::abs(p / dp) < 1e-16)
        break;
    }
    const double dp = legendre(n, x).second;
    const double w = 1.0 / ((1.0 - x * x) * dp * dp);
    r.nodes[i] = 0.5 * (1.0 - x);
    r.nodes[n - 1 - i] = 0.5 * (1.0 + x);
    r.weights[i] = r.weights[n - 1 - i] = w;
  }
  return r;
}

} // namespace pillow
