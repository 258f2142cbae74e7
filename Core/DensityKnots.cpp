#include "DensityKnots.h"

#include <algorithm>
#include <stdexcept>

namespace pillow
{

KnotVector densityKnots(std::vector<double> samples, int nCoefs, int degree, double uniformShare)
{
  if (!(uniformShare > 0.0 && uniformShare <= 1.0))
    throw std::invalid_argument("the knots' uniform share must lie in (0,1]");
  const int spans = nCoefs - degree;
  if (samples.empty() || uniformShare == 1.0 || spans < 2)
    return KnotVector::uniformClamped(degree, nCoefs);
  // Each sample is a box of one uniform span's width centred on it, so a cluster narrower than
  // a span still gets spans of a bounded width (at most about spans times thinner than uniform),
  // and the mass function is continuous and strictly increasing: the knots are distinct.
  // Boxes reaching past an end are folded back (mirror samples), so evenly spread data give
  // uniform knots rather than wider end spans.
  const double h = 1.0 / spans;
  const size_t count = samples.size();
  for (size_t i = 0; i < count; ++i)
  {
    if (samples[i] < 0.5 * h)
      samples.push_back(-samples[i]);
    if (samples[i] > 1.0 - 0.5 * h)
      samples.push_back(2.0 - samples[i]);
  }
  std::sort(samples.begin(), samples.end());
  const double n = static_cast<double>(count);
  auto dataMass = [&](double x) {
    // Σ_i clamp((x - s_i)/h + 1/2, 0, 1): samples left of x - h/2 count whole, those within h/2 in part.
    const auto lo = std::lower_bound(samples.begin(), samples.end(), x - 0.5 * h);
    const auto hi = std::upper_bound(lo, samples.end(), x + 0.5 * h);
    double m = static_cast<double>(lo - samples.begin());
    for (auto it = lo; it != hi; ++it)
      m += (x - *it) / h + 0.5;
    return m / n;
  };
  const double m0 = dataMass(0.0), m1 = dataMass(1.0);
  auto mass = [&](double x) {
    return uniformShare * x + (1.0 - uniformShare) * (dataMass(x) - m0) / (m1 - m0);
  };
  std::vector<double> interior;
  double left = 0.0;
  for (int j = 1; j < spans; ++j)
  {
    const double target = static_cast<double>(j) / spans;
    double a = left, b = 1.0;
    for (int it = 0; it < 60; ++it)
    {
      const double c = 0.5 * (a + b);
      (mass(c) < target ? a : b) = c;
    }
    interior.push_back(0.5 * (a + b));
    left = interior.back();
  }
  return KnotVector::clamped(degree, interior);
}

std::array<KnotVector, 3> densityAxisKnots(const PillowPartitionResult& partition,
  const std::array<int, 4>& grid, int degree, double uniformShare)
{
  std::array<std::vector<double>, 3> samples;
  for (int b = 1; b < kPillowBlocks; ++b)
  {
    const auto ax = frustumFaceAxes(b);
    const Eigen::MatrixX3d& s = partition.blocks[b].blockCoords;
    for (Eigen::Index v = 0; v < s.rows(); ++v)
    {
      const bool onOuterFace = s(v, 2) == 0.0;
      const bool onFaceEdge = s(v, 0) <= 0.0 || s(v, 0) >= 1.0 || s(v, 1) <= 0.0 || s(v, 1) >= 1.0;
      if (onOuterFace && !onFaceEdge)
        for (int l = 0; l < 2; ++l)
          samples[ax[l]].push_back(s(v, l));
    }
  }
  std::array<KnotVector, 3> knots;
  for (int a = 0; a < 3; ++a)
    knots[a] = densityKnots(std::move(samples[a]), grid[a], degree, uniformShare);
  return knots;
}

} // namespace pillow
