#include "partition/PillowPartition.h"

#include "parameterization/VolumeParameterization.h"
#include "partition/BlockCoordsUnfold.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace pillow
{

// The pillow partition is the minimization diagram of seven affine functions of the cube
// point: L_core = 1/3 and, for face p (axis d = p/2), L_p = x_d (side 0) or 1 - x_d (side 1),
// the distance to the face. A point belongs to the block whose function is smallest: to the
// core when every face is at least 1/3 away, else to the frustum of the nearest face — the
// region bounded by the core face and the diagonal planes v_i v_i^c v_j^c v_j (§5.1).
//
// The mesh is cut by inserting the functions one at a time, each piece labelled with the
// smallest function so far; a piece of label b is cut by the plane L_k = L_b. The faces come
// first, the core last, so every cut surface is either a plane through the cube centre (the
// diagonal planes and the mid-planes, which every frustum's block map takes to a plane) or
// a core face inside its own frustum: no cut is curved in the block coordinates of the block
// it ends up in. The classification is per vertex (g = L_k - min so far), cut vertices are
// keyed by their edge and pieces are tetrahedralized by the global-index rule of Dompierre et
// al. (quad diagonals from their smallest vertex), so the cut mesh stays conforming.
double pillowEnvelopeFunction(int block, const Eigen::Vector3d& x)
{
  if (block == 0)
    return 1.0 / 3.0;
  const int d = frustumAxis(block);
  return frustumSide(block) == 0 ? x[d] : 1.0 - x[d];
}

namespace
{
// Vertices within this distance (cube units) of a cut plane count as on it.
constexpr double kOnPlane = 1e-10;
// Block coordinates of a block-boundary triangle must be this close to a block face.
constexpr double kOnFace = 1e-6;

struct CutMesh
{
  std::vector<Eigen::Vector3d> cube, phys;
  std::vector<double> envelope; // min over the functions inserted so far
  std::vector<std::array<int, 4>> tets;
  std::vector<int> label;

  double volume(const std::array<int, 4>& t) const
  {
    const Eigen::Vector3d a = cube[t[0]];
    return (cube[t[1]] - a).dot((cube[t[2]] - a).cross(cube[t[3]] - a)) / 6.0;
  }
};

// Gradient of pillowEnvelopeFunction(block, ·) (the functions are affine).
Eigen::Vector3d envelopeGradient(int block)
{
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  if (block != 0)
    g[frustumAxis(block)] = frustumSide(block) == 0 ? 1.0 : -1.0;
  return g;
}

// Beyond the paper, where the cut leaves BlockCoords folded: a vertex this close to a cut
// plane (share of its shortest edge in the cube) moves onto it before the cut. A plane
// passing that close makes a sliver whose block map (not affine in a frustum) can fold it;
// on the plane, the vertex is a corner of the pieces instead.
constexpr double kSnapShare = 0.2;

class Cutter
{
public:
  /// inserted: the functions in the envelope so far, before `function`; snap: vertices near
  /// the plane move onto it (snapNearPlane).
  Cutter(CutMesh& mesh, int function, const std::vector<int>& inserted, bool snap) : m_(mesh), k_(function)
  {
    g_.resize(m_.cube.size());
    side_.resize(m_.cube.size());
    for (size_t v = 0; v < m_.cube.size(); ++v)
      g_[v] = pillowEnvelopeFunction(k_, m_.cube[v]) - m_.envelope[v];
    if (snap)
      snapNearPlane(inserted);
    for (size_t v = 0; v < m_.cube.size(); ++v)
      side_[v] = g_[v] < -kOnPlane ? -1 : (g_[v] > kOnPlane ? 1 : 0);
  }

  void run()
  {
    std::vector<std::array<int, 4>> oldTets;
    std::vector<int> oldLabel;
    oldTets.swap(m_.tets);
    oldLabel.swap(m_.label);
    for (size_t t = 0; t < oldTets.size(); ++t)
      cutTet(oldTets[t], oldLabel[t]);
    for (size_t v = 0; v < m_.cube.size(); ++v)
      m_.envelope[v] = std::min(m_.envelope[v], pillowEnvelopeFunction(k_, m_.cube[v]));
  }

  int degenerate() const { return degenerate_; }

private:
  // Moves the vertices within kSnapShare of their shortest cube edge of the plane onto it,
  // where that keeps them in the region of the same envelope function, off the earlier cut
  // planes, on their cube faces, and leaves every tet around them at least half its volume.
  void snapNearPlane(const std::vector<int>& inserted)
  {
    const size_t nv = m_.cube.size();
    std::vector<double> shortest(nv, HUGE_VAL);
    std::vector<std::vector<int>> around(nv);
    for (size_t t = 0; t < m_.tets.size(); ++t)
      for (int a = 0; a < 4; ++a)
      {
        around[m_.tets[t][a]].push_back(static_cast<int>(t));
        for (int b = a + 1; b < 4; ++b)
        {
          const double l = (m_.cube[m_.tets[t][a]] - m_.cube[m_.tets[t][b]]).norm();
          shortest[m_.tets[t][a]] = std::min(shortest[m_.tets[t][a]], l);
          shortest[m_.tets[t][b]] = std::min(shortest[m_.tets[t][b]], l);
        }
      }
    // The envelope function whose region holds x, if one does by more than `margin`.
    const auto region = [&](const Eigen::Vector3d& x, double margin) {
      int best = -1;
      double low = HUGE_VAL, second = HUGE_VAL;
      for (int j : inserted)
      {
        const double l = pillowEnvelopeFunction(j, x);
        if (l < low)
        {
          second = low;
          low = l;
          best = j;
        }
        else
          second = std::min(second, l);
      }
      return second - low > margin ? best : -1;
    };
    for (size_t v = 0; v < nv; ++v)
    {
      if (std::abs(g_[v]) <= kOnPlane || std::abs(g_[v]) >= kSnapShare * shortest[v])
        continue;
      const Eigen::Vector3d x = m_.cube[v];
      const int b = region(x, kSnapShare * shortest[v]);
      if (b < 0)
        continue;
      const Eigen::Vector3d normal = envelopeGradient(k_) - envelopeGradient(b); // of the plane g = 0
      Eigen::Vector3d dir = normal;
      for (int d = 0; d < 3; ++d)
        if (x[d] == 0.0 || x[d] == 1.0)
          dir[d] = 0; // a boundary vertex stays on its cube faces
      const double slope = normal.dot(dir);
      if (slope <= 0)
        continue;
      const Eigen::Vector3d y = x - (g_[v] / slope) * dir;
      if (region(y, 0.0) != b)
        continue;
      std::vector<double> before;
      for (int t : around[v])
        before.push_back(m_.volume(m_.tets[t]));
      m_.cube[v] = y;
      bool kept = true;
      for (size_t i = 0; i < around[v].size() && kept; ++i)
        kept = m_.volume(m_.tets[around[v][i]]) >= 0.5 * before[i];
      if (!kept)
      {
        m_.cube[v] = x;
        continue;
      }
      m_.envelope[v] = pillowEnvelopeFunction(b, y);
      g_[v] = 0.0;
    }
  }

  // The vertex where the plane crosses edge ab (a, b on opposite sides), made once per edge.
  int cut(int a, int b)
  {
    const int lo = std::min(a, b), hi = std::max(a, b);
    const uint64_t key = (static_cast<uint64_t>(lo) << 32) | static_cast<uint32_t>(hi);
    const auto it = cuts_.find(key);
    if (it != cuts_.end())
      return it->second;
    const double s = g_[lo] / (g_[lo] - g_[hi]);
    const int id = static_cast<int>(m_.cube.size());
    m_.cube.push_back(m_.cube[lo] + s * (m_.cube[hi] - m_.cube[lo]));
    m_.phys.push_back(m_.phys[lo] + s * (m_.phys[hi] - m_.phys[lo])); // the map is affine per tet
    m_.envelope.push_back(m_.envelope[lo] + s * (m_.envelope[hi] - m_.envelope[lo]));
    g_.push_back(0.0);
    side_.push_back(0);
    cuts_.emplace(key, id);
    return id;
  }

  void emit(std::array<int, 4> t, int label)
  {
    double v = m_.volume(t);
    if (v < 0)
    {
      std::swap(t[2], t[3]);
      v = -v;
    }
    if (v == 0)
      ++degenerate_;
    m_.tets.push_back(t);
    m_.label.push_back(label);
  }

  // Pyramid over quad q (cyclic) with apex a: the quad split by the diagonal from its smallest vertex.
  void pyramid(std::array<int, 4> q, int apex, int label)
  {
    const int first = static_cast<int>(std::min_element(q.begin(), q.end()) - q.begin()) % 2;
    emit({ apex, q[first], q[first + 1], q[(first + 2) % 4] }, label);
    emit({ apex, q[first], q[(first + 2) % 4], q[(first + 3) % 4] }, label);
  }

  // Prism with triangles (t0 t1 t2), (b0 b1 b2) and lateral edges ti-bi: the cone from its
  // smallest vertex over the faces not containing it (Dompierre et al.).
  void prism(std::array<int, 3> top, std::array<int, 3> bot, int label)
  {
    const int mt = *std::min_element(top.begin(), top.end());
    const int mb = *std::min_element(bot.begin(), bot.end());
    if (mb < mt)
      std::swap(top, bot);
    while (top[0] != std::min(mt, mb))
    {
      std::rotate(top.begin(), top.begin() + 1, top.end());
      std::rotate(bot.begin(), bot.begin() + 1, bot.end());
    }
    const int apex = top[0];
    emit({ apex, bot[0], bot[1], bot[2] }, label);
    if (std::min(top[1], bot[2]) < std::min(top[2], bot[1]))
    {
      emit({ apex, top[1], top[2], bot[2] }, label);
      emit({ apex, top[1], bot[2], bot[1] }, label);
    }
    else
    {
      emit({ apex, top[1], top[2], bot[1] }, label);
      emit({ apex, top[2], bot[2], bot[1] }, label);
    }
  }

  void cutTet(const std::array<int, 4>& t, int label)
  {
    std::vector<int> neg, zero, pos;
    for (int v : t)
      (side_[v] < 0 ? neg : (side_[v] > 0 ? pos : zero)).push_back(v);
    if (neg.empty() || pos.empty())
    {
      emit(t, neg.empty() ? label : k_);
      return;
    }
    // The smaller group is `few` (labelled lf), the other `many` (lm).
    const bool negFew = neg.size() <= pos.size();
    const std::vector<int>& few = negFew ? neg : pos;
    const std::vector<int>& many = negFew ? pos : neg;
    const int lf = negFew ? k_ : label, lm = negFew ? label : k_;
    if (few.size() == 1 && many.size() == 3)
    {
      const int c0 = cut(few[0], many[0]), c1 = cut(few[0], many[1]), c2 = cut(few[0], many[2]);
      emit({ few[0], c0, c1, c2 }, lf);
      prism({ c0, c1, c2 }, { many[0], many[1], many[2] }, lm);
    }
    else if (few.size() == 2 && many.size() == 2)
    {
      const int c00 = cut(few[0], many[0]), c01 = cut(few[0], many[1]);
      const int c10 = cut(few[1], many[0]), c11 = cut(few[1], many[1]);
      prism({ few[0], c00, c01 }, { few[1], c10, c11 }, lf);
      prism({ many[0], c00, c10 }, { many[1], c01, c11 }, lm);
    }
    else if (zero.size() == 1) // one, one zero, two
    {
      const int c0 = cut(few[0], many[0]), c1 = cut(few[0], many[1]);
      emit({ few[0], zero[0], c0, c1 }, lf);
      pyramid({ c0, many[0], many[1], c1 }, zero[0], lm);
    }
    else // one, two zeros, one
    {
      const int c = cut(few[0], many[0]);
      emit({ few[0], zero[0], zero[1], c }, lf);
      emit({ many[0], zero[0], zero[1], c }, lm);
    }
  }

  CutMesh& m_;
  const int k_;
  std::vector<double> g_;
  std::vector<int> side_;
  std::unordered_map<uint64_t, int> cuts_;
  int degenerate_ = 0;
};

// Block coordinates of the block's vertices, clamped to [0,1] and set exactly to 0 or 1 on
// the block faces: each boundary triangle of the block lies on one face of its cube. Returns
// per vertex the set of block faces (bit 2 axis + side) it is on.
std::vector<unsigned> snapBlockCoords(int block, const TetMesh& mesh, Eigen::MatrixX3d& bc)
{
  std::vector<unsigned> faces(static_cast<size_t>(bc.rows()), 0u);
  bc = bc.cwiseMax(0.0).cwiseMin(1.0);
  std::map<std::array<int, 3>, int> faceCount;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    for (int skip = 0; skip < 4; ++skip)
    {
      std::array<int, 3> f;
      for (int k = 0, n = 0; k < 4; ++k)
        if (k != skip)
          f[n++] = mesh.tets(t, k);
      std::sort(f.begin(), f.end());
      ++faceCount[f];
    }
  for (const auto& [f, count] : faceCount)
  {
    if (count != 1)
      continue;
    int bestAxis = 0, bestSide = 0;
    double best = HUGE_VAL;
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side)
      {
        double dev = 0;
        for (int v : f)
          dev = std::max(dev, std::abs(bc(v, axis) - side));
        if (dev < best)
        {
          best = dev;
          bestAxis = axis;
          bestSide = side;
        }
      }
    if (best > kOnFace)
      throw std::runtime_error("pillow partition: a boundary triangle of block " + std::to_string(block) +
        " is not on a face of the block (off by " + std::to_string(best) + ")");
    for (int v : f)
    {
      bc(v, bestAxis) = bestSide;
      faces[v] |= 1u << (2 * bestAxis + bestSide);
    }
  }
  return faces;
}

// The blocks of the cut mesh.
PillowPartitionResult extractBlocks(const CutMesh& cm)
{
  PillowPartitionResult result;
  std::array<BlockVertexIds, kPillowBlocks> ids;
  std::vector<int> local(cm.cube.size(), -1);
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    std::vector<int> verts, tetIds;
    for (size_t t = 0; t < cm.tets.size(); ++t)
      if (cm.label[t] == b)
      {
        tetIds.push_back(static_cast<int>(t));
        verts.insert(verts.end(), cm.tets[t].begin(), cm.tets[t].end());
      }
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    PillowSubVolume& sv = result.blocks[b];
    const auto n = static_cast<Eigen::Index>(verts.size());
    sv.mesh.vertices.resize(n, 3);
    sv.cubeCoords.resize(n, 3);
    sv.blockCoords.resize(n, 3);
    for (Eigen::Index i = 0; i < n; ++i)
    {
      local[verts[i]] = static_cast<int>(i);
      sv.mesh.vertices.row(i) = cm.phys[verts[i]].transpose();
      sv.cubeCoords.row(i) = cm.cube[verts[i]].transpose();
      sv.blockCoords.row(i) = cubeToBlock(b, cm.cube[verts[i]]).transpose();
    }
    sv.mesh.tets.resize(static_cast<Eigen::Index>(tetIds.size()), 4);
    for (size_t t = 0; t < tetIds.size(); ++t)
      for (int k = 0; k < 4; ++k)
        sv.mesh.tets(static_cast<Eigen::Index>(t), k) = local[cm.tets[tetIds[t]][k]];
    ids[b].cutVertex = verts;
    ids[b].faces = snapBlockCoords(b, sv.mesh, sv.blockCoords);
  }
  unfoldBlockCoords(result.blocks, ids);
  return result;
}

// The cut mesh of the input, its vertices moved onto nearby cut planes with snap.
CutMesh cutPillow(const TetMesh& mesh, const Eigen::MatrixX3d& cubeCoords, bool snap)
{
  CutMesh cm;
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v)
  {
    cm.cube.push_back(cubeCoords.row(v).transpose());
    cm.phys.push_back(mesh.vertices.row(v).transpose());
    cm.envelope.push_back(pillowEnvelopeFunction(1, cm.cube.back()));
  }
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
  {
    cm.tets.push_back({ mesh.tets(t, 0), mesh.tets(t, 1), mesh.tets(t, 2), mesh.tets(t, 3) });
    cm.label.push_back(1);
  }
  std::vector<int> inserted{ 1 };
  for (int k : { 2, 3, 4, 5, 6, 0 })
  {
    Cutter cutter(cm, k, inserted, snap);
    cutter.run();
    inserted.push_back(k);
    if (cutter.degenerate())
      throw std::runtime_error("pillow partition: cutting made " + std::to_string(cutter.degenerate()) +
        " flat tets");
  }
  return cm;
}

int foldedTets(const PillowPartitionResult& r)
{
  int n = 0;
  for (const PillowSubVolume& b : r.blocks)
    n += b.foldedTets;
  return n;
}

} // namespace

PillowPartitionResult partitionPillow(const TetMesh& mesh, const Eigen::MatrixX3d& cubeCoords, CutSnapping snapping)
{
  const Eigen::Index nv = mesh.vertices.rows();
  if (cubeCoords.rows() != nv)
    throw std::runtime_error("pillow partition: " + std::to_string(cubeCoords.rows()) +
      " cube coordinates for " + std::to_string(nv) + " vertices");
  int inverted = 0;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    inverted += signedTetVolume(cubeCoords, mesh.tets, t) <= 0;
  if (inverted)
    throw std::runtime_error("pillow partition: " + std::to_string(inverted) +
      " tets are inverted or flat in the cube parameterization");

  // The cut as mapped first: the repair of the last few folds depends on where it starts, and
  // from a snapped cut it can leave folds the plain cut's repair does not; where the plain cut
  // leaves some, the snapped one can repair them.
  const bool snapFirst = snapping == CutSnapping::Always;
  PillowPartitionResult result = extractBlocks(cutPillow(mesh, cubeCoords, snapFirst));
  result.snappedCut = snapFirst;
  if (snapping == CutSnapping::WhereFolded && foldedTets(result) > 0)
  {
    PillowPartitionResult snapped = extractBlocks(cutPillow(mesh, cubeCoords, true));
    snapped.snappedCut = true;
    if (foldedTets(snapped) < foldedTets(result))
      result = std::move(snapped);
  }
  return result;
}

} // namespace pillow
