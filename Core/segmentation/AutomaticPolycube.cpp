#include "segmentation/AutomaticPolycube.h"

#include "mesh/SurfaceTopology.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <set>
#include <stdexcept>

namespace pillow
{

namespace
{
constexpr double kOpposite = 1e3; // opposite directions never meet along an edge of a polycube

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

// The label a set of triangles may take from its neighbours' labels: none opposite to a
// neighbour's, the least data cost; -1 where there are no neighbours.
int neighbourLabel(const LabelProblem& p, const std::vector<int>& tris, const std::set<int>& neighbours)
{
  int best = -1;
  double bestCost = 0.0, bestClash = 0.0;
  for (int l : neighbours)
  {
    double c = 0.0;
    for (int t : tris)
      c += p.cost[t][l];
    const double clash = static_cast<double>(std::count_if(neighbours.begin(), neighbours.end(),
      [&](int o) { return opposite(o, l); }));
    if (best < 0 || clash < bestClash || (clash == bestClash && c < bestCost))
    {
      best = l;
      bestCost = c;
      bestClash = clash;
    }
  }
  return best;
}

// One repair: the smallest chart below the share merged into a neighbour, else the smallest
// chart at a vertex where other than three charts of three axes meet. False when none is left.
bool repairOnce(const LabelProblem& p, double smallShare, std::vector<int>& label)
{
  int charts = 0;
  const std::vector<int> chart = labelComponents(p.topo, label, charts);
  std::vector<double> chartArea(charts, 0.0);
  std::vector<std::vector<int>> members(charts);
  for (size_t t = 0; t < label.size(); ++t)
  {
    chartArea[chart[t]] += p.area[t];
    members[chart[t]].push_back(static_cast<int>(t));
  }
  const double total = std::accumulate(chartArea.begin(), chartArea.end(), 0.0);
  std::vector<int> order(charts);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return chartArea[a] < chartArea[b]; });

  const auto relabel = [&](const std::vector<int>& tris, int c) {
    std::set<int> neighbours;
    for (int t : tris)
      for (int k = 0; k < 3; ++k)
        if (const int o = p.topo.across(t, k); chart[o] != c)
          neighbours.insert(label[o]);
    const int l = neighbourLabel(p, tris, neighbours);
    if (l < 0)
      return false;
    for (int t : tris)
      label[t] = l;
    return true;
  };
  if (charts > 1 && chartArea[order[0]] < smallShare * total)
    return relabel(members[order[0]], order[0]);

  // Vertices where the charts do not meet as at a polycube corner: the smallest chart there
  // gives up its triangles at the vertex.
  const auto nv = p.s.vertices.rows();
  int worstChart = -1;
  std::vector<int> worstFan;
  for (Eigen::Index v = 0; v < nv; ++v)
  {
    std::set<int> around;
    std::set<int> axes;
    for (const int* t = p.topo.vertexTriangles.begin(static_cast<int>(v)); t != p.topo.vertexTriangles.end(static_cast<int>(v)); ++t)
    {
      around.insert(chart[*t]);
      axes.insert(label[*t] / 2);
    }
    if (around.size() <= 2 && axes.size() == around.size())
      continue;
    if (around.size() == 3 && axes.size() == 3)
      continue;
    const int smallest = *std::min_element(around.begin(), around.end(),
      [&](int a, int b) { return chartArea[a] < chartArea[b]; });
    if (worstChart < 0 || chartArea[smallest] < chartArea[worstChart])
    {
      worstChart = smallest;
      worstFan.clear();
      for (const int* t = p.topo.vertexTriangles.begin(static_cast<int>(v)); t != p.topo.vertexTriangles.end(static_cast<int>(v)); ++t)
        if (chart[*t] == smallest)
          worstFan.push_back(*t);
    }
  }
  return worstChart >= 0 && relabel(worstFan, worstChart);
}
} // namespace

std::vector<int> polycubeLabelsOfDeformed(const TriMesh& deformed, const AutomaticPolycubeOptions& options)
{
  const LabelProblem p(deformed);
  std::vector<int> label(p.cost.size());
  for (size_t t = 0; t < label.size(); ++t)
    label[t] = static_cast<int>(std::min_element(p.cost[t].begin(), p.cost[t].end()) - p.cost[t].begin());
  compactLabels(p, options.smoothness, label);
  for (int round = 0; round < options.repairRounds && repairOnce(p, options.smallChartShare, label); ++round)
  {
  }
  return label;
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
