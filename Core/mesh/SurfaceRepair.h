// From a triangle surface as files give it (.stl soups, .obj texture seams, small
// self-intersections of scanned models) to a closed, manifold, outward-oriented, genus-0,
// self-intersection-free surface a mesher accepts — or one line saying why not.
//
//   TriMesh clean;
//   ValidationResult r = repairSurface(input, clean);   // r.notes: what was repaired
//   ValidationResult r = validateSurface(input);        // the same checks, repairing nothing
#pragma once

#include "mesh/MeshValidation.h"

namespace pillow
{

/// When repairSurface relaxes the surface tangentially (TangentialRelaxation.h).
enum class SurfaceRelaxation
{
  never,
  whereNeedles, // more than needleShare of the triangles have a shape below needleShape
  always
};

struct SurfaceRepairOptions
{
  /// Vertices closer than mergeTolerance * (bounding-box diagonal) are one vertex.
  double mergeTolerance = 1e-9;
  /// Edges shorter than this share of the mean edge length are collapsed (ShortEdgeCollapse.h;
  /// 0: kept). Scanned and modelled surfaces have hardly any such edges; marching-cubes
  /// surfaces have them by the hundred. Not the default: the collapse mends some cube maps but
  /// others fail with it, for a reason not found (MEASUREMENTS.md, short-edge-share).
  double shortEdgeShare = 0;
  /// Tangential relaxation after the collapse. Marching-cubes surfaces have 2 to 11 % of their
  /// triangles below shape 0.05 (triangleShape), scanned and modelled surfaces a small fraction
  /// of one percent, so by default only the former are relaxed and the others stay as given
  /// (MEASUREMENTS.md, surface-relaxation).
  SurfaceRelaxation relaxation = SurfaceRelaxation::whereNeedles;
  double needleShape = 0.05;
  double needleShare = 0.01;
  /// false: report the first defect instead of repairing it (validateSurface).
  bool repair = true;
  /// Rounds of local smoothing against self-intersections; round r smooths the vertices of
  /// the crossing triangles and their r-ring.
  int maxSmoothingRounds = 8;
  /// Jacobi steps of the uniform Laplacian (step 1/2) per round.
  int smoothingSteps = 4;
};

/// In order: empty, index range, non-finite coordinates (used vertices), merge of duplicated
/// vertices, removal of triangles with a repeated vertex and of duplicated triangles, zero-area
/// triangles (refused), unused vertices dropped, consistent orientation, closed + manifold +
/// one component + genus 0 (validateClosedSurface), outward orientation (enclosed volume > 0),
/// short edges collapsed, tangential relaxation, self-intersections repaired by local
/// Laplacian smoothing. Messages name input vertex and triangle ids. `out` is meaningful only
/// when the result is ok; then keptTriangles (when given) gets per triangle of `out` its row
/// in `in`.
ValidationResult repairSurface(const TriMesh& in, TriMesh& out, const SurfaceRepairOptions& options = {},
  std::vector<int>* keptTriangles = nullptr);

/// The checks of repairSurface without repairs: ok only for a surface ready to mesh.
ValidationResult validateSurface(const TriMesh& surface);

/// Volume enclosed by a closed oriented surface (divergence theorem; > 0 when outward).
double enclosedVolume(const TriMesh& surface);

} // namespace pillow
