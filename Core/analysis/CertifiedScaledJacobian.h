// The minimum scaled Jacobian SJ = det J / (|H_u| |H_v| |H_w|) of B-spline solids as a certified
// interval [lower, best]: best is a value SJ takes (at a point it names), lower a bound of SJ
// everywhere. Samples alone can miss a minimum inside an element; here each sub-box of a Bézier
// element bounds SJ from below by the Bernstein coefficients of det J (their minimum bounds
// det J, convex hull property) over the largest norms of the coefficients of H_u, H_v, H_w
// (which bound the norms), or tighter, where det J > 0, by the least ratio of the coefficients
// of det J^2 and |H_u|^2 |H_v|^2 |H_w|^2 (as in Johnen, Remacle, Geuzaine 2013), and branch and
// bound subdivides (de Casteljau) only the boxes whose bound is more than the gap below the
// best value found, until best - lower <= gap.
#pragma once

#include "analysis/Quality.h"
#include "spline/BezierOperators.h"

#include <array>
#include <vector>

namespace pillow
{

/// A lower bound of SJ on the box where det J has the Bernstein coefficients `det` and
/// H_u, H_v, H_w the nets D (derivativeBernstein): the cheap first one, for every element.
/// Where det J may be <= 0, it divides by lower bounds of the norms (the coefficients projected
/// on their mean direction), or is -1 (Hadamard) where those vanish.
double scaledJacobianLowerBound(const Eigen::VectorXd& det, const std::array<ControlPoints, 3>& D);

/// What the quality pass knows of one element before the search: its root bound and its least
/// sampled value with the sample's local coordinates in [0,1]^3.
struct ElementScaledJacobian
{
  int patch = 0;
  std::array<int, 3> element{}; // element index per direction
  double lowerBound = -1;       // scaledJacobianLowerBound on the whole element
  double sampled = 1;           // least SJ at the element's samples
  Eigen::Vector3d sampledAt = Eigen::Vector3d::Zero();
};

struct ScaledJacobianMinimum
{
  double best = 1;   // SJ at `at`: the least value found (attained)
  double lower = -1; // certified: SJ >= lower on every element of every patch
  int patch = 0;
  std::array<int, 3> element{};                   // element index per direction
  Eigen::Vector3d at = Eigen::Vector3d::Zero();   // the patch's parameters (u, v, w)
  int refinedElements = 0;                        // elements whose boxes were subdivided
  long long boxes = 0;                            // sub-boxes examined
};

/// The certified minimum over all elements (one entry per Bézier element of the patches, any
/// order; ops[i] = bezierExtractionOperators(patches[i])) to within options.scaledJacobianGap.
/// Elements are refined in batches of a fixed size, lowest sample first, the best value updated
/// between batches: the result does not depend on options.threads.
ScaledJacobianMinimum certifyMinimumScaledJacobian(const std::vector<BSplineSolid>& patches,
  const std::vector<SolidExtraction>& ops, const std::vector<ElementScaledJacobian>& elements,
  const QualityOptions& options);

} // namespace pillow
