#include "mesh/TangentialRelaxation.h"

#include "mesh/SurfaceDistance.h"
#include "mesh/SurfaceTopology.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace pillow
{

double triangleShape(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const double edges = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  return edges > 0 ? 2 * std::sqrt(3.0) * (b - a).cross(c - a).norm() / edges : 0.0;
}

namespace
{
Eigen::Vector3d corner(const Eigen::MatrixX3d& x, const TriMesh& s, int t, int k)
{
  return x.row(s.triangles(t, k)).transpose();
}

double shapeOf(const Eigen::MatrixX3d& x, const TriMesh& s, int t)
{
  return triangleShape(corner(x, s, t, 0), corner(x, s, t, 1), corner(x, s, t, 2));
}

Eigen::Vector3d doubledAreaNormal(const Eigen::MatrixX3d& x, const TriMesh& s, int t)
{
  const Eigen::Vector3d a = corner(x, s, t, 0);
  return (corner(x, s, t, 1) - a).cross(corner(x, s, t, 2) - a);
}

double minShape(const TriMesh& s)
{
  double worst = std::numeric_limits<double>::infinity();
  for (Eigen::Index t = 0; t < s.triangles.rows(); ++t)
    worst = std::min(worst, shapeOf(s.vertices, s, static_cast<int>(t)));
  return worst;
}

// Area-weighted normal of vertex v (not normalized).
Eigen::Vector3d vertexNormal(const Eigen::MatrixX3d& x, const TriMesh& s, const SurfaceTopology& topo, int v)
{
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (const int* t = topo.vertexTriangles.begin(v); t != topo.vertexTriangles.end(v); ++t)
    n += doubledAreaNormal(x, s, *t);
  return n;
}

// The nearest point to p of the input triangles sharing a vertex with triangle `hint`,
// walking on (hint updated) while a closer one is found elsewhere than at the hint.
Eigen::Vector3d projectOntoInput(const TriMesh& input, const SurfaceTopology& topo, const Eigen::Vector3d& p, int& hint)
{
  Eigen::Vector3d best = p;
  for (int walk = 0; walk < 16; ++walk)
  {
    double bestDistance = std::numeric_limits<double>::infinity();
    int bestTriangle = hint;
    for (int k = 0; k < 3; ++k)
    {
      const int v = input.triangles(hint, k);
      for (const int* t = topo.vertexTriangles.begin(v); t != topo.vertexTriangles.end(v); ++t)
      {
        const Eigen::Vector3d q = closestPointOnTriangle(p, corner(input.vertices, input, *t, 0),
          corner(input.vertices, input, *t, 1), corner(input.vertices, input, *t, 2));
        const double d = (q - p).squaredNorm();
        if (d < bestDistance || (d == bestDistance && *t == hint))
        {
          bestDistance = d;
          bestTriangle = *t;
          best = q;
        }
      }
    }
    if (bestTriangle == hint)
      break;
    hint = bestTriangle;
  }
  return best;
}
} // namespace

double poorTriangleShare(const TriMesh& surface, double below)
{
  if (surface.triangles.rows() == 0)
    return 0;
  Eigen::Index poor = 0;
  for (Eigen::Index t = 0; t < surface.triangles.rows(); ++t)
    poor += shapeOf(surface.vertices, surface, static_cast<int>(t)) < below;
  return static_cast<double>(poor) / static_cast<double>(surface.triangles.rows());
}

TangentialRelaxationReport relaxTangentially(TriMesh& surface, const TangentialRelaxationOptions& options)
{
  const TriMesh input = surface;
  const SurfaceTopology topo = surfaceTopology(input);
  const int nv = static_cast<int>(surface.vertices.rows());
  Eigen::MatrixX3d& x = surface.vertices;
  TangentialRelaxationReport report;
  report.minShapeBefore = minShape(surface);

  std::vector<int> hint(nv, -1); // per vertex, the input triangle it was last found in
  for (int v = 0; v < nv; ++v)
    if (topo.vertexTriangles.size(v) > 0)
      hint[v] = *topo.vertexTriangles.begin(v);
  std::vector<std::pair<Eigen::Vector3d, bool>> corners; // per corner of v's triangles
  for (int sweep = 0; sweep < options.sweeps; ++sweep)
    for (int v = 0; v < nv; ++v)
    {
      if (hint[v] < 0)
        continue;
      const int* first = topo.vertexTriangles.begin(v);
      const int* last = topo.vertexTriangles.end(v);
      Eigen::Vector3d normal = Eigen::Vector3d::Zero(), centroid = Eigen::Vector3d::Zero();
      double area = 0, worst = std::numeric_limits<double>::infinity();
      for (const int* t = first; t != last; ++t)
      {
        const Eigen::Vector3d n = doubledAreaNormal(x, surface, *t);
        const double a = n.norm();
        normal += n;
        centroid += a * (corner(x, surface, *t, 0) + corner(x, surface, *t, 1) + corner(x, surface, *t, 2)) / 3;
        area += a;
        worst = std::min(worst, shapeOf(x, surface, *t));
      }
      if (!(area > 0) || !(normal.norm() > 0))
        continue;
      normal.normalize();
      const Eigen::Vector3d old = x.row(v).transpose();
      Eigen::Vector3d d = centroid / area - old;
      d -= d.dot(normal) * normal;
      int h = hint[v];
      const Eigen::Vector3d moved = projectOntoInput(input, topo, old + options.step * d, h);

      // Each triangle of v seen from the normals of its three corners: a move may not turn one
      // against a corner normal it faced (a fold round a neighbour, not only round v).
      corners.clear();
      for (const int* t = first; t != last; ++t)
        for (int k = 0; k < 3; ++k)
        {
          const Eigen::Vector3d n = vertexNormal(x, surface, topo, surface.triangles(*t, k));
          corners.push_back({ n, doubledAreaNormal(x, surface, *t).dot(n) > 0 });
        }
      x.row(v) = moved.transpose();
      double worstAfter = std::numeric_limits<double>::infinity();
      bool flipped = false;
      for (const int* t = first; t != last; ++t)
      {
        worstAfter = std::min(worstAfter, shapeOf(x, surface, *t));
        const Eigen::Vector3d n = doubledAreaNormal(x, surface, *t);
        for (int k = 0; k < 3; ++k)
        {
          const auto& [cornerNormal, faced] = corners[3 * (t - first) + k];
          flipped |= faced && !(n.dot(cornerNormal) > 0);
        }
      }
      if (flipped || worstAfter < worst)
        x.row(v) = old.transpose();
      else
        hint[v] = h;
    }

  report.minShapeAfter = minShape(surface);
  for (int v = 0; v < nv; ++v)
  {
    const double move = (x.row(v) - input.vertices.row(v)).norm();
    report.movedVertices += move > 0;
    report.maxMove = std::max(report.maxMove, move);
  }
  return report;
}

} // namespace pillow
