// A structured control grid (curve, surface or solid) inside a larger array of control points,
// so that one point array can hold several grids (the smoothing problem, eq. 25).
#pragma once

#include <array>
#include <utility>
#include <vector>

namespace pillow
{

struct ControlGrid
{
  int dim = 3;                         // 1 curve, 2 surface, 3 solid
  std::array<int, 3> sizes{ 1, 1, 1 }; // control points per direction (1 beyond dim)
  std::array<int, 3> degrees{ 0, 0, 0 };
  int offset = 0;                      // row of point (0,0,0) when ids is empty
  std::vector<int> ids;                // optional: row of local point i + n0*(j + n1*k)

  int numPoints() const { return sizes[0] * sizes[1] * sizes[2]; }
  int local(int i, int j, int k) const { return i + sizes[0] * (j + sizes[1] * k); }
  int point(int i, int j, int k) const
  {
    const int l = local(i, j, k);
    return ids.empty() ? offset + l : ids[l];
  }
  /// True for points on the grid's boundary (curve ends, surface border, solid faces).
  bool onBoundary(int i, int j, int k) const
  {
    const int ijk[3] = { i, j, k };
    for (int d = 0; d < dim; ++d)
      if (ijk[d] == 0 || ijk[d] == sizes[d] - 1)
        return true;
    return false;
  }
};

/// Edges (P, P + e_dir) of the grid along direction dir, as pairs of point rows (from, to).
inline std::vector<std::pair<int, int>> gridEdges(const ControlGrid& g, int dir)
{
  std::vector<std::pair<int, int>> e;
  std::array<int, 3> hi = g.sizes;
  hi[dir] -= 1;
  for (int k = 0; k < hi[2]; ++k)
    for (int j = 0; j < hi[1]; ++j)
      for (int i = 0; i < hi[0]; ++i)
      {
        const int n[3] = { i + (dir == 0), j + (dir == 1), k + (dir == 2) };
        e.emplace_back(g.point(i, j, k), g.point(n[0], n[1], n[2]));
      }
  return e;
}

} // namespace pillow
