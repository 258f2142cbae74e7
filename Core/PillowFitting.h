// The fitting chain of the 7 pillow solids (paper §5.2-5.3): initial solids, then the 32 block
// curves (eq. 16), the 24 block faces (eq. 20), the 7 solids (eq. 24) and the smoothness and
// fairness improvement across them (eq. 25), each solved by the GFD algorithm (Algorithm 1)
// with the validity conditions as hard constraints. Shared curves and faces are fitted once
// and written into every solid that has them, so the solids stay conforming.
#pragma once

#include "GFD.h"
#include "PillowPartition.h"
#include "PillowTopology.h"

#include <functional>
#include <string>
#include <vector>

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
  // outwards (hand's volume +2.7% in the pass, blub's +0.68%).
  double jacobianSurfaceHold = 1;
  // Beyond the paper: after the 7 solids, the faces the surfaces stage's validity held (its
  // GFD stopped with no feasible descent step: the sampled interior behind them would fold)
  // are fitted again against the fitted interior, then the solids that hold them. false: the
  // paper's one pass of each stage; measured in the README (TBSFit SurfaceRefit), not the default.
  bool surfaceRefit = false;
  // Workers of the curve, face and solid fits (0: all cores). The solids do not depend on it:
  // the fits run side by side only where they share no element.
  int threads = 0;
  std::function<void(double)> progress;    // fraction of the stage done
};

/// A grid that meets the fitting-error target from the mesh size (vertices per block).
std::array<int, 4> defaultPillowGrid(const PillowPartitionResult& partition, int degree);

/// The same from a vertex count.
std::array<int, 4> defaultPillowGrid(Eigen::Index vertices, int degree);

/// Control points per direction of the `single` method's one solid for a pillow grid: as many
/// as the pillow solids have across the cube (core plus two layers), so both are compared at
/// the same resolution.
std::array<int, 3> singleSolidSizes(const std::array<int, 4>& grid);

/// Per entity of `entities` (curves or faces of topo, in their order of fitting), the earlier
/// ones whose inner control points share a Bézier element or a Prop. 3 sub-grid with its own:
/// the fits an entity's fit must wait for. Those sharing none are fitted side by side.
std::vector<std::vector<int>> earlierSharingElements(const PillowTopology& topo,
  const std::vector<PillowEntity>& entities);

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

/// §5.2: samples the initial solids; repairs those failing the validity condition (say how in
/// log). Throws std::runtime_error when no valid start can be found.
PillowFit pillowInitialSolids(const PillowPartitionResult& partition, const PillowFitOptions& options);

/// §5.3.1-5.3.4: one stage each, in this order. pillowFitSurfaces records the faces its
/// validity held (fit.surfaceStage); pillowFitSolids, with options.surfaceRefit, fits those again
/// after the 7 solids (the surfaces stage's λs, μs and parameter correction, from the map's
/// parameters; options' validity and iterations), then the solids holding their inner points,
/// and records the faces still held.
void pillowFitCurves(PillowFit& fit, const PillowPartitionResult& partition, const PillowFitOptions& options);
void pillowFitSurfaces(PillowFit& fit, const PillowPartitionResult& partition, const PillowFitOptions& options);
void pillowFitSolids(PillowFit& fit, const PillowPartitionResult& partition, const PillowFitOptions& options);
void pillowSmoothFair(PillowFit& fit, const PillowPartitionResult& partition, const PillowFitOptions& options);

/// Beyond the paper, the end of the smooth stage when options.jacobianTarget > 0: the GFD on
/// the barrier E_SJ (ScaledJacobianBarrier.h) plus the proximity to the solids it starts from,
/// moving every control point off the outer boundary (so the pillow edges and the core corners
/// too, whose first control points fix det J at the block corners) and, with
/// options.jacobianMovesBoundary, the outer ones but the 8 cube corners, held to the surface by
/// options.jacobianSurfaceHold (or, at 0, in its tangent plane). The validity condition holds
/// after every move.
void pillowRaiseJacobian(PillowFit& fit, const PillowFitOptions& options);

/// The topology of solids produced by an earlier stage (grid and degree read off them).
PillowTopology topologyOfSolids(const std::vector<BSplineSolid>& solids);

} // namespace pillow
