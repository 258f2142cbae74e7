// The boundary of a genus-0 solid split into six disk-like patches meeting like the faces of a
// cube (paper §2, Fig. 3(a)). Patch p is the cube face of axis p/2 on side p%2
// (0:-X 1:+X 2:-Y 3:+Y 4:-Z 5:+Z), the same numbering as the frustum blocks p+1 of
// PillowLayout.h. Cube corner c = i + 2j + 4k is the point (i, j, k) of [0,1]^3.
// Cube edge e joins two corners that differ in one coordinate; edges are listed as in
// cubeEdgeCorners().
#pragma once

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

/// Display name of patch p: "-X", "+X", "-Y", "+Y", "-Z", "+Z".
std::string patchName(int p);

} // namespace pillow
