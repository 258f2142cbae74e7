#include "segmentation/PolycubeLabelling.h"

#include <algorithm>
#include <array>

namespace pillow
{

namespace
{

constexpr int kRelabelSweeps = 10;
constexpr int kCleanupRounds = 60;

// Affinity of a frame-space normal with patch p: its signed component along the face normal.
double affinity(const Eigen::Vector3d& m, int p) { return (p % 2 ? 1.0 : -1.0) * m(p / 2); }

int bestPatch(const Eigen::Vector3d& m)
{
  int best = 0;
  for (int p = 1; p < 6; ++p)
    if (affinity(m, p) > affinity(m, best))
      best = p;
  return best;
}

// Islands (every component of a patch but its largest) take the neighbouring patch they
// share the longest boundary with. Returns whether anything changed.
bool mergeIslands(const SurfaceTopology& topo, const Eigen::VectorXd& area,
  const Eigen::MatrixX3d& edgeLength, std::vector<int>& labels)
{
  const int nt = static_cast<int>(labels.size());
  int nc = 0;
  const std::vector<int> comp = labelComponents(topo, labels, nc);
  std::vector<double> compArea(nc, 0.0);
  std::vector<int> compLabel(nc);
  for (int t = 0; t < nt; ++t)
  {
    compArea[comp[t]] += area(t);
    compLabel[comp[t]] = labels[t];
  }
  std::array<int, 6> main;
  main.fill(-1);
  for (int c = 0; c < nc; ++c)
    if (main[compLabel[c]] < 0 || compArea[c] > compArea[main[compLabel[c]]])
      main[compLabel[c]] = c;
  std::vector<std::array<double, 6>> shared(nc);
  for (auto& s : shared)
    s.fill(0.0);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k)
    {
      const int u = topo.across(t, k);
      if (labels[u] != labels[t])
        shared[comp[t]][labels[u]] += edgeLength(t, k);
    }
  std::vector<int> target(nc, -1);
  bool changed = false;
  for (int c = 0; c < nc; ++c)
    if (main[compLabel[c]] != c)
    {
      int best = -1;
      for (int p = 0; p < 6; ++p)
        if (shared[c][p] > 0 && (best < 0 || shared[c][p] > shared[c][best]))
          best = p;
      target[c] = best;
      changed = true;
    }
  for (int t = 0; t < nt; ++t)
    if (target[comp[t]] >= 0)
      labels[t] = target[comp[t]];
  return changed;
}

// Where opposite patches touch at a vertex, the one with less area in the vertex's fan gives
// those triangles to the fan's main other patch. Returns whether anything changed.
bool separateOpposites(const TriMesh& surface, const SurfaceTopology& topo,
  const Eigen::VectorXd& area, const Eigen::MatrixX3d& frameNormal, std::vector<int>& labels)
{
  bool changed = false;
  const int nv = static_cast<int>(surface.vertices.rows());
  for (int v = 0; v < nv; ++v)
    for (int d = 0; d < 3; ++d)
    {
      std::array<double, 6> fan{};
      for (const int* t = topo.vertexTriangles.begin(v); t != topo.vertexTriangles.end(v); ++t)
        fan[labels[*t]] += area(*t);
      if (fan[2 * d] == 0 || fan[2 * d + 1] == 0)
        continue;
      const int loser = fan[2 * d] < fan[2 * d + 1] ? 2 * d : 2 * d + 1;
      int other = -1;
      for (int p = 0; p < 6; ++p)
        if (p / 2 != d && fan[p] > 0 && (other < 0 || fan[p] > fan[other]))
          other = p;
      for (const int* t = topo.vertexTriangles.begin(v); t != topo.vertexTriangles.end(v); ++t)
        if (labels[*t] == loser)
        {
          int to = other;
          if (to < 0) // only the two opposite patches here: the best of the four others
            for (int p = 0; p < 6; ++p)
              if (p / 2 != d && (to < 0 || affinity(frameNormal.row(*t), p) > affinity(frameNormal.row(*t), to)))
                to = p;
          labels[*t] = to;
        }
      changed = true;
    }
  return changed;
}

} // namespace

std::vector<PolycubeLabelOptions> polycubeAttempts()
{
  return { { 2, 0.5, 0.3 }, { 10, 1.0, 0.5 }, { 40, 2.0, 1.0 } };
}

std::vector<int> polycubeLabels(const TriMesh& surface, const SurfaceTopology& topo,
  const PrincipalFrame& frame, const PolycubeLabelOptions& options)
{
  const int nt = static_cast<int>(surface.triangles.rows());
  Eigen::VectorXd area(nt);
  Eigen::MatrixX3d normal(nt, 3), edgeLength(nt, 3);
  double totalLength = 0;
  for (int t = 0; t < nt; ++t)
  {
    std::array<Eigen::Vector3d, 3> p;
    for (int k = 0; k < 3; ++k)
      p[k] = surface.vertices.row(surface.triangles(t, k));
    const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    area(t) = 0.5 * n.norm();
    // Frame coordinates of the unit normal.
    normal.row(t) = (frame.axes.transpose() * (n.norm() > 0 ? n.normalized() : n)).transpose();
    for (int k = 0; k < 3; ++k)
    {
      edgeLength(t, k) = (p[(k + 1) % 3] - p[k]).norm();
      totalLength += edgeLength(t, k);
    }
  }
  const double lambda = options.smoothness * totalLength / (3.0 * nt);

  for (int pass = 0; pass < options.normalSmoothing; ++pass)
  {
    Eigen::MatrixX3d next = normal.array().colwise() * area.array();
    // Neighbours weighted by the squared cosine of the angle between the normals, nothing
    // across creases of 90 degrees or more: noise is averaged out, a box's edges stay sharp.
    for (int t = 0; t < nt; ++t)
      for (int k = 0; k < 3; ++k)
      {
        const int u = topo.across(t, k);
        const double cosine = std::max(0.0, normal.row(t).dot(normal.row(u)));
        next.row(t) += area(u) * cosine * cosine * normal.row(u);
      }
    next.rowwise().normalize();
    normal = next;
  }

  std::vector<int> labels(nt);
  for (int t = 0; t < nt; ++t)
    labels[t] = bestPatch(normal.row(t));

  // Iterated conditional modes on area-weighted normal deviation + lambda * boundary length;
  // a triangle never takes the patch opposite one of its neighbours.
  for (int sweep = 0; sweep < kRelabelSweeps; ++sweep)
  {
    bool changed = false;
    for (int t = 0; t < nt; ++t)
    {
      // Cost of giving t patch p; infinite when a neighbour has the opposite patch.
      const auto cost = [&](int p) {
        double c = area(t) * (1.0 - affinity(normal.row(t), p));
        for (int k = 0; k < 3; ++k)
        {
          const int q = labels[topo.across(t, k)];
          if (q == (p ^ 1))
            return 1e300;
          c += q != p ? lambda * edgeLength(t, k) : 0.0;
        }
        return c;
      };
      int best = labels[t];
      double bestCost = cost(best);
      const double floor = affinity(normal.row(t), bestPatch(normal.row(t))) - options.relabelMargin;
      for (int p = 0; p < 6; ++p)
      {
        if (affinity(normal.row(t), p) < floor)
          continue;
        const double c = cost(p);
        if (c < bestCost - 1e-15)
        {
          best = p;
          bestCost = c;
        }
      }
      changed |= best != labels[t];
      labels[t] = best;
    }
    if (!changed)
      break;
  }

  for (int round = 0; round < kCleanupRounds; ++round)
    if (!mergeIslands(topo, area, edgeLength, labels) &&
      !separateOpposites(surface, topo, area, normal, labels))
      break;
  return labels;
}

} // namespace pillow
