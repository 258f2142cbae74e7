// Midpoint splitting of single edges, and centroid splitting of single faces, of a tet mesh
// whose faces carry labels (e.g. the boundary patch of each boundary face), keeping the mesh
// conforming: every tet around the edge (face) is cut in two (three), the pieces inherit the
// labels of the faces they are part of, the new inner faces are unlabelled (-1). Vertex ids of
// the input are kept; new vertices are appended.
//
//   TetEdgeSplitter s(mesh, labels);  int m = s.split(a, b);  s.mesh(), s.faceLabels()
#pragma once

#include "mesh/TetMesh.h"

#include <vector>

namespace pillow
{

using TetFaceLabels = Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>; // face opposite local k

class TetEdgeSplitter
{
public:
  /// carried: per vertex a second position (the physical one, where mesh places its vertices
  /// elsewhere), split as the vertices are; empty: none.
  TetEdgeSplitter(const TetMesh& mesh, const TetFaceLabels& labels, const Eigen::MatrixX3d& carried = {});

  /// Whether a, b span an edge; if so `labels` gets the labels (>= 0) of the faces at the edge
  /// (two for a boundary edge of a closed mesh, none for an interior edge).
  bool edgeFaceLabels(int a, int b, std::vector<int>& labels) const;

  /// Splits edge ab at its midpoint; returns the new vertex id.
  int split(int a, int b);

  /// Splits face abc at its centroid (every tet containing it into three); returns the new
  /// vertex id, or -1 if no tet has that face.
  int splitFace(int a, int b, int c);

  /// The tets containing vertex v.
  const std::vector<int>& vertexTets(int v) const { return vertexTets_[v]; }
  const std::array<int, 4>& tet(int t) const { return tets_[t]; }

  int vertexCount() const { return static_cast<int>(vertices_.size()); }
  int tetCount() const { return static_cast<int>(tets_.size()); }
  TetMesh mesh() const;
  /// The carried positions, one row per vertex of mesh() (empty if none were given).
  Eigen::MatrixX3d carried() const;
  TetFaceLabels faceLabels() const;

private:
  std::vector<int> edgeTets(int a, int b) const;

  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Eigen::Vector3d> carried_;
  std::vector<std::array<int, 4>> tets_;
  std::vector<std::array<int, 4>> labels_;
  std::vector<std::vector<int>> vertexTets_;
};

} // namespace pillow
