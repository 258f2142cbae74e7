#include "segmentation/ChainStraightening.h"

#include "segmentation/SegmentationFromLabels.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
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
    if (u == b)
      break;
    if (d > dist[u])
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

// Vertices all of whose triangles carry label p or q.
std::vector<char> innerVertices(const TriMesh& surface, const std::vector<int>& labels, int p, int q)
{
  std::vector<char> inside(surface.vertices.rows(), 1);
  for (long t = 0; t < surface.triangles.rows(); ++t)
    if (labels[t] != p && labels[t] != q)
      for (int k = 0; k < 3; ++k)
        inside[surface.triangles(t, k)] = 0;
  return inside;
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

// The chain of cube edge e read from corner c.
std::vector<int> chainFrom(const CubeSegmentation& seg, int e, int c)
{
  std::vector<int> chain = seg.edgeChain[e];
  if (cubeEdgeCorners()[e][0] != c)
    std::reverse(chain.begin(), chain.end());
  return chain;
}

// Index of the first chain vertex at least arc length s from the chain's start.
size_t vertexAtLength(const TriMesh& surface, const std::vector<int>& chain, double s)
{
  double l = 0;
  for (size_t i = 1; i < chain.size(); ++i)
  {
    l += (surface.vertices.row(chain[i]) - surface.vertices.row(chain[i - 1])).norm();
    if (l >= s)
      return i;
  }
  return chain.size() - 1;
}

double chainLength(const TriMesh& surface, const std::vector<int>& chain)
{
  double l = 0;
  for (size_t i = 1; i < chain.size(); ++i)
    l += (surface.vertices.row(chain[i]) - surface.vertices.row(chain[i - 1])).norm();
  return l;
}

// Normal of the surface around vertex v: the angle-weighted normals of the vertices within
// distance r of it (reached over edges, so the far side of a thin part does not count).
// Angle weights make it independent of how flat parts are triangulated.
Eigen::Vector3d normalNear(const TriMesh& surface, const SurfaceTopology& topo, int v, double r)
{
  const Eigen::Vector3d centre = surface.vertices.row(v);
  std::vector<int> stack{ v };
  std::set<int> seen{ v };
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  while (!stack.empty())
  {
    const int u = stack.back();
    stack.pop_back();
    for (const int* t = topo.vertexTriangles.begin(u); t != topo.vertexTriangles.end(u); ++t)
    {
      const int k = localIndex(surface, *t, u);
      const Eigen::Vector3d p = surface.vertices.row(u);
      const Eigen::Vector3d a = surface.vertices.row(surface.triangles(*t, (k + 1) % 3)).transpose() - p;
      const Eigen::Vector3d b = surface.vertices.row(surface.triangles(*t, (k + 2) % 3)).transpose() - p;
      const Eigen::Vector3d normal = a.cross(b);
      n += std::atan2(normal.norm(), a.dot(b)) * normal.normalized();
    }
    for (const int* w = topo.vertexNeighbors.begin(u); w != topo.vertexNeighbors.end(u); ++w)
      if ((surface.vertices.row(*w).transpose() - centre).norm() <= r && seen.insert(*w).second)
        stack.push_back(*w);
  }
  return n.normalized();
}

// The three cube edges at corner c.
std::array<int, 3> edgesAt(int c)
{
  std::array<int, 3> edges{};
  int n = 0;
  for (int e = 0; e < 12; ++e)
    if (cubeEdgeCorners()[e][0] == c || cubeEdgeCorners()[e][1] == c)
      edges[n++] = e;
  return edges;
}

int otherCorner(int e, int c) { return cubeEdgeCorners()[e][0] == c ? cubeEdgeCorners()[e][1] : cubeEdgeCorners()[e][0]; }

// Corner c moved to vertex to on one of its curves: the two curves of patch wide are traced
// again from there as shortest paths inside wide and their other patch. Empty if the labels
// would not make six cube-like disks with the corner at to.
std::optional<CubeSegmentation> slideCorner(const TriMesh& surface, const SurfaceTopology& topo,
  const CubeSegmentation& seg, int c, int to, int wide)
{
  std::vector<int> labels = seg.patchOfTriangle;
  for (const int e : edgesAt(c))
  {
    const auto patches = edgePatches(e);
    if (patches[0] != wide && patches[1] != wide)
      continue;
    const int other = patches[0] == wide ? patches[1] : patches[0];
    const std::vector<int> path = shortestInnerPath(surface, topo, innerVertices(surface, labels, wide, other),
      to, seg.cornerVertex[otherCorner(e, c)]);
    if (path.empty() || !relabelAlong(surface, topo, path, wide, other, labels))
      return std::nullopt;
  }
  try
  {
    CubeSegmentation next = segmentationFromLabels(surface, topo, labels);
    next.method = seg.method;
    if (next.cornerVertex[c] != to)
      return std::nullopt;
    return next;
  }
  catch (const std::runtime_error&)
  {
    return std::nullopt;
  }
}
} // namespace

CubeSegmentation straightenChains(const TriMesh& surface, const SurfaceTopology& topo,
  const CubeSegmentation& segmentation, int passes)
{
  CubeSegmentation seg = segmentation;
  for (int pass = 0; pass < passes; ++pass)
    for (int e = 0; e < 12; ++e)
    {
      const auto [p, q] = edgePatches(e);
      const auto edge = cubeEdgeCorners()[e];
      const std::vector<int> path = shortestInnerPath(surface, topo, innerVertices(surface, seg.patchOfTriangle, p, q),
        seg.cornerVertex[edge[0]], seg.cornerVertex[edge[1]]);
      if (path.empty() || path == seg.edgeChain[e])
        continue;
      std::vector<int> labels = seg.patchOfTriangle;
      if (!relabelAlong(surface, topo, path, p, q, labels))
        continue;
      try
      {
        CubeSegmentation next = segmentationFromLabels(surface, topo, labels);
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

std::array<CornerSectors, 8> cornerSectors(const TriMesh& surface, const SurfaceTopology& topo,
  const CubeSegmentation& seg, double chordFraction)
{
  std::array<CornerSectors, 8> result;
  for (int c = 0; c < 8; ++c)
  {
    const int v = seg.cornerVertex[c];
    const Eigen::Vector3d x = surface.vertices.row(v);
    const std::array<int, 3> edges = edgesAt(c);
    std::array<Eigen::Vector3d, 3> chord;
    std::array<int, 3> first{};
    double radius = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a)
    {
      const std::vector<int> chain = chainFrom(seg, edges[a], c);
      const double s = chordFraction * chainLength(surface, chain);
      chord[a] = surface.vertices.row(chain[vertexAtLength(surface, chain, s)]).transpose() - x;
      first[a] = chain[1];
      radius = std::min(radius, s);
    }
    const Eigen::Vector3d n = normalNear(surface, topo, v, radius);
    for (auto& d : chord)
      d -= n.dot(d) * n;
    // Counter-clockwise (about the outward normal) around v, triangle (v, y, z) turns y into z.
    std::vector<std::pair<int, int>> turn; // (y, triangle)
    for (const int* t = topo.vertexTriangles.begin(v); t != topo.vertexTriangles.end(v); ++t)
      turn.push_back({ surface.triangles(*t, (localIndex(surface, *t, v) + 1) % 3), *t });
    for (int a = 0; a < 3; ++a)
    {
      // Walk counter-clockwise from curve a to the next curve; the triangles passed are its patch.
      int y = first[a], patch = -1, b = -1;
      for (size_t step = 0; step < turn.size() && b < 0; ++step)
      {
        const auto it = std::find_if(turn.begin(), turn.end(), [&](const auto& p) { return p.first == y; });
        if (it == turn.end())
          break;
        patch = seg.patchOfTriangle[it->second];
        y = surface.triangles(it->second, (localIndex(surface, it->second, v) + 2) % 3);
        for (int k = 0; k < 3; ++k)
          if (k != a && first[k] == y)
            b = k;
      }
      double degrees = 360;
      if (b >= 0)
      {
        degrees = std::atan2(n.dot(chord[a].cross(chord[b])), chord[a].dot(chord[b])) * 180 / M_PI;
        if (degrees <= 0)
          degrees += 360;
      }
      result[c].patch[a] = patch;
      result[c].degrees[a] = degrees;
    }
  }
  return result;
}

CubeSegmentation relocateCorners(const TriMesh& surface, const SurfaceTopology& topo,
  const CubeSegmentation& segmentation, double maxSectorDeg)
{
  constexpr int kSlideSteps = 8;          // candidate positions along a curve
  constexpr double kSlideReach = 1.0 / 3; // the farthest, as a fraction of the curve's length
  constexpr double kEvenSector = 120;     // three patches sharing a smooth corner evenly
  constexpr double kShortCurve = 0.3;     // share of the mean of the four parallel curves
  constexpr double kShortWeight = 1e5;    // a curve at 0.2 of the mean weighs like 32° excess
  // How far the layout is from even corners and balanced curves: the squared excess of every
  // patch angle over kEvenSector, and the squared shortfall of every curve below kShortCurve of
  // the mean of its parallel curves (two corners close together crowd the elements there).
  auto shortfall = [&](const CubeSegmentation& s) {
    std::array<double, 12> length{}, result{};
    for (int e = 0; e < 12; ++e)
      length[e] = chainLength(surface, s.edgeChain[e]);
    for (int e = 0; e < 12; ++e)
    {
      const int axis = e / 4; // cubeEdgeCorners lists the edges along X, Y, Z in fours
      const double mean = (length[4 * axis] + length[4 * axis + 1] + length[4 * axis + 2] + length[4 * axis + 3]) / 4;
      result[e] = std::max(0.0, kShortCurve - length[e] / mean);
    }
    return result;
  };
  auto cost = [&](const CubeSegmentation& s, const std::array<CornerSectors, 8>& sectors) {
    double sum = 0;
    for (const CornerSectors& c : sectors)
      for (const double d : c.degrees)
        sum += std::pow(std::max(0.0, d - kEvenSector), 2);
    for (const double f : shortfall(s))
      sum += kShortWeight * f * f;
    return sum;
  };
  CubeSegmentation seg = segmentation;
  std::array<CornerSectors, 8> sectors = cornerSectors(surface, topo, seg); // of seg
  for (int round = 0; round < 3; ++round)
  {
    bool moved = false;
    for (int c = 0; c < 8; ++c)
    {
      const std::array<double, 12> shortBy = shortfall(seg);
      const std::array<int, 3> edges = edgesAt(c);
      if (sectors[c].widest() <= maxSectorDeg &&
        std::all_of(edges.begin(), edges.end(), [&](int e) { return shortBy[e] == 0; }))
        continue;
      double bestCost = cost(seg, sectors);
      std::optional<CubeSegmentation> best;
      std::array<CornerSectors, 8> bestSectors;
      for (const int slideEdge : edges)
      {
        // Along this curve the corner leaves the patch between the other two curves: the cube
        // face through c across the curve's axis (cubeEdgeCorners lists the axes in fours).
        const int axis = slideEdge / 4;
        const int wide = 2 * axis + ((c >> axis) & 1);
        const std::vector<int> chain = chainFrom(seg, slideEdge, c);
        const double length = chainLength(surface, chain);
        size_t last = 0;
        for (int step = 1; step <= kSlideSteps; ++step)
        {
          const size_t i = vertexAtLength(surface, chain, step * kSlideReach / kSlideSteps * length);
          if (i == last || i + 1 >= chain.size())
            continue;
          last = i;
          std::optional<CubeSegmentation> next = slideCorner(surface, topo, seg, c, chain[i], wide);
          if (!next)
            continue;
          const std::array<CornerSectors, 8> nextSectors = cornerSectors(surface, topo, *next);
          const double nextCost = cost(*next, nextSectors);
          if (nextCost < bestCost)
          {
            bestCost = nextCost;
            best = std::move(next);
            bestSectors = nextSectors;
          }
        }
      }
      if (best)
      {
        seg = std::move(*best);
        sectors = bestSectors;
        moved = true;
      }
    }
    if (!moved)
      break;
  }
  return seg;
}

} // namespace pillow
