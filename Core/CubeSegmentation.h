// The boundary of a genus-0 solid split into six disk-like patches meeting like the faces of a
// cube (paper §2, Fig. 3(a)). Patch p is the cube face of axis p/2 on side p%2
// (0:-X 1:+X 2:-Y 3:+Y 4:-Z 5:+Z), the same numbering as the frustum blocks p+1 of
// PillowLayout.h. Cube corner c = i + 2j + 4k is the point (i, j, k) of [0,1]^3.
// Cube edge e joins two corners that differ in one coordinate; edges are listed as in
// cubeEdgeCorners().
#pragma once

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
};

/// The 12 cube edges as (corner a, corner b) with a < b, in a fixed order.
std::array<std::array<int, 2>, 12> cubeEdgeCorners();

/// Automatic segmentation of a closed, outward-oriented, genus-0 triangle surface
/// (polycube-like labelling into ±X, ±Y, ±Z in the principal-axis frame, cleaned so each
/// patch is a disk with four boundary curves and 8 valence-3 corners, orientation as the cube's).
/// Throws std::runtime_error with a one-line message if it cannot.
CubeSegmentation segmentBoundary(const TriMesh& surface);

/// Checks user labels (PatchId 0..5 per triangle): six disks meeting like the faces of a cube,
/// in a right-handed arrangement; returns the corners and edge chains, or throws
/// std::runtime_error naming the problem (e.g. "patch 3 has 2 components").
CubeSegmentation segmentationFromLabels(const TriMesh& surface, const std::vector<int>& labels);

} // namespace pillow
