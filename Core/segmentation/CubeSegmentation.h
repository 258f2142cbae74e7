// Making a cube segmentation of a solid's boundary (paper §2, Fig. 3(a)): six disk-like patches
// meeting like the faces of a cube, numbered as in CubeSegmentationTypes.h.
#pragma once

#include "mesh/SurfaceTopology.h"
#include "mesh/TetMesh.h"
#include "segmentation/CubeSegmentationTypes.h"

#include <array>
#include <string>
#include <vector>

namespace pillow
{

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

} // namespace pillow
