// Procedural tet meshes for tests: the unit cube as an n×n×n grid of cubes, 6 tets each
// (Kuhn/Freudenthal split along the main diagonal, all positively oriented, conforming), and
// synthetic partitions of a block layout made of such meshes.
#pragma once

#include "layout/BlockLayout.h"
#include "layout/PillowLayout.h"
#include "mesh/CubeLattice.h"
#include "mesh/TetMesh.h"
#include "partition/LayoutSampling.h"
#include "partition/PillowPartition.h"

#include <array>
#include <cmath>
#include <functional>
#include <algorithm>
#include <map>
#include <numeric>
#include <vector>

namespace pillow
{
namespace test
{

inline TetMesh unitCubeTetMesh(int n) { return cubeLatticeTetMesh(n); }

/// A polycube's cells (i, j, k), each an n×n×n grid of cubes split as unitCubeTetMesh's (so the
/// tets of neighbouring cells conform); vertices at their domain points.
inline TetMesh polycubeTetMesh(const std::vector<std::array<int, 3>>& cells, int n)
{
  std::map<std::array<int, 3>, int> id; // lattice point (in 1/n units) -> vertex
  std::vector<Eigen::RowVector3d> points;
  std::vector<std::array<int, 4>> tets;
  const TetMesh cube = unitCubeTetMesh(n);
  for (const auto& c : cells)
    for (Eigen::Index t = 0; t < cube.tets.rows(); ++t)
    {
      std::array<int, 4> tet;
      for (int k = 0; k < 4; ++k)
      {
        const Eigen::RowVector3d x = cube.vertices.row(cube.tets(t, k));
        const std::array<int, 3> lattice{ static_cast<int>(std::lround(x[0] * n)) + n * c[0],
          static_cast<int>(std::lround(x[1] * n)) + n * c[1], static_cast<int>(std::lround(x[2] * n)) + n * c[2] };
        const auto it = id.emplace(lattice, static_cast<int>(points.size())).first;
        if (it->second == static_cast<int>(points.size()))
          points.push_back(Eigen::RowVector3d(lattice[0], lattice[1], lattice[2]) / n);
        tet[k] = it->second;
      }
      tets.push_back(tet);
    }
  TetMesh m;
  m.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (size_t v = 0; v < points.size(); ++v)
    m.vertices.row(static_cast<Eigen::Index>(v)) = points[v];
  m.tets.resize(static_cast<Eigen::Index>(tets.size()), 4);
  for (size_t t = 0; t < tets.size(); ++t)
    for (int k = 0; k < 4; ++k)
      m.tets(static_cast<Eigen::Index>(t), k) = tets[t][k];
  return m;
}

/// The least of the cells' images under the 48 symmetries of the cube, each moved to start at 0:
/// equal for two polycubes that differ by a rotation, reflection and translation.
inline std::vector<std::array<int, 3>> canonicalCells(const std::vector<std::array<int, 3>>& cells)
{
  std::vector<std::array<int, 3>> best;
  std::array<int, 3> axes{ 0, 1, 2 };
  do
    for (int signs = 0; signs < 8; ++signs)
    {
      std::vector<std::array<int, 3>> image;
      for (const auto& c : cells)
      {
        std::array<int, 3> x;
        for (int k = 0; k < 3; ++k)
          x[k] = (signs >> k & 1) ? -c[axes[k]] : c[axes[k]];
        image.push_back(x);
      }
      std::array<int, 3> lo = image.front();
      for (const auto& x : image)
        for (int k = 0; k < 3; ++k)
          lo[k] = std::min(lo[k], x[k]);
      for (auto& x : image)
        for (int k = 0; k < 3; ++k)
          x[k] -= lo[k];
      std::sort(image.begin(), image.end());
      if (best.empty() || image < best)
        best = image;
    }
  while (std::next_permutation(axes.begin(), axes.end()));
  return best;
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

/// The mesh with every vertex moved to place(vertex).
inline TetMesh placedMesh(const TetMesh& m, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& place)
{
  TetMesh out = m;
  for (Eigen::Index v = 0; v < m.vertices.rows(); ++v)
    out.vertices.row(v) = place(m.vertices.row(v).transpose()).transpose();
  return out;
}

/// The volume of the mesh's tets with vertex positions x.
inline double tetMeshVolume(const Eigen::MatrixX3d& x, const TetMesh& m)
{
  double v = 0;
  for (Eigen::Index t = 0; t < m.tets.rows(); ++t)
    v += signedVolume(x, m, static_cast<int>(t));
  return v;
}

/// A synthetic partition of a layout's blocks: every block sampled as an n-lattice of its own
/// parameters (sampleLayoutBlocks), with positions place(domain).
inline PillowPartitionResult syntheticPartition(const BlockLayout& layout, int n,
  const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& place)
{
  return sampleLayoutBlocks(layout, n, place);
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
