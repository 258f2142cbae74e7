// Gauss–Legendre quadrature on [0, 1].
#pragma once

#include <vector>

namespace pillow
{

/// n-point Gauss–Legendre rule on [0, 1] (exact for polynomials of degree <= 2n-1):
/// nodes in increasing order and their weights (summing to 1). n >= 1.
struct GaussRule
{
  std::vector<double> nodes, weights;
};
GaussRule gaussLegendre(int n);

} // namespace pillow
