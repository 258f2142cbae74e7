// Straightening of the patch-boundary curves of a cube segmentation (beyond the paper). A
// labelling cleaned from normals, or cut along a smooth cap loop, leaves curves that wander
// and corners where two curves leave side by side or straight on (a patch corner angle of
// 180° or more): no B-spline solid of the pillow layout is valid there. Each of the 12 edge
// chains is replaced by the shortest edge path between its corners through the inside of its
// two patches, which are relabelled on either side; a change is kept only if the labels still
// make six cube-like disks.
//
//   CubeSegmentation s = straightenChains(surface, topo, segmentation);
#pragma once

#include "CubeSegmentation.h"
#include "SurfaceTopology.h"

namespace pillow
{

/// segmentation: a valid segmentation of surface (segmentationFromLabels accepts it); passes:
/// sweeps over the 12 chains. Returns the straightened segmentation (method unchanged).
CubeSegmentation straightenChains(const TriMesh& surface, const SurfaceTopology& topo,
  const CubeSegmentation& segmentation, int passes = 2);

} // namespace pillow
