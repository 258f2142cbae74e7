// The boundary of a genus-0 solid split into six disk-like patches meeting like the faces of a
// cube (paper §2, Fig. 3(a)). Patch p is the cube face of axis p/2 on side p%2
// (0:-X 1:+X 2:-Y 3:+Y 4:-Z 5:+Z), the same numbering as the frustum blocks p+1 of
// PillowLayout.h. Cube corner c = i + 2j + 4k is the point (i, j, k) of [0,1]^3.
// Cube edge e joins two corners that differ in one coordinate; edges are listed as in
// cubeEdgeCorners().
#pragma once

#include "SurfaceTopology.h"
#include "TetMesh.h"

#include <array>
#include <string>
#include <vector>

namespace pillow
{

struct CubeSegmentation
{
  std::vector<int> patchOfTriangle;         // per boundary triangle: 0..5
  std::array<int, 8> cornerVertex{};        // boundary-surface vertex id at each cube corner
  std::array<std::vector<int>, 12> edgeChain; // per cube edge: vertex ids from its first corner
                                              // to its second (cubeEdgeCorners), both included
  std::string method;                       // how the labels were made: "labels" (given),
                                            // "normals" or "cut-graph" (segmentBoundary)
};

/// The 12 cube edges as (corner a, corner b) with a < b, in a fixed order: the four edges
/// along X (0,1) (2,3) (4,5) (6,7), along Y (0,2) (1,3) (4,6) (5,7), along Z (0,4) (1,5)
/// (2,6) (3,7).
std::array<std::array<int, 2>, 12> cubeEdgeCorners();

/// Which constructions segmentBoundary may use. Automatic: the polycube labelling of the
/// normals, and when it cannot be cleaned into six cube-like disks the cut-graph construction.
enum class SegmentationMethod
{
  Automatic,
  NormalLabels, // polycube labelling only (fails on shapes it cannot label)
  CutGraph      // two polar caps, an annulus cut by four disjoint paths: topology by design
};

struct SegmentationOptions
{
  SegmentationMethod method = SegmentationMethod::Automatic;
  /// Beyond the paper: replace each patch-boundary curve by the shortest path between its
  /// corners inside its two patches (ChainStraightening.h). false: the curves as labelled.
  bool straighten = true;
  /// Beyond the paper: slide corners whose curves leave into one half-plane (a patch angle over
  /// 150° at the grid scale) or that sit next to another corner, along a curve
  /// (ChainStraightening.h). Off by default: it rescues some layouts whose initial solids
  /// cannot be valid and spoils some that were, so `run` turns it on only when those fail.
  bool relocateCorners = false;
};

/// Automatic segmentation of a closed, outward-oriented, genus-0 triangle surface
/// (polycube-like labelling into ±X, ±Y, ±Z in the principal-axis frame, cleaned so each
/// patch is a disk with four boundary curves and 8 valence-3 corners, orientation as the cube's).
/// Automatic: the normal labelling (PolycubeLabelling.h, three smoothing strengths) is kept if
/// segmentationFromLabels accepts it, else the cut-graph construction (CubeCutLabelling.h) along
/// the principal axes X, Y, Z with shrinking caps, whose topology is right by construction.
/// Deterministic. Throws std::runtime_error with a one-line message if it cannot (not closed,
/// not a sphere, oriented inward, or too few triangles for four disjoint side curves).
CubeSegmentation segmentBoundary(const TriMesh& surface, const SegmentationOptions& options = {});

/// Every segmentation segmentBoundary would try that is six cube-like patches, in its order
/// (the first is segmentBoundary's), labels distinct. Throws as segmentBoundary if none is.
std::vector<CubeSegmentation> segmentationCandidates(const TriMesh& surface, const SegmentationOptions& options = {});

/// Checks user labels (PatchId 0..5 per triangle): six disks meeting like the faces of a cube,
/// in a right-handed arrangement; returns the corners and edge chains, or throws
/// std::runtime_error naming the problem (e.g. "patch 3 has 2 components").
CubeSegmentation segmentationFromLabels(const TriMesh& surface, const std::vector<int>& labels);
/// The same with the surface's topology already built (surfaceTopology).
CubeSegmentation segmentationFromLabels(const TriMesh& surface, const SurfaceTopology& topo,
  const std::vector<int>& labels);

/// Display name of patch p: "-X", "+X", "-Y", "+Y", "-Z", "+Z".
std::string patchName(int p);

} // namespace pillow
