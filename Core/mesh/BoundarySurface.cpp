#include "mesh/BoundarySurface.h"

#include <algorithm>

namespace pillow
{

const int kTetFaces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };

std::vector<TetFace> sortedTetFaces(const TetMesh& mesh)
{
  const int nt = static_cast<int>(mesh.tets.rows());
  std::vector<TetFace> faces;
  faces.reserve(4 * static_cast<size_t>(nt));
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 4; ++k)
    {
      std::array<int, 3> f = { mesh.tets(t, kTetFaces[k][0]), mesh.tets(t, kTetFaces[k][1]),
        mesh.tets(t, kTetFaces[k][2]) };
      std::sort(f.begin(), f.end());
      faces.push_back({ f, t, k });
    }
  std::sort(faces.begin(), faces.end(), [](const TetFace& a, const TetFace& b) {
    return a.sorted != b.sorted ? a.sorted < b.sorted
                                : (a.tet != b.tet ? a.tet < b.tet : a.local < b.local);
  });
  return faces;
}

TetBoundary boundaryOfTetMesh(const TetMesh& mesh)
{
  const std::vector<TetFace> faces = sortedTetFaces(mesh);
  std::vector<const TetFace*> boundary;
  for (size_t i = 0; i < faces.size();)
  {
    size_t j = i + 1;
    while (j < faces.size() && faces[j].sorted == faces[i].sorted)
      ++j;
    if (j - i == 1)
      boundary.push_back(&faces[i]);
    i = j;
  }
  // Keep the boundary in tet order so the output does not depend on the sort's tie-breaking.
  std::sort(boundary.begin(), boundary.end(), [](const TetFace* a, const TetFace* b) {
    return a->tet != b->tet ? a->tet < b->tet : a->local < b->local;
  });

  TetBoundary b;
  b.surfaceVertex = Eigen::VectorXi::Constant(mesh.vertices.rows(), -1);
  b.surface.triangles.resize(static_cast<Eigen::Index>(boundary.size()), 3);
  b.faceTet.resize(static_cast<Eigen::Index>(boundary.size()));
  std::vector<int> order;
  for (size_t t = 0; t < boundary.size(); ++t)
  {
    const TetFace& f = *boundary[t];
    b.faceTet(t) = f.tet;
    for (int c = 0; c < 3; ++c)
    {
      const int v = mesh.tets(f.tet, kTetFaces[f.local][c]);
      if (b.surfaceVertex(v) < 0)
      {
        b.surfaceVertex(v) = static_cast<int>(order.size());
        order.push_back(v);
      }
      b.surface.triangles(t, c) = b.surfaceVertex(v);
    }
  }
  b.tetVertex = Eigen::Map<Eigen::VectorXi>(order.data(), static_cast<Eigen::Index>(order.size()));
  b.surface.vertices.resize(b.tetVertex.size(), 3);
  for (Eigen::Index i = 0; i < b.tetVertex.size(); ++i)
    b.surface.vertices.row(i) = mesh.vertices.row(b.tetVertex(i));
  return b;
}

} // namespace pillow
