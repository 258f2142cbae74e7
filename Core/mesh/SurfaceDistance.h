// Distance from points to a triangle surface (TriMesh): exact point–triangle distances, the
// triangles in a bounding-box tree so a query visits a few of them instead of all.
//   SurfaceDistance d(surface);   d.distance(p): min over triangles of |p - closest point|;
//   d.distances(points): the same per row of an n×3 matrix. An empty surface gives +inf.
#pragma once

#include "mesh/TetMesh.h"

#include <vector>

namespace pillow
{

/// The point of the triangle (a, b, c), its inside, edges or corners, nearest to p (Ericson,
/// Real-Time Collision Detection §5.1.5); a degenerate triangle counts as its edges.
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Distance from p to the triangle (a, b, c): |p - closestPointOnTriangle(p, a, b, c)|.
double pointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c);

class SurfaceDistance
{
public:
  explicit SurfaceDistance(TriMesh surface);

  double distance(const Eigen::Vector3d& p) const;
  Eigen::VectorXd distances(const Eigen::MatrixX3d& points) const;

private:
  struct Node
  {
    Eigen::AlignedBox3d box;
    int first = 0, count = 0; // leaf: triangles order_[first, first + count)
    int left = -1, right = -1; // inner node: children in nodes_
  };
  int build(int first, int count);
  Eigen::Vector3d corner(int triangle, int k) const;

  TriMesh surface_;
  std::vector<int> order_; // triangle ids, grouped by leaf
  std::vector<Eigen::AlignedBox3d> triangleBoxes_;
  std::vector<Node> nodes_;
};

} // namespace pillow
