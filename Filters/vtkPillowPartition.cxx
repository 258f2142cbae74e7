#include "vtkPillowPartition.h"

#include "mesh/BoundarySurface.h"
#include "mesh/MeshValidation.h"
#include "mesh/SurfaceTopology.h"
#include "partition/PartitionRecipe.h"
#include "PillowMeshConversion.h"
#include "PillowPartitionData.h"
#include "segmentation/ChainStraightening.h"
#include "PillowUpstream.h"

#include <vtkCellData.h>
#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkLogger.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkPillowPartition);

namespace
{
vtkSmartPointer<vtkDoubleArray> pointArray(const Eigen::MatrixX3d& x, const char* name)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (int c = 0; c < 3; ++c)
      a->SetTypedComponent(i, c, x(i, c));
  return a;
}

template <typename ArrayT, typename T>
void addField(vtkDataObject* data, const char* name, T value)
{
  vtkNew<ArrayT> a;
  a->SetName(name);
  a->InsertNextValue(value);
  data->GetFieldData()->AddArray(a);
}

} // namespace

vtkPillowPartition::vtkPillowPartition()
{
  pillow::vtk::markEmptyOutputs(this);
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  const pillow::PartitionOptions o;
  const pillow::VolumeParameterizationOptions& p = o.parameterization;
  this->SegmentationMethod = static_cast<int>(o.segmentationMethod);
  this->RelocateCorners = static_cast<int>(o.relocateCorners);
  this->ChooseSegmentation = o.chooseSegmentation;
  this->SplitConstrainedEdges = p.splitConstrainedEdges;
  this->SlideBoundary = p.slideBoundary;
  this->GlobalUntangle = p.foldoverFree;
  this->StretchRounds = p.stretchRounds;
  this->DistortionIterations = p.distortionIterations;
  this->DistortionAbove = p.distortionAbove;
  this->RefineRounds = p.refineRounds;
  this->MaxUntangleSweeps = p.untangle.maxSweeps;
  this->PersistentUntangle = p.persistentRetry;
  this->SnapToCutPlanes = static_cast<int>(o.snapping);
}

int vtkPillowPartition::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    // Any data set: fromDataSet names the first cell that is not a tet.
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkPillowPartition::FillOutputPortInformation(int port, vtkInformation* info)
{
  const char* types[3] = { "vtkMultiBlockDataSet", "vtkUnstructuredGrid", "vtkPolyData" };
  info->Set(vtkDataObject::DATA_TYPE_NAME(), types[port]);
  return 1;
}

pillow::PartitionOptions vtkPillowPartition::GetPartitionOptions() const
{
  pillow::PartitionOptions o;
  pillow::VolumeParameterizationOptions& p = o.parameterization;
  o.segmentationMethod = static_cast<pillow::SegmentationMethod>(this->SegmentationMethod);
  o.relocateCorners = static_cast<pillow::CornerRelocation>(this->RelocateCorners);
  o.chooseSegmentation = this->ChooseSegmentation;
  p.splitConstrainedEdges = this->SplitConstrainedEdges;
  p.slideBoundary = this->SlideBoundary;
  p.refineRounds = this->RefineRounds;
  p.foldoverFree = this->GlobalUntangle;
  p.untangle.maxSweeps = this->MaxUntangleSweeps;
  p.stretchRounds = this->StretchRounds;
  p.distortionIterations = this->DistortionIterations;
  p.distortionAbove = this->DistortionAbove;
  p.persistentRetry = this->PersistentUntangle;
  o.snapping = static_cast<pillow::CutSnapping>(this->SnapToCutPlanes);
  return o;
}

vtkSmartPointer<vtkMultiBlockDataSet> vtkPillowPartition::BlocksOf(
  const pillow::PartitionRun& run, const pillow::TetBoundary& boundary) const
{
  const pillow::ChosenParameterization& chosen = run.chosen;
  const pillow::VolumeParameterization& param = chosen.param;
  const pillow::PillowPartitionResult& partition = run.partition;
  vtkSmartPointer<vtkMultiBlockDataSet> blocks = pillow::vtk::partitionToVTK(partition);
  int folded = 0;
  for (const auto& b : partition.blocks)
    folded += b.foldedTets;
  addField<vtkIntArray>(blocks, "SplitEdges", param.splitEdges);
  addField<vtkIntArray>(blocks, "InvertedHarmonic", param.invertedHarmonic);
  addField<vtkIntArray>(blocks, "InvertedAfterUntangle", param.untangle.invertedAfter);
  addField<vtkIntArray>(blocks, "UntangleSweeps", param.untangle.sweeps);
  addField<vtkIntArray>(blocks, "UntangleRounds", param.untangleRounds);
  addField<vtkIntArray>(blocks, "RefinedEdges", param.refinedEdges);
  addField<vtkIntArray>(blocks, "SplitInnerFaces", param.splitInnerFaces);
  addField<vtkIntArray>(blocks, "SplitCapFaces", param.splitFaces);
  addField<vtkIntArray>(blocks, "GlobalUntangleRuns", param.foldoverFreeRuns);
  addField<vtkIntArray>(blocks, "SlidBoundaryVertices", param.untangle.slidVertices);
  addField<vtkIntArray>(blocks, "FoldedBlockTets", folded);
  addField<vtkDoubleArray>(blocks, "FaceStretchMeanValue", param.faceStretchMeanValue);
  addField<vtkDoubleArray>(blocks, "FaceStretch", param.faceStretch);
  addField<vtkIntArray>(blocks, "MeanValueFallback", param.meanValueFallback);
  addField<vtkDoubleArray>(blocks, "CrushedShareFirst", chosen.crushedFirst);
  addField<vtkDoubleArray>(blocks, "CrushedShare", param.crushedShare);
  addField<vtkDoubleArray>(blocks, "CrushedShareKept", param.crushedShareKept);
  addField<vtkIntArray>(blocks, "SegmentationCandidate", chosen.candidate);
  addField<vtkIntArray>(blocks, "SegmentationCandidates", chosen.candidates);
  addField<vtkStringArray>(blocks, "SegmentationMethod", chosen.segmentation.method);
  addField<vtkDoubleArray>(blocks, "MinVolumeRatioUntangled", param.minVolumeRatioBefore);
  addField<vtkDoubleArray>(blocks, "MinVolumeRatio", param.minVolumeRatio);
  addField<vtkIntArray>(blocks, "DistortionLowered", param.distortionLowered);
  addField<vtkIntArray>(blocks, "PersistentUntangle", param.persistentRetry);
  addField<vtkIntArray>(blocks, "SnappedCut", partition.snappedCut);
  addField<vtkIntArray>(blocks, "CornersRelocated", run.cornersRelocated);
  addField<vtkIntArray>(blocks, "SegmentationChosen", run.segmentationChosen);
  vtkNew<vtkDoubleArray> widest; // per cube corner, its widest patch angle at the grid scale
  widest->SetName("WidestCornerAngles");
  for (const pillow::CornerSectors& c :
    pillow::cornerSectors(boundary.surface, pillow::surfaceTopology(boundary.surface), chosen.segmentation))
    widest->InsertNextValue(c.widest());
  blocks->GetFieldData()->AddArray(widest);
  return blocks;
}

pillow::PartitionAcceptance vtkPillowPartition::GetAcceptance(const pillow::TetBoundary&)
{
  return {};
}

void vtkPillowPartition::DisplayNote(const pillow::PartitionNote& note)
{
  vtkOutputWindowDisplayText(("PillowPartition: " + note.text + "\n").c_str());
}

std::string vtkPillowPartition::FailureText(const std::vector<pillow::PartitionAttemptError>& errors)
{
  std::vector<std::string> messages;
  for (const pillow::PartitionAttemptError& e : errors)
    messages.push_back(e.message);
  return pillow::attemptsFailedMessage(messages); // vtkErrorMacro names the filter
}

int vtkPillowPartition::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (pillow::vtk::passEmptyInput(this, inputVector, outputVector))
    return 1; // the stage above failed and said why
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkPolyData* patches = vtkPolyData::GetData(inputVector[1], 0);
  vtkMultiBlockDataSet* blocks = vtkMultiBlockDataSet::GetData(outputVector, 0);
  vtkUnstructuredGrid* parameterized = vtkUnstructuredGrid::GetData(outputVector, 1);
  vtkPolyData* boundaryOut = vtkPolyData::GetData(outputVector, 2);

  // The stages' seconds: validation and output here, the recipe's (summed over its attempts)
  // in between.
  using Clock = std::chrono::steady_clock;
  auto start = Clock::now();
  std::vector<std::pair<std::string, double>> stages;
  auto stage = [&](const std::string& name, double seconds, double progress) {
    vtkLogF(TRACE, "PillowPartition: %s %.3f s", name.c_str(), seconds); // also field data Seconds_*
    this->UpdateProgress(progress);
  };
  auto lap = [&](const char* name, double progress) {
    const auto now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - start).count();
    start = now;
    stages.emplace_back(name, seconds);
    stage(name, seconds, progress);
  };

  try
  {
    pillow::vtk::checkRunMemory(input, this->GetRunSize());
    pillow::TetMesh raw, mesh;
    std::string error;
    if (!input || !pillow::vtk::fromDataSet(input, raw, error))
      throw std::runtime_error(input ? error : std::string("no input"));
    std::vector<int> vertexMap;
    const pillow::ValidationResult valid = pillow::prepareTetMesh(raw, mesh, vertexMap);
    if (!valid.ok)
      throw std::runtime_error(valid.message);
    const pillow::TetBoundary boundary = pillow::boundaryOfTetMesh(mesh);
    std::vector<int> labels;
    if (patches)
      labels = pillow::vtk::boundaryLabelsFromSurface(patches, boundary);
    lap("validation", 0.05);

    pillow::PartitionEvents events;
    events.stage = stage;
    events.note = [this](const pillow::PartitionNote& note) { this->DisplayNote(note); };
    const pillow::PartitionRun run = pillow::runPartition(
      mesh, boundary, patches ? &labels : nullptr, this->GetPartitionOptions(), events, this->GetAcceptance(boundary));
    stages.insert(stages.end(), run.stageSeconds.begin(), run.stageSeconds.end());
    start = Clock::now();

    const pillow::VolumeParameterization& param = run.chosen.param;
    blocks->ShallowCopy(this->BlocksOf(run, boundary));
    vtkNew<vtkIntArray> patchIds;
    patchIds->SetName("PatchId");
    for (int p : run.chosen.segmentation.patchOfTriangle)
      patchIds->InsertNextValue(p);

    parameterized->ShallowCopy(pillow::vtk::toUnstructuredGrid(param.mesh));
    parameterized->GetPointData()->AddArray(pointArray(param.cubeCoords, "CubeCoords"));

    boundaryOut->ShallowCopy(pillow::vtk::toPolyData(boundary.surface));
    boundaryOut->GetCellData()->AddArray(patchIds);
    Eigen::MatrixX3d surfaceCube(boundary.tetVertex.size(), 3);
    for (Eigen::Index v = 0; v < boundary.tetVertex.size(); ++v)
      surfaceCube.row(v) = param.cubeCoords.row(boundary.tetVertex(v));
    boundaryOut->GetPointData()->AddArray(pointArray(surfaceCube, "CubeCoords"));
    lap("output", 1.0);
    vtkNew<vtkFieldData> seconds;
    for (const auto& [name, s] : stages)
    {
      vtkNew<vtkDoubleArray> a;
      a->SetName(("Seconds_" + name).c_str());
      a->InsertNextValue(s);
      seconds->AddArray(a);
      blocks->GetFieldData()->AddArray(a);
    }
    this->WriteLaterStage(seconds, outputVector);
  }
  catch (const std::exception& e)
  {
    const auto* failure = dynamic_cast<const pillow::PartitionFailure*>(&e);
    const std::string text = this->FailureText(failure ? failure->errors()
                                                       : std::vector<pillow::PartitionAttemptError>{ { false, false, false, e.what() } });
    blocks->Initialize();
    parameterized->Initialize();
    boundaryOut->Initialize();
    this->ClearLaterStage(outputVector);
    vtkErrorMacro(<< text);
  }
  return 1;
}

pillow::RunSize vtkPillowPartition::GetRunSize()
{
  pillow::RunSize size;
  size.blocks = 0;
  return size;
}

void vtkPillowPartition::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SegmentationMethod: " << this->SegmentationMethod << "\n";
  os << indent << "RelocateCorners: " << this->RelocateCorners << "\n";
  os << indent << "ChooseSegmentation: " << this->ChooseSegmentation << "\n";
  os << indent << "SplitConstrainedEdges: " << this->SplitConstrainedEdges << "\n";
  os << indent << "SlideBoundary: " << this->SlideBoundary << "\n";
  os << indent << "StretchRounds: " << this->StretchRounds << "\n";
  os << indent << "DistortionIterations: " << this->DistortionIterations << "\n";
  os << indent << "DistortionAbove: " << this->DistortionAbove << "\n";
  os << indent << "GlobalUntangle: " << this->GlobalUntangle << "\n";
  os << indent << "RefineRounds: " << this->RefineRounds << "\n";
  os << indent << "MaxUntangleSweeps: " << this->MaxUntangleSweeps << "\n";
  os << indent << "PersistentUntangle: " << this->PersistentUntangle << "\n";
  os << indent << "SnapToCutPlanes: " << this->SnapToCutPlanes << "\n";
}
