#include "mesh/SurfaceDistance.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace pillow
{

namespace
{

constexpr int kLeafTriangles = 4;

Eigen::Vector3d closestPointOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

} // namespace

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d ab = b - a, ac = c - a;
  // The barycentric region tests below divide by the doubled area; a sliver whose area is
  // lost to rounding is its three edges.
  if (!(ab.cross(ac).squaredNorm() > 1e-30 * ab.squaredNorm() * ac.squaredNorm()))
  {
    const Eigen::Vector3d q[3] = { closestPointOnSegment(p, a, b), closestPointOnSegment(p, b, c),
      closestPointOnSegment(p, c, a) };
    int best = 0;
    for (int k = 1; k < 3; ++k)
      if ((q[k] - p).norm() < (q[best] - p).norm())
        best = k;
    return q[best];
  }
  // Voronoi regions of the corners, then of the edges, else the face (Ericson §5.1.5).
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
    return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
    return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
    return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double pointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  return (p - closestPointOnTriangle(p, a, b, c)).norm();
}

SurfaceDistance::SurfaceDistance(TriMesh surface)
  : surface_(std::move(surface))
{
  const int n = static_cast<int>(surface_.triangles.rows());
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  triangleBoxes_.resize(n);
  for (int t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k)
      triangleBoxes_[t].extend(corner(t, k));
  if (n > 0)
    build(0, n);
}

Eigen::Vector3d SurfaceDistance::corner(int triangle, int k) const
{
  return surface_.vertices.row(surface_.triangles(triangle, k)).transpose();
}

// Median split of order_[first, first + count) along the longest axis of the triangles'
// centres: a balanced tree, so queries descend O(log n) levels.
int SurfaceDistance::build(int first, int count)
{
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box, centres;
  for (int i = first; i < first + count; ++i)
  {
    box.extend(triangleBoxes_[order_[i]]);
    centres.extend(triangleBoxes_[order_[i]].center());
  }
  nodes_[id].box = box;
  if (count <= kLeafTriangles)
  {
    nodes_[id].first = first;
    nodes_[id].count = count;
    return id;
  }
  Eigen::Index axis;
  centres.sizes().maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
    [&](int s, int t) { return triangleBoxes_[s].center()[axis] < triangleBoxes_[t].center()[axis]; });
  const int left = build(first, half);
  const int right = build(first + half, count - half);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

double SurfaceDistance::distance(const Eigen::Vector3d& p) const
{
  double best = std::numeric_limits<double>::infinity();
  if (nodes_.empty())
    return best;
  // Depth first, nearer child first; a box no nearer than the best distance so far cannot
  // hold a nearer triangle.
  std::vector<int> stack{ 0 };
  while (!stack.empty())
  {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (node.box.squaredExteriorDistance(p) >= best * best)
      continue;
    if (node.left < 0)
    {
      for (int i = node.first; i < node.first + node.count; ++i)
        best = std::min(best, pointTriangleDistance(p, corner(order_[i], 0), corner(order_[i], 1),
          corner(order_[i], 2)));
      continue;
    }
    const bool leftNearer = nodes_[node.left].box.squaredExteriorDistance(p) <=
      nodes_[node.right].box.squaredExteriorDistance(p);
    stack.push_back(leftNearer ? node.right : node.left);
    stack.push_back(leftNearer ? node.left : node.right);
  }
  return best;
}

Eigen::VectorXd SurfaceDistance::distances(const Eigen::MatrixX3d& points) const
{
  Eigen::VectorXd out(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    out[i] = distance(points.row(i).transpose());
  return out;
}

} // namespace pillow
