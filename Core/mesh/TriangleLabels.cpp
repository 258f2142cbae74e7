#include "mesh/TriangleLabels.h"

#include <algorithm>
#include <array>
#include <map>

namespace pillow
{

CarriedLabels labelsByVertexPositions(const TriMesh& labelled, const std::vector<int>& labels,
  const TriMesh& target)
{
  // Vertices at one position are one (an .obj splits them at texture seams): the first's id.
  std::map<std::array<double, 3>, int> vertexAt;
  std::vector<int> canonical(static_cast<size_t>(target.vertices.rows()));
  for (Eigen::Index v = 0; v < target.vertices.rows(); ++v)
    canonical[v] = vertexAt.emplace(std::array<double, 3>{ target.vertices(v, 0), target.vertices(v, 1),
      target.vertices(v, 2) }, static_cast<int>(v)).first->second;
  std::map<std::array<int, 3>, int> triangleOf;
  for (Eigen::Index t = 0; t < target.triangles.rows(); ++t)
  {
    std::array<int, 3> k = { canonical[target.triangles(t, 0)], canonical[target.triangles(t, 1)],
      canonical[target.triangles(t, 2)] };
    std::sort(k.begin(), k.end());
    triangleOf.emplace(k, static_cast<int>(t));
  }
  CarriedLabels out;
  out.labels.assign(static_cast<size_t>(target.triangles.rows()), -1);
  std::vector<char> taken(out.labels.size(), 0);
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
    out.labels[it->second] = labels[t];
    ++out.matched;
  }
  out.oneToOne = out.matched == target.triangles.rows() && out.matched == labelled.triangles.rows();
  return out;
}

} // namespace pillow
