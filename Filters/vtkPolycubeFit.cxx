#include "vtkPolycubeFit.h"

#include "PillowDataConversion.h"
#include "PillowMeshConversion.h"
#include "PillowPartitionData.h"

#include "analysis/BoundaryDistance.h"
#include "analysis/FitMetrics.h"
#include "fitting/PolycubeChain.h"
#include "mesh/BoundarySurface.h"
#include "PillowUpstream.h"

#include <vtkCompositeDataSet.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <chrono>
#include <sstream>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkPolycubeFit);

namespace
{
void addString(vtkDataObject* d, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  d->GetFieldData()->AddArray(a);
}

// The layout as the report's `layout` object.
std::string layoutJson(const pillow::PolycubeChainRun& run, int interfaces)
{
  std::ostringstream j;
  j << "{\"kind\": \"polycube\", \"blocks\": " << run.layout.layout.numBlocks() << ", \"interfaces\": " << interfaces
    << ", \"charts\": " << run.polycube.boundary.squareLabel.size() << ", \"cells\": [";
  for (size_t c = 0; c < run.polycube.cells.size(); ++c)
  {
    const auto& cell = run.polycube.cells[c];
    j << (c ? ", " : "") << "[" << cell[0] << ", " << cell[1] << ", " << cell[2] << "]";
  }
  j << "], \"why\": \"";
  if (run.deformation.vertices.rows() == 0) // no deformation: the labels were given
    j << "a polycube labelling was given";
  else
    j << "found from the shape: the solid deformed towards a polycube in " << run.deformation.iterations
      << " steps (normal deviation " << run.deformation.normalDeviation << "), its boundary labelled by the deformed normals";
  j << "\"}";
  return j.str();
}
} // namespace

vtkPolycubeFit::vtkPolycubeFit()
{
  pillow::vtk::markEmptyOutputs(this);
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
  const pillow::PillowFitOptions o;
  for (int d = 0; d < 4; ++d)
    this->Grid[d] = o.grid[d];
  this->Degree = o.degree;
  this->MaxIterations = o.maxIterations;
  this->Until = static_cast<int>(pillow::PolycubeChainOptions{}.until);
}

int vtkPolycubeFit::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  if (port == 1)
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1); // none: the polycube found from the shape
  return 1;
}

int vtkPolycubeFit::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (pillow::vtk::passEmptyInput(this, inputVector, outputVector))
    return 1; // the stage above failed and said why
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkPolyData* labels = vtkPolyData::GetData(inputVector[1]);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector);
  try
  {
    // 1. The tet mesh and the direction of each of its boundary triangles where given, the
    // memory the run needs checked first (the polycube's blocks unknown yet: as the pillow's seven).
    pillow::RunSize size;
    for (int d = 0; d < 4; ++d)
      size.grid[d] = this->Grid[d];
    size.degree = this->Degree;
    pillow::vtk::checkRunMemory(input, size);
    pillow::TetMesh mesh;
    std::string error;
    if (!input || !pillow::vtk::fromDataSet(input, mesh, error) || mesh.tets.rows() == 0)
      throw std::runtime_error(error.empty() ? "input 0 holds no tetrahedra" : error);
    const pillow::TetBoundary boundary = pillow::boundaryOfTetMesh(mesh);
    const std::vector<int> directions =
      labels ? pillow::vtk::boundaryLabelsFromSurface(labels, boundary) : std::vector<int>{}; // none: found

    // 2. The chain (Core's recipe).
    pillow::PolycubeChainOptions options;
    options.fit.degree = this->Degree;
    options.fit.maxIterations = this->MaxIterations;
    options.until = static_cast<pillow::PolycubeStage>(this->Until);
    options.fit.progress = [this](double f) { this->UpdateProgress(0.1 + 0.85 * f); }; // after the map
    for (int d = 0; d < 4; ++d)
      options.fit.grid[d] = this->Grid[d];
    this->UpdateProgress(0.05);
    const pillow::PolycubeChainRun run = pillow::runPolycubeChain(mesh, directions, options);

    // 3. Measures of the result and the output blocks.
    const pillow::FitError fe = pillow::layoutFittingError(run.fit.solids, run.partition);
    const pillow::MultiPatch topology = pillow::computeTopology(run.fit.solids);
    const pillow::KinkStats kinks = pillow::g1Kinks(topology);
    const auto distanceStart = std::chrono::steady_clock::now();
    const pillow::TwoSidedDistance distance = pillow::twoSidedBoundaryDistance(
      topology, boundary.surface, pillow::distancesToBoundary(topology, boundary.surface.vertices));
    const double distanceSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - distanceStart).count();

    auto solids = pillow::vtk::toMultiBlock(run.fit.solids);
    std::ostringstream seconds;
    seconds << "{";
    for (size_t i = 0; i < run.stageSeconds.size(); ++i)
      seconds << (i ? ", " : "") << "\"" << run.stageSeconds[i].first << "\": " << run.stageSeconds[i].second;
    seconds << "}";
    addString(solids, "Stage", run.stageSeconds.back().first); // the last stage run
    addString(solids, "StageSeconds", seconds.str());
    addString(solids, "Log", run.fit.log);
    addString(solids, "Layout", layoutJson(run, static_cast<int>(topology.interfaces.size())));
    const std::vector<int>& classGrid = run.topology.grid; // control points per direction class
    vtkNew<vtkIntArray> grid;
    grid->SetName("Grid");
    grid->SetNumberOfComponents(4);
    const int layerClass = run.layout.layout.axisClass[run.layout.cores][2];
    const int coreClass = run.layout.layout.axisClass[0][0];
    grid->InsertNextTuple4(classGrid[coreClass], classGrid[coreClass], classGrid[coreClass], classGrid[layerClass]);
    solids->GetFieldData()->AddArray(grid);
    pillow::vtk::addFitMeasures(solids, this->Degree, fe, kinks, distance, distanceSeconds);

    output->SetNumberOfBlocks(2);
    output->SetBlock(0, solids);
    output->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "Solids");
    output->SetBlock(1, pillow::vtk::partitionToVTK(run.partition));
    output->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "Partition");
    this->UpdateProgress(1.0);
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro("polycube: " << e.what());
  }
  return 1;
}

void vtkPolycubeFit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Grid: " << this->Grid[0] << "," << this->Grid[1] << "," << this->Grid[2] << ","
     << this->Grid[3] << "\n";
  os << indent << "Degree: " << this->Degree << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "Until: " << this->Until << "\n";
}
