#include "segmentation/SegmentationFromLabels.h"

#include <stdexcept>

namespace pillow
{

namespace
{

std::string pairName(int a, int b)
{
  return "patches " + std::to_string(a) + " and " + std::to_string(b) + " (" + patchName(a) + ", " +
    patchName(b) + ")";
}

[[noreturn]] void fail(const std::string& message) { throw std::runtime_error(message); }

// Each patch one edge-connected component.
void checkComponents(const SurfaceTopology& topo, const std::vector<int>& labels)
{
  int count = 0;
  const std::vector<int> component = labelComponents(topo, labels, count);
  std::vector<char> seen(count, 0);
  std::array<int, 6> components{};
  for (size_t t = 0; t < labels.size(); ++t)
    if (!seen[component[t]])
    {
      seen[component[t]] = 1;
      ++components[labels[t]];
    }
  for (int p = 0; p < 6; ++p)
    if (components[p] != 1)
      fail("patch " + std::to_string(p) + " has " + std::to_string(components[p]) + " components");
}

// Each patch a disk: Euler characteristic V - E + F = 1 and one simple boundary cycle.
void checkDisks(const TriMesh& surface, const SurfaceTopology& topo, const std::vector<int>& labels,
  const std::vector<unsigned char>& vertexPatches)
{
  const int nt = static_cast<int>(labels.size());
  const int nv = static_cast<int>(surface.vertices.rows());
  std::array<long, 6> faces{}, boundaryHalfEdges{}, vertices{};
  std::vector<std::array<int, 6>> successor(nv);
  for (auto& s : successor)
    s.fill(-1);
  for (int t = 0; t < nt; ++t)
  {
    const int p = labels[t];
    ++faces[p];
    for (int k = 0; k < 3; ++k)
      if (labels[topo.across(t, k)] != p)
      {
        ++boundaryHalfEdges[p];
        int& next = successor[surface.triangles(t, k)][p];
        if (next >= 0)
          fail("patch " + std::to_string(p) + " is not a disk (its boundary touches itself at vertex " +
            std::to_string(surface.triangles(t, k)) + ")");
        next = surface.triangles(t, (k + 1) % 3);
      }
  }
  for (int v = 0; v < nv; ++v)
    for (int p = 0; p < 6; ++p)
      vertices[p] += (vertexPatches[v] >> p) & 1;
  for (int p = 0; p < 6; ++p)
  {
    const long edges = (3 * faces[p] + boundaryHalfEdges[p]) / 2;
    if (vertices[p] - edges + faces[p] != 1)
      fail("patch " + std::to_string(p) + " is not a disk");
    int start = -1;
    for (int v = 0; v < nv && start < 0; ++v)
      if (successor[v][p] >= 0)
        start = v;
    long length = 0;
    for (int v = start; length == 0 || v != start; v = successor[v][p])
      ++length;
    if (length != boundaryHalfEdges[p])
      fail("patch " + std::to_string(p) + " is not a disk (its boundary has several loops)");
  }
}

// Opposite patches share no vertex; the others share an edge.
void checkAdjacency(const SurfaceTopology& topo, const std::vector<int>& labels,
  const std::vector<unsigned char>& vertexPatches)
{
  for (unsigned char m : vertexPatches)
    for (int d = 0; d < 3; ++d)
      if (((m >> (2 * d)) & 3) == 3)
        fail(pairName(2 * d, 2 * d + 1) + " touch");
  std::array<std::array<bool, 6>, 6> meet{};
  for (size_t t = 0; t < labels.size(); ++t)
    for (int k = 0; k < 3; ++k)
      meet[labels[t]][labels[topo.across(t, k)]] = true;
  for (int a = 0; a < 6; ++a)
    for (int b = a + 1; b < 6; ++b)
      if (a / 2 != b / 2 && !meet[a][b])
        fail(pairName(a, b) + " do not meet");
}

// Patch labels around vertex v in counter-clockwise order seen from outside, runs merged.
std::vector<int> labelsAroundVertex(const TriMesh& surface, const SurfaceTopology& topo,
  const std::vector<int>& labels, int v)
{
  std::vector<int> around;
  const int t0 = *topo.vertexTriangles.begin(v);
  int t = t0;
  for (int guard = 0; guard <= topo.vertexTriangles.size(v); ++guard)
  {
    if (around.empty() || around.back() != labels[t])
      around.push_back(labels[t]);
    // Triangle (v, p, q) is followed counter-clockwise by the one across its edge (q, v).
    t = topo.across(t, (localIndex(surface, t, v) + 2) % 3);
    if (t == t0)
      break;
  }
  if (around.size() > 1 && around.front() == around.back())
    around.pop_back();
  return around;
}

// The vertices along the curve between patches p and q from corner vertex a to b.
std::vector<int> walkInterface(const std::vector<std::vector<std::array<int, 2>>>& interfaces,
  int key, int a, int b)
{
  std::vector<int> chain{ a };
  int previous = -1, current = a;
  while (current != b)
  {
    int next = -1;
    for (const auto& e : interfaces[current])
      if (e[1] == key && e[0] != previous)
      {
        next = e[0];
        break;
      }
    if (next < 0 || chain.size() > interfaces.size())
      fail("the boundary curve between corners at vertices " + std::to_string(a) + " and " +
        std::to_string(b) + " is broken");
    previous = current;
    current = next;
    chain.push_back(current);
  }
  return chain;
}

CubeSegmentation checkLabels(const TriMesh& surface, const SurfaceTopology& topo,
  const std::vector<int>& labels)
{
  const int nt = static_cast<int>(surface.triangles.rows());
  const int nv = static_cast<int>(surface.vertices.rows());
  if (static_cast<int>(labels.size()) != nt)
    fail("PatchId has " + std::to_string(labels.size()) + " values, expected one per boundary triangle (" +
      std::to_string(nt) + ")");
  std::array<int, 6> count{};
  for (int t = 0; t < nt; ++t)
  {
    if (labels[t] < 0 || labels[t] > 5)
      fail("PatchId " + std::to_string(labels[t]) + " at triangle " + std::to_string(t) +
        " is not a patch id 0..5");
    ++count[labels[t]];
  }
  for (int p = 0; p < 6; ++p)
    if (count[p] == 0)
      fail("patch " + std::to_string(p) + " (" + patchName(p) + ") is empty");

  std::vector<unsigned char> vertexPatches(nv, 0);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k)
      vertexPatches[surface.triangles(t, k)] |= static_cast<unsigned char>(1u << labels[t]);

  checkComponents(topo, labels);
  checkDisks(surface, topo, labels, vertexPatches);
  checkAdjacency(topo, labels, vertexPatches);

  CubeSegmentation seg;
  seg.patchOfTriangle = labels;
  seg.cornerVertex.fill(-1);
  std::vector<int> corners;
  for (int v = 0; v < nv; ++v)
  {
    const int n = __builtin_popcount(vertexPatches[v]);
    if (n > 3)
      fail("vertex " + std::to_string(v) + " joins " + std::to_string(n) + " patches (a corner joins 3)");
    if (n == 3)
      corners.push_back(v);
  }
  if (corners.size() != 8)
    fail("found " + std::to_string(corners.size()) + " corners where three patches meet, expected 8");
  for (int p = 0; p < 6; ++p)
  {
    int curves = 0;
    for (int v : corners)
      curves += (vertexPatches[v] >> p) & 1;
    if (curves != 4)
      fail("patch " + std::to_string(p) + " has " + std::to_string(std::max(curves, 1)) +
        " boundary curves, expected 4");
  }
  for (int v : corners)
  {
    const unsigned m = vertexPatches[v];
    const int i = (m >> 1) & 1, j = (m >> 3) & 1, k = (m >> 5) & 1;
    const int c = i + 2 * j + 4 * k;
    if (seg.cornerVertex[c] >= 0)
      fail("vertices " + std::to_string(seg.cornerVertex[c]) + " and " + std::to_string(v) +
        " are both corners of patches " + patchName(i) + ", " + patchName(2 + j) + ", " + patchName(4 + k));
    seg.cornerVertex[c] = v;
    // Seen from outside, the faces +X, +Y, +Z of corner (1,1,1) follow each other
    // counter-clockwise; every reflection of an axis reverses the order.
    const std::vector<int> around = labelsAroundVertex(surface, topo, labels, v);
    const int px = i, py = 2 + j, pz = 4 + k;
    const bool even = (i + j + k) % 2 == 1; // an odd number of '+' sides: sx*sy*sz > 0
    size_t at = 0;
    while (at < around.size() && around[at] != px)
      ++at;
    if (around.size() != 3 || at == 3)
      fail("the patches around corner vertex " + std::to_string(v) + " do not form a fan of three");
    if (around[(at + 1) % 3] != (even ? py : pz))
      fail("labels are mirrored (left-handed)");
  }

  std::vector<std::vector<std::array<int, 2>>> interfaces(nv);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k)
    {
      const int u = topo.across(t, k);
      if (labels[u] == labels[t])
        continue;
      const int key = std::min(labels[t], labels[u]) * 6 + std::max(labels[t], labels[u]);
      // Each interface edge once from each of its two half-edges: one direction per half-edge.
      interfaces[surface.triangles(t, k)].push_back({ surface.triangles(t, (k + 1) % 3), key });
      interfaces[surface.triangles(t, (k + 1) % 3)].push_back({ surface.triangles(t, k), key });
    }
  const auto edges = cubeEdgeCorners();
  for (int e = 0; e < 12; ++e)
  {
    const int a = edges[e][0], b = edges[e][1];
    const int along = __builtin_ctz(static_cast<unsigned>(a ^ b));
    std::array<int, 2> faces{};
    int n = 0;
    for (int d = 0; d < 3; ++d)
      if (d != along)
        faces[n++] = 2 * d + ((a >> d) & 1);
    seg.edgeChain[e] = walkInterface(interfaces, faces[0] * 6 + faces[1], seg.cornerVertex[a], seg.cornerVertex[b]);
  }
  seg.method = "labels";
  return seg;
}

} // namespace

CubeSegmentation segmentationFromLabels(const TriMesh& surface, const std::vector<int>& labels)
{
  return checkLabels(surface, surfaceTopology(surface), labels);
}

CubeSegmentation segmentationFromLabels(const TriMesh& surface, const SurfaceTopology& topo,
  const std::vector<int>& labels)
{
  return checkLabels(surface, topo, labels);
}

} // namespace pillow
