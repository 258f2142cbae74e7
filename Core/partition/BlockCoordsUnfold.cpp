#include "partition/BlockCoordsUnfold.h"

#include "parameterization/Untangle.h"
#include "parameterization/VolumeParameterization.h"
#include "partition/BlockFoldRepair.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <unordered_map>

namespace pillow
{

namespace
{
// The face of block `block` shared with block `other`: its local axis and value. The core
// meets frustum b on the core's side of b's axis, a frustum meets the core at c = 1, and two
// frusta of different axes meet where the local coordinate along the other's cube axis (it
// runs with the cube coordinate) reaches the other's side.
struct BlockFace
{
  int axis;
  int side;
  unsigned bit() const { return 1u << (2 * axis + side); }
};

BlockFace sharedFace(int block, int other)
{
  if (block == 0)
    return { frustumAxis(other), frustumSide(other) };
  if (other == 0)
    return { 2, 1 };
  const auto ax = frustumFaceAxes(block);
  return { ax[0] == frustumAxis(other) ? 0 : 1, frustumSide(other) };
}

// Axes a vertex on the block faces `faces` may move along: all inside the block; on faces
// that are all `sliding`, the axes in all of them (two in a face, one along an edge); none on
// any other face. The outer face slides only at the vertices of folded tets: sliding it
// everywhere near the folds moves the boundary parameterization enough to make the fitted
// boundary bulge off the surface.
char freeAxesOf(unsigned faces, unsigned sliding)
{
  if (faces & ~sliding)
    return kFixedVertex;
  char axes = kFreeVertex;
  for (int bit = 0; bit < 6; ++bit)
    if (faces >> bit & 1u)
      axes = static_cast<char>(axes & ~(1 << (bit / 2)));
  return axes;
}

} // namespace

InterfaceGlue interfaceGlue(int a, int b)
{
  const BlockFace fa = sharedFace(a, b), fb = sharedFace(b, a);
  Eigen::Vector3d y0 = Eigen::Vector3d::Zero();
  y0[fb.axis] = fb.side;
  Eigen::Matrix3d dy; // columns: b's two face directions and its inward normal
  dy.col(0) = Eigen::Vector3d::Unit((fb.axis + 1) % 3);
  dy.col(1) = Eigen::Vector3d::Unit((fb.axis + 2) % 3);
  dy.col(2) = Eigen::Vector3d::Unit(fb.axis) * (fb.side == 0 ? 1.0 : -1.0);
  auto image = [&](const Eigen::Vector3d& y) { // of a corner of the face: a corner of a's face
    return Eigen::Vector3d(cubeToBlock(a, blockToCube(b, y)).array().round());
  };
  const Eigen::Vector3d x0 = image(y0);
  Eigen::Matrix3d dx;
  dx.col(0) = image(y0 + dy.col(0)) - x0;
  dx.col(1) = image(y0 + dy.col(1)) - x0;
  dx.col(2) = Eigen::Vector3d::Unit(fa.axis) * (fa.side == 0 ? -1.0 : 1.0); // out of a
  InterfaceGlue g;
  g.M = dx * dy.transpose(); // dy is a signed permutation: its inverse is its transpose
  g.t = x0 - g.M * y0;
  return g;
}

namespace
{
using Tets = Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>;

// The shape a tet of block b should have in block coordinates: its cube-coordinate shape
// under the block map linearized at its centroid, fattened in its thinnest direction to at
// least 1% of its largest extent. The harmonic map compresses whole regions on purpose; the
// untangler's default target, the regular tet, would move vertices far (across much of the
// block) to make them isotropic, and so would a regular target for a sliver.
Eigen::Matrix3d referenceEdges(int b, const Eigen::MatrixX3d& cube, const Tets& tets, Eigen::Index t)
{
  Eigen::Matrix3d e;
  Eigen::Vector3d centroid = cube.row(tets(t, 0)).transpose() / 4.0;
  for (int k = 0; k < 3; ++k)
  {
    e.col(k) = (cube.row(tets(t, k + 1)) - cube.row(tets(t, 0))).transpose();
    centroid += cube.row(tets(t, k + 1)).transpose() / 4.0;
  }
  Eigen::Matrix3d jacobian; // of the block map, by central differences
  const double h = 1e-7;
  for (int k = 0; k < 3; ++k)
  {
    const Eigen::Vector3d d = Eigen::Vector3d::Unit(k) * h;
    jacobian.col(k) = (cubeToBlock(b, centroid + d) - cubeToBlock(b, centroid - d)) / (2 * h);
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(jacobian * e, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3d sigma = svd.singularValues().cwiseMax(1e-2 * svd.singularValues()[0]);
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0)
    sigma[2] = -sigma[2]; // a flat or folded shape: the positive one nearest to it
  return svd.matrixU() * sigma.asDiagonal() * svd.matrixV().transpose();
}

// How hard the untangler tries: vertex rings of the region round the folds, sweeps, sweeps
// without progress before it gives up, and whether the outer-face vertices of folded tets
// slide. Most folds go at the quick effort; the few left get the thorough one, on regions
// that are small by then; what is still left, at outer faces and block edges, may slide
// there. Sliding from the start is no better: the repairs then take other paths, which can
// leave more folded.
struct Effort
{
  int rings, sweeps, patience;
  bool slideOuter;
};
constexpr Effort kQuick{ 2, 30, 3, false }, kThorough{ 3, 50, 20, false }, kSliding{ 3, 50, 20, true };
// The thorough effort is for a handful of slivers; more (long thin parts, where the cube map
// itself is strained) are beyond a local repair and would only cost time.
constexpr int kThoroughAtMost = 12;
// Rounds of splitting what no untangling repairs; each halves the longest edges left folded.
constexpr int kRefineRounds = 4;

// Untangles the tets within a few vertex rings of the folded ones that touch a seed vertex,
// the rest fixed: the folds are a few slivers among tens of thousands of tets. x changes only
// if fewer stay folded.
bool untangleNearFolds(const Tets& tets, Eigen::MatrixX3d& x, const std::vector<char>& freeAxes,
  const std::vector<char>& seed, const Effort& effort, const std::function<Eigen::Matrix3d(Eigen::Index)>& reference)
{
  const Eigen::Index nt = tets.rows();
  auto touches = [&](const std::vector<char>& mark, Eigen::Index t) {
    return mark[tets(t, 0)] || mark[tets(t, 1)] || mark[tets(t, 2)] || mark[tets(t, 3)];
  };
  std::vector<char> near(static_cast<size_t>(x.rows()), 0);
  for (Eigen::Index t = 0; t < nt; ++t)
    if (signedTetVolume(x, tets, t) <= 0 && touches(seed, t))
      for (int k = 0; k < 4; ++k)
        near[tets(t, k)] = 1;
  for (int ring = 0; ring < effort.rings; ++ring)
  {
    std::vector<char> grown = near;
    for (Eigen::Index t = 0; t < nt; ++t)
      if (touches(near, t))
        for (int k = 0; k < 4; ++k)
          grown[tets(t, k)] = 1;
    near.swap(grown);
  }
  std::vector<int> local(near.size(), -1), global;
  std::vector<std::array<int, 4>> region;
  UntangleOptions untangle;
  for (Eigen::Index t = 0; t < nt; ++t)
    if (touches(near, t))
    {
      untangle.referenceEdges.push_back(reference(t));
      std::array<int, 4> r;
      for (int k = 0; k < 4; ++k)
      {
        int& l = local[tets(t, k)];
        if (l < 0)
        {
          l = static_cast<int>(global.size());
          global.push_back(tets(t, k));
        }
        r[k] = l;
      }
      region.push_back(r);
    }
  Tets sub(static_cast<Eigen::Index>(region.size()), 4);
  for (size_t t = 0; t < region.size(); ++t)
    for (int k = 0; k < 4; ++k)
      sub(static_cast<Eigen::Index>(t), k) = region[t][k];
  Eigen::MatrixX3d xs(static_cast<Eigen::Index>(global.size()), 3);
  std::vector<char> free(global.size());
  for (size_t l = 0; l < global.size(); ++l)
  {
    xs.row(static_cast<Eigen::Index>(l)) = x.row(global[l]);
    free[l] = near[global[l]] ? freeAxes[global[l]] : kFixedVertex; // the region's rim holds it
  }
  untangle.targetVolumeRatio = 1e-6; // repair only: what is valid stays where it is
  untangle.maxSweeps = effort.sweeps;
  untangle.maxRings = effort.rings;
  untangle.patience = effort.patience;
  const UntangleReport r = untangleTets(sub, xs, free, untangle);
  if (r.invertedAfter >= r.invertedBefore)
    return false;
  for (size_t l = 0; l < global.size(); ++l)
    x.row(global[l]) = xs.row(static_cast<Eigen::Index>(l));
  return true;
}

// Per vertex of block b, the faces it may slide in besides an interface: with the effort's
// slideOuter, the outer face (c = 0) at the vertices of folded tets; otherwise none.
std::vector<unsigned> outerSliding(int b, const PillowSubVolume& sv, const Effort& effort)
{
  std::vector<unsigned> sliding(static_cast<size_t>(sv.blockCoords.rows()), 0u);
  if (!effort.slideOuter || b == 0)
    return sliding;
  for (Eigen::Index t = 0; t < sv.mesh.tets.rows(); ++t)
    if (signedTetVolume(sv.blockCoords, sv.mesh.tets, t) <= 0)
      for (int k = 0; k < 4; ++k)
        sliding[sv.mesh.tets(t, k)] = BlockFace{ 2, 0 }.bit();
  return sliding;
}

// Block b's vertices whose local coordinates changed from `before` to x; their cube
// coordinates follow.
void moveVertices(int b, PillowSubVolume& sv, const Eigen::MatrixX3d& x, const Eigen::MatrixX3d& before)
{
  for (Eigen::Index v = 0; v < x.rows(); ++v)
    if (x.row(v) != before.row(v))
    {
      sv.blockCoords.row(v) = x.row(v);
      sv.cubeCoords.row(v) = blockToCube(b, x.row(v).transpose()).transpose();
    }
}

// One block's folds repaired inside it: its interior vertices move.
void unfoldAlone(int b, PillowSubVolume& sv, const BlockVertexIds& ids, const Effort& effort)
{
  const std::vector<unsigned> sliding = outerSliding(b, sv, effort);
  std::vector<char> freeAxes(ids.faces.size());
  for (size_t v = 0; v < ids.faces.size(); ++v)
    freeAxes[v] = freeAxesOf(ids.faces[v], sliding[v]);
  Eigen::MatrixX3d x = sv.blockCoords;
  auto reference = [&](Eigen::Index t) { return referenceEdges(b, sv.cubeCoords, sv.mesh.tets, t); };
  if (untangleNearFolds(sv.mesh.tets, x, freeAxes, std::vector<char>(ids.faces.size(), 1), effort, reference))
    moveVertices(b, sv, x, sv.blockCoords);
}

// Blocks a and b (adjacent) untangled together in a's chart, seeded by the folded tets at
// their interface, whose vertices slide in it.
void unfoldPair(int a, int b, std::vector<PillowSubVolume>& blocks,
  const std::array<BlockVertexIds, kPillowBlocks>& ids, const Effort& effort)
{
  PillowSubVolume& A = blocks[a];
  PillowSubVolume& B = blocks[b];
  const InterfaceGlue glue = interfaceGlue(a, b);
  const BlockFace fa = sharedFace(a, b), fb = sharedFace(b, a);
  const Eigen::Index na = A.blockCoords.rows(), nb = B.blockCoords.rows();

  std::unordered_map<int, int> localInA;
  for (Eigen::Index v = 0; v < na; ++v)
    localInA.emplace(ids[a].cutVertex[v], static_cast<int>(v));
  std::vector<int> chartOfB(nb);
  std::vector<char> sharedB(nb, 0);
  int n = static_cast<int>(na);
  for (Eigen::Index v = 0; v < nb; ++v)
  {
    const auto it = localInA.find(ids[b].cutVertex[v]);
    sharedB[v] = it != localInA.end();
    chartOfB[v] = sharedB[v] ? it->second : n++;
  }

  Eigen::MatrixX3d x(n, 3);
  x.topRows(na) = A.blockCoords;
  std::vector<char> freeAxes(n, kFixedVertex);
  const std::vector<unsigned> slidingA = outerSliding(a, A, effort), slidingB = outerSliding(b, B, effort);
  for (Eigen::Index v = 0; v < na; ++v)
    freeAxes[v] = freeAxesOf(ids[a].faces[v], fa.bit() | slidingA[v]);
  for (Eigen::Index v = 0; v < nb; ++v)
    if (!sharedB[v])
    {
      x.row(chartOfB[v]) = (glue.M * B.blockCoords.row(v).transpose() + glue.t).transpose();
      const char inB = freeAxesOf(ids[b].faces[v], slidingB[v]);
      char inA = 0; // the same axes in a's chart: M permutes them
      for (int k = 0; k < 3; ++k)
        if (inB >> k & 1)
          for (int j = 0; j < 3; ++j)
            if (glue.M(j, k) != 0)
              inA = static_cast<char>(inA | (1 << j));
      freeAxes[chartOfB[v]] = inA;
    }
  Tets tets(A.mesh.tets.rows() + B.mesh.tets.rows(), 4);
  tets.topRows(A.mesh.tets.rows()) = A.mesh.tets;
  for (Eigen::Index t = 0; t < B.mesh.tets.rows(); ++t)
    for (int k = 0; k < 4; ++k)
      tets(A.mesh.tets.rows() + t, k) = chartOfB[B.mesh.tets(t, k)];

  std::vector<char> onFace(n, 0);
  for (Eigen::Index v = 0; v < nb; ++v)
    onFace[chartOfB[v]] = sharedB[v];
  const Eigen::MatrixX3d before = x;
  const Eigen::Index ta = A.mesh.tets.rows();
  auto reference = [&](Eigen::Index t) -> Eigen::Matrix3d {
    return t < ta ? referenceEdges(a, A.cubeCoords, A.mesh.tets, t)
                  : glue.M * referenceEdges(b, B.cubeCoords, B.mesh.tets, t - ta);
  };
  if (!untangleNearFolds(tets, x, freeAxes, onFace, effort, reference))
    return;
  moveVertices(a, A, x.topRows(na), before.topRows(na));
  for (Eigen::Index v = 0; v < nb; ++v)
  {
    const int c = chartOfB[v];
    if (x.row(c) == before.row(c))
      continue;
    Eigen::Vector3d y = glue.M.transpose() * (x.row(c).transpose() - glue.t);
    if (sharedB[v])
    {
      y[fb.axis] = fb.side; // exactly on the face, as snapped
      B.cubeCoords.row(v) = A.cubeCoords.row(c);
    }
    else
      B.cubeCoords.row(v) = blockToCube(b, y).transpose();
    B.blockCoords.row(v) = y.transpose();
  }
}
} // namespace

void unfoldBlockCoords(std::vector<PillowSubVolume>& blocks,
  std::array<BlockVertexIds, kPillowBlocks>& ids)
{
  auto foldedIn = [&](int b) { return countInvertedTets(blocks[b].blockCoords, blocks[b].mesh.tets); };
  auto folded = [&]() {
    int n = 0;
    for (int b = 0; b < kPillowBlocks; ++b)
      n += foldedIn(b);
    return n;
  };
  auto pass = [&](const Effort& effort) {
    for (int b = 0; b < kPillowBlocks; ++b)
      if (foldedIn(b) > 0)
        unfoldAlone(b, blocks[b], ids[b], effort);
    // A repair across one interface can leave a tet for the next one (a tet at a block edge
    // touches two); rounds stop when one gains nothing.
    for (int round = 0, total = folded(); round < 4 && total > 0; ++round)
    {
      for (int a = 0; a < kPillowBlocks; ++a)
        for (int b = a + 1; b < kPillowBlocks; ++b)
          if ((a == 0 || frustumAxis(a) != frustumAxis(b)) && foldedIn(a) + foldedIn(b) > 0)
            unfoldPair(a, b, blocks, ids, effort);
      const int now = folded();
      if (now >= total)
        break;
      total = now;
    }
    for (int b = 0; b < kPillowBlocks; ++b)
      if (foldedIn(b) > 0)
        pushSlivers(b, blocks[b], ids[b]);
  };
  pass(kQuick);
  const int left = folded();
  if (left > 0 && left <= kThoroughAtMost)
    pass(kThorough);
  if (folded() > 0)
    pass(kSliding);
  if (folded() > 0 && slideEdgeVertices(blocks, ids) > 0 && folded() > 0)
    pass(kSliding);
  // A split round's pieces can fold anew, and the pass after it may not repair them all (the
  // count can grow): a round that leaves no fewer is undone, and ends it.
  for (int round = 0, total = folded(); round < kRefineRounds && total > 0; ++round)
  {
    const auto keptBlocks = blocks;
    const auto keptIds = ids;
    for (int b = 0; b < kPillowBlocks; ++b)
      if (foldedIn(b) > 0)
        splitFoldedTets(b, blocks[b], ids[b]);
    pass(kSliding);
    const int now = folded();
    if (now >= total)
    {
      blocks = keptBlocks;
      ids = keptIds;
      break;
    }
    total = now;
  }
  for (int b = 0; b < kPillowBlocks; ++b)
    blocks[b].foldedTets = foldedIn(b);
}

} // namespace pillow
