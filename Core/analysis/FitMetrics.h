// The contract's fitting and smoothness measures: fitting error of the solids against the tet
// mesh vertices, and the G1 kink angle between adjacent solids.
#pragma once

#include "partition/PillowPartition.h"
#include "spline/MultiPatch.h"

#include <vector>

namespace pillow
{

struct FitError
{
  double rmsRel = 0; // RMS of |H(u_i) - V_i| over the points, divided by the bbox diagonal
  double maxRel = 0;
};

/// RMS and max of per-vertex distances, divided by the bounding-box diagonal of the vertices.
FitError relativeFitError(const Eigen::VectorXd& distances, const Eigen::MatrixX3d& vertices);

/// Fitting error of the 7 pillow solids at mesh vertices with cube parameters cubeCoords
/// (each point evaluated in the block holding its cube point, PillowLayout.h); with distances,
/// also each vertex's |H(u_i) - V_i| in input units.
FitError pillowFittingError(const std::vector<BSplineSolid>& solids,
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3d& cubeCoords,
  Eigen::VectorXd* distances = nullptr);

/// The same over every vertex of the partition's sub-volumes; with vertexError, per block
/// the distance of each of its vertices.
FitError pillowFittingError(const std::vector<BSplineSolid>& solids,
  const PillowPartitionResult& partition, std::vector<Eigen::VectorXd>* vertexError = nullptr);

/// Fitting error of the solids of any block layout over every vertex of the partition's
/// sub-volumes, each evaluated in its own block at its block coordinates (the layout's
/// parameters; for the pillow, pillowFittingError's cube parameters are the paper's u_i).
FitError layoutFittingError(const std::vector<BSplineSolid>& solids, const PillowPartitionResult& partition);

/// Fitting error of one solid over the whole cube (the `single` method).
FitError singleFittingError(const BSplineSolid& solid, const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3d& cubeCoords);

struct KinkStats
{
  double meanDeg = 0; // mean over interfaces and samples of the kink angle
  double maxDeg = 0;
  int samples = 0;
};

/// Angle between the outward transverse derivative of one patch and the inward one of its
/// neighbour, sampled on a samples×samples grid of every interface (0 = tangent-continuous).
/// Face parameters are matched through the shared corner points.
KinkStats g1Kinks(const MultiPatch& mp, int samples = 7);

} // namespace pillow
