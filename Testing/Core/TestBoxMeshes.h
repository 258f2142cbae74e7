// Procedural box-like tet meshes for the parameterization and partition tests: the unit-cube
// grid (TestMeshes.h) warped smoothly or mapped onto an ellipsoid, and the segmentation of
// such a mesh into the six faces of the grid's reference cube (no segmentation algorithm
// involved: the labels are the faces the reference vertices lie on).
#pragma once

#include "mesh/BoundarySurface.h"
#include "segmentation/CubeSegmentation.h"
#include "TestMeshes.h"

#include <algorithm>
#include <cmath>

namespace pillow
{
namespace test
{

/// The unit-cube grid with every vertex moved by a smooth warp (tets stay positive).
inline TetMesh warpedCubeTetMesh(int n)
{
  TetMesh m = unitCubeTetMesh(n);
  for (Eigen::Index v = 0; v < m.vertices.rows(); ++v)
  {
    const Eigen::RowVector3d p = m.vertices.row(v);
    m.vertices(v, 0) = p[0] + 0.08 * std::sin(M_PI * p[1]) * std::sin(M_PI * p[2]) + 0.2 * p[0] * p[0];
    m.vertices(v, 1) = 1.5 * p[1] + 0.1 * std::sin(2 * M_PI * p[0]);
    m.vertices(v, 2) = p[2] * (1.0 + 0.3 * p[0]);
  }
  return m;
}

/// The unit-cube grid mapped radially onto the ellipsoid with semi-axes 1, 0.7, 0.5.
inline TetMesh ellipsoidTetMesh(int n)
{
  TetMesh m = unitCubeTetMesh(n);
  for (Eigen::Index v = 0; v < m.vertices.rows(); ++v)
  {
    const Eigen::Vector3d c = 2.0 * m.vertices.row(v).transpose() - Eigen::Vector3d::Ones();
    const double r = c.norm();
    const Eigen::Vector3d s = r > 0 ? Eigen::Vector3d(c * (c.cwiseAbs().maxCoeff() / r)) : c;
    m.vertices.row(v) = Eigen::RowVector3d(s[0], 0.7 * s[1], 0.5 * s[2]);
  }
  return m;
}

/// Segmentation of boundary.surface by the faces of the unit cube the reference positions
/// `cube` (one row per tet-mesh vertex, in [0,1]^3) lie on.
inline CubeSegmentation referenceCubeSegmentation(const TetBoundary& boundary, const Eigen::MatrixX3d& cube)
{
  CubeSegmentation seg;
  const TriMesh& s = boundary.surface;
  auto ref = [&](int sv) { return Eigen::Vector3d(cube.row(boundary.tetVertex(sv))); };
  for (Eigen::Index t = 0; t < s.triangles.rows(); ++t)
    for (int p = 0; p < 6; ++p)
    {
      bool on = true;
      for (int c = 0; c < 3; ++c)
        on = on && ref(s.triangles(t, c))[p / 2] == p % 2;
      if (on)
      {
        seg.patchOfTriangle.push_back(p);
        break;
      }
    }
  for (Eigen::Index v = 0; v < s.vertices.rows(); ++v)
  {
    const Eigen::Vector3d r = ref(static_cast<int>(v));
    bool corner = true;
    for (int d = 0; d < 3; ++d)
      corner = corner && (r[d] == 0 || r[d] == 1);
    if (corner)
      seg.cornerVertex[static_cast<int>(r[0] + 2 * r[1] + 4 * r[2])] = static_cast<int>(v);
  }
  const auto edges = cubeEdgeCorners();
  for (int e = 0; e < 12; ++e)
  {
    const int d = (edges[e][0] ^ edges[e][1]) == 1 ? 0 : ((edges[e][0] ^ edges[e][1]) == 2 ? 1 : 2);
    const Eigen::Vector3d a = ref(seg.cornerVertex[edges[e][0]]);
    std::vector<int> chain;
    for (Eigen::Index v = 0; v < s.vertices.rows(); ++v)
    {
      const Eigen::Vector3d r = ref(static_cast<int>(v));
      if (r[(d + 1) % 3] == a[(d + 1) % 3] && r[(d + 2) % 3] == a[(d + 2) % 3])
        chain.push_back(static_cast<int>(v));
    }
    std::sort(chain.begin(), chain.end(), [&](int x, int y) { return ref(x)[d] < ref(y)[d]; });
    seg.edgeChain[e] = chain;
  }
  return seg;
}

} // namespace test
} // namespace pillow
