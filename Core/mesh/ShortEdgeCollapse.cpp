#include "mesh/ShortEdgeCollapse.h"

#include <algorithm>
#include <tuple>

namespace pillow
{

namespace
{
Eigen::Vector3d normalOf(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  return (b - a).cross(c - a);
}

struct Collapser
{
  TriMesh& s;
  std::vector<std::vector<int>> around; // vertex -> live triangles
  std::vector<char> deadTriangle, deadVertex;

  explicit Collapser(TriMesh& surface)
    : s(surface)
    , around(surface.vertices.rows())
    , deadTriangle(surface.triangles.rows(), 0)
    , deadVertex(surface.vertices.rows(), 0)
  {
    for (int t = 0; t < s.triangles.rows(); ++t)
      for (int c = 0; c < 3; ++c)
        around[s.triangles(t, c)].push_back(t);
  }

  std::vector<int> neighbours(int v) const
  {
    std::vector<int> n;
    for (int t : around[v])
      for (int c = 0; c < 3; ++c)
        if (s.triangles(t, c) != v)
          n.push_back(s.triangles(t, c));
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
    return n;
  }

  // The link condition: a and b share exactly the two vertices opposite their edge, and those
  // keep three neighbours or more; every triangle that moves keeps its side.
  bool canCollapse(int a, int b, const Eigen::Vector3d& m) const
  {
    const std::vector<int> na = neighbours(a), nb = neighbours(b);
    std::vector<int> common;
    std::set_intersection(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(common));
    if (common.size() != 2 || na.size() + nb.size() - 2 - 2 < 3)
      return false;
    for (int c : common)
      if (neighbours(c).size() <= 3)
        return false;
    for (int v : { a, b })
      for (int t : around[v])
      {
        std::array<Eigen::Vector3d, 3> p;
        bool both = false;
        for (int c = 0; c < 3; ++c)
        {
          const int w = s.triangles(t, c);
          both |= w == (v == a ? b : a);
          p[c] = s.vertices.row(w).transpose();
        }
        if (both)
          continue; // one of the two triangles that vanish
        const Eigen::Vector3d before = normalOf(p[0], p[1], p[2]);
        for (int c = 0; c < 3; ++c)
          if (s.triangles(t, c) == v)
            p[c] = m;
        const Eigen::Vector3d after = normalOf(p[0], p[1], p[2]);
        if (!(before.dot(after) > 0.5 * before.norm() * after.norm()))
          return false;
      }
    return true;
  }

  void collapse(int a, int b, const Eigen::Vector3d& m)
  {
    s.vertices.row(a) = m.transpose();
    std::vector<int> merged;
    for (int v : { a, b })
      for (int t : around[v])
      {
        bool hasA = false, hasB = false;
        for (int c = 0; c < 3; ++c)
        {
          hasA |= s.triangles(t, c) == a;
          hasB |= s.triangles(t, c) == b;
        }
        if (hasA && hasB)
        {
          if (!deadTriangle[t])
            for (int c = 0; c < 3; ++c)
            {
              auto& list = around[s.triangles(t, c)];
              if (s.triangles(t, c) != a && s.triangles(t, c) != b)
                list.erase(std::remove(list.begin(), list.end(), t), list.end());
            }
          deadTriangle[t] = 1;
          continue;
        }
        for (int c = 0; c < 3; ++c)
          if (s.triangles(t, c) == b)
            s.triangles(t, c) = a;
        merged.push_back(t);
      }
    std::sort(merged.begin(), merged.end());
    merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
    around[a] = merged;
    around[b].clear();
    deadVertex[b] = 1;
  }
};
} // namespace

int collapseShortEdges(TriMesh& surface, double minLength, std::vector<int>* keptTriangles)
{
  Collapser k(surface);
  int collapses = 0;
  for (bool changed = true; changed;)
  {
    changed = false;
    // Short edges of the live triangles, shortest first (ties by vertex ids: deterministic).
    std::vector<std::tuple<double, int, int>> edges;
    for (int t = 0; t < surface.triangles.rows(); ++t)
      if (!k.deadTriangle[t])
        for (int c = 0; c < 3; ++c)
        {
          const int a = surface.triangles(t, c), b = surface.triangles(t, (c + 1) % 3);
          const double l = (surface.vertices.row(a) - surface.vertices.row(b)).norm();
          if (l < minLength && a < b)
            edges.emplace_back(l, a, b);
        }
    std::sort(edges.begin(), edges.end());
    std::vector<char> touched(surface.vertices.rows(), 0);
    for (const auto& [l, a, b] : edges)
    {
      if (touched[a] || touched[b] || k.deadVertex[a] || k.deadVertex[b])
        continue; // its neighbourhood changed: the next pass sees it again
      const Eigen::Vector3d m = 0.5 * (surface.vertices.row(a) + surface.vertices.row(b)).transpose();
      if (!k.canCollapse(a, b, m))
        continue;
      for (int v : k.neighbours(a))
        touched[v] = 1;
      for (int v : k.neighbours(b))
        touched[v] = 1;
      touched[a] = touched[b] = 1;
      k.collapse(a, b, m);
      ++collapses;
      changed = true;
    }
  }
  // Compact, in the input's order (without collapses: the same surface).
  std::vector<int> newId(surface.vertices.rows(), -1);
  int nv = 0;
  for (int v = 0; v < surface.vertices.rows(); ++v)
    if (!k.deadVertex[v])
      newId[v] = nv++;
  TriMesh out;
  out.vertices.resize(nv, 3);
  for (int v = 0; v < surface.vertices.rows(); ++v)
    if (newId[v] >= 0)
      out.vertices.row(newId[v]) = surface.vertices.row(v);
  std::vector<int> kept;
  for (int t = 0; t < surface.triangles.rows(); ++t)
    if (!k.deadTriangle[t])
      kept.push_back(t);
  out.triangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (size_t i = 0; i < kept.size(); ++i)
    for (int c = 0; c < 3; ++c)
      out.triangles(static_cast<Eigen::Index>(i), c) = newId[surface.triangles(kept[i], c)];
  surface = std::move(out);
  if (keptTriangles)
    *keptTriangles = std::move(kept);
  return collapses;
}

} // namespace pillow
