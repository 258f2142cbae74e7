// Propositions 1-3 of paper §3.1 on whole objects: on every span of a curve, every
// sub-control-polygon of a surface, every sub-grid of a solid (their grids' conditions in one go).
#pragma once

#include "spline/BSpline.h"
#include "validity/Propositions.h"

namespace pillow
{

bool curveSatisfiesProp1(const BSplineCurve& c, double maxAperture = kHalfPi);
bool surfaceSatisfiesProp2(const BSplineSurface& s, Prop2Test test = Prop2Test::NormalSide);
/// Number of sub-grids of h violating Prop. 3 (0: h satisfies Proposition 3).
int prop3Violations(const BSplineSolid& h, Prop3Test test = Prop3Test::Fast);

} // namespace pillow
