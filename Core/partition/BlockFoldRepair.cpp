#include "partition/BlockFoldRepair.h"

#include "layout/PillowLayout.h"
#include "mesh/TetEdgeSplit.h"
#include "parameterization/VolumeParameterization.h"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <unordered_map>

namespace pillow
{

namespace
{
using Tets = Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>;

// Per vertex: the tets round it.
std::vector<std::vector<int>> tetsAround(const Tets& tets, Eigen::Index vertices)
{
  std::vector<std::vector<int>> around(static_cast<size_t>(vertices));
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
    for (int k = 0; k < 4; ++k)
      around[tets(t, k)].push_back(static_cast<int>(t));
  return around;
}
} // namespace

void pushSlivers(int b, PillowSubVolume& sv, const BlockVertexIds& ids)
{
  const Tets& tets = sv.mesh.tets;
  const std::vector<std::vector<int>> around = tetsAround(tets, sv.blockCoords.rows());
  Eigen::MatrixX3d& x = sv.blockCoords;
  auto volume = [&](int t) { return signedTetVolume(x, tets, t); };
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
    for (int k = 0; k < 4 && volume(static_cast<int>(t)) <= 0; ++k)
    {
      const int v = tets(t, k);
      if (ids.faces[v] != 0)
        continue; // on a block face: shared with a neighbour, or on the outer boundary
      const Eigen::RowVector3d p = x.row(v);
      Eigen::RowVector3d grad; // of tet t's volume in v's position
      const double v0 = volume(static_cast<int>(t));
      double scale = 0;
      for (int i = 0; i < 3; ++i)
      {
        x(v, i) = p[i] + 1.0;
        grad[i] = volume(static_cast<int>(t)) - v0;
        x(v, i) = p[i];
      }
      double shortest = HUGE_VAL; // edge at v: a push never goes further than a tenth of it
      for (int u : around[v])
      {
        scale = std::max(scale, std::abs(volume(u)));
        for (int j = 0; j < 4; ++j)
          if (tets(u, j) != v)
            shortest = std::min(shortest, (x.row(tets(u, j)) - p).norm());
      }
      if (grad.squaredNorm() == 0)
        continue;
      // Target volumes from a thousandth of the largest round the vertex down: the first
      // position keeping all of them positive (and in the block) is kept.
      for (double target = 1e-3 * scale; target > 1e-9 * scale; target *= 0.1)
      {
        const Eigen::RowVector3d step = (target - v0) / grad.squaredNorm() * grad;
        if (step.norm() > 0.1 * shortest)
          continue;
        x.row(v) = p + step;
        bool valid = x.row(v).minCoeff() >= 0 && x.row(v).maxCoeff() <= 1;
        for (size_t i = 0; valid && i < around[v].size(); ++i)
          valid = volume(around[v][i]) > 0;
        if (valid)
          break;
        x.row(v) = p;
      }
      if (x.row(v) != p)
        sv.cubeCoords.row(v) = blockToCube(b, x.row(v).transpose()).transpose();
    }
}

namespace
{
// A tet's signed volume over the cube of its root-mean-square edge length: the same for any
// scale, so slivers of small and large tets weigh alike in a max-min.
double signedShape(const Eigen::MatrixX3d& x, const Tets& tets, int t)
{
  double squares = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      squares += (x.row(tets(t, i)) - x.row(tets(t, j))).squaredNorm();
  return signedTetVolume(x, tets, t) / std::pow(squares / 6, 1.5);
}
} // namespace

int slideEdgeVertices(std::vector<PillowSubVolume>& blocks,
  const std::array<BlockVertexIds, kPillowBlocks>& ids)
{
  struct Occurrence
  {
    int block, local;
  };
  auto onEdge = [](unsigned faces) { return std::bitset<6>(faces).count() == 2; };
  std::array<std::vector<std::vector<int>>, kPillowBlocks> around;
  std::unordered_map<int, std::vector<Occurrence>> occurrences; // of the edge vertices
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    around[b] = tetsAround(blocks[b].mesh.tets, blocks[b].blockCoords.rows());
    for (size_t v = 0; v < ids[b].faces.size(); ++v)
      if (onEdge(ids[b].faces[v]))
        occurrences[ids[b].cutVertex[v]].push_back({ b, static_cast<int>(v) });
  }
  int moved = 0;
  auto freeAxis = [](unsigned faces) {
    int axis = 0;
    while (faces >> (2 * axis) & 3u)
      ++axis;
    return axis;
  };
  for (int b0 = 0; b0 < kPillowBlocks; ++b0)
  {
    const PillowSubVolume& sv = blocks[b0];
    for (Eigen::Index t = 0; t < sv.mesh.tets.rows(); ++t)
      for (int k = 0; k < 4 && signedTetVolume(sv.blockCoords, sv.mesh.tets, t) <= 0; ++k)
      {
        const int v0 = sv.mesh.tets(t, k);
        const unsigned faces = ids[b0].faces[v0];
        if (!onEdge(faces))
          continue;
        const std::vector<Occurrence>& at = occurrences[ids[b0].cutVertex[v0]];
        const int axis = freeAxis(faces);
        // Its two neighbours on the edge (or at the edge's ends) bound the search, wherever
        // v is now: a fold may have put it beyond one of them.
        double lo = HUGE_VAL, hi = -HUGE_VAL; // none or one neighbour: an empty range
        for (int u : around[b0][v0])
          for (int j = 0; j < 4; ++j)
          {
            const int w = sv.mesh.tets(u, j);
            if (w == v0 || (ids[b0].faces[w] & faces) != faces)
              continue;
            lo = std::min(lo, sv.blockCoords(w, axis));
            hi = std::max(hi, sv.blockCoords(w, axis));
          }
        if (!(lo < hi))
          continue;
        const double s0 = sv.blockCoords(v0, axis);
        auto place = [&](double s) { // v at s along the edge, in every block of the edge
          Eigen::Vector3d y = sv.blockCoords.row(v0).transpose();
          y[axis] = s;
          const Eigen::Vector3d cube = blockToCube(b0, y);
          for (const Occurrence& o : at)
          {
            PillowSubVolume& ob = blocks[o.block];
            const int a = freeAxis(ids[o.block].faces[o.local]);
            ob.blockCoords(o.local, a) = o.block == b0 ? s : std::clamp(cubeToBlock(o.block, cube)[a], 0.0, 1.0);
            ob.cubeCoords.row(o.local) = cube.transpose();
          }
        };
        auto score = [&]() { // folded tets round v, worst shape
          std::pair<int, double> r{ 0, HUGE_VAL };
          for (const Occurrence& o : at)
            for (int u : around[o.block][o.local])
            {
              const double q = signedShape(blocks[o.block].blockCoords, blocks[o.block].mesh.tets, u);
              r.first += q <= 0;
              r.second = std::min(r.second, q);
            }
          return r;
        };
        std::vector<std::pair<Eigen::RowVector3d, Eigen::RowVector3d>> kept;
        for (const Occurrence& o : at)
          kept.emplace_back(blocks[o.block].blockCoords.row(o.local), blocks[o.block].cubeCoords.row(o.local));
        const std::pair<int, double> now = score();
        std::pair<int, double> best = now;
        double bestS = s0;
        constexpr int kSamples = 64;
        for (int i = 1; i < kSamples; ++i)
        {
          const double s = lo + (hi - lo) * i / kSamples;
          place(s);
          const std::pair<int, double> r = score();
          if (r.first < best.first || (r.first == best.first && r.second > best.second))
          {
            best = r;
            bestS = s;
          }
        }
        if (best != now)
        {
          place(bestS);
          ++moved;
        }
        else
          for (size_t i = 0; i < at.size(); ++i)
          {
            blocks[at[i].block].blockCoords.row(at[i].local) = kept[i].first;
            blocks[at[i].block].cubeCoords.row(at[i].local) = kept[i].second;
          }
      }
  }
  return moved;
}

void splitFoldedTets(int b, PillowSubVolume& sv, BlockVertexIds& ids)
{
  const Tets& tets = sv.mesh.tets;
  std::vector<std::array<int, 2>> edges;
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
  {
    if (signedTetVolume(sv.blockCoords, tets, t) > 0)
      continue;
    double longest = 0;
    std::array<int, 2> edge{ -1, -1 };
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
      {
        const int p = tets(t, i), q = tets(t, j);
        const double length = (sv.blockCoords.row(p) - sv.blockCoords.row(q)).norm();
        if ((ids.faces[p] & ids.faces[q]) == 0 && length > longest)
        {
          longest = length;
          edge = { std::min(p, q), std::max(p, q) };
        }
      }
    if (edge[0] >= 0 && std::find(edges.begin(), edges.end(), edge) == edges.end())
      edges.push_back(edge);
  }
  if (edges.empty())
    return;
  TetEdgeSplitter splitter(sv.mesh, TetFaceLabels::Constant(tets.rows(), 4, -1));
  const Eigen::Index before = sv.blockCoords.rows();
  std::vector<Eigen::Vector3d> cube;
  for (const auto& e : edges)
  {
    splitter.split(e[0], e[1]);
    cube.push_back(0.5 * (sv.cubeCoords.row(e[0]) + sv.cubeCoords.row(e[1])).transpose());
  }
  sv.mesh = splitter.mesh();
  sv.cubeCoords.conservativeResize(sv.mesh.vertices.rows(), 3);
  sv.blockCoords.conservativeResize(sv.mesh.vertices.rows(), 3);
  for (size_t i = 0; i < cube.size(); ++i)
  {
    const Eigen::Index v = before + static_cast<Eigen::Index>(i);
    sv.cubeCoords.row(v) = cube[i].transpose();
    sv.blockCoords.row(v) = cubeToBlock(b, cube[i]).transpose();
    ids.faces.push_back(0);
    // An id in no other block: the cut mesh's are >= 0, the blocks' new ones distinct.
    ids.cutVertex.push_back(-1 - b - kPillowBlocks * static_cast<int>(ids.cutVertex.size()));
  }
}

} // namespace pillow
