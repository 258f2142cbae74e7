// Distance between the outer boundary surface of a set of solids (the sides listed in
// MultiPatch::boundaries) and the input's boundary surface, both ways: from points to the
// solids' boundary (the fitting error of `pillow check --mesh`, which knows the mesh but not
// the parameters u_i of its vertices that the contract's ‖H(u_i) − V_i‖ needs), and from
// samples of the solids' boundary to the input's triangles (SurfaceDistance.h).
#pragma once

#include "analysis/FitMetrics.h"
#include "mesh/TetMesh.h"
#include "spline/MultiPatch.h"

#include <algorithm>
#include <limits>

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

/// Points of the solids' boundary faces: per direction of a face, samplesPerElement per Bézier
/// element and the face's last parameter (element breaks included, so corners and edges too).
Eigen::MatrixX3d boundarySamples(const MultiPatch& mp, int samplesPerElement = 4);

/// The two sides of the boundary distance, divided by the input surface's bounding-box diagonal.
struct TwoSidedDistance
{
  double meshToSolidMax = 0; // over the surface's vertices, distance to the solids' boundary
  double solidToMeshMax = 0; // over boundarySamples, distance to the surface's triangles
  double solidToMeshRms = 0;
  /// Where each side's max is reached: the surface vertex farthest from the solids' boundary,
  /// the boundary sample farthest from the surface (the first such in their order; input units).
  /// NaN where a side has no points.
  Eigen::Vector3d meshToSolidAt = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d solidToMeshAt = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// Estimate of the Hausdorff distance of the two surfaces (both sides sampled).
  double max() const { return std::max(meshToSolidMax, solidToMeshMax); }
};

/// The two sides from the mesh side's distances of surface.vertices (exact, as from
/// distancesToBoundary, or upper bounds) and the solid side measured here.
TwoSidedDistance twoSidedBoundaryDistance(const MultiPatch& mp, const TriMesh& surface,
  const Eigen::VectorXd& meshToSolid);

/// The pipeline's boundary distance of the 7 pillow solids (mp, patches in block order) to the
/// input's boundary: the partition's triangles on the outer block faces (local c = 0). The mesh
/// side is an upper bound per vertex V_i, cheaper than distancesToBoundary: from its block
/// coordinates u_i (H_b(u_i) lies on the solids' boundary) a few projected Gauss–Newton steps
/// towards V_i on block b's outer face, each kept only if it brings the face point closer, and
/// where that stops on the face's border, the same on the faces across it. Never above
/// ‖H_b(u_i) − V_i‖, never below the distance, and equal to it where the closest point is the
/// nearest local one on those faces (the steps stop at rounding level when they converge).
/// The largest bounds are then replaced by distancesToBoundary until none left exceeds the
/// largest of those, so the side's max is distancesToBoundary's. With vertexDistance, also that
/// side per vertex of each partition block (in input units: the bound, or the distance where it
/// was tightened; a point in several blocks gets the least of its copies' values), NaN at
/// vertices not on an outer block face (the core block's all).
TwoSidedDistance pillowBoundaryDistance(const MultiPatch& mp, const PillowPartitionResult& partition,
  std::vector<Eigen::VectorXd>* vertexDistance = nullptr);

/// The same for one solid over the whole cube (the `single` method): the tet mesh's boundary,
/// the mesh side from each boundary vertex's cube parameters on the cube face they lie on.
TwoSidedDistance singleBoundaryDistance(const MultiPatch& mp, const TetMesh& mesh,
  const Eigen::MatrixX3d& cubeCoords);

} // namespace pillow
