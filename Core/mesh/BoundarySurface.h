// The boundary surface of a tet mesh and the face/edge incidence both the validation and the
// segmentation/parameterization stages need.
//
//   TetBoundary b = boundaryOfTetMesh(mesh);
//   b.surface            TriMesh of the faces used by exactly one tet, oriented OUTWARD for
//                        positively oriented tets (TetMesh.h), vertices numbered 0..n-1
//   b.tetVertex(i)       tet-mesh vertex id of surface vertex i
//   b.surfaceVertex(v)   surface vertex id of tet-mesh vertex v, -1 for interior vertices
//   b.faceTet(t)         the tet whose face is surface triangle t
#pragma once

#include "mesh/TetMesh.h"

#include <algorithm>
#include <array>
#include <vector>

namespace pillow
{

struct TetBoundary
{
  TriMesh surface;
  Eigen::VectorXi tetVertex;
  Eigen::VectorXi surfaceVertex;
  Eigen::VectorXi faceTet;
};

/// Local vertex indices of the face of a tet opposite local vertex k, ordered so that its
/// normal points out of a positively oriented tet.
extern const int kTetFaces[4][3];

/// Boundary of a tet mesh: the faces used by exactly one tet (faces shared by three or more
/// tets are not boundary; validateTetMesh reports them). Indices must be in range.
TetBoundary boundaryOfTetMesh(const TetMesh& mesh);

/// One record per tet face, sorted so equal faces (same vertex set) are adjacent.
struct TetFace
{
  std::array<int, 3> sorted; // the face's vertex ids, ascending
  int tet;
  int local; // the face is opposite local vertex `local` of `tet`
};
std::vector<TetFace> sortedTetFaces(const TetMesh& mesh);

/// The boundary faces of `mesh` (faces of one tet only) whose three corners v all have
/// onSurface(v). Only those faces are sorted to pair the shared ones, not all four of every tet
/// as boundaryOfTetMesh does: the boundary distance takes them after every fitting stage, on
/// 10^5 tets and more.
template <typename OnSurface>
std::vector<std::array<int, 3>> boundaryFacesWhere(const TetMesh& mesh, OnSurface&& onSurface)
{
  std::vector<std::array<int, 3>> faces;
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    for (const int* f : kTetFaces)
    {
      std::array<int, 3> face{ mesh.tets(t, f[0]), mesh.tets(t, f[1]), mesh.tets(t, f[2]) };
      if (onSurface(face[0]) && onSurface(face[1]) && onSurface(face[2]))
      {
        std::sort(face.begin(), face.end());
        faces.push_back(face);
      }
    }
  std::sort(faces.begin(), faces.end());
  std::vector<std::array<int, 3>> once;
  for (size_t i = 0; i < faces.size();)
  {
    size_t j = i + 1;
    while (j < faces.size() && faces[j] == faces[i])
      ++j;
    if (j == i + 1)
      once.push_back(faces[i]);
    i = j;
  }
  return once;
}

} // namespace pillow
