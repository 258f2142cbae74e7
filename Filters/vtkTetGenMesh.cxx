#include "vtkTetGenMesh.h"

#include "mesh/MeshValidation.h"
#include "mesh/SurfaceRepair.h"
#include "mesh/TriangleLabels.h"
#include "PillowMeshConversion.h"
#include "PillowTetGen.h"
#include "PillowUpstream.h"

#include <vtkAlgorithm.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <numeric>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkTetGenMesh);

vtkTetGenMesh::vtkTetGenMesh()
{
  pillow::vtk::markEmptyOutputs(this);
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  const pillow::TetGenOptions tetgen;
  this->MaxRadiusEdgeRatio = tetgen.maxRadiusEdgeRatio;
  this->MinDihedralAngle = tetgen.minDihedralAngle;
  this->MaxVolume = tetgen.maxVolume;
  const pillow::SurfaceRepairOptions repair;
  this->ShortEdgeShare = repair.shortEdgeShare;
  this->SurfaceRelaxation = static_cast<int>(repair.relaxation);
  this->Repair = repair.repair;
}

int vtkTetGenMesh::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 0)
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  else
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkTetGenMesh::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkTetGenMesh::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (pillow::vtk::passEmptyInput(this, inputVector, outputVector))
    return 1; // the stage above failed and said why
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkPolyData* patches = vtkPolyData::GetData(inputVector[1]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* boundaryOut = vtkPolyData::GetData(outputVector, 1);
  output->Initialize();
  boundaryOut->Initialize();
  std::string error;
  pillow::ValidationResult check;
  std::string meshed; // TetGen's switches and counts
  vtkSmartPointer<vtkUnstructuredGrid> result;

  if (auto* poly = vtkPolyData::SafeDownCast(input))
  {
    if (this->MaxRadiusEdgeRatio > 0 && this->MaxRadiusEdgeRatio < 1)
    {
      vtkErrorMacro(<< "MaxRadiusEdgeRatio " << this->MaxRadiusEdgeRatio
                    << " is out of range (0 = off, or 1 to 10)");
      return 1;
    }
    pillow::TriMesh surface, clean;
    if (!pillow::vtk::fromPolyData(poly, surface, error))
    {
      vtkErrorMacro(<< error);
      return 1;
    }
    // Patch labels of the input's triangles, carried through the repairs to the surface meshed.
    std::vector<int> labels;
    if (patches)
    {
      pillow::TriMesh labelled;
      std::vector<int> ids;
      if (!pillow::vtk::patchIdsFromPolyData(patches, labelled, ids, error))
      {
        vtkErrorMacro(<< error);
        return 1;
      }
      pillow::CarriedLabels carried = pillow::labelsByVertexPositions(labelled, ids, surface);
      if (!carried.oneToOne)
      {
        vtkErrorMacro(<< "patch surface does not match the input surface (" << carried.matched << " of "
                      << surface.triangles.rows() << " triangles found at the same points)");
        return 1;
      }
      labels = std::move(carried.labels);
    }
    this->UpdateProgress(0.05);
    std::vector<int> kept;
    if (this->Repair)
    {
      pillow::SurfaceRepairOptions repair;
      repair.shortEdgeShare = this->ShortEdgeShare;
      repair.relaxation = static_cast<pillow::SurfaceRelaxation>(this->SurfaceRelaxation);
      check = pillow::repairSurface(surface, clean, repair, &kept);
    }
    else
    {
      check = pillow::validateSurface(surface);
      clean = surface;
      kept.resize(static_cast<size_t>(surface.triangles.rows()));
      std::iota(kept.begin(), kept.end(), 0);
    }
    if (!check.ok)
    {
      vtkErrorMacro(<< check.message);
      return 1;
    }
    this->UpdateProgress(0.2);
    pillow::TetGenOptions options;
    options.maxRadiusEdgeRatio = this->MaxRadiusEdgeRatio;
    options.minDihedralAngle = this->MinDihedralAngle;
    options.maxVolume = this->MaxVolume;
    pillow::TetMesh mesh;
    if (!pillow::tetrahedralizeSurface(clean, options, mesh, error))
    {
      vtkErrorMacro(<< error);
      return 1;
    }
    this->UpdateProgress(0.9);
    const pillow::ValidationResult tets = pillow::validateTetMesh(mesh);
    if (!tets.ok)
    {
      vtkErrorMacro(<< "TetGen's mesh is not valid: " << tets.message);
      return 1;
    }
    meshed = "TetGen (" + pillow::tetgenSwitches(options, clean) + "): " +
      std::to_string(mesh.tets.rows()) + " tets, " + std::to_string(mesh.vertices.rows()) +
      " vertices";
    result = pillow::vtk::toUnstructuredGrid(mesh);
    // TetGen keeps the surface as the boundary (no Steiner points on it), so these are the
    // mesh's boundary triangles at the mesh's points: PillowPartition's Patches match them.
    boundaryOut->ShallowCopy(pillow::vtk::toPolyData(clean));
    if (patches)
    {
      vtkNew<vtkIntArray> ids;
      ids->SetName("PatchId");
      for (int k : kept)
        ids->InsertNextValue(labels[k]);
      boundaryOut->GetCellData()->AddArray(ids);
    }
  }
  else
  {
    pillow::TetMesh in, mesh;
    std::vector<int> kept;
    if (!pillow::vtk::fromDataSet(vtkDataSet::SafeDownCast(input), in, error))
    {
      vtkErrorMacro(<< error);
      return 1;
    }
    check = pillow::prepareTetMesh(in, mesh, kept);
    if (!check.ok)
    {
      vtkErrorMacro(<< check.message);
      return 1;
    }
    result = pillow::vtk::toUnstructuredGrid(mesh);
    vtkPointData* from = vtkDataSet::SafeDownCast(input)->GetPointData();
    result->GetPointData()->CopyAllocate(from, static_cast<vtkIdType>(kept.size()));
    for (size_t i = 0; i < kept.size(); ++i)
      result->GetPointData()->CopyData(from, kept[i], static_cast<vtkIdType>(i));
  }

  output->ShallowCopy(result);
  vtkNew<vtkStringArray> notes;
  notes->SetName("InputNotes");
  for (const std::string& note : check.notes)
  {
    notes->InsertNextValue(note);
    vtkOutputWindowDisplayText(("TetGenMesh: " + note + "\n").c_str());
  }
  // What TetGen made is routine (a caller prints its counts): logged at trace level only. The
  // repairs above changed the input, so they are shown.
  if (!meshed.empty())
  {
    notes->InsertNextValue(meshed);
    vtkLogF(TRACE, "TetGenMesh: %s", meshed.c_str());
  }
  output->GetFieldData()->AddArray(notes);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkTetGenMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaxRadiusEdgeRatio: " << this->MaxRadiusEdgeRatio << "\n";
  os << indent << "MinDihedralAngle: " << this->MinDihedralAngle << "\n";
  os << indent << "MaxVolume: " << this->MaxVolume << "\n";
  os << indent << "ShortEdgeShare: " << this->ShortEdgeShare << "\n";
  os << indent << "SurfaceRelaxation: " << this->SurfaceRelaxation << "\n";
  os << indent << "Repair: " << this->Repair << "\n";
}
