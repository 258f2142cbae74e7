// Procedural tet meshes for tests: the unit cube as an n×n×n grid of cubes, 6 tets each
// (Kuhn/Freudenthal split along the main diagonal, all positively oriented, conforming), and
// synthetic partitions of a block layout made of such meshes.
#pragma once

#include "layout/BlockLayout.h"
#include "layout/PillowLayout.h"
#include "mesh/TetMesh.h"
#include "partition/PillowPartition.h"

#include <array>
#include <functional>
#include <numeric>
#include <vector>

namespace pillow
{
namespace test
{

inline TetMesh unitCubeTetMesh(int n)
{
  TetMesh m;
  m.vertices.resize((n + 1) * (n + 1) * (n + 1), 3);
  auto vid = [&](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        m.vertices.row(vid(i, j, k)) = Eigen::RowVector3d(i, j, k) / n;
  std::vector<std::array<int, 4>> tets;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const int c[8] = { vid(i, j, k), vid(i + 1, j, k), vid(i, j + 1, k), vid(i + 1, j + 1, k),
          vid(i, j, k + 1), vid(i + 1, j, k + 1), vid(i, j + 1, k + 1), vid(i + 1, j + 1, k + 1) };
        // Monotone lattice paths from corner 0 to corner 7; orientation alternates with the
        // parity of the axis permutation.
        const int path[6][2] = { { 1, 3 }, { 2, 3 }, { 2, 6 }, { 4, 6 }, { 4, 5 }, { 1, 5 } };
        for (int p = 0; p < 6; ++p)
        {
          std::array<int, 4> t{ c[0], c[path[p][0]], c[path[p][1]], c[7] };
          if (p % 2 == 1)
            std::swap(t[1], t[2]);
          tets.push_back(t);
        }
      }
  m.tets.resize(static_cast<Eigen::Index>(tets.size()), 4);
  for (size_t t = 0; t < tets.size(); ++t)
    for (int c = 0; c < 4; ++c)
      m.tets(static_cast<Eigen::Index>(t), c) = tets[t][c];
  return m;
}

/// 0, 1, ..., n − 1: the rows of a point array that holds one entity's control points alone.
inline std::vector<int> identityRows(int n)
{
  std::vector<int> rows(static_cast<size_t>(n));
  std::iota(rows.begin(), rows.end(), 0);
  return rows;
}

inline double signedVolume(const Eigen::MatrixX3d& x, const TetMesh& m, int t)
{
  const Eigen::Vector3d a = x.row(m.tets(t, 0)), b = x.row(m.tets(t, 1)), c = x.row(m.tets(t, 2)),
                        d = x.row(m.tets(t, 3));
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

/// A synthetic partition of a layout's blocks: every block meshed as unitCubeTetMesh(n) in its
/// own parameters, with domain coordinates from the exact block map and positions place(domain).
inline PillowPartitionResult syntheticPartition(const BlockLayout& layout, int n,
  const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& place)
{
  PillowPartitionResult p;
  p.blocks.resize(layout.numBlocks());
  const TetMesh m = unitCubeTetMesh(n);
  for (int b = 0; b < layout.numBlocks(); ++b)
  {
    p.blocks[b].blockCoords = m.vertices;
    p.blocks[b].mesh.tets = m.tets;
    p.blocks[b].cubeCoords.resize(m.vertices.rows(), 3);
    p.blocks[b].mesh.vertices.resize(m.vertices.rows(), 3);
    for (int v = 0; v < m.vertices.rows(); ++v)
    {
      const Eigen::Vector3d c = layout.toDomain(b, m.vertices.row(v).transpose());
      p.blocks[b].cubeCoords.row(v) = c.transpose();
      p.blocks[b].mesh.vertices.row(v) = place(c).transpose();
    }
  }
  return p;
}

/// The same for the pillow's 7 blocks, cube coordinates from blockToCube.
inline PillowPartitionResult syntheticPillowPartition(int n,
  const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& place)
{
  return syntheticPartition(pillowLayout(), n, place);
}

/// The outer-face vertices of a partition (block coordinate c = 0 of blocks 1..6), as f(block,
/// vertex) in block order.
template <typename F>
void forOuterVertices(const PillowPartitionResult& p, F&& f)
{
  for (int b = 1; b < kPillowBlocks; ++b)
    for (Eigen::Index v = 0; v < p.blocks[b].blockCoords.rows(); ++v)
      if (p.blocks[b].blockCoords(v, 2) == 0.0)
        f(b, v);
}

} // namespace test
} // namespace pillow
