// Meshes between VTK and the core (Core/TetMesh.h):
//   vtkPolyData (polygons)          <-> pillow::TriMesh   (polygons fan-triangulated)
//   vtkDataSet of VTK_TETRA cells   <-> pillow::TetMesh
// Point data is not converted; vertex i of the core mesh is point i of the VTK data set.
#pragma once

#include "fitting/RunMemory.h"
#include "mesh/BoundarySurface.h"
#include "mesh/TetMesh.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkDataSet;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace pillow
{
namespace vtk
{

/// The polygons of `poly` as triangles (n-gons split into n-2 triangles around their first
/// point; strips, lines and vertices ignored). false and a reason when there are none.
bool fromPolyData(vtkPolyData* poly, TriMesh& mesh, std::string& error);

/// The tets of a data set; false and a reason (naming the first other cell type) when it has
/// cells that are not tetrahedra. An empty data set converts to an empty mesh.
bool fromDataSet(vtkDataSet* data, TetMesh& mesh, std::string& error);

/// Throws std::runtime_error with Core's one line (fitting/RunMemory.h) where a run of `size`
/// on `data` (its points and cells put in) needs more memory than this machine has: the
/// filters call it before any work.
void checkRunMemory(vtkDataSet* data, RunSize size);

/// The triangles of a patch surface and their cell array PatchId (one component, one value
/// per cell, so every cell must be a triangle); false and a reason prefixed "patch surface: ".
bool patchIdsFromPolyData(vtkPolyData* poly, TriMesh& mesh, std::vector<int>& patchIds, std::string& error);

/// PatchId of the boundary triangles of `boundary` from a labelled surface whose points are the
/// boundary's points (matched by exact coordinates, as a surface written by PillowPartition's
/// output 2 is). Throws std::runtime_error with a one-line reason where they do not match.
std::vector<int> boundaryLabelsFromSurface(vtkPolyData* poly, const TetBoundary& boundary);

vtkSmartPointer<vtkUnstructuredGrid> toUnstructuredGrid(const TetMesh& mesh);

vtkSmartPointer<vtkPolyData> toPolyData(const TriMesh& mesh);

} // namespace vtk
} // namespace pillow
