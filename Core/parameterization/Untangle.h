// Untangling a tet mesh in parameter space: moves free vertices until no tet is inverted,
// by local minimization of Escobar et al.'s regularized mean-ratio energy ("Simultaneous
// untangling and smoothing of tetrahedral meshes", CMAME 192 (2003)): per tet
// |S|² / (3 h(σ)^{2/3}), S the map from the regular tet of the local size, σ = det S,
// h(σ) = (σ + sqrt(σ² + 4δ²)) / 2 finite for inverted tets, a barrier once δ is small.
//
//   UntangleReport r = untangleTets(tets, x, freeAxes);   // x is updated in place
#pragma once

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace pillow
{

/// Per-vertex freedom in untangling: one bit per coordinate axis the vertex may move along.
/// A vertex of a cube face slides in its face (two bits), of a cube edge along it (one bit).
constexpr char kFixedVertex = 0;
constexpr char kFreeVertex = 7;

/// A boundary triangle lying in a plane normal to `axis`: untangling keeps its orientation in
/// that plane, so sliding vertices cannot fold the boundary over itself.
struct GuardTriangle
{
  std::array<int, 3> vertices;
  int axis = 0;
};

/// Orientation of a guard triangle in its plane under the map x: the normal's component along
/// its axis (positive, negative, or 0 when flat).
double guardOrientation(const Eigen::MatrixX3d& x, const GuardTriangle& g);

struct UntangleOptions
{
  /// Tets are "poor" while σ (signed volume over the mean |volume| of the tets around its
  /// vertices on entry) is below this; the untangler works on the vertices of those.
  double targetVolumeRatio = 1e-3;
  int maxSweeps = 200;
  /// Vertex rings the active region may grow by around the poor tets when progress stalls.
  int maxRings = 4;
  /// Sweeps without progress at the widest active region before giving up on the target.
  int patience = 20;
  /// Per tet, the edge matrix (columns x1 - x0, x2 - x0, x3 - x0) of the shape it should take,
  /// det > 0; empty: the regular tet of the local size. A map that is anisotropic on purpose
  /// (block coordinates of a compressed region) keeps its shapes this way, where regular
  /// targets would move vertices far to make the tets isotropic.
  std::vector<Eigen::Matrix3d> referenceEdges;
  /// The δ-regularized energy lets a tet cross to inverted on the way down, and a stalled run
  /// can end with more tets inverted than a state it passed, even than on entry
  /// (MEASUREMENTS.md, persistent-untangle). true: the state with the fewest is returned;
  /// false: the last one.
  bool keepFewestInverted = false;
};

struct UntangleReport
{
  int invertedBefore = 0;   // tets with parameter volume <= 0 on entry
  int invertedAfter = 0;    // ... on exit (0 on success)
  int poorAfter = 0;        // tets with a movable vertex and σ below the target on exit
  int frozenInverted = 0;   // inverted tets without a movable vertex (cannot be repaired here)
  int slidVertices = 0;     // vertices with some but not all axes free that moved
  int sweeps = 0;           // Gauss–Seidel sweeps over the active vertices
  double minVolumeRatio = 0; // min σ on exit over the tets with a movable vertex
};

/// tets: 4 vertex ids each; x: positions (rows), coordinate k of vertex v changes only if bit k
/// of freeAxes[v] is set; guards: triangles whose orientation in their plane must not flip.
UntangleReport untangleTets(const Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>& tets,
  Eigen::MatrixX3d& x, const std::vector<char>& freeAxes, const UntangleOptions& options = {},
  const std::vector<GuardTriangle>& guards = {});

} // namespace pillow
