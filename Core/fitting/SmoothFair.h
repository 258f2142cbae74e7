// Smoothness and fairness improvement (paper §5.3.4, eq. 25), several solids at once:
//   min (1 − λf) E_smooth + λf E_fair  s.t. Prop. 3 (or certified) for each solid, boundary
//   control points of each solid fixed.
// E_smooth is the mean of 1 − T_1·T_2 over the Prop. 4 edge pairs; E_fair the thin-plate
// integral (trapezoidal rule) divided by L², L the diagonal of all control points' box.
#pragma once

#include "fitting/FitEnergies.h"
#include "fitting/SolidFit.h"
#include "spline/MultiPatch.h"

namespace pillow
{

struct SmoothFairOptions
{
  double lambdaF = 0.5;
  SolidValiditySettings validity;
  GFDOptions gfd = [] { GFDOptions o; o.epsilon = 1e-5; return o; }();
  int fairSamplesPerSpan = 4;
};

struct SmoothFairResult
{
  std::vector<BSplineSolid> solids;
  GFDResult report;
};

/// Rows of the concatenated point array: solid s's local point l is row offset_s + l,
/// offset_s the number of points of the solids before s.
std::vector<ControlGrid> concatenatedGrids(const std::vector<BSplineSolid>& solids);

/// The Prop. 4 pairs across every interface of mp (rows as in concatenatedGrids): for each
/// control point of the shared face, the first patch's edge into the face and the second's
/// edge out of it. Throws std::invalid_argument for non-matching face grids.
std::vector<EdgePair> interfaceEdgePairs(const MultiPatch& mp);

/// Eq. 25 from valid solids (mp.patches) and their pairs.
SmoothFairResult smoothAndFair(const std::vector<BSplineSolid>& solids,
  const std::vector<EdgePair>& pairs, const SmoothFairOptions& options = {});

} // namespace pillow
