// Distance from points to the outer boundary surface of a set of solids (the sides listed in
// MultiPatch::boundaries): the fitting error of `pillow check --mesh`, which knows the mesh but
// not the parameters u_i of its vertices that the contract's ‖H(u_i) − V_i‖ needs.
#pragma once

#include "FitMetrics.h"
#include "MultiPatch.h"

namespace pillow
{

struct BoundaryDistanceOptions
{
  int samplesPerElement = 8;       // start points per Bézier element edge of a boundary face,
  int maxSamplesPerDirection = 64; // fewer on faces of many elements (down to 2 per element)
  int newtonSteps = 30;      // projection steps from the nearest start points
};

/// Per point, its distance to the closest point of the solids' boundary faces: the nearest
/// sample of each face refined by projected Gauss–Newton on that face, the minimum over the
/// faces whose nearest sample is not clearly farther than the overall nearest one.
Eigen::VectorXd distancesToBoundary(const MultiPatch& mp, const Eigen::MatrixX3d& points,
  const BoundaryDistanceOptions& options = {});

/// RMS and max of distancesToBoundary over the points, divided by their bounding-box diagonal.
FitError boundaryFittingError(const MultiPatch& mp, const Eigen::MatrixX3d& points,
  const BoundaryDistanceOptions& options = {});

} // namespace pillow
