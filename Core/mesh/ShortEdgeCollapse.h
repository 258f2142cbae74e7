// Near-degenerate needles of a triangle surface (two vertices almost at one point, as marching
// cubes leaves where the surface passes close to a grid node) become tets many orders of
// magnitude smaller than a typical one once meshed, which no cube map keeps positive in double
// precision: they are the last tets left inverted (MEASUREMENTS.md, short-edge-share).
// Collapsing those edges before meshing removes them.
#pragma once

#include "mesh/TetMesh.h"

#include <vector>

namespace pillow
{

/// Collapses the edges of a closed, manifold, oriented surface shorter than minLength, each
/// to its midpoint, shortest first, where the collapse keeps the surface a manifold of the
/// same topology (link condition, no vertex left with fewer than three neighbours) and turns
/// no surrounding triangle by more than 60°. Returns the number of collapses; keptTriangles
/// (when given) gets the surviving triangles' rows in the input, in order.
int collapseShortEdges(TriMesh& surface, double minLength, std::vector<int>* keptTriangles = nullptr);

} // namespace pillow
