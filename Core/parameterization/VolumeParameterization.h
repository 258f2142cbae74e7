// Volume parameterization of a tet mesh onto the unit cube (paper §5.1, after Ref. [20]): the
// 12 edge chains of the boundary segmentation onto the cube edges by chord length, each patch
// p onto its cube face (axis p/2, side p%2) by the mean-value convex-combination map
// (MeanValueMap.h), the interior by the discrete harmonic map (P1 finite-element Laplacian,
// i.e. cotangent weights; linear precision), then untangling (Untangle.h) of the tets the
// harmonic map inverts, globally (FoldoverFreeMap.h) where the local untangling stalls. The
// same onto a polycube (parameterizeDomain): its boundary squares in place of the cube faces.
//
//   VolumeParameterization p = parameterizeVolume(mesh, boundaryOfTetMesh(mesh), segmentation);
//   p.mesh, p.cubeCoords (one row per vertex of p.mesh), p.untangle.invertedAfter == 0 on success
#pragma once

#include "mesh/BoundarySurface.h"
#include "mesh/TetMesh.h"
#include "parameterization/FoldoverFreeMap.h"
#include "parameterization/Untangle.h"
#include "segmentation/CubeSegmentation.h"
#include "segmentation/DomainBoundary.h"

#include <vector>

namespace pillow
{

struct VolumeParameterizationOptions
{
  /// Beyond the paper: split at their midpoints the edges that keep tets from adapting to the
  /// boundary map — inner edges with both ends on the boundary (in a cube face they would lie
  /// in it), boundary edges inside a patch with both ends on one edge chain (a flat triangle) —
  /// and at their centroids the inner faces whose three vertices share a patch (the boundary
  /// map puts them in a cube face, with tets on both sides) and the inner face of each cap tet
  /// (three boundary faces) the boundary map makes flat. false: the mesh as given (the paper's
  /// setting; such meshes keep flat or inverted tets).
  bool splitConstrainedEdges = true;
  /// Beyond the paper: untangling may slide boundary vertices within their cube face and
  /// edge-chain vertices along their cube edge (corners stay), keeping every boundary
  /// triangle's orientation in its face. false: the boundary map stays as mapped (ref. [20]).
  bool slideBoundary = true;
  /// Beyond the paper: rounds of splitting the inner edges of the tets untangling leaves
  /// inverted, then untangling again (0: untangle once).
  int refineRounds = 8;
  /// Beyond the paper: where the local untangling leaves tets inverted, untangle globally
  /// (FoldoverFreeMap.h) before refining: all free coordinates at once, the physical tets as
  /// reference shapes. false: local untangling and refinement only.
  bool foldoverFree = true;
  /// ... only when the local untangling leaves more than this many tets inverted, except in
  /// the last refinement round: a handful are refined away (0: whenever any are left).
  int foldoverFreeAbove = 5;
  /// Beyond the paper: where untangling and refinement leave tets inverted, all of it again,
  /// persistent: each local untangling returns its state with the fewest inverted tets (the
  /// δ-regularized energy lets tets cross on the way down), and refinement goes on through a
  /// round that leaves a few more than the best, whose splits the next round can repair. Kept
  /// if it leaves fewer. Not the first try: it can change a map the plain untangling makes
  /// valid, whose BlockCoords then keep a fold (MEASUREMENTS.md, persistent-untangle).
  bool persistentRetry = true;
  /// Beyond ref. [20]: rounds of stretch-minimizing reweighting of each patch's mean-value map
  /// (StretchMinimizingMap.h), which spreads protrusions the mean-value map crowds into a
  /// corner of the face. 0: the mean-value map (ref. [20]). Where the untangling then leaves
  /// tets inverted, the mean-value map is tried, then (persistentRetry) both persistently:
  /// the first try that leaves none is kept, else the one that leaves the fewest.
  int stretchRounds = 10;
  /// Beyond ref. [20]: L-BFGS iterations per solve lowering the distortion of the untangled
  /// map (FoldoverFreeMap.h's shape + volume energy against the physical tets, started from
  /// the valid map, kept only if valid again), the boundary sliding as in untangling. Why: a
  /// harmonic function decays exponentially into a protrusion whose sides all lie on one cube
  /// face, so the fingers' and wings' interiors get a parameter volume many orders of magnitude
  /// below their share and their faces specks; the volume term gives each tet its share back,
  /// the guard triangles' term the boundary. 0: the harmonic map as untangled (ref. [20]).
  int distortionIterations = 300;
  /// ... only where the harmonic map crushes at least this share of the volume (inclusive;
  /// crushedShareKept: the map of the try being lowered). Maps that crush well under this
  /// share meet the fitting targets as the harmonic map is, and lowering them anyway costs many
  /// times the partition's time; the measured maps whose fits miss a target crush more than
  /// this (MEASUREMENTS.md, distortion-iterations). 0: every map.
  double distortionAbove = 0.005;
  /// ... over the vertices within foldoverFreeOptions.rings of the tets whose parameter volume
  /// is below this share of their physical one: where the map crushes only part of the volume
  /// the solves move only that part, for a fraction of the time of all vertices (HUGE_VAL)
  /// (MEASUREMENTS.md, distortion-iterations).
  double distortionBelow = 0.1;
  /// A tet is crushed where its parameter volume is below this share of its physical one
  /// (the cube's volume 1 spread like the physical volume); VolumeParameterization::crushedShare.
  double crushedBelow = 1e-3;
  UntangleOptions untangle;
  FoldoverFreeOptions foldoverFreeOptions;
};

struct VolumeParameterization
{
  TetMesh mesh;                     // the input mesh: its vertices first, then the midpoints
                                    // of the split edges
  Eigen::MatrixX3d cubeCoords;      // per vertex of mesh: the point of [0,1]^3
  TetBoundary boundary;             // boundary of mesh (BoundarySurface.h)
  std::vector<int> patchOfTriangle; // per triangle of boundary.surface: patch 0..5 (onto a
                                    // polycube, parameterizeDomain: its square)
  int splitEdges = 0;               // edges split by splitConstrainedEdges
  int splitInnerFaces = 0;          // inner faces on one patch split by splitConstrainedEdges
  int splitFaces = 0;               // cap faces split by splitConstrainedEdges
  double faceStretchMeanValue = 0;  // mean over the patches of the L2 stretch of the
  double faceStretch = 0;           // mean-value map, and of the map kept (1: isometric)
  bool meanValueFallback = false;   // stretchRounds > 0 left tets inverted, the mean-value
                                    // map did better and is kept
  int invertedHarmonic = 0;         // tets with parameter volume <= 0 after the harmonic map
  double crushedShare = 0;          // share of the physical volume in tets the first try's
                                    // harmonic map crushes (crushedBelow) or inverts: a
                                    // protrusion all on one cube face decays to a sheet there
                                    // (a bulb on a neck in one patch: most of the bulb)
  double crushedShareKept = 0;      // ... of the try kept (differs where a fallback is kept),
                                    // which distortionAbove gates
  UntangleReport untangle;          // the last local untangling; invertedAfter after the
                                    // global one if kept: 0 is a bijection onto the cube
  int untangleRounds = 0;           // untangling runs (1 + refinement rounds used)
  int refinedEdges = 0;             // inner edges split by the refinement rounds
  int foldoverFreeRuns = 0;         // global untangling runs (foldoverFree), kept or not
  double minVolumeRatioBefore = 0;  // min over the tets of parameter volume / physical share
  double minVolumeRatio = 0;        // (the cube's volume 1 spread like the physical volume)
                                    // before and after distortionIterations
  bool distortionLowered = false;   // the distortion-lowered map is valid and kept
  bool persistentRetry = false;     // the map is persistentRetry's
};

/// mesh: positively oriented tets; boundary = boundaryOfTetMesh(mesh); segmentation of
/// boundary.surface (CubeSegmentation.h). Throws std::runtime_error with a one-line message if
/// the segmentation does not fit the mesh.
VolumeParameterization parameterizeVolume(const TetMesh& mesh, const TetBoundary& boundary,
  const CubeSegmentation& segmentation, const VolumeParameterizationOptions& options = {});

/// The same onto any domain bounded by axis-aligned squares (DomainBoundary.h: a polycube's),
/// the options' volume shares taken of the domain's volume; patchOfTriangle then holds squares.
/// shape: per mesh vertex the positions the map is computed from (chords, face maps, harmonic
/// weights, reference tets), where the mesh deformed towards the domain makes the map nearly
/// affine (PolycubeDeformation.h); the result's mesh keeps the physical positions. Empty: the
/// mesh's own.
VolumeParameterization parameterizeDomain(const TetMesh& mesh, const TetBoundary& boundary,
  const DomainBoundary& domain, const VolumeParameterizationOptions& options = {},
  const Eigen::MatrixX3d& shape = {});

/// VolumeParameterization::crushedShare of parameterizeVolume's first try, without the
/// untangling: what the harmonic map makes of a segmentation, for choosing among several.
double crushedVolumeShare(const TetMesh& mesh, const TetBoundary& boundary,
  const CubeSegmentation& segmentation, const VolumeParameterizationOptions& options = {});

/// Signed volume of tet t with vertex positions x (rows).
double signedTetVolume(const Eigen::MatrixX3d& x, const Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>& tets, Eigen::Index t);

/// Tets with signed volume <= 0 (inverted or flat) with vertex positions x.
int countInvertedTets(const Eigen::MatrixX3d& x, const Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>& tets);

} // namespace pillow
