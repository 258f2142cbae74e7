// The fitting chain of the 7 pillow solids (paper §5.2-5.3): initial solids, then the 32 block
// curves (eq. 16), the 24 block faces (eq. 20), the 7 solids (eq. 24) and the smoothness and
// fairness improvement across them (eq. 25), each solved by the GFD algorithm (Algorithm 1)
// with the validity conditions as hard constraints. Shared curves and faces are fitted once
// and written into every solid that has them, so the solids stay conforming.
//
// One stage a header, run in this order on one PillowFit (PillowFit.h), each with the chain's
// options (PillowFitOptions.h):
//   pillowInitialSolids (InitialStage.h, §5.2), pillowFitCurves and pillowFitSurfaces
//   (EntityStages.h, §5.3.1-5.3.2), pillowFitSolids (SolidStage.h, §5.3.3), pillowSmoothFair
//   (SmoothFairStage.h, §5.3.4) and, beyond the paper, pillowRaiseJacobian (JacobianPass.h);
//   the grid and its defaults in PillowGrid.h.
#pragma once

#include "fitting/EntityStages.h"
#include "fitting/InitialStage.h"
#include "fitting/JacobianPass.h"
#include "fitting/PillowFit.h"
#include "fitting/PillowFitOptions.h"
#include "fitting/PillowGrid.h"
#include "fitting/SmoothFairStage.h"
#include "fitting/SolidStage.h"
