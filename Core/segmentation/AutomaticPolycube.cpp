#include "segmentation/AutomaticPolycube.h"

#include "mesh/SurfaceTopology.h"

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

namespace pillow
{

namespace
{
constexpr double kOpposite = 1e3; // opposite directions never meet along an edge of a polycube
constexpr double kWholeChartShares = 5; // a chart at a defect merged whole: up to 5 small-chart shares

struct LabelProblem
{
  const TriMesh& s;
  SurfaceTopology topo;
  std::vector<std::array<double, 6>> cost; // per triangle and label: area (1 - n . axis)
  std::vector<double> area;
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> edgeLength;

  explicit LabelProblem(const TriMesh& surface) : s(surface), topo(surfaceTopology(surface))
  {
    const auto nf = s.triangles.rows();
    cost.resize(nf);
    area.resize(nf);
    edgeLength.resize(nf, 3);
    for (Eigen::Index t = 0; t < nf; ++t)
    {
      const Eigen::Vector3d a = s.vertices.row(s.triangles(t, 0)), b = s.vertices.row(s.triangles(t, 1)),
                            c = s.vertices.row(s.triangles(t, 2));
      const Eigen::Vector3d n2 = (b - a).cross(c - a);
      area[t] = 0.5 * n2.norm();
      const Eigen::Vector3d n = area[t] > 0 ? Eigen::Vector3d(n2 / n2.norm()) : Eigen::Vector3d::Zero();
      for (int l = 0; l < 6; ++l)
        cost[t][l] = area[t] * (1.0 - (l % 2 ? 1.0 : -1.0) * n[l / 2]);
      edgeLength.row(t) << (b - a).norm(), (c - b).norm(), (a - c).norm();
    }
  }
};

bool opposite(int a, int b) { return a != b && a / 2 == b / 2; }

// Iterated conditional modes on cost + smoothness * boundary length, in triangle order.
void compactLabels(const LabelProblem& p, double smoothness, std::vector<int>& label)
{
  const auto nf = static_cast<Eigen::Index>(label.size());
  const double meanArea = std::accumulate(p.area.begin(), p.area.end(), 0.0) / static_cast<double>(nf);
  const double meanEdge = p.edgeLength.mean();
  const double w = smoothness * meanArea / meanEdge;
  for (int sweep = 0; sweep < 100; ++sweep)
  {
    int changed = 0;
    for (Eigen::Index t = 0; t < nf; ++t)
    {
      int best = label[t];
      double bestEnergy = 0.0;
      for (int l = 0; l < 6; ++l)
      {
        double e = p.cost[t][l];
        for (int k = 0; k < 3; ++k)
        {
          const int o = label[p.topo.across(t, k)];
          if (o != l)
            e += w * p.edgeLength(t, k) * (opposite(o, l) ? kOpposite : 1.0);
        }
        if (l == 0 || e < bestEnergy)
        {
          bestEnergy = e;
          best = l;
        }
      }
      if (best != label[t])
      {
        label[t] = best;
        ++changed;
      }
    }
    if (changed == 0)
      return;
  }
}

// The label a set of triangles may take: one of its neighbours' labels opposite to none of
// them (a merge), else a label opposite to none of them (a chart of its own), the least data
// cost first; -1 where every label is opposite to a neighbour's.
int clashFreeLabel(const LabelProblem& p, const std::vector<int>& tris, const std::set<int>& neighbours)
{
  const auto clashes = [&](int l) {
    return std::any_of(neighbours.begin(), neighbours.end(), [&](int o) { return opposite(o, l); });
  };
  const auto cheapest = [&](bool merge) {
    int best = -1;
    double bestCost = 0.0;
    for (int l = 0; l < 6; ++l)
    {
      if (clashes(l) || (merge && !neighbours.count(l)))
        continue;
      double c = 0.0;
      for (int t : tris)
        c += p.cost[t][l];
      if (best < 0 || c < bestCost)
      {
        best = l;
        bestCost = c;
      }
    }
    return best;
  };
  const int merged = cheapest(true);
  return merged >= 0 ? merged : cheapest(false);
}

struct Charts
{
  std::vector<int> of;                 // per triangle
  std::vector<double> area;            // per chart
  std::vector<std::vector<int>> members;
};

Charts chartsOf(const LabelProblem& p, const std::vector<int>& label)
{
  Charts c;
  int count = 0;
  c.of = labelComponents(p.topo, label, count);
  c.area.assign(count, 0.0);
  c.members.resize(count);
  for (size_t t = 0; t < label.size(); ++t)
  {
    c.area[c.of[t]] += p.area[t];
    c.members[c.of[t]].push_back(static_cast<int>(t));
  }
  return c;
}

// Whether the labels around vertex v meet as on a polycube: one label, or two or three of as
// many axes, each one run around v (the fan's edges at v change label as often as there are
// labels).
bool meetsAsOnPolycube(const LabelProblem& p, const std::vector<int>& label, int v)
{
  std::set<int> labels, axes;
  int changes = 0;
  for (const int* t = p.topo.vertexTriangles.begin(v); t != p.topo.vertexTriangles.end(v); ++t)
  {
    labels.insert(label[*t]);
    axes.insert(label[*t] / 2);
    for (int k = 0; k < 3; ++k) // the fan edge leaving v in this triangle
      if (p.s.triangles(*t, k) == v && label[p.topo.across(*t, k)] != label[*t])
        ++changes;
  }
  const int n = static_cast<int>(labels.size());
  return n == 1 || (n <= 3 && static_cast<int>(axes.size()) == n && changes == n);
}

// What the repairs lower: vertices not meeting as on a polycube and edges between opposite
// directions, counted at the corners and edges of the triangles tris.
int localDefects(const LabelProblem& p, const std::vector<int>& label, const std::vector<int>& tris)
{
  std::set<int> vertices;
  int defects = 0;
  for (int t : tris)
    for (int k = 0; k < 3; ++k)
    {
      vertices.insert(p.s.triangles(t, k));
      defects += opposite(label[t], label[p.topo.across(t, k)]);
    }
  for (int v : vertices)
    defects += !meetsAsOnPolycube(p, label, v);
  return defects;
}

// Relabels tris (all of chart `own`) by clashFreeLabel of the labels across their edges, kept
// where the defects around them drop (merge: do not rise, and the label is a neighbour's, so a
// chart is gone): every kept repair lowers a bounded count, the repairs end.
bool relabel(const LabelProblem& p, const Charts& c, const std::vector<int>& tris, int own, bool merge,
  std::vector<int>& label)
{
  std::set<int> neighbours;
  for (int t : tris)
    for (int k = 0; k < 3; ++k)
      if (const int o = p.topo.across(t, k); c.of[o] != own)
        neighbours.insert(label[o]);
  const int l = clashFreeLabel(p, tris, neighbours);
  if (l < 0 || l == label[tris.front()] || (merge && !neighbours.count(l)))
    return false;
  const int before = localDefects(p, label, tris);
  std::vector<int> old;
  for (int t : tris)
  {
    old.push_back(label[t]);
    label[t] = l;
  }
  const int after = localDefects(p, label, tris);
  if (merge ? after <= before : after < before)
    return true;
  for (size_t i = 0; i < tris.size(); ++i)
    label[tris[i]] = old[i];
  return false;
}

// One repair, the first of: the smallest chart below the share merged into a neighbour; the
// triangle of the smaller chart at an edge between opposite directions; the smallest chart's
// triangles at a vertex where the labels do not meet as on a polycube. False when none is left
// (or none lowers the defects).
bool repairOnce(const LabelProblem& p, double smallShare, std::vector<int>& label)
{
  const Charts c = chartsOf(p, label);
  const int charts = static_cast<int>(c.area.size());
  const double total = std::accumulate(c.area.begin(), c.area.end(), 0.0);
  std::vector<int> order(charts);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return c.area[a] < c.area[b]; });
  // Charts with one neighbour (an island: its boundary a loop without a corner) are no face.
  std::vector<std::set<int>> neighbourCharts(charts);
  for (size_t t = 0; t < label.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (const int o = p.topo.across(static_cast<Eigen::Index>(t), k); c.of[o] != c.of[t])
        neighbourCharts[c.of[t]].insert(c.of[o]);
  for (int ch : order)
    if (charts > 1 && (c.area[ch] < smallShare * total || neighbourCharts[ch].size() == 1) &&
      relabel(p, c, c.members[ch], ch, true, label))
      return true;

  const auto nf = static_cast<Eigen::Index>(label.size());
  for (Eigen::Index t = 0; t < nf; ++t)
    for (int k = 0; k < 3; ++k)
      if (const int o = p.topo.across(t, k); opposite(label[t], label[o]))
      {
        const int small = c.area[c.of[t]] <= c.area[c.of[o]] ? static_cast<int>(t) : o;
        if (relabel(p, c, { small }, c.of[small], false, label))
          return true;
      }

  // Per chart at such a vertex its triangles there, the smallest chart first.
  std::vector<std::pair<int, std::vector<int>>> fans;
  for (int v = 0; v < static_cast<int>(p.s.vertices.rows()); ++v)
  {
    if (meetsAsOnPolycube(p, label, v))
      continue;
    std::map<int, std::vector<int>> byChart;
    for (const int* t = p.topo.vertexTriangles.begin(v); t != p.topo.vertexTriangles.end(v); ++t)
      byChart[c.of[*t]].push_back(*t);
    for (auto& [ch, tris] : byChart)
      fans.emplace_back(ch, std::move(tris));
  }
  std::stable_sort(fans.begin(), fans.end(), [&](const auto& a, const auto& b) { return c.area[a.first] < c.area[b.first]; });
  for (const auto& [ch, tris] : fans)
    if (relabel(p, c, tris, ch, false, label))
      return true;
  // Where no fan's relabelling lowers the defects: a chart there merged whole, if small.
  for (const auto& [ch, tris] : fans)
    if (c.area[ch] < kWholeChartShares * smallShare * total && relabel(p, c, c.members[ch], ch, true, label))
      return true;
  return false;
}
} // namespace

std::vector<int> repairPolycubeLabels(const TriMesh& surface, std::vector<int> label,
  const AutomaticPolycubeOptions& options)
{
  const LabelProblem p(surface);
  compactLabels(p, options.smoothness, label);
  for (int round = 0; round < options.repairRounds && repairOnce(p, options.smallChartShare, label); ++round)
  {
  }
  return label;
}

std::vector<int> nearestDirectionLabels(const TriMesh& s)
{
  std::vector<int> label(static_cast<size_t>(s.triangles.rows()));
  for (Eigen::Index t = 0; t < s.triangles.rows(); ++t)
  {
    const Eigen::Vector3d a = s.vertices.row(s.triangles(t, 0));
    const Eigen::Vector3d n =
      (Eigen::Vector3d(s.vertices.row(s.triangles(t, 1))) - a).cross(Eigen::Vector3d(s.vertices.row(s.triangles(t, 2))) - a);
    Eigen::Index d = 0;
    n.cwiseAbs().maxCoeff(&d);
    label[t] = static_cast<int>(2 * d + (n[d] > 0));
  }
  return label;
}

std::vector<int> polycubeLabelsOfDeformed(const TriMesh& deformed, const AutomaticPolycubeOptions& options)
{
  return repairPolycubeLabels(deformed, nearestDirectionLabels(deformed), options);
}

AutomaticPolycube automaticPolycube(const TetMesh& mesh, const TetBoundary& boundary,
  const AutomaticPolycubeOptions& options)
{
  AutomaticPolycube out;
  out.deformation = deformTowardsPolycube(mesh, boundary, options.deformation);
  TriMesh deformed = boundary.surface;
  for (Eigen::Index i = 0; i < boundary.tetVertex.size(); ++i)
    deformed.vertices.row(i) = out.deformation.vertices.row(boundary.tetVertex[i]);
  out.labels = polycubeLabelsOfDeformed(deformed, options);
  out.polycube = polycubeFromLabels(deformed, out.labels);
  return out;
}

} // namespace pillow
