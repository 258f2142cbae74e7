// Is a tet mesh a valid input of the pillow pipeline: one connected, genus-0 solid of
// positively oriented, non-degenerate tets with a manifold boundary (contract: "Bad input")?
//
//   ValidationResult r = validateTetMesh(mesh);        // checks only; r.message is one line
//   ValidationResult r = prepareTetMesh(in, out, map); // flips an all-negative mesh, drops
//                                                      // unused vertices, then validates out
// The boundary surface itself: boundaryOfTetMesh(mesh) in BoundarySurface.h.
#pragma once

#include "mesh/BoundarySurface.h"
#include "mesh/TetMesh.h"

#include <string>
#include <vector>

namespace pillow
{

struct ValidationResult
{
  bool ok = true;
  std::string message;            // one line naming the first problem found; empty when ok
  std::vector<std::string> notes; // one line per repair/normalization done (prepareTetMesh)
  bool allNegative = false;       // every tet negatively oriented (prepareTetMesh flips them)

  static ValidationResult failed(const std::string& message) { return { false, message, {}, false }; }
};

struct TetValidationOptions
{
  /// A tet is degenerate (flat) when |volume| < degenerateRelVolume * mean |volume|.
  double degenerateRelVolume = 1e-12;
};

/// Checks in order: empty, index range, repeated vertices in a tet, non-finite coordinates of
/// used vertices, degenerate and inverted tets (mixed orientation; an all-negative mesh is
/// accepted with allNegative set), faces shared by 3+ tets, connected components (through
/// faces; components touching at a vertex are named non-manifold), non-manifold boundary
/// edges and vertices, boundary shells (cavities), genus of the boundary (V - E + F = 2 - 2g).
ValidationResult validateTetMesh(const TetMesh& mesh, const TetValidationOptions& options = {});

/// Validates `in` and writes the normalized mesh to `out`: all tets flipped when all are
/// negatively oriented, unused vertices removed (vertexMap[i] = id in `in` of vertex i of
/// `out`). `out` is meaningful only when the result is ok.
ValidationResult prepareTetMesh(const TetMesh& in, TetMesh& out, std::vector<int>& vertexMap,
  const TetValidationOptions& options = {});

/// Checks a closed oriented triangle surface (e.g. a tet mesh boundary): manifold edges
/// (exactly two triangles, opposite directions), manifold vertices (one fan), one component,
/// genus 0. `what` starts the messages ("boundary", "surface"); messages name vertex v as
/// vertexIds(v) when vertexIds is given (e.g. TetBoundary::tetVertex).
ValidationResult validateClosedSurface(const TriMesh& surface, const std::string& what,
  const Eigen::VectorXi& vertexIds = Eigen::VectorXi());

/// Signed volume of the tet (6 V = (v1-v0)·((v2-v0)×(v3-v0)) / 6).
double tetVolume(const TetMesh& mesh, int t);

} // namespace pillow
