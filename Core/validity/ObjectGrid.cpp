#include "validity/ObjectGrid.h"

namespace pillow
{

ControlGrid gridOf(const BSplineCurve& c)
{
  ControlGrid g;
  g.dim = 1;
  g.sizes = { c.basis.numBasis(), 1, 1 };
  g.degrees = { c.basis.degree, 0, 0 };
  return g;
}

ControlGrid gridOf(const BSplineSurface& s)
{
  ControlGrid g;
  g.dim = 2;
  g.sizes = { s.basis[0].numBasis(), s.basis[1].numBasis(), 1 };
  g.degrees = { s.basis[0].degree, s.basis[1].degree, 0 };
  return g;
}

ControlGrid gridOf(const BSplineSolid& h)
{
  ControlGrid g;
  g.dim = 3;
  g.sizes = h.sizes();
  g.degrees = h.degrees();
  return g;
}

} // namespace pillow
