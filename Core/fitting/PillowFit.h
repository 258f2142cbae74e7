// The state the fitting chain (PillowFitting.h) hands from stage to stage: the 7 solids on
// their shared control-net topology, and what each stage did.
#pragma once

#include "fitting/PillowFitOptions.h"
#include "layout/PillowTopology.h"
#include "spline/BSpline.h"

#include <string>
#include <vector>

namespace pillow
{

/// What the surfaces stage did and with which settings, for the solids stage's refit.
struct SurfaceStageRecord
{
  std::vector<int> heldFaces; // topology.faces indices whose last fit the validity held (after
                              // pillowFitSolids' refit: those it still held)
  double lambdaS = PillowWeights{}.lambdaS, muS = PillowWeights{}.muS;
  int parameterCorrection = PillowFitOptions{}.parameterCorrection;
  double correctionReach = PillowFitOptions{}.correctionReach;
};

/// The state handed from stage to stage.
struct PillowFit
{
  PillowTopology topology;
  std::vector<BSplineSolid> solids; // 7, PillowLayout.h block order
  std::string log;                  // what each stage did (one line per event)
  SurfaceStageRecord surfaceStage;
};

} // namespace pillow
