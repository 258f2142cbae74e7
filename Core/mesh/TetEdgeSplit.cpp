#include "mesh/TetEdgeSplit.h"

#include <algorithm>

namespace pillow
{

TetEdgeSplitter::TetEdgeSplitter(const TetMesh& mesh, const TetFaceLabels& labels, const Eigen::MatrixX3d& carried)
{
  vertices_.resize(static_cast<size_t>(mesh.vertices.rows()));
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v)
    vertices_[v] = mesh.vertices.row(v).transpose();
  for (Eigen::Index v = 0; v < carried.rows(); ++v)
    carried_.push_back(carried.row(v).transpose());
  tets_.resize(static_cast<size_t>(mesh.tets.rows()));
  labels_.resize(tets_.size());
  vertexTets_.resize(vertices_.size());
  for (Eigen::Index t = 0; t < mesh.tets.rows(); ++t)
    for (int k = 0; k < 4; ++k)
    {
      tets_[t][k] = mesh.tets(t, k);
      labels_[t][k] = labels(t, k);
      vertexTets_[mesh.tets(t, k)].push_back(static_cast<int>(t));
    }
}

std::vector<int> TetEdgeSplitter::edgeTets(int a, int b) const
{
  std::vector<int> out;
  for (int t : vertexTets_[a])
    if (std::find(tets_[t].begin(), tets_[t].end(), b) != tets_[t].end())
      out.push_back(t);
  return out;
}

bool TetEdgeSplitter::edgeFaceLabels(int a, int b, std::vector<int>& labels) const
{
  labels.clear();
  const std::vector<int> around = edgeTets(a, b);
  for (int t : around)
    for (int k = 0; k < 4; ++k) // the faces containing a and b are opposite the other two
      if (tets_[t][k] != a && tets_[t][k] != b && labels_[t][k] >= 0)
        labels.push_back(labels_[t][k]);
  return !around.empty();
}

int TetEdgeSplitter::split(int a, int b)
{
  const int m = static_cast<int>(vertices_.size());
  vertices_.push_back(0.5 * (vertices_[a] + vertices_[b]));
  if (!carried_.empty())
    carried_.push_back(0.5 * (carried_[a] + carried_[b]));
  vertexTets_.emplace_back();
  for (int t : edgeTets(a, b))
  {
    const auto& old = tets_[t];
    const int i = static_cast<int>(std::find(old.begin(), old.end(), a) - old.begin());
    const int j = static_cast<int>(std::find(old.begin(), old.end(), b) - old.begin());
    // t keeps a (b -> m), the new tet keeps b (a -> m): same orientation, same slots.
    std::array<int, 4> second = old, secondLabels = labels_[t];
    second[i] = m;
    secondLabels[j] = -1; // face opposite b in the new tet is the inner face {m, others}
    tets_[t][j] = m;
    labels_[t][i] = -1;   // face opposite a in t is the inner face
    const int nt = static_cast<int>(tets_.size());
    tets_.push_back(second);
    labels_.push_back(secondLabels);
    auto& bt = vertexTets_[b];
    bt.erase(std::find(bt.begin(), bt.end(), t));
    bt.push_back(nt);
    for (int k = 0; k < 4; ++k)
      if (k != i && k != j)
        vertexTets_[second[k]].push_back(nt);
    vertexTets_[m].push_back(t);
    vertexTets_[m].push_back(nt);
  }
  return m;
}

int TetEdgeSplitter::splitFace(int a, int b, int c)
{
  std::vector<int> around;
  for (int t : edgeTets(a, b))
    if (std::find(tets_[t].begin(), tets_[t].end(), c) != tets_[t].end())
      around.push_back(t);
  if (around.empty())
    return -1;
  const int m = static_cast<int>(vertices_.size());
  vertices_.push_back((vertices_[a] + vertices_[b] + vertices_[c]) / 3.0);
  if (!carried_.empty())
    carried_.push_back((carried_[a] + carried_[b] + carried_[c]) / 3.0);
  vertexTets_.emplace_back();
  for (int t : around)
  {
    const std::array<int, 4> old = tets_[t], oldLabels = labels_[t];
    // Replacing one face vertex by the centroid m keeps the orientation (m is on that vertex's
    // side of the opposite face); the piece keeps the label opposite the replaced vertex and
    // of the face opposite the fourth vertex (part of abc), its other faces are new and inner.
    for (int face : { a, b, c })
    {
      const int slot = static_cast<int>(std::find(old.begin(), old.end(), face) - old.begin());
      std::array<int, 4> piece = old, pieceLabels;
      piece[slot] = m;
      for (int k = 0; k < 4; ++k)
        pieceLabels[k] = k == slot || (old[k] != a && old[k] != b && old[k] != c) ? oldLabels[k] : -1;
      const int id = face == a ? t : static_cast<int>(tets_.size());
      if (face == a)
      {
        tets_[t] = piece;
        labels_[t] = pieceLabels;
      }
      else
      {
        tets_.push_back(piece);
        labels_.push_back(pieceLabels);
      }
      for (int k = 0; k < 4; ++k)
        if (face != a && k != slot)
          vertexTets_[piece[k]].push_back(id);
    }
    auto& at = vertexTets_[a]; // a is in the pieces made for b and c, no longer in t
    at.erase(std::find(at.begin(), at.end(), t));
    vertexTets_[m].push_back(t);
    vertexTets_[m].push_back(static_cast<int>(tets_.size()) - 2);
    vertexTets_[m].push_back(static_cast<int>(tets_.size()) - 1);
  }
  return m;
}

TetMesh TetEdgeSplitter::mesh() const
{
  TetMesh out;
  out.vertices.resize(static_cast<Eigen::Index>(vertices_.size()), 3);
  for (size_t v = 0; v < vertices_.size(); ++v)
    out.vertices.row(static_cast<Eigen::Index>(v)) = vertices_[v].transpose();
  out.tets.resize(static_cast<Eigen::Index>(tets_.size()), 4);
  for (size_t t = 0; t < tets_.size(); ++t)
    for (int k = 0; k < 4; ++k)
      out.tets(static_cast<Eigen::Index>(t), k) = tets_[t][k];
  return out;
}

Eigen::MatrixX3d TetEdgeSplitter::carried() const
{
  Eigen::MatrixX3d out(static_cast<Eigen::Index>(carried_.size()), 3);
  for (size_t v = 0; v < carried_.size(); ++v)
    out.row(static_cast<Eigen::Index>(v)) = carried_[v].transpose();
  return out;
}

TetFaceLabels TetEdgeSplitter::faceLabels() const
{
  TetFaceLabels out(static_cast<Eigen::Index>(labels_.size()), 4);
  for (size_t t = 0; t < labels_.size(); ++t)
    for (int k = 0; k < 4; ++k)
      out(static_cast<Eigen::Index>(t), k) = labels_[t][k];
  return out;
}

} // namespace pillow
