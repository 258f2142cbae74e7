// Straightening of the patch-boundary curves of a cube segmentation (beyond the paper). A
// labelling cleaned from normals, or cut along a smooth cap loop, leaves curves that wander
// and corners where two curves leave side by side or straight on (a patch corner angle of
// 180° or more): no B-spline solid of the pillow layout is valid there. Each of the 12 edge
// chains is replaced by the shortest edge path between its corners through the inside of its
// two patches, which are relabelled on either side; a change is kept only if the labels still
// make six cube-like disks.
// A corner can still sit where its three curves leave into one half-plane, or right next to
// another corner (four patches nearly meeting at a point), and straight curves cannot fix
// that: corner relocation slides such corners along a curve.
//
//   CubeSegmentation s = straightenChains(surface, topo, segmentation);
//   s = relocateCorners(surface, topo, s);
//   std::array<CornerSectors, 8> a = cornerSectors(surface, topo, s);
#pragma once

#include "mesh/SurfaceTopology.h"
#include "segmentation/CubeSegmentationTypes.h"

#include <algorithm>
#include <array>

namespace pillow
{

/// segmentation: a valid segmentation of surface (segmentationFromLabels accepts it); passes:
/// sweeps over the 12 chains. Returns the straightened segmentation (method unchanged).
CubeSegmentation straightenChains(const TriMesh& surface, const SurfaceTopology& topo,
  const CubeSegmentation& segmentation, int passes = 2);

/// The angles of the three patches at a cube corner, measured at the scale of a control-point
/// spacing: between the curves' chords to the points a fraction of their length away,
/// projected into the surface's tangent plane there. They sum to 360°, or 720° where the
/// chords run round in the wrong order (a folded corner).
struct CornerSectors
{
  std::array<int, 3> patch{};       // the patches around the corner, counter-clockwise
  std::array<double, 3> degrees{};  // their angles
  double widest() const { return std::max({ degrees[0], degrees[1], degrees[2] }); }
};

constexpr double kCornerChordFraction = 1.0 / 8; // about one element of the default grid

std::array<CornerSectors, 8> cornerSectors(const TriMesh& surface, const SurfaceTopology& topo,
  const CubeSegmentation& segmentation, double chordFraction = kCornerChordFraction);

/// Moves corners whose widest patch angle exceeds maxSectorDeg, or whose curves include one
/// shorter than 0.3 of the mean of its three parallel curves, along one of their curves (up
/// to a third of its length), re-tracing the other two as shortest paths, to where the layout
/// comes closest to even angles (least squared excess over 120°) and balanced curves, and the
/// labels still make six cube-like disks.
CubeSegmentation relocateCorners(const TriMesh& surface, const SurfaceTopology& topo,
  const CubeSegmentation& segmentation, double maxSectorDeg = 150);

} // namespace pillow
