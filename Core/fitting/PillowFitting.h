// The fitting chain of the 7 pillow solids (paper §5.2-5.3): initial solids, then the 32 block
// curves (eq. 16), the 24 block faces (eq. 20), the 7 solids (eq. 24) and the smoothness and
// fairness improvement across them (eq. 25), each solved by the GFD algorithm (Algorithm 1)
// with the validity conditions as hard constraints. Shared curves and faces are fitted once
// and written into every solid that has them, so the solids stay conforming.
#pragma once

#include "fitting/PillowFit.h"
#include "fitting/PillowFitOptions.h"
#include "partition/PillowPartitionTypes.h"

#include <array>
#include <vector>

namespace pillow
{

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
