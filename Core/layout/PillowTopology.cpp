#include "layout/PillowTopology.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace pillow
{

std::array<KnotVector, 3> blockKnots(const PillowTopology& topo, int block)
{
  const std::array<int, 3>& c = topo.axisClass[block];
  return { topo.knots[c[0]], topo.knots[c[1]], topo.knots[c[2]] };
}

namespace
{
using Key = std::array<long long, 3>;

Key keyOf(const Eigen::Vector3d& x)
{
  // Domain points of shared control points agree to rounding; 1e-9 separates distinct ones.
  return { std::llround(x[0] * 1e9), std::llround(x[1] * 1e9), std::llround(x[2] * 1e9) };
}

// Adds the entity unless one with the same control points exists already.
void addUnique(std::vector<PillowEntity>& list, std::map<std::vector<int>, int>& seen,
  PillowEntity e)
{
  std::vector<int> key = e.globalIds;
  std::sort(key.begin(), key.end());
  if (seen.emplace(key, static_cast<int>(list.size())).second)
    list.push_back(std::move(e));
}
} // namespace

std::array<KnotVector, 4> uniformPillowKnots(const std::array<int, 4>& grid, int degree)
{
  for (int g : grid)
    if (g < degree + 1 || degree < 1)
      throw std::invalid_argument("grid " + std::to_string(grid[0]) + "," +
        std::to_string(grid[1]) + "," + std::to_string(grid[2]) + "," + std::to_string(grid[3]) +
        " is too small for degree " + std::to_string(degree) + " (need at least degree+1 per direction)");
  std::array<KnotVector, 4> knots;
  for (int d = 0; d < 4; ++d)
    knots[d] = KnotVector::uniformClamped(degree, grid[d]);
  return knots;
}

PillowTopology buildPillowTopology(const std::array<int, 4>& grid, int degree)
{
  return buildPillowTopology(uniformPillowKnots(grid, degree));
}

PillowTopology buildPillowTopology(const std::array<KnotVector, 4>& knots)
{
  return buildTopology(pillowLayout(), std::vector<KnotVector>(knots.begin(), knots.end()));
}

PillowTopology buildTopology(const BlockLayout& layout, const std::vector<KnotVector>& knots)
{
  if (static_cast<int>(knots.size()) != layout.numClasses || knots.empty())
    throw std::invalid_argument("the layout has " + std::to_string(layout.numClasses) +
      " direction classes, given " + std::to_string(knots.size()) + " knot vectors");
  for (const KnotVector& kv : knots)
    if (!kv.isValidClamped() || kv.degree != knots[0].degree || kv.front() != 0.0 || kv.back() != 1.0)
      throw std::invalid_argument("pillow knot vectors must be clamped on [0,1] with one degree");
  PillowTopology t;
  t.degree = knots[0].degree;
  t.knots = knots;
  for (const KnotVector& kv : knots)
    t.grid.push_back(kv.numBasis());
  t.axisClass = layout.axisClass;
  const int blocks = layout.numBlocks();
  t.sizes.resize(blocks);
  t.globalId.resize(blocks);
  std::map<Key, int> ids;
  for (int b = 0; b < blocks; ++b)
  {
    for (int d = 0; d < 3; ++d)
      t.sizes[b][d] = t.grid[layout.axisClass[b][d]];
    const auto kv = blockKnots(t, b);
    const std::array<std::vector<double>, 3> g = { kv[0].greville(), kv[1].greville(),
      kv[2].greville() };
    const auto& n = t.sizes[b];
    t.globalId[b].resize(static_cast<size_t>(n[0]) * n[1] * n[2]);
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
        {
          const int local = i + n[0] * (j + n[1] * k);
          const Key key = keyOf(layout.toDomain(b, Eigen::Vector3d(g[0][i], g[1][j], g[2][k])));
          auto it = ids.emplace(key, t.numGlobal);
          if (it.second)
            ++t.numGlobal;
          t.globalId[b][local] = it.first->second;
        }
  }
  std::map<std::vector<int>, int> seenCurves, seenFaces;
  for (int b = 0; b < blocks; ++b)
  {
    const auto& n = t.sizes[b];
    auto entity = [&](std::array<int, 3> fixedAt) {
      PillowEntity e;
      e.block = b;
      e.fixedAt = fixedAt;
      for (int d = 0; d < 3; ++d)
        if (fixedAt[d] < 0)
          e.free.push_back(d);
      for (size_t f = 0; f < e.free.size(); ++f)
        e.sizes[f] = n[e.free[f]];
      std::array<int, 3> ijk;
      for (int d = 0; d < 3; ++d)
        ijk[d] = fixedAt[d] == 1 ? n[d] - 1 : 0;
      for (int s1 = 0; s1 < e.sizes[1]; ++s1)
        for (int s0 = 0; s0 < e.sizes[0]; ++s0)
        {
          ijk[e.free[0]] = s0;
          if (e.free.size() > 1)
            ijk[e.free[1]] = s1;
          e.globalIds.push_back(t.globalId[b][ijk[0] + n[0] * (ijk[1] + n[1] * ijk[2])]);
        }
      // Outer: the entity lies on a side of the block on the domain's boundary.
      for (int d = 0; d < 3; ++d)
        e.outer |= fixedAt[d] >= 0 && layout.outerSide[b][d][fixedAt[d]];
      return e;
    };
    for (int d = 0; d < 3; ++d)
      for (int s = 0; s < 2; ++s)
      {
        std::array<int, 3> f{ -1, -1, -1 };
        f[d] = s;
        addUnique(t.faces, seenFaces, entity(f));
      }
    for (int d = 0; d < 3; ++d)
      for (int s1 = 0; s1 < 2; ++s1)
        for (int s2 = 0; s2 < 2; ++s2)
        {
          std::array<int, 3> f{ -1, -1, -1 };
          f[(d + 1) % 3] = s1;
          f[(d + 2) % 3] = s2;
          addUnique(t.curves, seenCurves, entity(f));
        }
  }
  return t;
}

} // namespace pillow
