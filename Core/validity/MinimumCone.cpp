#include "validity/MinimumCone.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pillow
{

double CircularCone::halfAngle() const
{
  return std::acos(std::clamp(cosHalfAngle, -1.0, 1.0));
}

namespace
{

bool inCone(const CircularCone& c, const Eigen::Vector3d& p)
{
  return c.axis.dot(p) >= c.cosHalfAngle - 1e-14;
}

CircularCone coneThrough(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  CircularCone c;
  const Eigen::Vector3d s = a + b;
  if (s.norm() < 1e-300)
  {
    // Antipodal pair: any great circle through both is a cone of half-angle π/2.
    c.axis = a.unitOrthogonal();
    c.cosHalfAngle = 0;
    return c;
  }
  c.axis = s.normalized();
  c.cosHalfAngle = c.axis.dot(a);
  return c;
}

CircularCone coneThrough(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  // The circle through three points of the sphere lies in the plane through them; of the two
  // caps it bounds, the smaller one is on the side of the plane's normal facing the points.
  const Eigen::Vector3d n = (b - a).cross(c - a);
  if (n.norm() < 1e-15)
  {
    // (Nearly) coincident or collinear points: the widest pair decides.
    CircularCone best = coneThrough(a, b);
    for (const CircularCone& k : { coneThrough(a, c), coneThrough(b, c) })
      if (k.cosHalfAngle < best.cosHalfAngle)
        best = k;
    return best;
  }
  CircularCone k;
  k.axis = n.normalized();
  if (k.axis.dot(a) < 0)
    k.axis = -k.axis;
  k.cosHalfAngle = k.axis.dot(a);
  return k;
}

} // namespace

CircularCone minimumEnclosingCone(const std::vector<Eigen::Vector3d>& v)
{
  CircularCone c;
  if (v.empty())
    return c;
  c.axis = v[0];
  c.cosHalfAngle = 1;
  // Welzl's algorithm, iterative form (each nested loop puts one more vector on the boundary).
  const int n = static_cast<int>(v.size());
  for (int i = 1; i < n; ++i)
  {
    if (inCone(c, v[i]))
      continue;
    c.axis = v[i];
    c.cosHalfAngle = 1;
    for (int j = 0; j < i; ++j)
    {
      if (inCone(c, v[j]))
        continue;
      c = coneThrough(v[i], v[j]);
      for (int k = 0; k < j; ++k)
        if (!inCone(c, v[k]))
          c = coneThrough(v[i], v[j], v[k]);
    }
  }
  c.cosHalfAngle = 1;
  for (const auto& x : v)
    c.cosHalfAngle = std::min(c.cosHalfAngle, c.axis.dot(x));
  return c;
}

bool openHemisphereAxis(const std::vector<Eigen::Vector3d>& v, Eigen::Vector3d& axis)
{
  auto minDot = [&](const Eigen::Vector3d& a) {
    double m = 1;
    for (const auto& x : v)
      m = std::min(m, a.dot(x));
    return m;
  };
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (const auto& x : v)
    s += x;
  if (s.norm() > 0)
  {
    axis = s.normalized();
    if (minDot(axis) > 0)
      return true;
  }
  const CircularCone c = minimumEnclosingCone(v);
  axis = c.axis;
  return c.cosHalfAngle > 0;
}

bool extremeRays(const std::vector<Eigen::Vector3d>& v, std::vector<int>& rays)
{
  rays.clear();
  Eigen::Vector3d axis;
  if (v.empty() || !openHemisphereAxis(v, axis))
    return false;
  const Eigen::Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  const int n = static_cast<int>(v.size());
  std::vector<Eigen::Vector2d> q(n);
  for (int i = 0; i < n; ++i)
  {
    const Eigen::Vector3d p = v[i] / axis.dot(v[i]);
    q[i] = { p.dot(e1), p.dot(e2) };
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (q[a].x() != q[b].x())
      return q[a].x() < q[b].x();
    if (q[a].y() != q[b].y())
      return q[a].y() < q[b].y();
    return a < b;
  });
  auto cross = [&](int o, int a, int b) {
    return (q[a] - q[o]).x() * (q[b] - q[o]).y() - (q[a] - q[o]).y() * (q[b] - q[o]).x();
  };
  // Andrew's monotone chain; collinear and repeated points are dropped (they are non-negative
  // combinations of the hull vertices).
  std::vector<int> hull(2 * n);
  int k = 0;
  for (int i = 0; i < n; ++i)
  {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], order[i]) <= 0)
      --k;
    hull[k++] = order[i];
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i)
  {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], order[i]) <= 0)
      --k;
    hull[k++] = order[i];
  }
  if (k > 1)
    --k; // the last point repeats the first
  hull.resize(k);
  // All points equal: the chain keeps one; make sure it is there.
  rays.assign(hull.begin(), hull.end());
  if (rays.empty())
    rays.push_back(order[0]);
  return true;
}

} // namespace pillow
