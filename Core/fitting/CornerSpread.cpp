#include "fitting/CornerSpread.h"

#include "layout/PillowLayout.h"

#include <algorithm>
#include <cmath>

namespace pillow
{

namespace
{
constexpr double kPi = 3.14159265358979323846;

double wrapAngle(double a) // into [0, 2π)
{
  a = std::fmod(a, 2 * kPi);
  return a < 0 ? a + 2 * kPi : a;
}

// An outer cube corner: its control point, the first control point of each outer curve leaving
// it (ordered by cube axis), the first one of its pillow curve, and the cube's cyclic order.
struct CubeCorner
{
  int point = -1;
  std::array<int, 3> curveNext{ -1, -1, -1 };
  int pillowNext = -1;
  double orientation = 1; // +1: axes x, y, z follow each other counter-clockwise about the
                          // outward normal
};

Eigen::Vector3d curveEnd(const PillowEntity& c, int end)
{
  Eigen::Vector3d local;
  for (int d = 0; d < 3; ++d)
    local[d] = c.fixedAt[d] >= 0 ? c.fixedAt[d] : end;
  return blockToCube(c.block, local);
}

std::vector<CubeCorner> cubeCorners(const PillowTopology& topo)
{
  std::vector<CubeCorner> corners(8);
  for (int c = 0; c < 8; ++c)
  {
    const Eigen::Vector3d p(c & 1, (c >> 1) & 1, (c >> 2) & 1);
    const Eigen::Vector3d outward = p - Eigen::Vector3d::Constant(0.5);
    std::array<Eigen::Vector3d, 3> edge;
    for (int a = 0; a < 3; ++a)
      edge[a] = Eigen::Vector3d::Unit(a) * (p[a] == 0 ? 1.0 : -1.0);
    corners[c].orientation = edge[0].cross(edge[1]).dot(outward) > 0 ? 1.0 : -1.0;
    for (const PillowEntity& curve : topo.curves)
      for (int end = 0; end < 2; ++end)
      {
        if ((curveEnd(curve, end) - p).norm() > 1e-12)
          continue;
        const auto& ids = curve.globalIds;
        const int at = end == 0 ? ids.front() : ids.back();
        const int next = end == 0 ? ids[1] : ids[ids.size() - 2];
        corners[c].point = at;
        if (!curve.outer)
          corners[c].pillowNext = next;
        else
        {
          int axis = 0;
          (curveEnd(curve, 1 - end) - p).cwiseAbs().maxCoeff(&axis);
          corners[c].curveNext[axis] = next;
        }
      }
  }
  return corners;
}

// Tangent frame at a corner: outward normal n (away from the pillow curve), u, v with u × v = n.
struct TangentFrame
{
  Eigen::Vector3d n, u, v;
  double angle(const Eigen::Vector3d& d) const { return wrapAngle(std::atan2(d.dot(v), d.dot(u))); }
};

TangentFrame tangentFrame(const Eigen::MatrixX3d& X, const CubeCorner& c)
{
  TangentFrame f;
  f.n = (X.row(c.point) - X.row(c.pillowNext)).transpose().normalized();
  const Eigen::Vector3d seed = std::abs(f.n[0]) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  f.u = (seed - seed.dot(f.n) * f.n).normalized();
  f.v = f.n.cross(f.u);
  return f;
}

// Angles of the three curves, and the widest counter-clockwise gap between consecutive ones.
double widestGap(const std::array<double, 3>& theta)
{
  std::array<double, 3> s = theta;
  std::sort(s.begin(), s.end());
  return std::max({ s[1] - s[0], s[2] - s[1], 2 * kPi - s[2] + s[0] });
}

// Whether the curves follow each other in the cube's cyclic order about n.
bool cubeOrder(const std::array<double, 3>& theta, double orientation)
{
  const double toY = wrapAngle(orientation * (theta[1] - theta[0]));
  const double toZ = wrapAngle(orientation * (theta[2] - theta[0]));
  return toY < toZ;
}

// The piecewise linear warp of the angle: sector [θ_a, θ_b] onto [φ_a, φ_b], cyclically.
double warpAngle(double t, const std::array<double, 3>& theta, const std::array<double, 3>& phi, double orientation)
{
  for (int a = 0; a < 3; ++a)
  {
    const int b = (a + 1) % 3;
    const double span = wrapAngle(orientation * (theta[b] - theta[a]));
    const double off = wrapAngle(orientation * (t - theta[a]));
    if (off <= span)
    {
      const double target = wrapAngle(orientation * (phi[b] - phi[a]));
      return phi[a] + orientation * (span > 0 ? off / span * target : 0.0);
    }
  }
  return t;
}
} // namespace

CornerSpreadReport spreadCorners(const PillowTopology& topo, const std::vector<std::vector<int>>& neighbours,
  Eigen::MatrixX3d& X, double maxGapDeg, int rings)
{
  CornerSpreadReport report;
  const double maxGap = maxGapDeg * kPi / 180.0;
  for (const CubeCorner& c : cubeCorners(topo))
  {
    const TangentFrame f = tangentFrame(X, c);
    const Eigen::Vector3d x0 = X.row(c.point).transpose();
    std::array<double, 3> theta;
    for (int a = 0; a < 3; ++a)
      theta[a] = f.angle(X.row(c.curveNext[a]).transpose() - x0);
    const double gap = widestGap(theta);
    report.maxGapBefore = std::max(report.maxGapBefore, gap);
    const bool ordered = cubeOrder(theta, c.orientation);
    if (gap <= maxGap && ordered)
    {
      report.maxGapAfter = std::max(report.maxGapAfter, gap);
      continue;
    }
    // Targets 120° apart in the cube's order, turned to stay closest to the curves as they are.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (int a = 0; a < 3; ++a)
    {
      const double base = theta[a] - c.orientation * a * 2 * kPi / 3;
      mean += Eigen::Vector2d(std::cos(base), std::sin(base));
    }
    const double base = std::atan2(mean[1], mean[0]);
    std::array<double, 3> phi;
    for (int a = 0; a < 3; ++a)
      phi[a] = wrapAngle(base + c.orientation * a * 2 * kPi / 3);

    // Grid rings around the corner (breadth first); ring r moves by the fraction 1 - (r-1)/rings.
    std::vector<int> ring(static_cast<size_t>(X.rows()), -1), frontier{ c.point };
    ring[c.point] = 0;
    for (int r = 1; r <= rings; ++r)
    {
      std::vector<int> next;
      for (int i : frontier)
        for (int j : neighbours[i])
          if (ring[j] < 0)
          {
            ring[j] = r;
            next.push_back(j);
          }
      frontier.swap(next);
      for (int j : frontier)
      {
        const Eigen::Vector3d d = X.row(j).transpose() - x0;
        const double h = d.dot(f.n);
        const Eigen::Vector3d t = d - h * f.n;
        if (t.norm() == 0)
          continue;
        const double a0 = f.angle(t);
        // Out of cube order nothing is a sector of both: only the curves themselves turn.
        const auto curve = std::find(c.curveNext.begin(), c.curveNext.end(), j);
        double a1 = a0;
        if (ordered)
          a1 = warpAngle(a0, theta, phi, c.orientation);
        else if (curve != c.curveNext.end())
          a1 = phi[curve - c.curveNext.begin()];
        const double a = a0 + std::remainder(a1 - a0, 2 * kPi) * (1.0 - (r - 1.0) / rings);
        X.row(j) = (x0 + h * f.n + t.norm() * (std::cos(a) * f.u + std::sin(a) * f.v)).transpose();
      }
    }
    ++report.spread;
    for (int a = 0; a < 3; ++a)
      theta[a] = f.angle(X.row(c.curveNext[a]).transpose() - x0);
    report.maxGapAfter = std::max(report.maxGapAfter, widestGap(theta));
  }
  return report;
}

} // namespace pillow
