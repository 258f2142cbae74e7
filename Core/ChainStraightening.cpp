#include "ChainStraightening.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <set>
#include <stdexcept>

namespace pillow
{

namespace
{
// The two patches along cube edge e: the faces of the other two axes through its corners.
std::array<int, 2> edgePatches(int e)
{
  const auto edge = cubeEdgeCorners()[e];
  const int along = (edge[0] ^ edge[1]) == 1 ? 0 : ((edge[0] ^ edge[1]) == 2 ? 1 : 2);
  std::array<int, 2> patches{};
  int n = 0;
  for (int axis = 0; axis < 3; ++axis)
    if (axis != along)
      patches[n++] = 2 * axis + ((edge[0] >> axis) & 1);
  return patches;
}

int opposite(int patch) { return patch ^ 1; }

// Shortest edge path from a to b whose inner vertices lie inside the region (all their
// triangles in it). Empty if there is none. Ties go to the lower vertex id (deterministic).
std::vector<int> shortestInnerPath(const TriMesh& surface, const SurfaceTopology& topo,
  const std::vector<char>& inside, int a, int b)
{
  const int nv = static_cast<int>(surface.vertices.rows());
  std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
  std::vector<int> from(nv, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[a] = 0;
  queue.push({ 0.0, a });
  while (!queue.empty())
  {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u] || u == b)
      continue;
    for (const int* w = topo.vertexNeighbors.begin(u); w != topo.vertexNeighbors.end(u); ++w)
    {
      if (*w != b && !inside[*w])
        continue;
      const double nd = d + (surface.vertices.row(*w) - surface.vertices.row(u)).norm();
      if (nd < dist[*w])
      {
        dist[*w] = nd;
        from[*w] = u;
        queue.push({ nd, *w });
      }
    }
  }
  std::vector<int> path;
  if (from[b] < 0)
    return path;
  for (int v = b; v != -1; v = from[v])
    path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

// Relabels the triangles of patches p and q on either side of the path, the side along the
// patch opposite q becoming p. False if the path does not cut the two patches into two such
// sides.
bool relabelAlong(const TriMesh& surface, const SurfaceTopology& topo, const std::vector<int>& path,
  int p, int q, std::vector<int>& labels)
{
  std::set<std::pair<int, int>> cut;
  for (size_t i = 1; i < path.size(); ++i)
    cut.insert({ std::min(path[i - 1], path[i]), std::max(path[i - 1], path[i]) });
  const int nt = static_cast<int>(labels.size());
  std::vector<int> side(nt, -1);
  std::vector<int> sideLabel;
  for (int seed = 0; seed < nt; ++seed)
  {
    if (side[seed] >= 0 || (labels[seed] != p && labels[seed] != q))
      continue;
    const int id = static_cast<int>(sideLabel.size());
    bool alongP = false, alongQ = false; // touches the patch opposite q (p's side) / opposite p
    std::vector<int> stack{ seed };
    side[seed] = id;
    while (!stack.empty())
    {
      const int t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const int u = surface.triangles(t, k), w = surface.triangles(t, (k + 1) % 3);
        const int n = topo.across(t, k);
        alongP = alongP || labels[n] == opposite(q);
        alongQ = alongQ || labels[n] == opposite(p);
        if ((labels[n] != p && labels[n] != q) || side[n] >= 0 || cut.count({ std::min(u, w), std::max(u, w) }))
          continue;
        side[n] = id;
        stack.push_back(n);
      }
    }
    if (alongP == alongQ)
      return false;
    sideLabel.push_back(alongP ? p : q);
  }
  if (sideLabel.size() != 2 || sideLabel[0] == sideLabel[1])
    return false;
  for (int t = 0; t < nt; ++t)
    if (side[t] >= 0)
      labels[t] = sideLabel[side[t]];
  return true;
}
} // namespace

CubeSegmentation straightenChains(const TriMesh& surface, const SurfaceTopology& topo,
  const CubeSegmentation& segmentation, int passes)
{
  CubeSegmentation seg = segmentation;
  const int nv = static_cast<int>(surface.vertices.rows());
  for (int pass = 0; pass < passes; ++pass)
    for (int e = 0; e < 12; ++e)
    {
      const auto [p, q] = edgePatches(e);
      std::vector<char> inside(nv, 1);
      for (long t = 0; t < surface.triangles.rows(); ++t)
        if (seg.patchOfTriangle[t] != p && seg.patchOfTriangle[t] != q)
          for (int k = 0; k < 3; ++k)
            inside[surface.triangles(t, k)] = 0;
      const auto edge = cubeEdgeCorners()[e];
      const std::vector<int> path =
        shortestInnerPath(surface, topo, inside, seg.cornerVertex[edge[0]], seg.cornerVertex[edge[1]]);
      if (path.empty() || path == seg.edgeChain[e])
        continue;
      std::vector<int> labels = seg.patchOfTriangle;
      if (!relabelAlong(surface, topo, path, p, q, labels))
        continue;
      try
      {
        CubeSegmentation next = segmentationFromLabels(surface, labels);
        next.method = seg.method;
        seg = next;
      }
      catch (const std::runtime_error&)
      {
        // the straightened chain would break the cube layout: keep the chain as it was
      }
    }
  return seg;
}

} // namespace pillow
