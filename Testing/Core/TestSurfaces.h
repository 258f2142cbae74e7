// Closed test surfaces with known counts, shared by the core and filter tests.
#pragma once

#include "mesh/TetMesh.h"

#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace pillow
{
namespace testsurfaces
{

inline TriMesh fromLists(const std::vector<Eigen::RowVector3d>& v, const std::vector<std::array<int, 3>>& f)
{
  TriMesh m;
  m.vertices.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i)
    m.vertices.row(static_cast<Eigen::Index>(i)) = v[i];
  m.triangles.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i)
    for (int c = 0; c < 3; ++c)
      m.triangles(static_cast<Eigen::Index>(i), c) = f[i][c];
  return m;
}

/// Unit icosphere (12 + 30 (4^l - 1) / 3 vertices, 20 4^l triangles, outward): the icosahedron with every triangle split into four `levels` times.
inline TriMesh icosphere(int levels)
{
  const double g = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::RowVector3d> v = { { -1, g, 0 }, { 1, g, 0 }, { -1, -g, 0 }, { 1, -g, 0 },
    { 0, -1, g }, { 0, 1, g }, { 0, -1, -g }, { 0, 1, -g }, { g, 0, -1 }, { g, 0, 1 },
    { -g, 0, -1 }, { -g, 0, 1 } };
  std::vector<std::array<int, 3>> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 },
    { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 },
    { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  for (int l = 0; l < levels; ++l)
  {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end())
        return it->second;
      v.push_back((v[a] + v[b]) / 2);
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& t : f)
    {
      const int a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
      next.push_back({ t[0], a, c });
      next.push_back({ t[1], b, a });
      next.push_back({ t[2], c, b });
      next.push_back({ a, b, c });
    }
    f = next;
  }
  for (auto& p : v)
    p.normalize();
  return fromLists(v, f);
}

/// Splits edge (a, b) at a + s (b − a) in both its triangles, keeping their orientation.
inline void splitEdge(TriMesh& m, int a, int b, double s)
{
  const int n = static_cast<int>(m.vertices.rows());
  m.vertices.conservativeResize(n + 1, 3);
  m.vertices.row(n) = m.vertices.row(a) + s * (m.vertices.row(b) - m.vertices.row(a));
  std::vector<std::array<int, 3>> tris;
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t)
  {
    std::array<int, 3> f = { m.triangles(t, 0), m.triangles(t, 1), m.triangles(t, 2) };
    int at = -1;
    for (int c = 0; c < 3; ++c)
      if ((f[c] == a && f[(c + 1) % 3] == b) || (f[c] == b && f[(c + 1) % 3] == a))
        at = c;
    if (at < 0)
    {
      tris.push_back(f);
      continue;
    }
    const int p = f[at], q = f[(at + 1) % 3], r = f[(at + 2) % 3];
    tris.push_back({ p, n, r });
    tris.push_back({ n, q, r });
  }
  m.triangles.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t t = 0; t < tris.size(); ++t)
    for (int c = 0; c < 3; ++c)
      m.triangles(static_cast<Eigen::Index>(t), c) = tris[t][c];
}

/// The icosphere of level 2 (320 triangles) with five edges of distinct triangles split at
/// 1e-4 of their length: ten needle triangles (330 in all), the same polyhedron.
inline TriMesh icosphereWithNeedles()
{
  const TriMesh sphere = icosphere(2);
  TriMesh needles = sphere;
  int made = 0;
  std::map<int, int> used;
  for (Eigen::Index t = 0; t < sphere.triangles.rows() && made < 5; t += 37)
  {
    const int a = sphere.triangles(t, 0), b = sphere.triangles(t, 1);
    if (used[a]++ || used[b]++)
      continue;
    splitEdge(needles, a, b, 1e-4);
    ++made;
  }
  return needles;
}

} // namespace testsurfaces
} // namespace pillow
