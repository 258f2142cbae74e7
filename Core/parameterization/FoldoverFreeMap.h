// Global untangling of a tet map, after Garanzha, Kaporin, Kudryavtseva, Protais, Ray and
// Sokolov, "Foldover-free maps in 50 lines of code" (ACM TOG 40(4), 2021). Over all free
// coordinates at once it minimizes
//     Σ_t vol_t [ (1-θ) |J_t|² / χ(det J_t, ε)^{2/3} + θ (det J_t² + 1) / χ(det J_t, ε) ],
// J_t the Jacobian of tet t's map from its reference shape (the physical tet, scaled to the
// volume the map encloses), χ(D, ε) = (D + sqrt(ε² + D²)) / 2: finite and smooth for inverted
// tets, a barrier as ε → 0. ε shrinks after each L-BFGS solve as the worst det J rises. The
// boundary triangles guarded in their cube face (Untangle.h) add the same energy in 2D, so
// sliding cannot fold a face.
//
// Why, next to Untangle.h: the local untangler moves one vertex at a time. Where the boundary
// map squeezes a whole long arm into a sliver of one cube face, a valid map needs the arm's
// inner vertices lifted off the face together, more near the body than near the tip; no single
// vertex move lowers the local energy towards that, the global minimization reaches it.
//
//   FoldoverFreeReport r = foldoverFreeMap(tets, physical, x, freeAxes, guards);  // x in place
#pragma once

#include "parameterization/Untangle.h"

#include <Eigen/Dense>

#include <vector>

namespace pillow
{

struct FoldoverFreeOptions
{
  /// Weight θ of the volume term against the shape term.
  double theta = 0.5;
  /// L-BFGS solves (each followed by a smaller ε) at the most. The inverted tets drop to a
  /// handful in the first solves and then stay at a few; the refinement round after it splits
  /// the edges of what is left (MEASUREMENTS.md, GlobalUntangle).
  int maxSolves = 20;
  /// Solves without fewer inverted tets before giving up: where the solves stall, refinement
  /// must take over anyway, and running all of them costs seconds for nothing.
  int patience = 5;
  /// L-BFGS iterations per solve at the most.
  int maxIterations = 300;
  /// Vertex rings around the seed tets whose vertices may move (the rest stay).
  int rings = 3;
  /// Seed tets of the region: those with det J at most this (J relative to the scaled
  /// reference shape, so det J is the tet's volume ratio to its share). 0: the inverted tets
  /// (untangling); above 0 on a valid map: the compressed tets, whose distortion the solves
  /// lower (HUGE_VAL: every tet).
  double seedDet = 0;
  /// ε of the first solve on a map valid on entry. 0 would be a barrier (χ = 0 at det J <= 0),
  /// but from a harmonic map that crushes a protrusion (tets at a tiny fraction of their volume
  /// share) no step of it is accepted; ε regularizes the compressed tets so they can move, and
  /// the solves then shrink it as after an untangling until the map is valid again
  /// (MEASUREMENTS.md, distortion-iterations).
  double validEps = 1e-3;
  /// Workers of the energy's terms (0: all cores); the map does not depend on it.
  int threads = 0;
};

struct FoldoverFreeReport
{
  int invertedBefore = 0;  // tets with det J <= 0 on entry
  int invertedAfter = 0;   // ... on exit (0 on success)
  int flippedGuards = 0;   // guard triangles whose orientation in their face differs from entry
  int solves = 0;          // L-BFGS solves run
  double minDet = 0;       // min det J on exit over tets and guard triangles, J relative to
                           // the scaled reference shapes
};

/// tets: positively oriented in `physical` (rows: vertex positions, the reference shapes);
/// x: the map (rows), coordinate k of vertex v changes only if bit k of freeAxes[v] is set;
/// guards: boundary triangles that must keep their orientation in their axis plane.
/// A map valid on entry (no tet inverted, no guard flat) starts at ε = options.validEps; the
/// map returned is the first one the solves reach that is valid again (or the entry map if
/// none is).
FoldoverFreeReport foldoverFreeMap(const Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>& tets,
  const Eigen::MatrixX3d& physical, Eigen::MatrixX3d& x, const std::vector<char>& freeAxes,
  const std::vector<GuardTriangle>& guards = {}, const FoldoverFreeOptions& options = {});

} // namespace pillow
