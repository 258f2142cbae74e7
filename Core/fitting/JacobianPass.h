// The quality pass of the fitting chain (PillowFitting.h), beyond the paper: after eq. 25, the
// scaled Jacobian raised where it is below a target, the validity condition held.
#pragma once

#include "fitting/PillowFit.h"
#include "fitting/PillowFitOptions.h"

namespace pillow
{

/// Beyond the paper, the end of the smooth stage when options.jacobianTarget > 0: the GFD on
/// the barrier E_SJ (ScaledJacobianBarrier.h) plus the proximity to the solids it starts from,
/// moving every control point off the outer boundary (so the pillow edges and the core corners
/// too, whose first control points fix det J at the block corners) and, with
/// options.jacobianMovesBoundary, the outer ones but the 8 cube corners, held to the surface by
/// options.jacobianSurfaceHold (or, at 0, in its tangent plane). The validity condition holds
/// after every move.
void pillowRaiseJacobian(PillowFit& fit, const PillowFitOptions& options);

} // namespace pillow
