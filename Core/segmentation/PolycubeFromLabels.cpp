#include "segmentation/PolycubeFromLabels.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace pillow
{

namespace
{
using Lattice = std::array<int, 3>;

[[noreturn]] void refuse(const std::string& why)
{
  throw std::runtime_error("polycube labelling: " + why);
}

// Connected regions of one label, through shared edges.
std::vector<int> findCharts(const TriMesh& s, const std::vector<int>& label,
  const std::map<std::pair<int, int>, int>& edgeTriangle, int& charts)
{
  const auto nf = s.triangles.rows();
  std::vector<int> chart(static_cast<size_t>(nf), -1);
  charts = 0;
  for (Eigen::Index seed = 0; seed < nf; ++seed)
  {
    if (chart[seed] >= 0)
      continue;
    std::vector<int> stack{ static_cast<int>(seed) };
    chart[seed] = charts;
    while (!stack.empty())
    {
      const int t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const auto other = edgeTriangle.find({ s.triangles(t, (k + 1) % 3), s.triangles(t, k) });
        if (other == edgeTriangle.end())
          refuse("the surface is not closed");
        const int n = other->second;
        if (chart[n] < 0 && label[n] == label[t])
        {
          chart[n] = charts;
          stack.push_back(n);
        }
      }
    }
    ++charts;
  }
  return chart;
}

// The chart's boundary segments in its plane: per chain its two corner points.
struct ChartOutline
{
  int axis = 0;
  std::vector<std::array<Eigen::Vector3i, 2>> segments;

  // Even-odd rule for a point of the chart's plane off the lattice lines: a ray along the first
  // in-plane axis crosses the segments along the second.
  bool contains(const Eigen::Vector3d& p) const
  {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    bool inside = false;
    for (const auto& [a, b] : segments)
      if (a[u] == b[u] && a[u] > p[u] && std::min(a[v], b[v]) < p[v] && p[v] < std::max(a[v], b[v]))
        inside = !inside;
    return inside;
  }
};
} // namespace

LabelledPolycube polycubeFromLabels(const TriMesh& s, const std::vector<int>& label)
{
  const auto nf = s.triangles.rows();
  if (static_cast<Eigen::Index>(label.size()) != nf)
    refuse(std::to_string(label.size()) + " labels for " + std::to_string(nf) + " boundary triangles");
  for (int l : label)
    if (l < 0 || l > 5)
      refuse("label " + std::to_string(l) + " outside 0..5");
  std::map<std::pair<int, int>, int> edgeTriangle; // directed edge -> its triangle
  for (Eigen::Index t = 0; t < nf; ++t)
    for (int k = 0; k < 3; ++k)
      edgeTriangle[{ s.triangles(t, k), s.triangles(t, (k + 1) % 3) }] = static_cast<int>(t);

  LabelledPolycube out;
  DomainBoundary& d = out.boundary;
  int charts = 0;
  d.squareOfTriangle = findCharts(s, label, edgeTriangle, charts);
  d.squareLabel.assign(charts, 0);
  for (Eigen::Index t = 0; t < nf; ++t)
    d.squareLabel[d.squareOfTriangle[t]] = label[t];
  const auto axis = [&](int c) { return d.squareLabel[c] / 2; };

  // Each chart's plane: its triangles' mean coordinate along its axis, by area.
  std::vector<double> area(charts, 0.0), moment(charts, 0.0);
  for (Eigen::Index t = 0; t < nf; ++t)
  {
    const Eigen::Vector3d a = s.vertices.row(s.triangles(t, 0)), b = s.vertices.row(s.triangles(t, 1)),
                          c = s.vertices.row(s.triangles(t, 2));
    const int ch = d.squareOfTriangle[t];
    const double w = 0.5 * (b - a).cross(c - a).norm();
    area[ch] += w;
    moment[ch] += w * (a + b + c)[axis(ch)] / 3.0;
  }
  out.fittedPlane.resize(charts);
  for (int c = 0; c < charts; ++c)
    out.fittedPlane[c] = area[c] > 0 ? moment[c] / area[c] : 0.0;

  // Quantized planes: per axis in their order, a whole number of cells apart.
  const double tolerance = 1e-9 * (s.vertices.colwise().maxCoeff() - s.vertices.colwise().minCoeff()).norm();
  std::array<std::vector<int>, 3> byAxis;
  for (int c = 0; c < charts; ++c)
    byAxis[axis(c)].push_back(c);
  std::vector<double> gaps;
  for (auto& list : byAxis)
  {
    std::sort(list.begin(), list.end(), [&](int a, int b) { return out.fittedPlane[a] < out.fittedPlane[b]; });
    for (size_t i = 1; i < list.size(); ++i)
    {
      const double gap = out.fittedPlane[list[i]] - out.fittedPlane[list[i - 1]];
      if (gap > tolerance)
        gaps.push_back(gap);
    }
  }
  std::sort(gaps.begin(), gaps.end());
  const double unit = gaps.empty() ? 1.0 : gaps[gaps.size() / 2];
  std::vector<int> plane(charts, 0);
  for (const auto& list : byAxis)
    for (size_t i = 1; i < list.size(); ++i)
    {
      const double gap = out.fittedPlane[list[i]] - out.fittedPlane[list[i - 1]];
      plane[list[i]] = plane[list[i - 1]] +
        (gap > tolerance ? std::clamp(static_cast<int>(std::lround(gap / unit)), 1, kMaxCellsPerGap) : 0);
    }
  for (int c = 0; c < charts; ++c)
    d.squarePlane.push_back(plane[c]);

  // Corners: three charts of three axes; their point, the three planes.
  const auto nv = s.vertices.rows();
  std::vector<std::set<int>> around(static_cast<size_t>(nv));
  for (Eigen::Index t = 0; t < nf; ++t)
    for (int k = 0; k < 3; ++k)
      around[s.triangles(t, k)].insert(d.squareOfTriangle[t]);
  std::vector<int> cornerOf(static_cast<size_t>(nv), -1);
  for (Eigen::Index v = 0; v < nv; ++v)
  {
    if (around[v].size() < 3)
      continue;
    if (around[v].size() > 3)
      refuse(std::to_string(around[v].size()) + " charts meet at boundary vertex " + std::to_string(v));
    Eigen::Vector3d p = Eigen::Vector3d::Constant(NAN);
    for (int c : around[v])
      p[axis(c)] = plane[c];
    if (!p.allFinite())
      refuse("charts of one axis meet at boundary vertex " + std::to_string(v));
    cornerOf[v] = static_cast<int>(d.cornerVertex.size());
    d.cornerVertex.push_back(static_cast<int>(v));
    d.cornerPoint.push_back(p);
  }

  // Chains: the edges between two charts, walked from corner to corner.
  std::map<std::pair<int, int>, std::map<int, std::vector<int>>> between;
  for (const auto& [e, t] : edgeTriangle)
  {
    if (e.first > e.second)
      continue;
    const int a = d.squareOfTriangle[t], b = d.squareOfTriangle[edgeTriangle.at({ e.second, e.first })];
    if (a == b)
      continue;
    if (axis(a) == axis(b))
      refuse("charts of opposite directions meet at boundary vertex " + std::to_string(e.first));
    auto& links = between[{ std::min(a, b), std::max(a, b) }];
    links[e.first].push_back(e.second);
    links[e.second].push_back(e.first);
  }
  std::vector<ChartOutline> outline(charts);
  for (int c = 0; c < charts; ++c)
    outline[c].axis = axis(c);
  for (const auto& [pair, links] : between)
  {
    std::set<std::pair<int, int>> walked;
    size_t walkedVertices = 0;
    for (const auto& [start, next] : links)
    {
      if (cornerOf[start] < 0 || next.size() != 1 || walked.count({ start, next[0] }))
        continue;
      std::vector<int> chain{ start, next[0] };
      while (cornerOf[chain.back()] < 0)
      {
        const std::vector<int>& n = links.at(chain.back());
        if (n.size() != 2)
          refuse("charts " + std::to_string(pair.first) + " and " + std::to_string(pair.second) +
            " meet along a branching path");
        chain.push_back(n[0] == chain[chain.size() - 2] ? n[1] : n[0]);
      }
      walked.insert({ chain.back(), chain[chain.size() - 2] });
      walkedVertices += chain.size();
      const int from = cornerOf[chain.front()], to = cornerOf[chain.back()];
      const Eigen::Vector3i a = d.cornerPoint[from].cast<int>(), b = d.cornerPoint[to].cast<int>();
      if ((a - b).cwiseAbs().sum() == 0)
        refuse("the chain between charts " + std::to_string(pair.first) + " and " + std::to_string(pair.second) +
          " has no length on the quantized polycube");
      d.chains.push_back(chain);
      d.chainCorners.push_back({ from, to });
      outline[pair.first].segments.push_back({ a, b });
      outline[pair.second].segments.push_back({ a, b });
    }
    if (walkedVertices < links.size())
      refuse("charts " + std::to_string(pair.first) + " and " + std::to_string(pair.second) +
        " meet along a loop with no corner");
  }

  // The cells: the unit cubes inside the charts (a ray along +X crosses an odd number of X charts).
  Eigen::Vector3i lo = Eigen::Vector3i::Constant(INT32_MAX), hi = Eigen::Vector3i::Constant(INT32_MIN);
  for (const Eigen::Vector3d& p : d.cornerPoint)
  {
    lo = lo.cwiseMin(p.cast<int>());
    hi = hi.cwiseMax(p.cast<int>());
  }
  std::set<Lattice> cells;
  for (int k = lo[2]; k < hi[2]; ++k)
    for (int j = lo[1]; j < hi[1]; ++j)
      for (int i = lo[0]; i < hi[0]; ++i)
      {
        const Eigen::Vector3d centre(i + 0.5, j + 0.5, k + 0.5);
        bool inside = false;
        for (int c : byAxis[0])
          if (plane[c] > centre[0] && outline[c].contains(centre))
            inside = !inside;
        if (inside)
        {
          cells.insert({ i, j, k });
          out.cells.push_back({ i, j, k });
        }
      }
  if (out.cells.empty())
    refuse("the quantized charts enclose no cell");
  d.volume = static_cast<double>(out.cells.size());

  // The cells' boundary squares must be the charts': each on one chart of its direction and
  // plane, every chart covered.
  std::vector<int> squaresOn(charts, 0);
  int stray = 0;
  for (const Lattice& c : cells)
    for (int side = 0; side < 6; ++side)
    {
      const int a = side / 2, up = side % 2;
      Lattice beyond = c;
      beyond[a] += up ? 1 : -1;
      if (cells.count(beyond))
        continue;
      Eigen::Vector3d centre(c[0] + 0.5, c[1] + 0.5, c[2] + 0.5);
      centre[a] = c[a] + up;
      int on = -1;
      for (int ch : byAxis[a])
        if (d.squareLabel[ch] == side && plane[ch] == centre[a] && outline[ch].contains(centre))
          on = on < 0 ? ch : -2;
      if (on < 0)
        ++stray;
      else
        ++squaresOn[on];
    }
  int empty = 0;
  for (int c = 0; c < charts; ++c)
    empty += squaresOn[c] == 0;
  if (stray || empty)
    refuse("the quantized charts do not bound the cells (" + std::to_string(stray) + " boundary squares off their charts, " +
      std::to_string(empty) + " charts without a square)");
  return out;
}

} // namespace pillow
