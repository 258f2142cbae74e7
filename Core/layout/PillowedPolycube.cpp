#include "layout/PillowedPolycube.h"

#include "base/UnionFind.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace pillow
{

namespace
{
using Cell = std::array<int, 3>;

std::string cellName(const Cell& c)
{
  return "(" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) + ")";
}

// Per axis d, the outward sign (-1, +1) of the boundary squares across d that have vertex v as a
// corner, 0 where there are none. The four squares around v in the plane x_d = v_d each lie on
// the boundary when exactly one of the two cells beside them is in the polycube.
Cell boundarySides(const std::set<Cell>& cells, const Cell& v)
{
  Cell sides{ 0, 0, 0 };
  for (int d = 0; d < 3; ++d)
  {
    const int a = (d + 1) % 3, b = (d + 2) % 3;
    for (int da = -1; da <= 0; ++da)
      for (int db = -1; db <= 0; ++db)
      {
        Cell below = v, above = v;
        below[a] += da;
        below[b] += db;
        below[d] -= 1;
        above[a] += da;
        above[b] += db;
        const bool lo = cells.count(below) > 0, hi = cells.count(above) > 0;
        if (lo == hi)
          continue;
        const int sign = lo ? 1 : -1; // outward: towards the empty side
        if (sides[d] == -sign)
          throw std::invalid_argument("the polycube is not a manifold at vertex " + cellName(v) +
            ": its boundary faces both ways along axis " + std::to_string(d));
        sides[d] = sign;
      }
  }
  return sides;
}

// Per axis d, whether vertex v lies on a concave edge of the polycube perpendicular to d: an edge
// segment from v along another axis e with three of the four cells around it in the polycube.
// The copy then moves only half the offset along d, so the cores meeting at the edge keep a
// convex corner there (at the full offset their corner's two edges would be collinear).
std::array<bool, 3> onConcaveEdge(const std::set<Cell>& cells, const Cell& v)
{
  std::array<bool, 3> halve{ false, false, false };
  for (int e = 0; e < 3; ++e)
  {
    const int a = (e + 1) % 3, b = (e + 2) % 3;
    for (int de = -1; de <= 0; ++de)
    {
      int filled = 0;
      for (int da = -1; da <= 0; ++da)
        for (int db = -1; db <= 0; ++db)
        {
          Cell c = v;
          c[e] += de;
          c[a] += da;
          c[b] += db;
          filled += cells.count(c) > 0;
        }
      if (filled == 3)
        halve[a] = halve[b] = true;
    }
  }
  return halve;
}

Eigen::Vector3d trilinear(const std::array<Eigen::Vector3d, 8>& c, const Eigen::Vector3d& s)
{
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        x += (i ? s[0] : 1 - s[0]) * (j ? s[1] : 1 - s[1]) * (k ? s[2] : 1 - s[2]) * c[i + 2 * j + 4 * k];
  return x;
}

using PointKey = std::array<long long, 3>;

PointKey keyOf(const Eigen::Vector3d& x)
{
  return { std::llround(x[0] * 1e9), std::llround(x[1] * 1e9), std::llround(x[2] * 1e9) };
}

// Direction classes: a block edge along local axis d joins two corners; blocks with an edge
// between the same two domain points carry it along one class.
void directionClasses(PillowedPolycube& p)
{
  const int blocks = static_cast<int>(p.corners.size());
  UnionFind classes(3 * blocks);
  std::map<std::pair<PointKey, PointKey>, int> firstAxis; // edge -> 3 block + axis
  for (int b = 0; b < blocks; ++b)
    for (int d = 0; d < 3; ++d)
      for (int e = 0; e < 4; ++e)
      {
        const int s = (d + 1) % 3, t = (d + 2) % 3;
        std::array<int, 3> from{};
        from[s] = e & 1;
        from[t] = e >> 1;
        std::array<int, 3> to = from;
        to[d] = 1;
        PointKey a = keyOf(p.corners[b][from[0] + 2 * from[1] + 4 * from[2]]);
        PointKey c = keyOf(p.corners[b][to[0] + 2 * to[1] + 4 * to[2]]);
        if (c < a)
          std::swap(a, c);
        auto it = firstAxis.emplace(std::make_pair(a, c), 3 * b + d);
        classes.unite(it.first->second, 3 * b + d);
      }
  const std::vector<int> label = classes.labels(p.layout.numClasses); // first appearance: 3b + d
  p.layout.axisClass.assign(blocks, {});
  for (int b = 0; b < blocks; ++b)
    for (int d = 0; d < 3; ++d)
      p.layout.axisClass[b][d] = label[3 * b + d];
}
} // namespace

PillowedPolycube pillowPolycube(const PolycubeCells& cellList, double offset)
{
  if (cellList.empty())
    throw std::invalid_argument("the polycube has no cells");
  if (!(offset > 0 && offset < 0.5))
    throw std::invalid_argument("the pillow layer's offset must lie in (0, 1/2)");
  const std::set<Cell> cells(cellList.begin(), cellList.end());
  if (cells.size() != cellList.size())
    throw std::invalid_argument("the polycube lists a cell twice");

  std::map<Cell, Eigen::Vector3d> copies; // boundary vertex -> its inner copy
  auto inner = [&](const Cell& v) {
    auto it = copies.find(v);
    if (it == copies.end())
    {
      const Cell sides = boundarySides(cells, v);
      const std::array<bool, 3> halve = onConcaveEdge(cells, v);
      Eigen::Vector3d x(v[0], v[1], v[2]);
      for (int d = 0; d < 3; ++d)
        x[d] -= sides[d] * offset * (halve[d] ? 0.5 : 1.0);
      it = copies.emplace(v, x).first;
    }
    return it->second;
  };

  PillowedPolycube p;
  for (const Cell& c : cellList)
  {
    std::array<Eigen::Vector3d, 8> corners;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
          corners[i + 2 * j + 4 * k] = inner({ c[0] + i, c[1] + j, c[2] + k });
    p.corners.push_back(corners);
    p.layout.outerSide.push_back({});
  }
  p.cores = static_cast<int>(cellList.size());
  for (size_t cell = 0; cell < cellList.size(); ++cell)
    for (int side = 0; side < 6; ++side)
    {
      const Cell& c = cellList[cell];
      const int d = side / 2, up = side % 2;
      Cell beyond = c;
      beyond[d] += up ? 1 : -1;
      if (cells.count(beyond))
        continue;
      // Local (a, b) along the face axes (d+1, d+2) on a '-' face, (d+2, d+1) on a '+' face, so
      // (a, b, c) is right-handed with c pointing inward.
      const int a = up ? (d + 2) % 3 : (d + 1) % 3, b = up ? (d + 1) % 3 : (d + 2) % 3;
      std::array<Eigen::Vector3d, 8> corners;
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
        {
          Cell v = c;
          v[d] += up;
          v[a] += i;
          v[b] += j;
          corners[i + 2 * j] = Eigen::Vector3d(v[0], v[1], v[2]);
          corners[i + 2 * j + 4] = inner(v);
        }
      p.corners.push_back(corners);
      std::array<std::array<bool, 2>, 3> outer{};
      outer[2][0] = true;
      p.layout.outerSide.push_back(outer);
      p.frustumOf.push_back({ static_cast<int>(cell), side });
    }
  directionClasses(p);
  p.layout.toDomain = [corners = p.corners](int block, const Eigen::Vector3d& s) {
    return trilinear(corners[block], s);
  };
  return p;
}

} // namespace pillow
