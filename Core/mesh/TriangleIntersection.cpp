#include "mesh/TriangleIntersection.h"

#include <algorithm>
#include <cmath>

namespace pillow
{

namespace
{
using V3 = Eigen::Vector3d;

double orient(const V3& a, const V3& b, const V3& c, const V3& d)
{
  return (b - a).dot((c - a).cross(d - a));
}

int sign(double x)
{
  return (x > 0) - (x < 0);
}

// 2D tests in the plane of coplanar triangles, after dropping the dominant normal axis.
using V2 = Eigen::Vector2d;

double orient2(const V2& a, const V2& b, const V2& c)
{
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

bool segmentsMeet2(const V2& a, const V2& b, const V2& c, const V2& d)
{
  const double o1 = orient2(a, b, c), o2 = orient2(a, b, d), o3 = orient2(c, d, a),
               o4 = orient2(c, d, b);
  if (sign(o1) * sign(o2) > 0 || sign(o3) * sign(o4) > 0)
    return false;
  if (o1 == 0 && o2 == 0) // collinear: overlap of the projections on the line
  {
    const int ax = std::abs(b.x() - a.x()) >= std::abs(b.y() - a.y()) ? 0 : 1;
    const double lo = std::min(a[ax], b[ax]), hi = std::max(a[ax], b[ax]);
    return std::max(c[ax], d[ax]) >= lo && std::min(c[ax], d[ax]) <= hi;
  }
  return true;
}

bool inside2(const V2& p, const V2& a, const V2& b, const V2& c)
{
  const int s1 = sign(orient2(a, b, p)), s2 = sign(orient2(b, c, p)), s3 = sign(orient2(c, a, p));
  return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
}

bool coplanarIntersect(const V3* p, const V3* q, const V3& normal)
{
  int drop = 0;
  normal.cwiseAbs().maxCoeff(&drop);
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  V2 P[3], Q[3];
  for (int i = 0; i < 3; ++i)
  {
    P[i] = V2(p[i][u], p[i][v]);
    Q[i] = V2(q[i][u], q[i][v]);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (segmentsMeet2(P[i], P[(i + 1) % 3], Q[j], Q[(j + 1) % 3]))
        return true;
  return inside2(P[0], Q[0], Q[1], Q[2]) || inside2(Q[0], P[0], P[1], P[2]);
}
} // namespace

bool segmentCrossesTriangle(const V3& s0, const V3& s1, const V3& a, const V3& b, const V3& c)
{
  const int d0 = sign(orient(a, b, c, s0)), d1 = sign(orient(a, b, c, s1));
  if (d0 * d1 > 0 || (d0 == 0 && d1 == 0))
    return false;
  // The line s0 s1 passes through the closed triangle iff it sees the three edges turning
  // the same way.
  const int e0 = sign(orient(s0, s1, a, b)), e1 = sign(orient(s0, s1, b, c)),
            e2 = sign(orient(s0, s1, c, a));
  return (e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0);
}

bool trianglesIntersect(
  const V3& p0, const V3& p1, const V3& p2, const V3& q0, const V3& q1, const V3& q2)
{
  const int a0 = sign(orient(p0, p1, p2, q0)), a1 = sign(orient(p0, p1, p2, q1)),
            a2 = sign(orient(p0, p1, p2, q2));
  if ((a0 > 0 && a1 > 0 && a2 > 0) || (a0 < 0 && a1 < 0 && a2 < 0))
    return false;
  const int b0 = sign(orient(q0, q1, q2, p0)), b1 = sign(orient(q0, q1, q2, p1)),
            b2 = sign(orient(q0, q1, q2, p2));
  if ((b0 > 0 && b1 > 0 && b2 > 0) || (b0 < 0 && b1 < 0 && b2 < 0))
    return false;
  const V3 p[3] = { p0, p1, p2 }, q[3] = { q0, q1, q2 };
  if (a0 == 0 && a1 == 0 && a2 == 0)
    return coplanarIntersect(p, q, (p1 - p0).cross(p2 - p0));
  // Non-coplanar: the intersection segment ends on an edge of one of the triangles.
  for (int i = 0; i < 3; ++i)
    if (segmentCrossesTriangle(p[i], p[(i + 1) % 3], q0, q1, q2) ||
      segmentCrossesTriangle(q[i], q[(i + 1) % 3], p0, p1, p2))
      return true;
  return false;
}

std::vector<std::pair<int, int>> selfIntersections(const TriMesh& s)
{
  const int nf = static_cast<int>(s.triangles.rows());
  std::vector<std::pair<int, int>> result;
  if (nf < 2)
    return result;
  Eigen::MatrixX3d lo(nf, 3), hi(nf, 3);
  double extent = 0;
  for (int t = 0; t < nf; ++t)
  {
    lo.row(t) = s.vertices.row(s.triangles(t, 0)).cwiseMin(s.vertices.row(s.triangles(t, 1)))
                  .cwiseMin(s.vertices.row(s.triangles(t, 2)));
    hi.row(t) = s.vertices.row(s.triangles(t, 0)).cwiseMax(s.vertices.row(s.triangles(t, 1)))
                  .cwiseMax(s.vertices.row(s.triangles(t, 2)));
    extent += (hi.row(t) - lo.row(t)).maxCoeff();
  }
  // Cells about twice the mean triangle size: a triangle overlaps a few cells and a cell
  // holds a few tens of triangles. Capped so the cell count stays O(nf).
  const Eigen::RowVector3d origin = lo.colwise().minCoeff();
  const Eigen::RowVector3d size = hi.colwise().maxCoeff() - origin;
  double h = std::max(2.0 * extent / nf, 1e-300);
  while ((size / h).array().floor().prod() > 8.0 * nf)
    h *= 1.25;
  Eigen::Array3i dims = ((size / h).array().floor().cast<int>() + 1).transpose();
  auto cellOf = [&](const Eigen::RowVector3d& x) {
    Eigen::Array3i c = ((x - origin) / h).array().floor().cast<int>().transpose();
    return c.min(dims - 1).max(0).eval();
  };

  std::vector<std::pair<long long, int>> entries; // (cell, triangle)
  for (int t = 0; t < nf; ++t)
  {
    const Eigen::Array3i a = cellOf(lo.row(t)), b = cellOf(hi.row(t));
    for (int i = a[0]; i <= b[0]; ++i)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int k = a[2]; k <= b[2]; ++k)
          entries.push_back({ (static_cast<long long>(k) * dims[1] + j) * dims[0] + i, t });
  }
  std::sort(entries.begin(), entries.end());

  auto sharedVertices = [&](int t, int u, int& count) {
    int shared = -1;
    count = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        if (s.triangles(t, a) == s.triangles(u, b))
        {
          count++;
          shared = a;
        }
    return shared;
  };
  auto P = [&](int t, int c) -> V3 { return s.vertices.row(s.triangles(t, c)).transpose(); };

  for (size_t g = 0; g < entries.size();)
  {
    size_t e = g + 1;
    while (e < entries.size() && entries[e].first == entries[g].first)
      ++e;
    const long long cell = entries[g].first;
    for (size_t x = g; x < e; ++x)
      for (size_t y = x + 1; y < e; ++y)
      {
        const int t = entries[x].second, u = entries[y].second;
        if ((lo.row(t).array() > hi.row(u).array()).any() ||
          (lo.row(u).array() > hi.row(t).array()).any())
          continue;
        // Test each pair once: in the cell holding the low corner of the boxes' overlap.
        const Eigen::Array3i c = cellOf(lo.row(t).cwiseMax(lo.row(u)));
        if ((static_cast<long long>(c[2]) * dims[1] + c[1]) * dims[0] + c[0] != cell)
          continue;
        int count = 0;
        const int a = sharedVertices(t, u, count);
        bool hit = false;
        if (count == 0)
          hit = trianglesIntersect(P(t, 0), P(t, 1), P(t, 2), P(u, 0), P(u, 1), P(u, 2));
        else if (count == 1)
        {
          int b = 0;
          while (s.triangles(u, b) != s.triangles(t, a))
            ++b;
          hit = segmentCrossesTriangle(P(t, (a + 1) % 3), P(t, (a + 2) % 3), P(u, 0), P(u, 1), P(u, 2)) ||
            segmentCrossesTriangle(P(u, (b + 1) % 3), P(u, (b + 2) % 3), P(t, 0), P(t, 1), P(t, 2));
        }
        if (hit)
          result.push_back({ std::min(t, u), std::max(t, u) });
      }
    g = e;
  }
  std::sort(result.begin(), result.end());
  return result;
}

} // namespace pillow
