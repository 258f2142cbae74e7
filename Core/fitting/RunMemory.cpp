#include "fitting/RunMemory.h"

#include "base/AvailableMemory.h"
#include "fitting/PillowGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pillow
{

namespace
{

// The estimate's terms, from peak resident memory of runs of several sizes (Testing/
// MEASUREMENTS.md, memory estimate), rounded up: what pvbatch holds with the plugin loaded and
// a picture rendered, the mesh's share (the cube map's solves and the blocks), and per
// nonzero of the solids' normal equations, where a control point couples with (2p + 1)^3
// others (the Hessians, their factors, the fairness operator).
constexpr double baseBytes = 0.55e9;
constexpr double bytesPerTet = 600;
constexpr double bytesPerCoupling = 80;

std::string gigabytes(double bytes)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.1f GB", bytes / 1e9);
  return text;
}

std::array<int, 4> gridOf(const RunSize& size)
{
  const bool unset = std::all_of(size.grid.begin(), size.grid.end(), [](int g) { return g == 0; });
  return unset ? defaultPillowGrid(static_cast<Eigen::Index>(size.vertices), size.degree) : size.grid;
}

} // namespace

double runControlPoints(const RunSize& size)
{
  if (size.blocks == 0)
    return 0;
  const std::array<int, 4> g = gridOf(size);
  const double m = g[0], n = g[1], k = g[2], l = g[3];
  if (size.blocks == 1) // the single solid spans the core and two layers each way
  {
    const std::array<int, 3> s = singleSolidSizes(g);
    return double(s[0]) * s[1] * s[2];
  }
  const double pillow = m * n * k + 2 * l * (n * k + m * k + m * n);
  return pillow * std::max(1, size.blocks) / 7.0;
}

double runMemoryBytes(const RunSize& size)
{
  const double coupled = std::pow(2.0 * size.degree + 1, 3);
  return baseBytes + bytesPerTet * size.tets + bytesPerCoupling * coupled * runControlPoints(size);
}

std::string runMemoryShortfall(const RunSize& size, double available)
{
  const double need = runMemoryBytes(size);
  if (need <= available)
    return "";
  char sizes[160];
  const int used = std::snprintf(sizes, sizeof sizes, "%.0f tets, %.0f vertices", size.tets, size.vertices);
  if (size.blocks > 0 && used > 0 && used < int(sizeof sizes))
  {
    const std::array<int, 4> g = gridOf(size);
    std::snprintf(sizes + used, sizeof sizes - used, ", grid %d,%d,%d,%d of degree %d: %.0f control points", g[0], g[1],
      g[2], g[3], size.degree, runControlPoints(size));
  }
  return "too large for this machine: the run needs about " + gigabytes(need) + " of memory (" + sizes +
    "), " + gigabytes(available) + " are available";
}

std::string runMemoryShortfall(const RunSize& size)
{
  return runMemoryShortfall(size, availableMemoryBytes());
}

} // namespace pillow
