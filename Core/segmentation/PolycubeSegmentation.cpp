#include "segmentation/PolycubeSegmentation.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace pillow
{

namespace
{
using Lattice = std::array<int, 3>;

std::string pointName(const Lattice& p)
{
  return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) + ")";
}

Lattice toLattice(const Eigen::Vector3i& p) { return { p[0], p[1], p[2] }; }
} // namespace

std::array<Eigen::Vector3i, 4> squareCorners(const PillowedPolycube& polycube, int s)
{
  const int side = polycube.frustumOf[s][1], d = side / 2, up = side % 2;
  // As the frustum's outer face: local (a, b) along (d+1, d+2) on a '-' side, (d+2, d+1) on a '+'
  // side, with its third axis pointing inward, so (a, b) runs counterclockwise seen from outside.
  const int a = up ? (d + 2) % 3 : (d + 1) % 3, b = up ? (d + 1) % 3 : (d + 2) % 3;
  const Eigen::Vector3d o = polycube.corners[polycube.cores + s][0];
  Eigen::Vector3i base(static_cast<int>(o[0]), static_cast<int>(o[1]), static_cast<int>(o[2]));
  std::array<Eigen::Vector3i, 4> c;
  c.fill(base);
  c[1][a] += 1;
  c[2][a] += 1;
  c[2][b] += 1;
  c[3][b] += 1;
  return c;
}

DomainBoundary polycubeDomainBoundary(const TriMesh& surface, const std::vector<int>& squareOfTriangle,
  const PillowedPolycube& polycube)
{
  const int squares = static_cast<int>(polycube.frustumOf.size());
  const auto nf = surface.triangles.rows();
  if (static_cast<Eigen::Index>(squareOfTriangle.size()) != nf)
    throw std::runtime_error("polycube labels: " + std::to_string(squareOfTriangle.size()) + " labels for " +
      std::to_string(nf) + " boundary triangles");
  for (int s : squareOfTriangle)
    if (s < 0 || s >= squares)
      throw std::runtime_error("polycube labels: square " + std::to_string(s) + " outside 0.." +
        std::to_string(squares - 1));

  DomainBoundary d;
  d.squareOfTriangle = squareOfTriangle;
  std::vector<std::set<Lattice>> cornersOf(squares);
  for (int s = 0; s < squares; ++s)
  {
    const int side = polycube.frustumOf[s][1];
    d.squareLabel.push_back(side);
    const auto c = squareCorners(polycube, s);
    d.squarePlane.push_back(c[0][side / 2]);
    for (const auto& p : c)
      cornersOf[s].insert(toLattice(p));
  }
  d.volume = static_cast<double>(polycube.cores);

  // The squares around each vertex.
  const auto nv = surface.vertices.rows();
  std::vector<std::set<int>> around(static_cast<size_t>(nv));
  for (Eigen::Index t = 0; t < nf; ++t)
    for (int k = 0; k < 3; ++k)
      around[surface.triangles(t, k)].insert(squareOfTriangle[t]);

  // Corners: the polycube vertex every square around the vertex has.
  std::map<Lattice, int> cornerAt;
  for (Eigen::Index v = 0; v < nv; ++v)
  {
    if (around[v].size() < 3)
      continue;
    std::set<Lattice> common = cornersOf[*around[v].begin()];
    for (int s : around[v])
    {
      std::set<Lattice> both;
      std::set_intersection(common.begin(), common.end(), cornersOf[s].begin(), cornersOf[s].end(),
        std::inserter(both, both.begin()));
      common.swap(both);
    }
    if (common.size() != 1)
      throw std::runtime_error("polycube labels: the " + std::to_string(around[v].size()) +
        " squares at boundary vertex " + std::to_string(v) + " meet at no corner of the polycube");
    const Lattice p = *common.begin();
    if (!cornerAt.emplace(p, static_cast<int>(v)).second)
      throw std::runtime_error("polycube labels: two boundary vertices at the polycube corner " + pointName(p));
  }
  for (const auto& c : cornersOf)
    for (const Lattice& p : c)
      if (!cornerAt.count(p))
        throw std::runtime_error("polycube labels: no boundary vertex where the squares meet at " + pointName(p));
  std::map<Lattice, int> cornerIndex;
  for (const auto& [p, v] : cornerAt)
  {
    cornerIndex[p] = static_cast<int>(d.cornerVertex.size());
    d.cornerVertex.push_back(v);
    d.cornerPoint.emplace_back(p[0], p[1], p[2]);
  }

  // Chains: the surface edges between the triangles of two squares, per pair, walked from the
  // corner at the smaller lattice point of the edge the two squares share.
  std::map<std::pair<int, int>, int> edgeTriangle; // directed edge -> triangle
  for (Eigen::Index t = 0; t < nf; ++t)
    for (int k = 0; k < 3; ++k)
      edgeTriangle[{ surface.triangles(t, k), surface.triangles(t, (k + 1) % 3) }] = static_cast<int>(t);
  std::map<std::pair<int, int>, std::map<int, std::vector<int>>> between; // square pair -> vertex links
  for (const auto& [e, t] : edgeTriangle)
  {
    const auto other = edgeTriangle.find({ e.second, e.first });
    if (other == edgeTriangle.end() || e.first > e.second)
      continue;
    const int a = squareOfTriangle[t], b = squareOfTriangle[other->second];
    if (a == b)
      continue;
    auto& links = between[{ std::min(a, b), std::max(a, b) }];
    links[e.first].push_back(e.second);
    links[e.second].push_back(e.first);
  }
  for (const auto& [pair, links] : between)
  {
    std::vector<Lattice> shared;
    std::set_intersection(cornersOf[pair.first].begin(), cornersOf[pair.first].end(),
      cornersOf[pair.second].begin(), cornersOf[pair.second].end(), std::back_inserter(shared));
    const std::string name = "squares " + std::to_string(pair.first) + " and " + std::to_string(pair.second);
    if (shared.size() != 2)
      throw std::runtime_error("polycube labels: " + name + " meet where the polycube's squares do not");
    std::vector<int> chain{ cornerAt.at(shared[0]) };
    const int last = cornerAt.at(shared[1]);
    while (chain.back() != last)
    {
      const auto it = links.find(chain.back());
      int next = -1;
      if (it != links.end())
        for (int w : it->second)
          if (chain.size() < 2 || w != chain[chain.size() - 2])
            next = next < 0 ? w : -2;
      if (next < 0 || chain.size() > links.size())
        throw std::runtime_error("polycube labels: where " + name + " meet is not one path between their corners");
      chain.push_back(next);
    }
    if (chain.size() != links.size())
      throw std::runtime_error("polycube labels: where " + name + " meet is not one path between their corners");
    d.chains.push_back(chain);
    d.chainCorners.push_back({ cornerIndex.at(shared[0]), cornerIndex.at(shared[1]) });
  }
  for (int a = 0; a < squares; ++a)
    for (int b = a + 1; b < squares; ++b)
    {
      std::vector<Lattice> shared;
      std::set_intersection(cornersOf[a].begin(), cornersOf[a].end(), cornersOf[b].begin(), cornersOf[b].end(),
        std::back_inserter(shared));
      if (shared.size() == 2 && !between.count({ a, b }))
        throw std::runtime_error("polycube labels: squares " + std::to_string(a) + " and " + std::to_string(b) +
          " share an edge of the polycube but no edge of the surface");
    }
  return d;
}

} // namespace pillow
