#include "mesh/SurfaceRepair.h"

#include "base/UnionFind.h"
#include "mesh/ShortEdgeCollapse.h"
#include "mesh/TangentialRelaxation.h"
#include "mesh/TriangleIntersection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <unordered_map>

namespace pillow
{

namespace
{
std::string str(long long x)
{
  return std::to_string(x);
}

// Representative (smallest id) of every vertex among those closer than tol.
std::vector<int> mergeClose(const Eigen::MatrixX3d& v, const std::vector<char>& used, double tol)
{
  const int n = static_cast<int>(v.rows());
  UnionFind sets(n);
  struct Hash
  {
    size_t operator()(const std::array<long long, 3>& k) const
    {
      return static_cast<size_t>(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
    }
  };
  std::unordered_map<std::array<long long, 3>, std::vector<int>, Hash> grid;
  for (int i = 0; i < n; ++i)
  {
    if (!used[i])
      continue;
    std::array<long long, 3> key;
    for (int d = 0; d < 3; ++d)
      key[d] = static_cast<long long>(std::floor(v(i, d) / tol));
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz)
        {
          auto it = grid.find({ key[0] + dx, key[1] + dy, key[2] + dz });
          if (it == grid.end())
            continue;
          for (int j : it->second)
            if ((v.row(i) - v.row(j)).norm() <= tol)
              sets.unite(i, j);
        }
    grid[key].push_back(i);
  }
  std::vector<int> rep(n, -1);
  for (int i = 0; i < n; ++i)
    if (used[i])
    {
      int& r = rep[sets.find(i)];
      if (r < 0)
        r = i; // the first (smallest) id of the set, since i increases
    }
  std::vector<int> out(n, -1);
  for (int i = 0; i < n; ++i)
    if (used[i])
      out[i] = rep[sets.find(i)];
  return out;
}

// Flips triangles so neighbours traverse their common edge in opposite directions
// (breadth-first over manifold edges). Returns the number flipped, -1 if not orientable.
int orientConsistently(TriMesh& s)
{
  const int nf = static_cast<int>(s.triangles.rows());
  struct Use
  {
    int a, b, tri;
  };
  std::vector<Use> uses;
  for (int t = 0; t < nf; ++t)
    for (int c = 0; c < 3; ++c)
    {
      const int p = s.triangles(t, c), q = s.triangles(t, (c + 1) % 3);
      uses.push_back({ std::min(p, q), std::max(p, q), t });
    }
  std::sort(uses.begin(), uses.end(), [](const Use& x, const Use& y) {
    return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.tri < y.tri);
  });
  std::vector<std::vector<std::pair<int, std::array<int, 2>>>> adj(nf);
  for (size_t i = 0; i + 1 < uses.size();)
  {
    size_t j = i + 1;
    while (j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b)
      ++j;
    if (j - i == 2)
    {
      adj[uses[i].tri].push_back({ uses[i + 1].tri, { uses[i].a, uses[i].b } });
      adj[uses[i + 1].tri].push_back({ uses[i].tri, { uses[i].a, uses[i].b } });
    }
    i = j;
  }
  auto forward = [&](int t, int a, int b) {
    for (int c = 0; c < 3; ++c)
      if (s.triangles(t, c) == a && s.triangles(t, (c + 1) % 3) == b)
        return true;
    return false;
  };
  std::vector<char> seen(nf, 0);
  int flipped = 0;
  std::vector<int> queue;
  for (int root = 0; root < nf; ++root)
  {
    if (seen[root])
      continue;
    seen[root] = 1;
    queue.assign(1, root);
    for (size_t q = 0; q < queue.size(); ++q)
    {
      const int t = queue[q];
      for (const auto& [u, e] : adj[t])
      {
        const bool same = forward(t, e[0], e[1]) == forward(u, e[0], e[1]);
        if (!seen[u])
        {
          seen[u] = 1;
          if (same)
          {
            std::swap(s.triangles(u, 1), s.triangles(u, 2));
            flipped++;
          }
          queue.push_back(u);
        }
        else if (same)
          return -1;
      }
    }
  }
  return flipped;
}

// Vertex neighbours (compressed rows) of a surface.
void vertexRings(const TriMesh& s, std::vector<int>& start, std::vector<int>& ring)
{
  std::vector<std::pair<int, int>> e;
  for (Eigen::Index t = 0; t < s.triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c)
    {
      e.push_back({ s.triangles(t, c), s.triangles(t, (c + 1) % 3) });
      e.push_back({ s.triangles(t, (c + 1) % 3), s.triangles(t, c) });
    }
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  start.assign(s.vertices.rows() + 1, 0);
  for (const auto& p : e)
    start[p.first + 1]++;
  for (size_t i = 1; i < start.size(); ++i)
    start[i] += start[i - 1];
  ring.resize(e.size());
  for (size_t i = 0; i < e.size(); ++i)
    ring[i] = e[i].second;
}

// Smooths the crossing triangles' vertices and their r-ring in round r until no pair
// intersects. Returns the pairs left; `moved` collects the vertices smoothed.
std::vector<std::pair<int, int>> smoothAwayIntersections(
  TriMesh& s, const SurfaceRepairOptions& o, std::vector<char>& moved)
{
  std::vector<int> start, ring;
  vertexRings(s, start, ring);
  moved.assign(s.vertices.rows(), 0);
  std::vector<std::pair<int, int>> pairs = selfIntersections(s);
  for (int round = 1; round <= o.maxSmoothingRounds && !pairs.empty(); ++round)
  {
    std::vector<char> in(s.vertices.rows(), 0);
    std::vector<int> region;
    for (const auto& [t, u] : pairs)
      for (int tri : { t, u })
        for (int c = 0; c < 3; ++c)
          if (!in[s.triangles(tri, c)])
          {
            in[s.triangles(tri, c)] = 1;
            region.push_back(s.triangles(tri, c));
          }
    for (int r = 0; r < round; ++r)
    {
      const size_t n = region.size();
      for (size_t i = 0; i < n; ++i)
        for (int k = start[region[i]]; k < start[region[i] + 1]; ++k)
          if (!in[ring[k]])
          {
            in[ring[k]] = 1;
            region.push_back(ring[k]);
          }
    }
    std::sort(region.begin(), region.end());
    Eigen::MatrixX3d next(static_cast<Eigen::Index>(region.size()), 3);
    for (int step = 0; step < o.smoothingSteps; ++step)
    {
      for (size_t i = 0; i < region.size(); ++i)
      {
        const int v = region[i];
        Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
        for (int k = start[v]; k < start[v + 1]; ++k)
          mean += s.vertices.row(ring[k]);
        mean /= start[v + 1] - start[v];
        next.row(static_cast<Eigen::Index>(i)) = 0.5 * (s.vertices.row(v) + mean);
      }
      for (size_t i = 0; i < region.size(); ++i)
        s.vertices.row(region[i]) = next.row(static_cast<Eigen::Index>(i));
    }
    for (int v : region)
      moved[v] = 1;
    pairs = selfIntersections(s);
  }
  return pairs;
}
} // namespace

double enclosedVolume(const TriMesh& s)
{
  if (s.vertices.rows() == 0)
    return 0;
  // Cones from a vertex of the surface, not from the origin: far from the origin the cones'
  // volumes are huge and cancel the enclosed one away.
  const Eigen::RowVector3d apex = s.vertices.row(0);
  double v = 0;
  for (Eigen::Index t = 0; t < s.triangles.rows(); ++t)
    v += (s.vertices.row(s.triangles(t, 0)) - apex)
           .dot((s.vertices.row(s.triangles(t, 1)) - apex).cross(s.vertices.row(s.triangles(t, 2)) - apex));
  return v / 6.0;
}

ValidationResult repairSurface(const TriMesh& in, TriMesh& out, const SurfaceRepairOptions& o,
  std::vector<int>* keptTriangles)
{
  const int nf = static_cast<int>(in.triangles.rows());
  const int nv = static_cast<int>(in.vertices.rows());
  if (nf == 0 || nv == 0)
    return ValidationResult::failed("surface has no triangles");
  std::vector<char> used(nv, 0);
  for (int t = 0; t < nf; ++t)
    for (int c = 0; c < 3; ++c)
    {
      const int v = in.triangles(t, c);
      if (v < 0 || v >= nv)
        return ValidationResult::failed("triangle " + str(t) + " references vertex " + str(v) +
          ", but the surface has " + str(nv) + " vertices");
      used[v] = 1;
    }
  Eigen::RowVector3d lo = Eigen::RowVector3d::Constant(INFINITY), hi = -lo;
  for (int v = 0; v < nv; ++v)
    if (used[v])
    {
      if (!in.vertices.row(v).allFinite())
        return ValidationResult::failed("vertex " + str(v) + " has " +
          (in.vertices.row(v).hasNaN() ? "a NaN" : "an infinite") + " coordinate");
      lo = lo.cwiseMin(in.vertices.row(v));
      hi = hi.cwiseMax(in.vertices.row(v));
    }
  const double diag = (hi - lo).norm();
  if (!(diag > 0))
    return ValidationResult::failed("surface is degenerate (all vertices at one point)");

  ValidationResult result;
  const std::vector<int> rep = mergeClose(in.vertices, used, o.mergeTolerance * diag);
  int merged = 0;
  for (int v = 0; v < nv; ++v)
    merged += used[v] && rep[v] != v;
  if (merged > 0)
  {
    if (!o.repair)
      for (int v = 0; v < nv; ++v)
        if (used[v] && rep[v] != v)
          return ValidationResult::failed("vertices " + str(rep[v]) + " and " + str(v) + " are at the same position (" +
            str(merged) + " duplicated vertices)");
    result.notes.push_back("merged " + str(merged) + " duplicated vertices");
  }

  // Triangles on the merged vertices, without repeated vertices or repeated triangles.
  std::vector<std::pair<std::array<int, 3>, int>> keys;
  int repeatedVertex = 0;
  for (int t = 0; t < nf; ++t)
  {
    std::array<int, 3> k = { rep[in.triangles(t, 0)], rep[in.triangles(t, 1)], rep[in.triangles(t, 2)] };
    if (k[0] == k[1] || k[1] == k[2] || k[0] == k[2])
    {
      if (!o.repair)
        return ValidationResult::failed("triangle " + str(t) + " is degenerate (a vertex appears twice)");
      repeatedVertex++;
      continue;
    }
    std::sort(k.begin(), k.end());
    keys.push_back({ k, t });
  }
  std::sort(keys.begin(), keys.end());
  std::vector<int> keep;
  int duplicated = 0;
  for (size_t i = 0; i < keys.size(); ++i)
    if (i > 0 && keys[i].first == keys[i - 1].first)
    {
      if (!o.repair)
        return ValidationResult::failed("triangles " + str(keys[i - 1].second) + " and " + str(keys[i].second) +
          " have the same vertices");
      duplicated++;
    }
    else
      keep.push_back(keys[i].second);
  std::sort(keep.begin(), keep.end());
  if (repeatedVertex > 0)
    result.notes.push_back("removed " + str(repeatedVertex) + " triangles with a repeated vertex");
  if (duplicated > 0)
    result.notes.push_back("removed " + str(duplicated) + " duplicated triangles");
  if (keep.empty())
    return ValidationResult::failed("surface has no triangles with three distinct vertices");

  // Compact numbering in input order; origId names input vertices in messages.
  std::vector<char> kept(nv, 0);
  for (int t : keep)
    for (int c = 0; c < 3; ++c)
      kept[rep[in.triangles(t, c)]] = 1;
  std::vector<int> newId(nv, -1);
  std::vector<int> origId;
  for (int v = 0; v < nv; ++v)
    if (kept[v])
    {
      newId[v] = static_cast<int>(origId.size());
      origId.push_back(v);
    }
  out.triangles.resize(static_cast<Eigen::Index>(keep.size()), 3);
  for (size_t i = 0; i < keep.size(); ++i)
    for (int c = 0; c < 3; ++c)
      out.triangles(static_cast<Eigen::Index>(i), c) = newId[rep[in.triangles(keep[i], c)]];
  out.vertices.resize(static_cast<Eigen::Index>(origId.size()), 3);
  for (size_t i = 0; i < origId.size(); ++i)
    out.vertices.row(static_cast<Eigen::Index>(i)) = in.vertices.row(origId[i]);
  const Eigen::VectorXi names = Eigen::Map<Eigen::VectorXi>(origId.data(), static_cast<Eigen::Index>(origId.size()));

  // Zero-area triangles cannot be dropped without opening the surface.
  Eigen::VectorXd area(out.triangles.rows());
  for (Eigen::Index t = 0; t < out.triangles.rows(); ++t)
    area(t) = (out.vertices.row(out.triangles(t, 1)) - out.vertices.row(out.triangles(t, 0)))
                .cross(out.vertices.row(out.triangles(t, 2)) - out.vertices.row(out.triangles(t, 0)))
                .norm();
  const double minArea = 1e-12 * area.mean();
  for (Eigen::Index t = 0; t < area.size(); ++t)
    if (area(t) <= minArea)
      return ValidationResult::failed("triangle " + str(keep[t]) + " is degenerate (zero area)");

  if (o.repair)
  {
    const int flipped = orientConsistently(out);
    if (flipped < 0)
      return ValidationResult::failed("surface is not orientable");
    if (flipped > 0)
      result.notes.push_back("reoriented " + str(flipped) + " triangles consistently");
  }
  ValidationResult closed = validateClosedSurface(out, "surface", names);
  if (!closed.ok)
    return closed;
  const double volume = enclosedVolume(out);
  if (std::abs(volume) <= 1e-12 * diag * diag * diag)
    return ValidationResult::failed("surface encloses no volume (it is flat)");
  if (volume < 0)
  {
    if (!o.repair)
      return ValidationResult::failed("surface is oriented inward (enclosed volume < 0)");
    out.triangles.col(1).swap(out.triangles.col(2));
    result.notes.push_back("flipped all triangles to face outward");
  }

  if (o.repair && o.shortEdgeShare > 0)
  {
    double total = 0;
    for (Eigen::Index t = 0; t < out.triangles.rows(); ++t)
      for (int c = 0; c < 3; ++c)
        total += (out.vertices.row(out.triangles(t, c)) - out.vertices.row(out.triangles(t, (c + 1) % 3))).norm();
    const double mean = total / (3.0 * out.triangles.rows());
    std::vector<int> kept;
    const int collapsed = collapseShortEdges(out, o.shortEdgeShare * mean, &kept);
    if (collapsed > 0)
    {
      for (int& k : kept)
        k = keep[k];
      keep.swap(kept);
      std::ostringstream note;
      note << "collapsed " << collapsed << " edges shorter than " << o.shortEdgeShare << " of the mean edge length";
      result.notes.push_back(note.str());
    }
  }

  if (o.repair && o.relaxation != SurfaceRelaxation::never)
  {
    const double needles = poorTriangleShare(out, o.needleShape);
    if (o.relaxation == SurfaceRelaxation::always || needles > o.needleShare)
    {
      const TangentialRelaxationReport r = relaxTangentially(out);
      std::ostringstream note;
      note << "relaxed " << r.movedVertices << " vertices tangentially on the surface ("
           << std::lround(100 * needles) << "% of the triangles had a shape below " << o.needleShape
           << "; worst shape " << r.minShapeBefore << " -> " << r.minShapeAfter << ")";
      result.notes.push_back(note.str());
    }
  }

  std::vector<std::pair<int, int>> pairs = selfIntersections(out);
  if (!pairs.empty())
  {
    // Pairs without a common vertex cross; the others fold over their common vertex.
    long long crossing = 0;
    for (const auto& [t, u] : pairs)
    {
      bool shared = false;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          shared |= out.triangles(t, a) == out.triangles(u, b);
      crossing += !shared;
    }
    const long long folded = static_cast<long long>(pairs.size()) - crossing;
    const std::string what = str(crossing) + " crossing triangle pairs" +
      (folded > 0 ? " (and " + str(folded) + " pairs folded at a common vertex)" : "");
    std::vector<char> moved;
    if (o.repair)
      pairs = smoothAwayIntersections(out, o, moved);
    if (!pairs.empty())
      return ValidationResult::failed("surface intersects itself: " +
        (o.repair ? str(static_cast<long long>(pairs.size())) + " triangle pairs left of " + what +
              " after local smoothing"
                  : what) +
        " (first: triangles " + str(keep[pairs[0].first]) + " and " + str(keep[pairs[0].second]) + ")");
    result.notes.push_back("repaired " + what + " by smoothing " +
      str(std::count(moved.begin(), moved.end(), 1)) + " vertices");
  }
  if (keptTriangles)
    keptTriangles->swap(keep);
  return result;
}

ValidationResult validateSurface(const TriMesh& surface)
{
  SurfaceRepairOptions o;
  o.repair = false;
  TriMesh scratch;
  return repairSurface(surface, scratch, o);
}

} // namespace pillow
