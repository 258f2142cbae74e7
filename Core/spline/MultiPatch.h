// A set of B-spline solids with their conforming interfaces and outer boundary sides,
// in G+Smo's convention (sides: west=1 u=0, east=2 u=1, south=3 v=0, north=4 v=1,
// front=5 w=0, back=6 w=1; patches numbered from 0).
#pragma once

#include "spline/BSpline.h"

#include <vector>

namespace pillow
{

struct PatchSide
{
  int patch = 0;
  int side = 0; // 1..6
  bool operator==(const PatchSide& o) const { return patch == o.patch && side == o.side; }
};

/// Two patch sides glued together. dirMap[d] is the direction of the second patch that
/// direction d of the first maps to (the normal direction maps to the normal one);
/// dirOrientation[d] is true when it runs the same way. (G+Smo's boundaryInterface.)
struct PatchInterface
{
  PatchSide first, second;
  std::array<int, 3> dirMap{ 0, 1, 2 };
  std::array<bool, 3> dirOrientation{ true, true, true };
};

struct MultiPatch
{
  std::vector<BSplineSolid> patches;
  std::vector<PatchInterface> interfaces;
  std::vector<PatchSide> boundaries;
};

/// Finds interfaces by matching the corner control points of patch sides (within tol times the
/// bounding-box diagonal); every unmatched side is an outer boundary side.
MultiPatch computeTopology(std::vector<BSplineSolid> patches, double tol = 1e-9);

} // namespace pillow
