// The unit cube as a lattice of n×n×n cubes, each split into 6 tets along its main diagonal
// (Kuhn/Freudenthal: the monotone lattice paths from its corner 0 to its corner 7), every tet
// positively oriented, the whole conforming.
#pragma once

#include "mesh/TetMesh.h"

namespace pillow
{

/// Vertex i + (n+1)(j + (n+1)k) at (i, j, k)/n.
TetMesh cubeLatticeTetMesh(int n);

} // namespace pillow
