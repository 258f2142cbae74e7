#include "fitting/SurfaceFit.h"

#include "fitting/GridFit.h"

#include <stdexcept>

namespace pillow
{

SurfaceFitResult fitSurface(const BSplineSurface& initial, const Eigen::MatrixX2d& uv,
  const Eigen::MatrixX3d& points, const std::vector<SurfaceCompatibility>& compatibility,
  const SurfaceFitOptions& o)
{
  const ControlGrid g = gridOf(initial);
  if (initial.coefs.rows() != g.numPoints())
    throw std::invalid_argument("fitSurface: control points do not match the knot vectors");
  ConeValidityOptions vo;
  vo.prop2 = o.prop2;
  vo.prop3 = o.prop3;
  ConeValidity validity(g.numPoints(), vo);
  validity.addGridConditions(g);
  for (const auto& c : compatibility)
  {
    if (c.solidDirection[0] == c.solidDirection[1] || c.solidDirection[0] < 0 ||
      c.solidDirection[0] > 2 || c.solidDirection[1] < 0 || c.solidDirection[1] > 2)
      throw std::invalid_argument("fitSurface: compatibility needs two distinct solid directions");
    std::array<EdgeList, 3> edges;
    // The corner sub-control-polygon: d_u+1 by d_v+1 points at the corner.
    const int i0 = c.cornerU ? g.sizes[0] - 1 - g.degrees[0] : 0;
    const int j0 = c.cornerV ? g.sizes[1] - 1 - g.degrees[1] : 0;
    for (int dir = 0; dir < 2; ++dir)
      for (int j = j0; j <= j0 + g.degrees[1] - (dir == 1); ++j)
        for (int i = i0; i <= i0 + g.degrees[0] - (dir == 0); ++i)
        {
          const int a = g.point(i, j, 0), b = g.point(i + (dir == 0), j + (dir == 1), 0);
          edges[c.solidDirection[dir]].emplace_back(c.reversed[dir] ? b : a, c.reversed[dir] ? a : b);
        }
    validity.addCondition(3, edges, c.fixed);
  }
  GridFitSetup s;
  s.bases = { initial.basis[0], initial.basis[1] };
  s.initial = initial.coefs;
  s.params = uv;
  s.points = points;
  s.fixed.assign(g.numPoints(), 0);
  for (int j = 0; j < g.sizes[1]; ++j)
    for (int i = 0; i < g.sizes[0]; ++i)
      s.fixed[g.local(i, j, 0)] = g.onBoundary(i, j, 0);
  s.lambda = o.lambdaS;
  s.mu = o.muS;
  s.validity = &validity;
  s.gfd = o.gfd;
  s.preconditionerFairness = o.preconditionerFairness;
  SurfaceFitResult r;
  r.report = solveGridFit(s);
  r.surface = initial;
  r.surface.coefs = r.report.X;
  return r;
}

} // namespace pillow
