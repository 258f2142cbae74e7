#include "TriangleLabels.h"

#include <algorithm>
#include <array>
#include <map>

namespace pillow
{

std::vector<int> labelsByVertexPositions(const TriMesh& labelled, const std::vector<int>& labels,
  const TriMesh& target, int& matched)
{
  std::map<std::array<double, 3>, int> vertexAt;
  for (Eigen::Index v = 0; v < target.vertices.rows(); ++v)
    vertexAt[{ target.vertices(v, 0), target.vertices(v, 1), target.vertices(v, 2) }] = static_cast<int>(v);
  std::map<std::array<int, 3>, int> triangleOf;
  for (Eigen::Index t = 0; t < target.triangles.rows(); ++t)
  {
    std::array<int, 3> k = { target.triangles(t, 0), target.triangles(t, 1), target.triangles(t, 2) };
    std::sort(k.begin(), k.end());
    triangleOf[k] = static_cast<int>(t);
  }
  std::vector<int> out(static_cast<size_t>(target.triangles.rows()), -1);
  std::vector<char> taken(out.size(), 0);
  matched = 0;
  for (Eigen::Index t = 0; t < labelled.triangles.rows(); ++t)
  {
    std::array<int, 3> k;
    bool found = true;
    for (int c = 0; c < 3 && found; ++c)
    {
      const auto p = labelled.vertices.row(labelled.triangles(t, c));
      const auto it = vertexAt.find({ p[0], p[1], p[2] });
      found = it != vertexAt.end();
      k[c] = found ? it->second : -1;
    }
    std::sort(k.begin(), k.end());
    const auto it = found ? triangleOf.find(k) : triangleOf.end();
    if (it == triangleOf.end() || taken[it->second])
      continue;
    taken[it->second] = 1;
    out[it->second] = labels[t];
    ++matched;
  }
  return out;
}

} // namespace pillow
