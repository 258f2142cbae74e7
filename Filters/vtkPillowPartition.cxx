#include "vtkPillowPartition.h"

#include "mesh/BoundarySurface.h"
#include "mesh/MeshValidation.h"
#include "mesh/SurfaceTopology.h"
#include "mesh/TriangleLabels.h"
#include "parameterization/VolumeParameterization.h"
#include "partition/PillowPartition.h"
#include "partition/SegmentationChoice.h"
#include "PillowMeshConversion.h"
#include "PillowPartitionData.h"
#include "segmentation/ChainStraightening.h"
#include "segmentation/CubeSegmentation.h"
#include "segmentation/SegmentationFromLabels.h"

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
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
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

std::string percent(double share)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.1f%%", 100 * share);
  return text;
}

// PatchId of the boundary triangles of `boundary` from a labelled surface whose points are the
// boundary's points (matched by exact coordinates, as a surface written by output 2 is).
std::vector<int> labelsFromSurface(vtkPolyData* poly, const pillow::TetBoundary& boundary)
{
  pillow::TriMesh surface;
  std::vector<int> ids;
  std::string error;
  if (!pillow::vtk::patchIdsFromPolyData(poly, surface, ids, error))
    throw std::runtime_error(error);
  pillow::CarriedLabels carried = pillow::labelsByVertexPositions(surface, ids, boundary.surface);
  if (!carried.oneToOne)
    throw std::runtime_error("patch surface does not match the mesh boundary (" + std::to_string(carried.matched) +
      " of " + std::to_string(carried.labels.size()) + " boundary triangles found; TetGenMesh's repairs and relaxation move "
      "vertices: give it the patch surface too and take its Boundary output, as run --patches does)");
  return std::move(carried.labels);
}
} // namespace

vtkPillowPartition::vtkPillowPartition()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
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

int vtkPillowPartition::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkPolyData* patches = vtkPolyData::GetData(inputVector[1], 0);
  vtkMultiBlockDataSet* blocks = vtkMultiBlockDataSet::GetData(outputVector, 0);
  vtkUnstructuredGrid* parameterized = vtkUnstructuredGrid::GetData(outputVector, 1);
  vtkPolyData* boundaryOut = vtkPolyData::GetData(outputVector, 2);

  using Clock = std::chrono::steady_clock;
  auto start = Clock::now();
  std::vector<std::pair<const char*, double>> stages;
  auto stage = [&](const char* name, double progress) {
    const auto now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - start).count();
    start = now;
    // A second try (RelocateCorners auto) adds to its stages' times.
    auto same = std::find_if(stages.begin(), stages.end(), [&](const auto& st) { return std::string(st.first) == name; });
    if (same != stages.end())
      same->second += seconds;
    else
      stages.emplace_back(name, seconds);
    vtkLogF(INFO, "PillowPartition: %s %.3f s", name, seconds);
    this->UpdateProgress(progress);
  };

  try
  {
    pillow::TetMesh raw, mesh;
    std::string error;
    if (!input || !pillow::vtk::fromDataSet(input, raw, error))
      throw std::runtime_error(input ? error : std::string("no input"));
    std::vector<int> vertexMap;
    const pillow::ValidationResult valid = pillow::prepareTetMesh(raw, mesh, vertexMap);
    if (!valid.ok)
      throw std::runtime_error(valid.message);
    const pillow::TetBoundary boundary = pillow::boundaryOfTetMesh(mesh);
    stage("validation", 0.05);

    pillow::VolumeParameterizationOptions options;
    options.splitConstrainedEdges = this->SplitConstrainedEdges;
    options.slideBoundary = this->SlideBoundary;
    options.refineRounds = this->RefineRounds;
    options.foldoverFree = this->GlobalUntangle;
    options.untangle.maxSweeps = this->MaxUntangleSweeps;
    options.stretchRounds = this->StretchRounds;
    options.distortionIterations = this->DistortionIterations;
    options.distortionAbove = this->DistortionAbove;
    options.persistentRetry = this->PersistentUntangle;
    // Segmentation, cube map and pillow cut, with the corners relocated or as labelled.
    struct Attempt
    {
      pillow::ChosenParameterization chosen;
      pillow::PillowPartitionResult partition;
    };
    auto attempt = [&](bool relocate) {
      pillow::SegmentationOptions segmentationOptions;
      segmentationOptions.method = static_cast<pillow::SegmentationMethod>(this->SegmentationMethod);
      segmentationOptions.relocateCorners = relocate;
      const pillow::CubeSegmentation first = patches
        ? pillow::segmentationFromLabels(boundary.surface, labelsFromSurface(patches, boundary))
        : pillow::segmentBoundary(boundary.surface, segmentationOptions);
      stage("segmentation", 0.2);

      pillow::SegmentationChoiceOptions choice; // given labels stand as given
      if (patches || !this->ChooseSegmentation)
        choice.measureAbove = HUGE_VAL;
      Attempt a{ pillow::parameterizeChoosingSegmentation(mesh, boundary, first, segmentationOptions, options, choice), {} };
      const pillow::VolumeParameterization& param = a.chosen.param;
      if (a.chosen.candidate > 0)
        vtkOutputWindowDisplayText(("PillowPartition: the first segmentation's harmonic map crushes " +
          percent(a.chosen.crushedFirst) + " of the volume; kept candidate " + std::to_string(a.chosen.candidate + 1) +
          " of " + std::to_string(a.chosen.candidates) + " (" + a.chosen.segmentation.method + "), which crushes " +
          percent(param.crushedShare) + "\n").c_str());
      if (param.meanValueFallback)
        vtkOutputWindowDisplayText("PillowPartition: the stretch-minimized boundary map left tets inverted; kept the mean-value map\n");
      if (param.persistentRetry)
        vtkOutputWindowDisplayText("PillowPartition: untangling left tets inverted; untangled again keeping each run's fewest inverted, and refining on\n");
      if (param.untangle.invertedAfter > 0)
        throw std::runtime_error("volume parameterization: " + std::to_string(param.untangle.invertedAfter) +
          " tets stay inverted after untangling and " + std::to_string(param.refinedEdges) + " edge splits (" + std::to_string(param.untangle.frozenInverted) +
          " of them with no vertex free to move)");
      stage("parameterization", 0.6);

      a.partition = pillow::partitionPillow(param.mesh, param.cubeCoords, static_cast<pillow::CutSnapping>(this->SnapToCutPlanes));
      stage("partition", 0.9);
      return a;
    };
    // Auto: as `pillow run`, the corners as labelled where the partition fails with them
    // relocated (the octopus).
    bool relocated = this->RelocateCorners != 0 && !patches;
    std::unique_ptr<Attempt> kept;
    try
    {
      kept = std::make_unique<Attempt>(attempt(relocated));
    }
    catch (const std::exception& withRelocated)
    {
      if (this->RelocateCorners != 2 || !relocated)
        throw;
      vtkOutputWindowDisplayText((std::string("PillowPartition: with the corners relocated, ") +
        withRelocated.what() + "; trying them as labelled\n").c_str());
      relocated = false;
      try
      {
        kept = std::make_unique<Attempt>(attempt(false));
      }
      catch (const std::exception& asLabelled)
      {
        throw std::runtime_error(std::string(asLabelled.what()) + " as labelled (with relocated corners: " +
          withRelocated.what() + ")");
      }
    }
    const pillow::ChosenParameterization& chosen = kept->chosen;
    const pillow::CubeSegmentation& segmentation = chosen.segmentation;
    const pillow::VolumeParameterization& param = chosen.param;
    const pillow::PillowPartitionResult& partition = kept->partition;
    if (partition.snappedCut)
      vtkOutputWindowDisplayText(this->SnapToCutPlanes == 2
          ? "PillowPartition: cut with the vertices near the cut planes snapped onto them\n"
          : "PillowPartition: the cut left BlockCoords folded; cut again with the vertices near the cut planes snapped onto them\n");

    blocks->ShallowCopy(pillow::vtk::partitionToVTK(partition));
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
    addField<vtkStringArray>(blocks, "SegmentationMethod", segmentation.method);
    addField<vtkDoubleArray>(blocks, "MinVolumeRatioUntangled", param.minVolumeRatioBefore);
    addField<vtkDoubleArray>(blocks, "MinVolumeRatio", param.minVolumeRatio);
    addField<vtkIntArray>(blocks, "DistortionLowered", param.distortionLowered);
    addField<vtkIntArray>(blocks, "PersistentUntangle", param.persistentRetry);
    addField<vtkIntArray>(blocks, "SnappedCut", partition.snappedCut);
    addField<vtkIntArray>(blocks, "CornersRelocated", relocated);
    vtkNew<vtkDoubleArray> widest; // per cube corner, its widest patch angle at the grid scale
    widest->SetName("WidestCornerAngles");
    for (const pillow::CornerSectors& c :
      pillow::cornerSectors(boundary.surface, pillow::surfaceTopology(boundary.surface), segmentation))
      widest->InsertNextValue(c.widest());
    blocks->GetFieldData()->AddArray(widest);
    vtkNew<vtkIntArray> patchIds;
    patchIds->SetName("PatchId");
    for (int p : segmentation.patchOfTriangle)
      patchIds->InsertNextValue(p);

    parameterized->ShallowCopy(pillow::vtk::toUnstructuredGrid(param.mesh));
    parameterized->GetPointData()->AddArray(pointArray(param.cubeCoords, "CubeCoords"));

    boundaryOut->ShallowCopy(pillow::vtk::toPolyData(boundary.surface));
    boundaryOut->GetCellData()->AddArray(patchIds);
    Eigen::MatrixX3d surfaceCube(boundary.tetVertex.size(), 3);
    for (Eigen::Index v = 0; v < boundary.tetVertex.size(); ++v)
      surfaceCube.row(v) = param.cubeCoords.row(boundary.tetVertex(v));
    boundaryOut->GetPointData()->AddArray(pointArray(surfaceCube, "CubeCoords"));
    stage("output", 1.0);
    for (const auto& [name, seconds] : stages)
      addField<vtkDoubleArray>(blocks, (std::string("Seconds_") + name).c_str(), seconds);
  }
  catch (const std::exception& e)
  {
    blocks->Initialize();
    parameterized->Initialize();
    boundaryOut->Initialize();
    vtkErrorMacro("PillowPartition: " << e.what());
  }
  return 1;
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
