#include "validity/ObjectPropositions.h"

#include "validity/ConeValidity.h"
#include "validity/ObjectGrid.h"

namespace pillow
{

namespace
{
int gridViolations(const ControlGrid& g, const ControlPoints& X, const ConeValidityOptions& o)
{
  ConeValidity v(static_cast<int>(X.rows()), o);
  v.addGridConditions(g);
  return v.countViolations(X);
}
} // namespace

bool curveSatisfiesProp1(const BSplineCurve& c, double maxAperture)
{
  ConeValidityOptions o;
  o.maxAperture = maxAperture;
  return gridViolations(gridOf(c), c.coefs, o) == 0;
}

bool surfaceSatisfiesProp2(const BSplineSurface& s, Prop2Test test)
{
  ConeValidityOptions o;
  o.prop2 = test;
  return gridViolations(gridOf(s), s.coefs, o) == 0;
}

int prop3Violations(const BSplineSolid& h, Prop3Test test)
{
  ConeValidityOptions o;
  o.prop3 = test;
  return gridViolations(gridOf(h), h.coefs, o);
}

} // namespace pillow
