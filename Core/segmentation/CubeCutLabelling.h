// A cube-like segmentation whose topology holds by construction (the fallback of
// segmentBoundary for bent, elongated or otherwise hard shapes). Along a principal axis d:
//   1. two polar caps grown from the extreme vertices by geodesic distance, each kept a
//      disk triangle by triangle (a triangle joins only along one edge with a new vertex, or
//      along two edges); the caps are the patches -d and +d and are vertex-disjoint,
//   2. the annulus between them is cut by four vertex-disjoint paths (minimum total length,
//      a min-cost flow) from four corners on the lower cap's boundary, chosen in the frame
//      directions, to the upper cap's boundary; disjoint paths across an annulus keep their
//      cyclic order, so the four pieces are disks meeting like the side faces of a cube.
// Every boundary runs along edges; the eight path ends are the corners.
#pragma once

#include "mesh/SurfaceTopology.h"
#include "segmentation/PrincipalFrame.h"

#include <vector>

namespace pillow
{

/// Patch id 0..5 per triangle, axis d (0..2) of the frame as the polar axis; capScale scales
/// the caps' geodesic radius (1: about a cube face). Throws std::runtime_error if the four
/// disjoint paths do not exist (caps too close).
std::vector<int> cubeCutLabels(const TriMesh& surface, const SurfaceTopology& topo,
  const PrincipalFrame& frame, int axis, double capScale);

} // namespace pillow
