// The options of the fitting chain (PillowFitting.h): the weights of eqs. 16, 20, 24, 25, the
// validity condition, the grid, and what the product does beyond the paper, each with the
// paper's variant selectable. Every default of the chain is stated here, once.
#pragma once

#include "fitting/GFD.h"

#include <array>
#include <functional>

namespace pillow
{

/// The weights of eqs. 16, 20, 24, 25 (the paper's Table 3 names). One default set for every
/// model: the energies are normalized (data term per point and per squared bbox diagonal).
struct PillowWeights
{
  double lambdaC = 1e-4; // eq. 16: validity (cone aperture) vs fitting of curves
  double lambdaS = 1e-4; // eq. 20: cone apertures of surfaces
  double muS = 1e-4;     // eq. 20: orthogonality of the surface cones
  double lambdaH = 1e-4; // eq. 24: cone apertures of solids
  double muH = 1e-4;     // eq. 24: orthogonality of the solid cones
  double lambdaF = 0.1;  // eq. 25: fairness vs smoothness
};

enum class PillowValidity
{
  Paper,     // Propositions 1-3 (sufficient, conservative)
  Certified  // det J > 0 proven from Bernstein coefficients on every Bézier element
};

struct PillowFitOptions
{
  std::array<int, 4> grid{ 0, 0, 0, 0 }; // M,N,K,L control points; 0 = chosen from the mesh
  int degree = 3;
  // Beyond the paper: the cube axes' knots placed by the outer surface's area (DensityKnots.h),
  // with this share of the uniform density; 1 = the paper's uniform knots. The layer's stay
  // uniform.
  double knotUniformShare = 0.3;
  PillowWeights weights;
  PillowValidity validity = PillowValidity::Certified;
  int maxIterations = 300;                 // GFD iterations per problem
  // Which points the GFD searches a weight τ_i for when the whole move is refused (GFD.h);
  // AllPoints is the paper's Algorithm 1.
  GFDWeightSearch weightSearch = GFDWeightSearch::ViolatingPoints;
  // Beyond the paper: rounds of parameter correction of the curve and face data
  // (ParameterCorrection.h), each a foot-point projection onto the fitted entity and a new
  // fit from it; 0 = the paper's fixed parameters from the partition.
  int parameterCorrection = 2;
  // How far a foot point may lie for its data point's parameters to move, as a share of the
  // entity data's bounding-box diagonal (farther, the fit misses a feature and the foot point
  // is no better a parameter than the map's); 1: every foot point.
  double correctionReach = 0.005;
  // Beyond the paper: eq. 25 has no fitting term, so smoothing drifts off the data. This
  // weight adds the normalized E_fit of the inner vertices to it (0 = the paper's eq. 25).
  double smoothFitWeight = 100;
  // Beyond the paper: turn the control points around outer cube corners whose curves do not
  // span the tangent plane (CornerSpread.h) before the §5.2 repair. false: the paper's start.
  bool spreadCorners = true;
  // Beyond the paper: where the repair leaves elements without det J > 0, move their control
  // points on the exact det J model (ElementUntangle.h; certified validity only).
  bool untangleElements = true;
  // Beyond the paper: after eq. 25, raise the scaled Jacobian where it is below this target
  // (pillowRaiseJacobian); 0 = off, the paper's result.
  double jacobianTarget = 0.3;
  // With it, the outer control points move too (not the 8 outer cube corners), held to the
  // surface: a patch corner near 180° or a sheared outer face bounds the scaled Jacobian there,
  // whatever the inner points do.
  bool jacobianMovesBoundary = true;
  // With it, the weight κ of the outer surface's normal displacement (NormalDisplacement.h):
  // the outer points move freely and the term holds the surface where SurfaceFit left it.
  // 0: they slide in their tangent planes instead, whose straight moves leave a curved surface
  // outwards, so the volume grows (Testing/MEASUREMENTS.md#surface-hold).
  double jacobianSurfaceHold = 1;
  // Beyond the paper: after the 7 solids, the faces the surfaces stage's validity held (its
  // GFD stopped with no feasible descent step: the sampled interior behind them would fold)
  // are fitted again against the fitted interior, then the solids that hold them. false: the
  // paper's one pass of each stage; measured in Testing/MEASUREMENTS.md#surface-refit, not the default.
  bool surfaceRefit = false;
  // Workers of the curve, face and solid fits (0: all cores). The solids do not depend on it:
  // the fits run side by side only where they share no element.
  int threads = 0;
  std::function<void(double)> progress;    // fraction of the stage done
};

/// The options with progress reported as the part [from, to] of the caller's (a stage of a
/// stage, or a stage of a chain).
PillowFitOptions progressPart(const PillowFitOptions& options, double from, double to);

} // namespace pillow
