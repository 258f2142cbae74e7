// A cube segmentation from given patch labels (paper §2): the check that six labelled patches
// are disks meeting like the faces of a cube, and the corners and patch-boundary curves it
// finds. Every segmentation the product makes or refines passes through it.
#pragma once

#include "mesh/SurfaceTopology.h"
#include "mesh/TetMesh.h"
#include "segmentation/CubeSegmentationTypes.h"

#include <vector>

namespace pillow
{

/// Checks user labels (PatchId 0..5 per triangle): six disks meeting like the faces of a cube,
/// in a right-handed arrangement; returns the corners and edge chains, or throws
/// std::runtime_error naming the problem (e.g. "patch 3 has 2 components").
CubeSegmentation segmentationFromLabels(const TriMesh& surface, const std::vector<int>& labels);
/// The same with the surface's topology already built (surfaceTopology).
CubeSegmentation segmentationFromLabels(const TriMesh& surface, const SurfaceTopology& topo,
  const std::vector<int>& labels);

} // namespace pillow
