#include "fitting/PillowGrid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pillow
{

std::array<int, 4> defaultPillowGrid(const PillowPartitionResult& partition, int degree)
{
  Eigen::Index vertices = 0;
  for (const auto& b : partition.blocks)
    vertices += b.mesh.vertices.rows();
  return defaultPillowGrid(vertices, degree);
}

std::array<int, 3> singleSolidSizes(const std::array<int, 4>& grid)
{
  return { grid[0] + 2 * (grid[3] - 1), grid[1] + 2 * (grid[3] - 1), grid[2] + 2 * (grid[3] - 1) };
}

std::array<int, 4> defaultPillowGrid(Eigen::Index vertices, int degree)
{
  // Control points grow with the cube root of the data; the layer takes about half as many.
  const int core = std::clamp(static_cast<int>(std::lround(std::cbrt(double(vertices)) / 2.5)),
    std::max(degree + 1, 6), 14);
  const int layer = std::clamp(core / 2 + 1, degree + 1, 8);
  return { core, core, core, layer };
}

PillowTopology topologyOfSolids(const std::vector<BSplineSolid>& solids)
{
  if (solids.size() != static_cast<size_t>(kPillowBlocks))
    throw std::runtime_error("expected the 7 pillow solids, got " + std::to_string(solids.size()));
  const auto& core = solids[0].basis;
  PillowTopology topo;
  try
  {
    topo = buildPillowTopology({ core[0], core[1], core[2], solids[1].basis[2] });
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error(std::string("solids 0 and 1 do not fit the pillow layout: ") + e.what());
  }
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    const auto expected = blockKnots(topo, b);
    for (int d = 0; d < 3; ++d)
      if (solids[b].basis[d].degree != topo.degree || solids[b].basis[d].knots != expected[d].knots)
        throw std::runtime_error("solid " + std::to_string(b) + " does not fit the pillow layout of grid " +
          std::to_string(topo.grid[0]) + "," + std::to_string(topo.grid[1]) + "," +
          std::to_string(topo.grid[2]) + "," + std::to_string(topo.grid[3]) + " (its knot vectors differ)");
  }
  return topo;
}

} // namespace pillow
