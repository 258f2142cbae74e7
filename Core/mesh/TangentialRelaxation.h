// Tangential relaxation of a triangle surface: each vertex in turn moves towards the
// area-weighted centroid of its triangles within its tangent plane, and then onto the nearest
// point of the input surface, so the triangles get even while the surface keeps its geometry
// and topology. Why: marching cubes leaves needles (a vertex almost on an edge or another
// vertex, shape 1e-4), TetGen keeps the surface's triangles as the boundary, and the tets
// on them are too thin for the cube map: it stays tangled, where the relaxed surface's maps
// untangle in seconds (MEASUREMENTS.md, surface-relaxation). Collapsing the short edges
// (ShortEdgeCollapse.h) also mends the needles, but it takes TetGen's inner points away and
// some cube maps fail with it.
//
//   TangentialRelaxationReport r = relaxTangentially(surface);   // surface.vertices in place
#pragma once

#include "mesh/TetMesh.h"

namespace pillow
{

struct TangentialRelaxationOptions
{
  /// Gauss–Seidel sweeps over the vertices.
  int sweeps = 10;
  /// Share of the way to the tangential centroid a vertex moves per sweep.
  double step = 0.5;
};

struct TangentialRelaxationReport
{
  int movedVertices = 0;     // vertices whose position changed
  double minShapeBefore = 0; // min triangle shape (triangleShape) before and after
  double minShapeAfter = 0;
  double maxMove = 0;        // largest distance a vertex slid from its input position
};

/// Shape quality of triangle (a, b, c): 4√3 area / (sum of squared edge lengths); 1 for the
/// equilateral triangle, 0 for a flat one.
double triangleShape(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Share of the triangles of the surface whose shape is below `below`.
double poorTriangleShare(const TriMesh& surface, double below);

/// surface: closed, manifold, consistently oriented. A move is kept only if it does not lower
/// the worst shape among the vertex's triangles and turns none of them against the normal of
/// a corner it faced; vertices stay on the input surface (the nearest point of
/// the input triangles round the one the vertex was last found in).
TangentialRelaxationReport relaxTangentially(TriMesh& surface, const TangentialRelaxationOptions& options = {});

} // namespace pillow
