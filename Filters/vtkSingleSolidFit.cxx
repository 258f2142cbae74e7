#include "vtkSingleSolidFit.h"

#include "PillowDataConversion.h"
#include "PillowMeshConversion.h"

#include "analysis/BoundaryDistance.h"
#include "analysis/FitMetrics.h"
#include "fitting/LeastSquaresFit.h"
#include "fitting/PillowFitting.h"
#include "PillowUpstream.h"

#include <vtkCompositeDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkSingleSolidFit);

vtkSingleSolidFit::vtkSingleSolidFit()
{
  pillow::vtk::markEmptyOutputs(this);
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  const pillow::PillowFitOptions o;
  for (int d = 0; d < 4; ++d)
    this->Grid[d] = o.grid[d];
  this->Degree = o.degree;
}

int vtkSingleSolidFit::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkSingleSolidFit::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (pillow::vtk::passEmptyInput(this, inputVector, outputVector))
    return 1; // the stage above failed and said why
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector);
  vtkDataArray* cube = input ? input->GetPointData()->GetArray("CubeCoords") : nullptr;
  if (!cube || cube->GetNumberOfComponents() != 3 || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("single: input needs point data CubeCoords (3 components), e.g. PillowPartition's second output");
    return 1;
  }
  const auto start = std::chrono::steady_clock::now();
  const vtkIdType n = input->GetNumberOfPoints();
  Eigen::MatrixX3d params(n, 3);
  for (vtkIdType i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c)
      params(i, c) = std::clamp(cube->GetComponent(i, c), 0.0, 1.0);
  std::array<int, 4> grid{ this->Grid[0], this->Grid[1], this->Grid[2], this->Grid[3] };
  if (std::all_of(grid.begin(), grid.end(), [](int g) { return g == 0; }))
    grid = pillow::defaultPillowGrid(n, this->Degree);
  const std::array<int, 3> sizes = pillow::singleSolidSizes(grid);
  try
  {
    const std::array<pillow::KnotVector, 3> basis = { pillow::KnotVector::uniformClamped(this->Degree, sizes[0]),
      pillow::KnotVector::uniformClamped(this->Degree, sizes[1]),
      pillow::KnotVector::uniformClamped(this->Degree, sizes[2]) };
    pillow::RunSize size;
    size.grid = grid;
    size.degree = this->Degree;
    size.blocks = 1;
    pillow::vtk::checkRunMemory(input, size);
    // The tets for the boundary distance, their vertices the points to fit.
    pillow::TetMesh mesh;
    std::string error;
    if (!pillow::vtk::fromDataSet(input, mesh, error))
      throw std::runtime_error(error);
    const Eigen::MatrixX3d& points = mesh.vertices;
    this->UpdateProgress(0.1);
    const pillow::BSplineSolid solid = pillow::fitSolidLeastSquares(basis, params, points);
    this->UpdateProgress(0.9);
    const pillow::FitError fe = pillow::singleFittingError(solid, points, params);
    const auto distanceStart = std::chrono::steady_clock::now();
    const pillow::TwoSidedDistance boundary =
      pillow::singleBoundaryDistance(pillow::computeTopology({ solid }), mesh, params);
    const double distanceSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - distanceStart).count();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    auto solids = pillow::vtk::toMultiBlock({ solid });
    auto addDouble = [&](const char* name, double v) {
      vtkNew<vtkDoubleArray> a;
      a->SetName(name);
      a->InsertNextValue(v);
      solids->GetFieldData()->AddArray(a);
    };
    addDouble("FittingErrorRMS", fe.rmsRel);
    addDouble("FittingErrorMax", fe.maxRel);
    addDouble("G1KinkMean", 0.0);
    addDouble("G1KinkMax", 0.0);
    pillow::vtk::addBoundaryDistance(solids, boundary, distanceSeconds);
    addDouble("Degree", this->Degree);
    vtkNew<vtkIntArray> g;
    g->SetName("Grid");
    g->SetNumberOfComponents(4);
    g->InsertNextTypedTuple(grid.data());
    solids->GetFieldData()->AddArray(g);
    vtkNew<vtkStringArray> stage;
    stage->SetName("StageSeconds");
    stage->InsertNextValue("{\"single\": " + std::to_string(seconds) + "}");
    solids->GetFieldData()->AddArray(stage);
    output->SetNumberOfBlocks(1);
    output->SetBlock(0, solids);
    output->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "Solids");
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro("single: " << e.what());
  }
  return 1;
}

void vtkSingleSolidFit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Grid: " << this->Grid[0] << "," << this->Grid[1] << "," << this->Grid[2] << ","
     << this->Grid[3] << "\n";
  os << indent << "Degree: " << this->Degree << "\n";
}
