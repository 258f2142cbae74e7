// The polycube-like labelling of a closed surface (paper §2 input, automatic): every triangle
// gets the cube face ±X, ±Y, ±Z (patch ids of CubeSegmentation.h) its normal points to most
// in the principal frame, smoothed and cleaned (islands merged, opposite faces pulled apart).
// The result is not guaranteed to be six cube-like disks: segmentBoundary checks it and falls
// back to the cut-graph construction (CubeCutLabelling.h) when it is not.
#pragma once

#include "mesh/SurfaceTopology.h"
#include "segmentation/PrincipalFrame.h"

#include <vector>

namespace pillow
{

struct PolycubeLabelOptions
{
  int normalSmoothing = 2;  // passes of area-weighted averaging of each normal with its neighbours'
  double smoothness = 0.5;  // weight of patch-boundary length (per mean edge length) against
                            // the normal deviation, in the iterated relabelling
  double relabelMargin = 0.3; // the relabelling may give a triangle only patches whose normal
                              // affinity is within this of its best one (keeps clear faces)
};

/// The attempts segmentBoundary makes, from the plain labelling to strongly smoothed ones.
std::vector<PolycubeLabelOptions> polycubeAttempts();

/// Patch id 0..5 per triangle (labels may still fail segmentationFromLabels).
std::vector<int> polycubeLabels(const TriMesh& surface, const SurfaceTopology& topo,
  const PrincipalFrame& frame, const PolycubeLabelOptions& options);

} // namespace pillow
