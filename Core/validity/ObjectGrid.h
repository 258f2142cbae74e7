// The control grid of a whole curve, surface or solid: its own point array, offset 0.
#pragma once

#include "spline/BSpline.h"
#include "spline/ControlGrid.h"

namespace pillow
{

/// The grid of a curve, surface or solid (offset 0).
ControlGrid gridOf(const BSplineCurve& c);
ControlGrid gridOf(const BSplineSurface& s);
ControlGrid gridOf(const BSplineSolid& h);

} // namespace pillow
