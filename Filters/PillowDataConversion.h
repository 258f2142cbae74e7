// How B-spline solids travel through a VTK pipeline.
//  - One solid: its control net as a vtkStructuredGrid (point (i,j,k) = control point, i fastest)
//    with field data "Degrees" (3 ints), "KnotsU", "KnotsV", "KnotsW" (doubles), "PatchId".
//  - A set of solids: a vtkMultiBlockDataSet of such grids, blocks named "Patch <n>".
//  - For display: the exact Bézier-hexahedron vtkUnstructuredGrid (VTK_BEZIER_HEXAHEDRON,
//    cell data "HigherOrderDegrees" and "PatchId", optionally point data "ScaledJacobian"),
//    and the knot lines (element edges) as vtkPolyData lines.
#pragma once

#include "analysis/BoundaryDistance.h"
#include "analysis/FitMetrics.h"
#include "spline/MultiPatch.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkDataObject;
class vtkMultiBlockDataSet;
class vtkPolyData;
class vtkStructuredGrid;
class vtkUnstructuredGrid;

namespace pillow
{
namespace vtk
{

vtkSmartPointer<vtkStructuredGrid> toControlNet(const BSplineSolid& h, int patchId);

/// Reads a control net back; false (and a reason in error) when the grid lacks the arrays,
/// they do not match its dimensions, a degree is below 1 or a coordinate is not finite.
bool fromControlNet(vtkStructuredGrid* grid, BSplineSolid& h, std::string& error);

vtkSmartPointer<vtkMultiBlockDataSet> toMultiBlock(const std::vector<BSplineSolid>& patches);

/// Every control net found in a composite (depth-first) or a single structured grid.
bool fromDataObject(vtkDataObject* data, std::vector<BSplineSolid>& patches, std::string& error);

/// The solids as exact Bézier hexahedra, one cell per Bézier element, with cell data PatchId.
/// Every cell has its own points (none shared), so per-node values may jump between cells.
vtkSmartPointer<vtkUnstructuredGrid> toBezierHexahedra(const std::vector<BSplineSolid>& patches);

/// The knot lines of the solids (Core/KnotLines.h), one polyline cell per element edge through
/// pointsPerEdge points (consecutive edges of a knot line share their end point). Cell data:
/// PatchId, Direction (0, 1, 2: u, v, w) and BezierCells, the ids of the up to four cells of
/// toBezierHexahedra(patches) that have the edge (-1 for none): a cut-away that removes whole
/// cells keeps the edges of the cells it keeps.
vtkSmartPointer<vtkPolyData> toKnotLines(const std::vector<BSplineSolid>& patches, int pointsPerEdge);

/// Adds point data "ScaledJacobian" (and makes it the active scalars) to a Bézier-hexahedron
/// grid: at every node, the scaled Jacobian of its cell's map at the node's parametric
/// location (a/p0, b/p1, c/p2). The cell's own polynomial is used, so values are exact also on
/// C0 element boundaries. Points shared by several cells keep the value of the last cell;
/// points of other cells (or of cells without HigherOrderDegrees) get 0.
void addScaledJacobian(vtkUnstructuredGrid* bezierHexahedra);

/// The grid with coincident points merged (relative tolerance 1e-9 of its bounds), so that
/// neighbouring Bézier cells share their nodes and a surface filter finds the outer boundary
/// only; point data ScaledJacobian (addScaledJacobian) becomes the least of the merged points'
/// values (it jumps across patch interfaces), the other point data comes from one of them.
vtkSmartPointer<vtkUnstructuredGrid> mergeSharedNodes(vtkUnstructuredGrid* bezierHexahedra);

/// The fit filters' boundary-distance field data on d: BoundaryDistanceMeshToSolid,
/// BoundaryDistanceSolidToMesh, BoundaryDistanceSolidToMeshRMS (over the input's diagonal),
/// BoundaryDistanceMeshToSolidAt and BoundaryDistanceSolidToMeshAt (3 components: where each
/// side's max is reached) and BoundaryDistanceSeconds.
void addBoundaryDistance(vtkDataObject* d, const TwoSidedDistance& distance, double seconds);

/// The fit filters' measures of their solids on d: Degree, FittingErrorRMS, FittingErrorMax,
/// G1KinkMean, G1KinkMax and the boundary distance (addBoundaryDistance).
void addFitMeasures(vtkDataObject* d, int degree, const FitError& fit, const KinkStats& kinks,
  const TwoSidedDistance& distance, double distanceSeconds);

} // namespace vtk
} // namespace pillow
