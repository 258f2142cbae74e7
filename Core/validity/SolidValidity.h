// The validity constraint of solids in one of the two modes: the paper's Proposition 3 on every
// sub-grid (ConeValidity), or det J > 0 certified on every Bézier element (CertifiedValidity).
#pragma once

#include "spline/BSpline.h"
#include "spline/ControlGrid.h"
#include "validity/Propositions.h"
#include "validity/ValidityConstraint.h"

#include <memory>
#include <vector>

namespace pillow
{

enum class ValidityMode
{
  Paper,    // Proposition 3 on every (d+1)^3 sub-grid
  Certified // det J > 0 proven from Bernstein coefficients on every Bézier element touched
};

struct SolidValiditySettings
{
  ValidityMode mode = ValidityMode::Paper;
  Prop3Test prop3 = Prop3Test::Fast; // Paper mode
  int certifyDepth = 4;              // Certified mode: subdivision depth
  int threads = 0;                   // Certified mode: workers over elements (0 = all cores)
};

/// The validity constraint of several solids whose control points sit at rows grids[s] of one
/// point array of numPoints rows.
std::unique_ptr<ValidityConstraint> solidValidity(const std::vector<BSplineSolid>& solids,
  const std::vector<ControlGrid>& grids, int numPoints, const SolidValiditySettings& settings);

} // namespace pillow
