#include "mesh/SurfaceTopology.h"

#include "base/UnionFind.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace pillow
{

namespace
{

// Rows of a relation given as (row, item) pairs; items of a row kept in ascending order.
CompressedRows compress(int rows, std::vector<std::array<int, 2>> pairs)
{
  std::sort(pairs.begin(), pairs.end());
  CompressedRows c;
  c.start.assign(rows + 1, 0);
  c.items.reserve(pairs.size());
  for (const auto& p : pairs)
  {
    ++c.start[p[0] + 1];
    c.items.push_back(p[1]);
  }
  for (int i = 0; i < rows; ++i)
    c.start[i + 1] += c.start[i];
  return c;
}

} // namespace

SurfaceTopology surfaceTopology(const TriMesh& surface)
{
  const int nt = static_cast<int>(surface.triangles.rows());
  const int nv = static_cast<int>(surface.vertices.rows());
  struct HalfEdge
  {
    int lo, hi, t, k;
  };
  std::vector<HalfEdge> half;
  half.reserve(3 * static_cast<size_t>(nt));
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k)
    {
      const int a = surface.triangles(t, k), b = surface.triangles(t, (k + 1) % 3);
      half.push_back({ std::min(a, b), std::max(a, b), t, k });
    }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : (x.hi != y.hi ? x.hi < y.hi : x.t < y.t);
  });

  SurfaceTopology topo;
  topo.across.setConstant(nt, 3, -1);
  std::vector<std::array<int, 2>> neighborPairs;
  neighborPairs.reserve(half.size());
  for (size_t i = 0; i < half.size();)
  {
    size_t j = i + 1;
    while (j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi)
      ++j;
    const std::string edge = "(" + std::to_string(half[i].lo) + ", " + std::to_string(half[i].hi) + ")";
    if (j - i != 2)
      throw std::runtime_error("surface edge " + edge + " is used by " + std::to_string(j - i) +
        " triangles (expected 2: closed and manifold)");
    const HalfEdge& x = half[i];
    const HalfEdge& y = half[i + 1];
    if (surface.triangles(x.t, x.k) == surface.triangles(y.t, y.k))
      throw std::runtime_error("surface edge " + edge +
        " runs the same way in both its triangles (inconsistent orientation)");
    topo.across(x.t, x.k) = y.t;
    topo.across(y.t, y.k) = x.t;
    neighborPairs.push_back({ x.lo, x.hi });
    neighborPairs.push_back({ x.hi, x.lo });
    i = j;
  }

  std::vector<std::array<int, 2>> triPairs;
  triPairs.reserve(3 * static_cast<size_t>(nt));
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k)
      triPairs.push_back({ surface.triangles(t, k), t });
  topo.vertexTriangles = compress(nv, std::move(triPairs));
  topo.vertexNeighbors = compress(nv, std::move(neighborPairs));
  return topo;
}

std::vector<int> labelComponents(const SurfaceTopology& topo, const std::vector<int>& labels, int& count)
{
  const int nt = static_cast<int>(labels.size());
  UnionFind uf(nt);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k)
      if (labels[topo.across(t, k)] == labels[t])
        uf.unite(t, topo.across(t, k));
  return uf.labels(count);
}

int localIndex(const TriMesh& surface, int t, int v)
{
  for (int k = 0; k < 3; ++k)
    if (surface.triangles(t, k) == v)
      return k;
  return -1;
}

} // namespace pillow
