// Untangling a tet mesh in parameter space: moves free vertices until no tet is inverted,
// by local minimization of Escobar et al.'s regularized mean-ratio energy ("Simultaneous
// untangling and smoothing of tetrahedral meshes", CMAME 192 (2003)): per tet
// |S|² / (3 h(σ)^{2/3}), S the map from the regular tet of the local size, σ = det S,
// h(σ) = (σ + sqrt(σ² + 4δ²)) / 2 finite for inverted tets, a barrier once δ is small.
//
//   UntangleReport r = untangleTets(tets, x, movable);   // x is updated in place
#pragma once

#include <Eigen/Dense>

#include <vector>

namespace pillow
{

struct UntangleOptions
{
  /// Tets are "poor" while σ (signed volume over the mean |volume| of the tets around its
  /// vertices on entry) is below this; the untangler works on the vertices of those.
  double targetVolumeRatio = 1e-3;
  int maxSweeps = 200;
  /// Vertex rings the active region may grow by around the poor tets when progress stalls.
  int maxRings = 4;
};

struct UntangleReport
{
  int invertedBefore = 0;   // tets with parameter volume <= 0 on entry
  int invertedAfter = 0;    // ... on exit (0 on success)
  int poorAfter = 0;        // tets with a movable vertex and σ below the target on exit
  int frozenInverted = 0;   // inverted tets without a movable vertex (cannot be repaired here)
  int sweeps = 0;           // Gauss–Seidel sweeps over the active vertices
  double minVolumeRatio = 0; // min σ on exit over the tets with a movable vertex
};

/// tets: 4 vertex ids each; x: positions (rows), changed only at vertices with movable[v] != 0.
UntangleReport untangleTets(const Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>& tets,
  Eigen::MatrixX3d& x, const std::vector<char>& movable, const UntangleOptions& options = {});

} // namespace pillow
