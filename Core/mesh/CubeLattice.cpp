#include "mesh/CubeLattice.h"

#include <array>
#include <vector>

namespace pillow
{

TetMesh cubeLatticeTetMesh(int n)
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

} // namespace pillow
