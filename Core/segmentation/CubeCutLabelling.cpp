#include "segmentation/CubeCutLabelling.h"

#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

namespace pillow
{

namespace
{

constexpr double kInfinity = std::numeric_limits<double>::infinity();

[[noreturn]] void fail(const std::string& message)
{
  throw std::runtime_error("cut-graph segmentation: " + message);
}

double edgeLength(const TriMesh& s, int a, int b)
{
  return (s.vertices.row(a) - s.vertices.row(b)).norm();
}

// Graph distances along mesh edges from one vertex (Dijkstra).
std::vector<double> edgeDistances(const TriMesh& surface, const SurfaceTopology& topo, int source)
{
  std::vector<double> dist(surface.vertices.rows(), kInfinity);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[source] = 0;
  queue.push({ 0.0, source });
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v])
      continue;
    for (const int* w = topo.vertexNeighbors.begin(v); w != topo.vertexNeighbors.end(v); ++w)
    {
      const double dw = d + edgeLength(surface, v, *w);
      if (dw < dist[*w])
      {
        dist[*w] = dw;
        queue.push({ dw, *w });
      }
    }
  }
  return dist;
}

// A disk of triangles grown from the pole vertex in order of the vertex function `distance`
// (triangle priority: its vertices' mean) while the priority is below `limit`, avoiding the
// vertices flagged in `blocked`. A triangle joins only if the union stays a disk: it shares
// one edge with the region and its third vertex is new, or it shares two edges.
std::vector<char> growDisk(const TriMesh& surface, const SurfaceTopology& topo,
  const std::vector<double>& distance, int pole, double limit, const std::vector<char>& blocked)
{
  const int nt = static_cast<int>(surface.triangles.rows());
  std::vector<char> in(nt, 0);
  std::vector<int> vertexUse(surface.vertices.rows(), 0);
  const auto priority = [&](int t) {
    return (distance[surface.triangles(t, 0)] + distance[surface.triangles(t, 1)] +
             distance[surface.triangles(t, 2)]) / 3.0;
  };
  const auto usable = [&](int t) {
    for (int k = 0; k < 3; ++k)
      if (blocked[surface.triangles(t, k)])
        return false;
    return true;
  };
  int seed = -1;
  for (const int* t = topo.vertexTriangles.begin(pole); t != topo.vertexTriangles.end(pole); ++t)
    if (usable(*t) && (seed < 0 || priority(*t) < priority(seed)))
      seed = *t;
  if (seed < 0)
    fail("no room for a cap at vertex " + std::to_string(pole));

  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  queue.push({ priority(seed), seed });
  bool first = true;
  while (!queue.empty() && (first || queue.top().first < limit))
  {
    const int t = queue.top().second;
    queue.pop();
    if (in[t] || !usable(t))
      continue;
    int shared = 0, sharedEdge = -1;
    for (int k = 0; k < 3; ++k)
      if (in[topo.across(t, k)])
      {
        ++shared;
        sharedEdge = k;
      }
    const bool keepsDisk = first || shared == 2 ||
      (shared == 1 && vertexUse[surface.triangles(t, (sharedEdge + 2) % 3)] == 0);
    if (!keepsDisk)
      continue; // pushed again when another neighbour joins
    first = false;
    in[t] = 1;
    for (int k = 0; k < 3; ++k)
    {
      ++vertexUse[surface.triangles(t, k)];
      const int u = topo.across(t, k);
      if (!in[u])
        queue.push({ priority(u), u });
    }
  }
  return in;
}

// Boundary of a disk region, directed as its triangles induce it (counter-clockwise seen from
// outside): next[v] the following boundary vertex, outside[v] the triangle beyond edge (v, next).
struct RegionBoundary
{
  std::vector<int> next, outside;
  std::vector<int> cycle; // the vertices in order
};

RegionBoundary boundaryOf(const TriMesh& surface, const SurfaceTopology& topo, const std::vector<char>& in)
{
  RegionBoundary b;
  b.next.assign(surface.vertices.rows(), -1);
  b.outside.assign(surface.vertices.rows(), -1);
  int start = -1;
  for (int t = 0; t < static_cast<int>(in.size()); ++t)
    for (int k = 0; k < 3; ++k)
      if (in[t] && !in[topo.across(t, k)])
      {
        const int v = surface.triangles(t, k);
        b.next[v] = surface.triangles(t, (k + 1) % 3);
        b.outside[v] = topo.across(t, k);
        if (start < 0)
          start = v;
      }
  for (int v = start; b.cycle.empty() || v != start; v = b.next[v])
    b.cycle.push_back(v);
  return b;
}

// Successive-shortest-path min-cost flow with unit capacities (Dijkstra on reduced costs).
class UnitFlow
{
public:
  explicit UnitFlow(int nodes) : head_(nodes, -1), potential_(nodes, 0.0) {}

  void addArc(int from, int to, double cost)
  {
    arcs_.push_back({ to, 1, cost, head_[from] });
    head_[from] = static_cast<int>(arcs_.size()) - 1;
    arcs_.push_back({ from, 0, -cost, head_[to] });
    head_[to] = static_cast<int>(arcs_.size()) - 1;
  }

  /// Sends one more unit from s to t along a cheapest residual path; false if none is left.
  bool augment(int s, int t)
  {
    const int n = static_cast<int>(head_.size());
    std::vector<double> dist(n, kInfinity);
    std::vector<int> via(n, -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    dist[s] = 0;
    queue.push({ 0.0, s });
    while (!queue.empty())
    {
      const auto [d, u] = queue.top();
      queue.pop();
      if (d > dist[u])
        continue;
      for (int a = head_[u]; a >= 0; a = arcs_[a].next)
      {
        const Arc& arc = arcs_[a];
        const double reduced = std::max(0.0, arc.cost + potential_[u] - potential_[arc.to]);
        if (arc.capacity > 0 && d + reduced < dist[arc.to])
        {
          dist[arc.to] = d + reduced;
          via[arc.to] = a;
          queue.push({ dist[arc.to], arc.to });
        }
      }
    }
    if (dist[t] == kInfinity)
      return false;
    // Unreached nodes get the largest finite distance: reduced costs stay non-negative.
    double reach = 0;
    for (double d : dist)
      if (d < kInfinity)
        reach = std::max(reach, d);
    for (int v = 0; v < n; ++v)
      potential_[v] += dist[v] < kInfinity ? dist[v] : reach;
    for (int v = t; v != s; v = arcs_[via[v] ^ 1].to)
    {
      --arcs_[via[v]].capacity;
      ++arcs_[via[v] ^ 1].capacity;
    }
    return true;
  }

  /// The node a used arc leaves `from` to (the flow is acyclic: every cost is positive).
  int usedSuccessor(int from) const
  {
    for (int a = head_[from]; a >= 0; a = arcs_[a].next)
      if (a % 2 == 0 && arcs_[a].capacity == 0)
        return arcs_[a].to;
    return -1;
  }

private:
  struct Arc
  {
    int to, capacity;
    double cost;
    int next;
  };
  std::vector<Arc> arcs_;
  std::vector<int> head_;
  std::vector<double> potential_;
};

// Four corners on the cycle, in cycle order, near the frame directions (-a,-b), (-a,+b),
// (+a,+b), (+a,-b) — the order in which the lower cap's boundary meets the side faces.
// Only vertices with an edge into the annulus are eligible.
std::array<int, 4> chooseCorners(const TriMesh& surface, const std::vector<int>& cycle,
  const std::vector<char>& eligible, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const int n = static_cast<int>(cycle.size());
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  for (int v : cycle)
    center += surface.vertices.row(v).transpose();
  center /= n;
  double ra = 1e-300, rb = 1e-300;
  for (int v : cycle)
  {
    const Eigen::Vector3d p = surface.vertices.row(v).transpose() - center;
    ra = std::max(ra, std::abs(p.dot(a)));
    rb = std::max(rb, std::abs(p.dot(b)));
  }
  const std::array<std::array<double, 2>, 4> target{ { { -1, -1 }, { -1, 1 }, { 1, 1 }, { 1, -1 } } };
  std::array<int, 4> at{};
  for (int c = 0; c < 4; ++c)
  {
    at[c] = -1;
    double best = -kInfinity;
    for (int i = 0; i < n; ++i)
    {
      const Eigen::Vector3d p = surface.vertices.row(cycle[i]).transpose() - center;
      const double score = target[c][0] * p.dot(a) / ra + target[c][1] * p.dot(b) / rb;
      if (eligible[cycle[i]] && score > best)
      {
        best = score;
        at[c] = i;
      }
    }
    if (at[c] < 0)
      fail("no corner can leave the lower cap");
  }
  const auto ordered = [&] {
    for (int c = 1; c < 4; ++c)
      if ((at[c] - at[0] + n) % n <= (at[c - 1] - at[0] + n) % n)
        return false;
    return true;
  };
  if (!ordered())
  {
    // The directions do not follow the cycle (a bent cap): quarter the cycle's length instead.
    std::vector<double> arc(n + 1, 0.0);
    for (int i = 0; i < n; ++i)
      arc[i + 1] = arc[i] + edgeLength(surface, cycle[(at[0] + i) % n], cycle[(at[0] + i + 1) % n]);
    int i = 0;
    for (int c = 1; c < 4; ++c)
    {
      while (i < n && (arc[i] < arc[n] * c / 4.0 || !eligible[cycle[(at[0] + i) % n]]))
        ++i;
      if (i >= n)
        fail("the lower cap has too few vertices for four corners");
      at[c] = (at[0] + i) % n;
      ++i;
    }
  }
  std::array<int, 4> corners;
  for (int c = 0; c < 4; ++c)
    corners[c] = cycle[at[c]];
  return corners;
}

// Per cycle vertex: the distance along the cycle to the nearest of the marked vertices.
std::vector<double> distanceAlongCycle(const TriMesh& surface, const std::vector<int>& cycle,
  const std::array<int, 4>& marked)
{
  const int n = static_cast<int>(cycle.size());
  std::vector<double> dist(n, kInfinity);
  for (int i = 0; i < n; ++i)
    if (std::find(marked.begin(), marked.end(), cycle[i]) != marked.end())
      dist[i] = 0;
  // Two sweeps each way round the cycle settle every distance.
  for (int sweep = 0; sweep < 2; ++sweep)
    for (int i = 0; i < 2 * n; ++i)
    {
      const int a = i % n, b = (i + 1) % n;
      const double len = edgeLength(surface, cycle[a], cycle[b]);
      dist[b] = std::min(dist[b], dist[a] + len);
      const int c = (2 * n - 1 - i) % n, d = (c + n - 1) % n;
      dist[d] = std::min(dist[d], dist[c] + edgeLength(surface, cycle[c], cycle[d]));
    }
  return dist;
}

} // namespace

std::vector<int> cubeCutLabels(const TriMesh& surface, const SurfaceTopology& topo,
  const PrincipalFrame& frame, int axis, double capScale)
{
  const int nv = static_cast<int>(surface.vertices.rows());
  const int nt = static_cast<int>(surface.triangles.rows());
  const Eigen::Vector3d up = frame.axes.col(axis);
  const Eigen::Vector3d sideA = frame.axes.col((axis + 1) % 3);
  const Eigen::Vector3d sideB = frame.axes.col((axis + 2) % 3);

  // Poles, and a cap radius like a cube face's: a quarter of the pole-to-pole distance (45
  // degrees on a sphere), at most the mean half-width across the axis (a cylinder's end disk).
  int bottom = 0, top = 0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInfinity), hi = -lo;
  for (int v = 0; v < nv; ++v)
  {
    const Eigen::Vector3d p = surface.vertices.row(v).transpose() - frame.center;
    const Eigen::Vector3d q(p.dot(sideA), p.dot(sideB), p.dot(up));
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
    if (q(2) < (surface.vertices.row(bottom).transpose() - frame.center).dot(up))
      bottom = v;
    if (q(2) > (surface.vertices.row(top).transpose() - frame.center).dot(up))
      top = v;
  }
  const std::vector<double> fromBottom = edgeDistances(surface, topo, bottom);
  const std::vector<double> fromTop = edgeDistances(surface, topo, top);
  const double halfWidth = 0.25 * ((hi(0) - lo(0)) + (hi(1) - lo(1)));
  const double radius = capScale * std::min(0.25 * fromBottom[top], halfWidth);

  const std::vector<char> inLower = growDisk(surface, topo, fromBottom, bottom, radius, std::vector<char>(nv, 0));
  std::vector<char> lowerVertex(nv, 0), nearLower(nv, 0);
  for (int t = 0; t < nt; ++t)
    if (inLower[t])
      for (int k = 0; k < 3; ++k)
        lowerVertex[surface.triangles(t, k)] = 1;
  for (int v = 0; v < nv; ++v)
    if (lowerVertex[v])
    {
      nearLower[v] = 1;
      for (const int* w = topo.vertexNeighbors.begin(v); w != topo.vertexNeighbors.end(v); ++w)
        nearLower[*w] = 1;
    }
  const std::vector<char> inUpper = growDisk(surface, topo, fromTop, top, radius, nearLower);
  std::vector<char> upperVertex(nv, 0);
  for (int t = 0; t < nt; ++t)
    if (inUpper[t])
      for (int k = 0; k < 3; ++k)
        upperVertex[surface.triangles(t, k)] = 1;
  const RegionBoundary lower = boundaryOf(surface, topo, inLower);
  const RegionBoundary upper = boundaryOf(surface, topo, inUpper);

  std::vector<char> eligible(nv, 0);
  for (int v : lower.cycle)
    for (const int* w = topo.vertexNeighbors.begin(v); w != topo.vertexNeighbors.end(v); ++w)
      eligible[v] |= !lowerVertex[*w];
  const std::array<int, 4> corners = chooseCorners(surface, lower.cycle, eligible, sideA, sideB);

  // Vertex-disjoint paths: vertex v is split into in(v) = 2v -> out(v) = 2v + 1.
  const int source = 2 * nv, sink = 2 * nv + 1;
  UnitFlow flow(2 * nv + 2);
  const auto annulus = [&](int v) { return !lowerVertex[v] && !upperVertex[v]; };
  for (int c : corners)
    flow.addArc(source, 2 * c + 1, 0.0);
  // The paths should end near four corners chosen on the upper cap like the lower ones (its
  // boundary runs the other way round the axis, hence the reversed cycle): a path ending a
  // distance delta (along the cycle) from the nearest of them pays 2 delta, more than any
  // path it could shorten by ending there, so the targets are taken wherever they can be.
  std::vector<int> upperCycle(upper.cycle.rbegin(), upper.cycle.rend());
  std::vector<char> upperEligible(nv, 0);
  for (int v : upperCycle)
    for (const int* w = topo.vertexNeighbors.begin(v); w != topo.vertexNeighbors.end(v); ++w)
      upperEligible[v] |= !upperVertex[*w];
  const std::array<int, 4> targets = chooseCorners(surface, upperCycle, upperEligible, sideA, sideB);
  const std::vector<double> offTarget = distanceAlongCycle(surface, upperCycle, targets);
  for (size_t i = 0; i < upperCycle.size(); ++i)
    flow.addArc(2 * upperCycle[i], sink, 2.0 * offTarget[i]);
  std::vector<char> tail(nv, 0);
  for (int v = 0; v < nv; ++v)
    tail[v] = annulus(v);
  for (int c : corners)
    tail[c] = 1;
  for (int v = 0; v < nv; ++v)
  {
    if (annulus(v))
      flow.addArc(2 * v, 2 * v + 1, 0.0);
    if (!tail[v])
      continue;
    for (const int* w = topo.vertexNeighbors.begin(v); w != topo.vertexNeighbors.end(v); ++w)
      if (annulus(*w) || upper.next[*w] >= 0)
        flow.addArc(2 * v + 1, 2 * *w, edgeLength(surface, v, *w));
  }
  for (int k = 0; k < 4; ++k)
    if (!flow.augment(source, sink))
      fail("the caps along axis " + std::to_string(axis) + " leave room for only " + std::to_string(k) +
        " disjoint side curves");

  std::vector<long long> cutEdges;
  for (int c : corners)
  {
    int v = c;
    while (upper.next[v] < 0)
    {
      const int w = flow.usedSuccessor(2 * v + 1) / 2;
      cutEdges.push_back(static_cast<long long>(std::min(v, w)) * nv + std::max(v, w));
      v = w;
    }
  }
  std::sort(cutEdges.begin(), cutEdges.end());

  std::vector<int> labels(nt, -1);
  for (int t = 0; t < nt; ++t)
    labels[t] = inLower[t] ? 2 * axis : (inUpper[t] ? 2 * axis + 1 : -1);
  // Side between corners c and c+1: -a, +b, +a, -b (see chooseCorners).
  const int ia = (axis + 1) % 3, ib = (axis + 2) % 3;
  const std::array<int, 4> side{ 2 * ia, 2 * ib + 1, 2 * ia + 1, 2 * ib };
  for (int c = 0; c < 4; ++c)
  {
    const int seed = lower.outside[corners[c]];
    if (labels[seed] >= 0)
      fail("side region " + std::to_string(c) + " is empty");
    std::vector<int> stack{ seed };
    labels[seed] = side[c];
    while (!stack.empty())
    {
      const int t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const int u = topo.across(t, k);
        const long long a = surface.triangles(t, k), b = surface.triangles(t, (k + 1) % 3);
        if (labels[u] >= 0 || std::binary_search(cutEdges.begin(), cutEdges.end(), std::min(a, b) * nv + std::max(a, b)))
          continue;
        labels[u] = side[c];
        stack.push_back(u);
      }
    }
  }
  if (std::count(labels.begin(), labels.end(), -1) > 0)
    fail("the side curves do not cut the annulus into four regions");
  return labels;
}

} // namespace pillow
