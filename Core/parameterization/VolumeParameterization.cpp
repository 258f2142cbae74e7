#include "parameterization/VolumeParameterization.h"

#include "mesh/GradientFit.h"
#include "mesh/TetEdgeSplit.h"
#include "parameterization/StretchMinimizingMap.h"


#include <algorithm>
#include <bitset>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pillow
{

using Tets = Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>;

double signedTetVolume(const Eigen::MatrixX3d& x, const Tets& tets, Eigen::Index t)
{
  const Eigen::RowVector3d a = x.row(tets(t, 0));
  return (x.row(tets(t, 1)) - a).dot((x.row(tets(t, 2)) - a).cross(x.row(tets(t, 3)) - a)) / 6.0;
}

int countInvertedTets(const Eigen::MatrixX3d& x, const Tets& tets)
{
  int n = 0;
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
    n += signedTetVolume(x, tets, t) <= 0;
  return n;
}

namespace
{
int popcount(unsigned m) { return static_cast<int>(std::bitset<8>(m).count()); }

// Local index of the vertex of boundary triangle f's tet that is not on f.
int oppositeLocal(const TetMesh& mesh, const TetBoundary& boundary, Eigen::Index f)
{
  const int t = boundary.faceTet(f);
  const auto tri = boundary.surface.triangles.row(f);
  for (int k = 0; k < 4; ++k)
  {
    const int s = boundary.surfaceVertex(mesh.tets(t, k));
    if (s != tri[0] && s != tri[1] && s != tri[2])
      return k;
  }
  return -1;
}

// Patch labels of the tet faces (-1: inner face) from the segmentation of the boundary.
TetFaceLabels boundaryFaceLabels(const TetMesh& mesh, const TetBoundary& boundary, const std::vector<int>& patch)
{
  TetFaceLabels labels = TetFaceLabels::Constant(mesh.tets.rows(), 4, -1);
  for (Eigen::Index f = 0; f < boundary.surface.triangles.rows(); ++f)
    labels(boundary.faceTet(f), oppositeLocal(mesh, boundary, f)) = patch[f];
  return labels;
}

// Splits, until there are none, the inner edges with both ends on the boundary (a tet spanned
// by boundary vertices alone cannot adapt to the boundary map) and the boundary edges inside a
// patch with both ends on one cube edge; mask[v] = set of labels at vertex v, label[s] that of
// square s.
int splitConstrainedEdges(TetEdgeSplitter& splitter, std::vector<unsigned>& mask, const std::vector<int>& label)
{
  std::vector<std::array<int, 2>> work;
  for (int t = 0; t < splitter.tetCount(); ++t)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
      {
        const int a = splitter.tet(t)[i], b = splitter.tet(t)[j];
        work.push_back({ std::min(a, b), std::max(a, b) });
      }
  std::sort(work.begin(), work.end());
  work.erase(std::unique(work.begin(), work.end()), work.end());
  std::reverse(work.begin(), work.end()); // processed from the back: ascending order

  int splits = 0;
  std::vector<int> faces;
  while (!work.empty())
  {
    const auto [a, b] = work.back();
    work.pop_back();
    if (!splitter.edgeFaceLabels(a, b, faces))
      continue;
    const unsigned common = mask[a] & mask[b];
    const bool inner = faces.empty();
    const bool insidePatch = faces.size() == 2 && faces[0] == faces[1];
    if (!(inner && common) && !(insidePatch && popcount(common) >= 2))
      continue;
    const int m = splitter.split(a, b);
    mask.push_back(inner ? 0u : 1u << label[faces[0]]);
    ++splits;
    for (int t : splitter.vertexTets(m))
      for (int v : splitter.tet(t))
        if (v != m)
          work.push_back({ std::min(v, m), std::max(v, m) });
  }
  return splits;
}

// Splits at its centroid each inner face whose three vertices share a patch (after
// splitConstrainedEdges its edges are boundary edges: the cross-section of an arm three
// vertices round). The boundary map puts such a face in its cube face, where the tets on both
// sides of it cannot both be positive. Returns how many.
int splitConstrainedFaces(TetEdgeSplitter& splitter, std::vector<unsigned>& mask)
{
  const TetMesh mesh = splitter.mesh();
  const TetFaceLabels labels = splitter.faceLabels();
  std::vector<std::array<int, 3>> innerFaces;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    for (int k = 0; k < 4; ++k)
    {
      const std::array<int, 3> f = { mesh.tets(t, kTetFaces[k][0]), mesh.tets(t, kTetFaces[k][1]),
        mesh.tets(t, kTetFaces[k][2]) };
      if (labels(t, k) < 0 && (mask[f[0]] & mask[f[1]] & mask[f[2]]))
        innerFaces.push_back(f);
    }
  int splits = 0;
  for (const auto& f : innerFaces)
    if (splitter.splitFace(f[0], f[1], f[2]) >= 0) // -1: the face's other tet split it already
    {
      mask.push_back(0u);
      ++splits;
    }
  return splits;
}

// Tets with four boundary vertices and no inner edge (after splitConstrainedEdges) are caps:
// three faces on the boundary. The boundary map makes them flat when all four vertices land
// on one cube face; their inner face is split at its centroid, a free vertex. Returns how many.
int splitFlatCaps(TetEdgeSplitter& splitter, std::vector<unsigned>& mask, Eigen::MatrixX3d& u)
{
  const TetMesh mesh = splitter.mesh();
  const TetFaceLabels labels = splitter.faceLabels();
  const double flat = 1e-9 / static_cast<double>(std::max<Eigen::Index>(1, mesh.tets.rows()));
  std::vector<std::array<int, 3>> innerFaces;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
  {
    bool allBoundary = true;
    for (int k = 0; k < 4; ++k)
      allBoundary = allBoundary && mask[mesh.tets(t, k)] != 0;
    if (allBoundary && signedTetVolume(u, mesh.tets, t) <= flat)
      for (int k = 0; k < 4; ++k)
        if (labels(t, k) < 0)
          innerFaces.push_back({ mesh.tets(t, kTetFaces[k][0]), mesh.tets(t, kTetFaces[k][1]),
            mesh.tets(t, kTetFaces[k][2]) });
  }
  int splits = 0;
  for (const auto& f : innerFaces)
  {
    const int m = splitter.splitFace(f[0], f[1], f[2]);
    if (m < 0)
      continue; // already cut by an earlier cap's split
    mask.push_back(0u);
    u.conservativeResize(m + 1, 3);
    u.row(m) = (u.row(f[0]) + u.row(f[1]) + u.row(f[2])) / 3.0;
    ++splits;
  }
  return splits;
}

// Splits the inner edges of the tets inverted in u; returns how many.
int splitEdgesOfInvertedTets(TetEdgeSplitter& splitter, std::vector<unsigned>& mask, Eigen::MatrixX3d& u)
{
  const TetMesh mesh = splitter.mesh();
  std::vector<std::array<int, 2>> edges;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    if (signedTetVolume(u, mesh.tets, t) <= 0)
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
          edges.push_back({ std::min(mesh.tets(t, i), mesh.tets(t, j)), std::max(mesh.tets(t, i), mesh.tets(t, j)) });
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  int splits = 0;
  std::vector<int> faces;
  for (const auto& [a, b] : edges)
    if (splitter.edgeFaceLabels(a, b, faces) && faces.empty())
    {
      const int m = splitter.split(a, b);
      mask.push_back(0u);
      u.conservativeResize(m + 1, 3);
      u.row(m) = 0.5 * (u.row(a) + u.row(b));
      ++splits;
    }
  return splits;
}

// Corners, edge chains (chord length) and squares (mean-value map, stretch-minimized in
// stretchRounds rounds) onto the domain's boundary; corner and chain: tet-mesh vertex ids.
// Returns the squares' mean L2 stretch before and after the reweighting.
std::array<double, 2> mapBoundary(const TetMesh& mesh, const TetFaceLabels& labels, const DomainBoundary& domain,
  const std::vector<int>& corner, const std::vector<std::vector<int>>& chain, const std::vector<unsigned>& mask,
  int stretchRounds, Eigen::MatrixX3d& u)
{
  const int nv = static_cast<int>(mesh.vertices.rows());
  std::vector<char> placed(nv, 0);
  for (size_t c = 0; c < corner.size(); ++c)
  {
    u.row(corner[c]) = domain.cornerPoint[c].transpose();
    placed[corner[c]] = 1;
  }
  for (size_t e = 0; e < chain.size(); ++e)
  {
    const auto& ch = chain[e];
    const auto [from, to] = domain.chainCorners[e];
    if (ch.size() < 2 || ch.front() != corner[from] || ch.back() != corner[to])
      throw std::runtime_error("volume parameterization: edge chain " + std::to_string(e) +
        " does not join the corners of its edge");
    std::vector<double> s(ch.size(), 0.0);
    for (size_t i = 1; i < ch.size(); ++i)
      s[i] = s[i - 1] + (mesh.vertices.row(ch[i]) - mesh.vertices.row(ch[i - 1])).norm();
    const Eigen::RowVector3d a = domain.cornerPoint[from].transpose(), b = domain.cornerPoint[to].transpose();
    int d = 0;
    (b - a).cwiseAbs().maxCoeff(&d);
    for (size_t i = 1; i + 1 < ch.size(); ++i)
    {
      u.row(ch[i]) = a;
      u(ch[i], d) = a[d] + s[i] / s.back() * (b[d] - a[d]); // the other two coordinates stay exact
      placed[ch[i]] = 1;
    }
  }
  for (int v = 0; v < nv; ++v)
    if (popcount(mask[v]) >= 2 && !placed[v])
      throw std::runtime_error("volume parameterization: boundary vertex " + std::to_string(v) +
        " touches two patches but lies on no edge chain");

  std::vector<char> fixed(placed);
  std::array<double, 2> stretch = { 0, 0 };
  const int squares = static_cast<int>(domain.squareLabel.size());
  for (int p = 0; p < squares; ++p)
  {
    std::vector<std::array<int, 3>> tris;
    for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
      for (int k = 0; k < 4; ++k)
        if (labels(t, k) == p)
          tris.push_back({ mesh.tets(t, kTetFaces[k][0]), mesh.tets(t, kTetFaces[k][1]),
            mesh.tets(t, kTetFaces[k][2]) });
    const int axis = domain.squareLabel[p] / 2;
    const StretchMinimizingReport r = stretchMinimizingMap(mesh.vertices, tris, fixed, axis, stretchRounds, u);
    stretch[0] += r.stretchBefore / squares;
    stretch[1] += r.stretchAfter / squares;
    for (const auto& tri : tris)
      for (int v : tri)
        u(v, axis) = domain.squarePlane[p]; // exactly on the square's plane
  }
  return stretch;
}

// What untangling may move (mask[v]: the patches at v): inner vertices freely; with slide,
// patch vertices within their cube face and edge-chain vertices along their cube edge (a
// fixed boundary map can force tets near a concave patch edge to fold); corners never.
std::vector<char> untangleFreedom(const std::vector<unsigned>& mask, bool slide)
{
  std::vector<char> freedom(mask.size(), kFixedVertex);
  for (size_t v = 0; v < mask.size(); ++v)
  {
    if (mask[v] == 0)
      freedom[v] = kFreeVertex;
    else if (slide && popcount(mask[v]) <= 2)
    {
      char axes = kFreeVertex;
      for (int p = 0; p < 6; ++p)
        if (mask[v] >> p & 1)
          axes &= static_cast<char>(~(1 << (p / 2)));
      freedom[v] = axes;
    }
  }
  return freedom;
}

// Per tet: its share of the physical volume (the domain's volume spread like it) and its
// parameter volume over that share.
struct VolumeShares
{
  Eigen::VectorXd share, ratio;
};
VolumeShares volumeShares(const TetMesh& mesh, const Eigen::MatrixX3d& u, double domainVolume)
{
  const Eigen::Index nt = mesh.tets.rows();
  VolumeShares v{ Eigen::VectorXd(nt), Eigen::VectorXd(nt) };
  double total = 0;
  for (Eigen::Index t = 0; t < nt; ++t)
    total += v.share[t] = signedTetVolume(mesh.vertices, mesh.tets, t);
  for (Eigen::Index t = 0; t < nt; ++t)
  {
    v.share[t] = v.share[t] / total * domainVolume;
    v.ratio[t] = signedTetVolume(u, mesh.tets, t) / v.share[t];
  }
  return v;
}

// Min over the tets of the parameter volume over the tet's share of the domain's volume.
double minVolumeRatio(const TetMesh& mesh, const Eigen::MatrixX3d& u, double domainVolume)
{
  return volumeShares(mesh, u, domainVolume).ratio.minCoeff();
}

// Share of the physical volume in tets whose parameter volume is below `below` of their share
// of the domain's volume (inverted ones too).
double shareBelow(const TetMesh& mesh, const Eigen::MatrixX3d& u, double below, double domainVolume)
{
  const VolumeShares v = volumeShares(mesh, u, domainVolume);
  double crushed = 0;
  for (Eigen::Index t = 0; t < v.ratio.size(); ++t)
    if (v.ratio[t] < below)
      crushed += v.share[t];
  return crushed;
}

// The boundary triangles, each in the plane of its square (label[s]: that of square s).
std::vector<GuardTriangle> guardTriangles(const TetMesh& mesh, const TetFaceLabels& labels, const std::vector<int>& label)
{
  std::vector<GuardTriangle> guards;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    for (int k = 0; k < 4; ++k)
      if (labels(t, k) >= 0)
        guards.push_back({ { mesh.tets(t, kTetFaces[k][0]), mesh.tets(t, kTetFaces[k][1]),
          mesh.tets(t, kTetFaces[k][2]) }, label[labels(t, k)] / 2 });
  return guards;
}
} // namespace

namespace
{
// persistent: each local untangling returns its state with the fewest inverted tets, and
// refinement goes on through a round that leaves a few more than the best one so far.
// harmonicOnly: stop after the harmonic map, measured (crushedVolumeShare).
VolumeParameterization parameterizeWith(const TetMesh& mesh, const TetBoundary& boundary,
  const DomainBoundary& domain, const VolumeParameterizationOptions& options, bool persistent,
  bool harmonicOnly = false, const Eigen::MatrixX3d& physical = {})
{
  const auto nf = boundary.surface.triangles.rows();
  if (static_cast<Eigen::Index>(domain.squareOfTriangle.size()) != nf)
    throw std::runtime_error("volume parameterization: the segmentation has " +
      std::to_string(domain.squareOfTriangle.size()) + " triangle labels for " +
      std::to_string(nf) + " boundary triangles");
  const int squares = static_cast<int>(domain.squareLabel.size());
  for (int p : domain.squareOfTriangle)
    if (p < 0 || p >= squares)
      throw std::runtime_error("volume parameterization: patch id " + std::to_string(p) + " outside 0.." +
        std::to_string(squares - 1));
  const std::vector<int>& label = domain.squareLabel;
  const double volume = domain.volume;

  // Everything below works on tet-mesh vertex ids.
  std::vector<int> corner;
  for (int v : domain.cornerVertex)
    corner.push_back(boundary.tetVertex(v));
  std::vector<std::vector<int>> chain(domain.chains.size());
  for (size_t e = 0; e < domain.chains.size(); ++e)
    for (int v : domain.chains[e])
      chain[e].push_back(boundary.tetVertex(v));

  // Face labels are squares; the masks hold the labels (directions) at each vertex, since what
  // may move, and which edges cannot adapt, depends on the planes a vertex lies on.
  TetFaceLabels labels = boundaryFaceLabels(mesh, boundary, domain.squareOfTriangle);
  std::vector<unsigned> mask(static_cast<size_t>(mesh.vertices.rows()), 0u);
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    for (int k = 0; k < 4; ++k)
      if (labels(t, k) >= 0)
        for (int c = 0; c < 3; ++c)
          mask[mesh.tets(t, kTetFaces[k][c])] |= 1u << label[labels(t, k)];

  VolumeParameterization out;
  TetEdgeSplitter splitter(mesh, labels, physical);
  if (options.splitConstrainedEdges)
  {
    out.splitEdges = splitConstrainedEdges(splitter, mask, label);
    out.splitInnerFaces = splitConstrainedFaces(splitter, mask);
  }
  out.mesh = splitter.mesh();
  labels = splitter.faceLabels();

  out.cubeCoords = Eigen::MatrixX3d::Zero(out.mesh.vertices.rows(), 3);
  const auto stretch =
    mapBoundary(out.mesh, labels, domain, corner, chain, mask, options.stretchRounds, out.cubeCoords);
  out.faceStretchMeanValue = stretch[0];
  out.faceStretch = stretch[1];

  if (options.splitConstrainedEdges)
    out.splitFaces = splitFlatCaps(splitter, mask, out.cubeCoords);
  out.mesh = splitter.mesh();

  const int nv = static_cast<int>(out.mesh.vertices.rows());
  std::vector<char> onBoundary(nv, 0);
  for (int v = 0; v < nv; ++v)
    onBoundary[v] = mask[v] != 0;
  harmonicInterior(out.mesh, onBoundary, out.cubeCoords);
  out.invertedHarmonic = countInvertedTets(out.cubeCoords, out.mesh.tets);
  out.crushedShare = out.crushedShareKept = shareBelow(out.mesh, out.cubeCoords, options.crushedBelow, volume);
  if (harmonicOnly)
    return out;

  // Untangling, and where it stalls, more freedom: the inner edges of the tets left inverted
  // are split (the midpoints are free) and untangling resumes, a few rounds at most.
  UntangleOptions untangle = options.untangle;
  untangle.keepFewestInverted |= persistent;
  int lastInverted = 0, fewestInverted = 0;
  for (int round = 0;; ++round)
  {
    labels = splitter.faceLabels();
    const std::vector<char> freedom = untangleFreedom(mask, options.slideBoundary);
    const std::vector<GuardTriangle> guards =
      options.slideBoundary ? guardTriangles(out.mesh, labels, label) : std::vector<GuardTriangle>{};
    UntangleReport r = untangleTets(out.mesh.tets, out.cubeCoords, freedom, untangle, guards);
    // A handful of inverted tets the refinement below removes more cheaply than a global run,
    // whose solves gain nothing on so few (MEASUREMENTS.md, GlobalUntangle); in the last round
    // the global run is tried in any case.
    const bool handful = r.invertedAfter <= options.foldoverFreeAbove && round < options.refineRounds;
    if (r.invertedAfter > 0 && options.foldoverFree && !handful)
    {
      // Kept only if it leaves fewer tets inverted and no boundary triangle folded in its face.
      Eigen::MatrixX3d global = out.cubeCoords;
      const FoldoverFreeReport g =
        foldoverFreeMap(out.mesh.tets, out.mesh.vertices, global, freedom, guards, options.foldoverFreeOptions);
      ++out.foldoverFreeRuns;
      if (g.flippedGuards == 0 && g.invertedAfter < r.invertedAfter)
      {
        out.cubeCoords.swap(global);
        r.invertedAfter = g.invertedAfter;
      }
    }
    const int before = round ? out.untangle.invertedBefore : r.invertedBefore;
    out.untangle = r;
    out.untangle.invertedBefore = before;
    out.untangleRounds = round + 1;
    // Refinement that does not lower the count feeds on itself (where the boundary map
    // crowds whole regions into a point, split tets stay inverted): stop there. Persistent,
    // only where it multiplies the count: a round may leave a few more than the last, whose
    // splits the next round repairs (MEASUREMENTS.md, persistent-untangle).
    fewestInverted = round ? std::min(fewestInverted, r.invertedAfter) : r.invertedAfter;
    const bool feeds = persistent ? r.invertedAfter > 2 * fewestInverted + options.foldoverFreeAbove
                                  : r.invertedAfter > lastInverted;
    if (r.invertedAfter == 0 || round == options.refineRounds || (round && feeds))
      break;
    lastInverted = r.invertedAfter;
    const int splits = splitEdgesOfInvertedTets(splitter, mask, out.cubeCoords);
    out.refinedEdges += splits;
    if (splits == 0)
      break;
    out.mesh = splitter.mesh();
  }
  labels = splitter.faceLabels();
  out.minVolumeRatioBefore = out.minVolumeRatio = minVolumeRatio(out.mesh, out.cubeCoords, volume);
  if (options.distortionIterations > 0 && out.untangle.invertedAfter == 0 &&
      out.crushedShareKept >= options.distortionAbove)
  {
    // From the valid map: the seeds are the compressed tets, and there is no count of inverted
    // tets to improve on, so the solves run until the map is valid again (or maxSolves).
    FoldoverFreeOptions distortion = options.foldoverFreeOptions;
    distortion.seedDet = options.distortionBelow;
    distortion.maxIterations = options.distortionIterations;
    distortion.patience = distortion.maxSolves;
    const std::vector<GuardTriangle> guards =
      options.slideBoundary ? guardTriangles(out.mesh, labels, label) : std::vector<GuardTriangle>{};
    Eigen::MatrixX3d lowered = out.cubeCoords;
    const FoldoverFreeReport d = foldoverFreeMap(out.mesh.tets, out.mesh.vertices, lowered,
      untangleFreedom(mask, options.slideBoundary), guards, distortion);
    if (d.invertedAfter == 0 && d.flippedGuards == 0 && d.minDet > 0)
    {
      out.cubeCoords.swap(lowered);
      out.minVolumeRatio = minVolumeRatio(out.mesh, out.cubeCoords, volume);
      out.distortionLowered = true;
    }
  }
  if (physical.rows() > 0)
    out.mesh.vertices = splitter.carried();
  out.boundary = boundaryOfTetMesh(out.mesh);
  out.patchOfTriangle.resize(static_cast<size_t>(out.boundary.surface.triangles.rows()));
  for (Eigen::Index f = 0; f < out.boundary.surface.triangles.rows(); ++f)
    out.patchOfTriangle[f] = labels(out.boundary.faceTet(f), oppositeLocal(out.mesh, out.boundary, f));
  return out;
}
} // namespace

VolumeParameterization parameterizeVolume(const TetMesh& mesh, const TetBoundary& boundary,
  const CubeSegmentation& segmentation, const VolumeParameterizationOptions& options)
{
  return parameterizeDomain(mesh, boundary, cubeDomainBoundary(segmentation), options);
}

VolumeParameterization parameterizeDomain(const TetMesh& mesh, const TetBoundary& boundary,
  const DomainBoundary& domain, const VolumeParameterizationOptions& options, const Eigen::MatrixX3d& shape)
{
  TetMesh shaped;
  if (shape.rows() > 0)
  {
    shaped.vertices = shape;
    shaped.tets = mesh.tets;
  }
  const TetMesh& from = shape.rows() > 0 ? shaped : mesh;
  const Eigen::MatrixX3d physical = shape.rows() > 0 ? mesh.vertices : Eigen::MatrixX3d();
  // The stretch-minimized boundary map asks more of the harmonic interior, and untangling can
  // fail where it succeeds with the mean-value map (ref. [20]); the persistent untangling
  // costs far more, most of all where it fails (MEASUREMENTS.md, stretch-rounds). So the
  // tries, in order:
  // stretched, mean-value, stretched persistently, mean-value persistently; the first that
  // leaves no tet inverted is kept, else the one that leaves the fewest.
  VolumeParameterizationOptions meanValue = options;
  meanValue.stretchRounds = 0;
  std::vector<std::pair<const VolumeParameterizationOptions*, bool>> tries = { { &options, false } };
  if (options.stretchRounds > 0)
    tries.push_back({ &meanValue, false });
  if (options.persistentRetry)
  {
    tries.push_back({ &options, true });
    if (options.stretchRounds > 0)
      tries.push_back({ &meanValue, true });
  }
  VolumeParameterization out;
  double firstCrushed = 0;
  for (size_t t = 0; t < tries.size(); ++t)
  {
    VolumeParameterization p = parameterizeWith(from, boundary, domain, *tries[t].first, tries[t].second, false, physical);
    p.persistentRetry = tries[t].second;
    p.meanValueFallback = tries[t].first == &meanValue;
    if (t == 0)
      firstCrushed = p.crushedShare;
    if (t == 0 || p.untangle.invertedAfter < out.untangle.invertedAfter)
      out = std::move(p);
    if (out.untangle.invertedAfter == 0)
      break;
  }
  out.crushedShare = firstCrushed;
  return out;
}

double crushedVolumeShare(const TetMesh& mesh, const TetBoundary& boundary,
  const CubeSegmentation& segmentation, const VolumeParameterizationOptions& options)
{
  return parameterizeWith(mesh, boundary, cubeDomainBoundary(segmentation), options, false, true).crushedShare;
}

} // namespace pillow
