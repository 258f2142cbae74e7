#include "fitting/SolidFit.h"

#include "fitting/GridFit.h"

#include <stdexcept>

namespace pillow
{

SolidFitResult fitSolid(const BSplineSolid& initial, const Eigen::MatrixX3d& uvw,
  const Eigen::MatrixX3d& points, const SolidFitOptions& o)
{
  if (!initial.isConsistent())
    throw std::invalid_argument("fitSolid: inconsistent initial solid");
  const ControlGrid g = gridOf(initial);
  auto validity = solidValidity({ initial }, { g }, g.numPoints(), o.validity);
  GridFitSetup s;
  s.bases = { initial.basis[0], initial.basis[1], initial.basis[2] };
  s.initial = initial.coefs;
  s.params = uvw;
  s.points = points;
  s.fixed.assign(g.numPoints(), 0);
  for (int k = 0; k < g.sizes[2]; ++k)
    for (int j = 0; j < g.sizes[1]; ++j)
      for (int i = 0; i < g.sizes[0]; ++i)
        s.fixed[g.local(i, j, k)] = g.onBoundary(i, j, k);
  s.lambda = o.lambdaH;
  s.mu = o.muH;
  s.validity = validity.get();
  s.gfd = o.gfd;
  s.preconditionerFairness = o.preconditionerFairness;
  SolidFitResult r;
  r.report = solveGridFit(s);
  r.solid = initial;
  r.solid.coefs = r.report.X;
  return r;
}

} // namespace pillow
