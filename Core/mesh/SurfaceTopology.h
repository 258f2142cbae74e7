// Adjacency of a closed, oriented, manifold triangle surface (TetMesh.h TriMesh): the triangle
// across each edge, the triangles and the neighbour vertices of each vertex, and the edge
// lengths needed by graph distances on the surface.
//
//   SurfaceTopology topo = surfaceTopology(surface);
//   topo.across(t, k)      triangle sharing edge k = (v_k, v_{k+1}) of triangle t
//   topo.vertexTriangles   per vertex (CSR, start/items) the triangles using it
//   topo.vertexNeighbors   per vertex (CSR) the vertices joined to it by an edge, ascending
#pragma once

#include "mesh/TetMesh.h"

#include <vector>

namespace pillow
{

/// Compressed rows: the items of row i are items[start[i]] .. items[start[i + 1] - 1].
struct CompressedRows
{
  std::vector<int> start;
  std::vector<int> items;
  int size(int i) const { return start[i + 1] - start[i]; }
  const int* begin(int i) const { return items.data() + start[i]; }
  const int* end(int i) const { return items.data() + start[i + 1]; }
};

struct SurfaceTopology
{
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> across;
  CompressedRows vertexTriangles;
  CompressedRows vertexNeighbors;
};

/// Builds the adjacency; throws std::runtime_error with one line if an edge is not shared by
/// exactly two triangles running it in opposite directions (not closed, manifold, oriented).
SurfaceTopology surfaceTopology(const TriMesh& surface);

/// Components of the triangles through edges joining equal labels: per triangle its component
/// id 0..count-1 (in order of first triangle), and the count.
std::vector<int> labelComponents(const SurfaceTopology& topo, const std::vector<int>& labels, int& count);

/// Local index (0..2) of vertex v in triangle t, -1 if t does not use v.
int localIndex(const TriMesh& surface, int t, int v);

} // namespace pillow
