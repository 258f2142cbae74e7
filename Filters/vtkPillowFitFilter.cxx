#include "vtkPillowFitFilter.h"

#include "PillowDataConversion.h"
#include "PillowPartitionData.h"

#include "analysis/BoundaryDistance.h"
#include "analysis/FitMetrics.h"
#include "fitting/PillowFitting.h"
#include "PillowUpstream.h"

#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>

namespace
{
std::string fieldString(vtkDataObject* d, const char* name)
{
  auto* a = d ? vtkStringArray::SafeDownCast(d->GetFieldData()->GetAbstractArray(name)) : nullptr;
  return a && a->GetNumberOfValues() ? a->GetValue(0) : std::string();
}

double fieldDouble(vtkDataObject* d, const char* name)
{
  vtkDataArray* a = d ? d->GetFieldData()->GetArray(name) : nullptr;
  return a && a->GetNumberOfTuples() ? a->GetTuple1(0) : 0.0;
}

void setString(vtkDataObject* d, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  d->GetFieldData()->AddArray(a);
}

// The partition handed on (ShallowCopy copies every block down to its array pointers, so the
// input's stays as it was) with per-block point data, in input units: BoundaryDistance, per
// vertex of an outer block face its distance to the solids' outer boundary (BoundaryDistance.h),
// NaN elsewhere, and FitError, every vertex's |H(u_i) - V_i| (FitMetrics.h); colour by them to
// see the misses.
vtkSmartPointer<vtkMultiBlockDataSet> withVertexFields(vtkMultiBlockDataSet* partition,
  const std::vector<std::pair<const char*, const std::vector<Eigen::VectorXd>*>>& fields)
{
  auto passed = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  passed->ShallowCopy(partition);
  for (const auto& [name, perBlock] : fields)
    for (unsigned b = 0; b < passed->GetNumberOfBlocks() && b < perBlock->size(); ++b)
    {
      auto* grid = vtkDataSet::SafeDownCast(passed->GetBlock(b));
      const Eigen::VectorXd& values = (*perBlock)[b];
      if (!grid || grid->GetNumberOfPoints() != values.size())
        continue;
      vtkNew<vtkDoubleArray> d;
      d->SetName(name);
      d->SetNumberOfValues(values.size());
      for (vtkIdType i = 0; i < d->GetNumberOfValues(); ++i)
        d->SetValue(i, values[i]);
      grid->GetPointData()->AddArray(d);
    }
  return passed;
}

// Appends "key": value to a JSON object held as text ("{}" when empty).
std::string jsonAppend(const std::string& object, const std::string& key, const std::string& value)
{
  std::string body = object.size() > 2 ? object.substr(1, object.size() - 2) + ", " : "";
  return "{" + body + "\"" + key + "\": " + value + "}";
}

std::string number(double v)
{
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// The surfaces stage's record (pillow::SurfaceStageRecord) as field data: HeldFaces (face
// indices) and SurfaceFitSettings (λs, μs, correction rounds, correction reach).
void setSurfaceStage(vtkDataObject* d, const pillow::SurfaceStageRecord& r)
{
  vtkNew<vtkIntArray> held;
  held->SetName("HeldFaces");
  for (int f : r.heldFaces)
    held->InsertNextValue(f);
  d->GetFieldData()->AddArray(held);
  vtkNew<vtkDoubleArray> settings;
  settings->SetName("SurfaceFitSettings");
  settings->SetNumberOfComponents(4);
  settings->InsertNextTuple4(r.lambdaS, r.muS, r.parameterCorrection, r.correctionReach);
  d->GetFieldData()->AddArray(settings);
}

pillow::SurfaceStageRecord surfaceStage(vtkDataObject* d, int faces)
{
  pillow::SurfaceStageRecord r;
  auto bad = [](const std::string& what) { throw std::runtime_error("field data " + what); };
  if (vtkDataArray* held = d->GetFieldData()->GetArray("HeldFaces"))
  {
    if (held->GetNumberOfComponents() != 1)
      bad("HeldFaces must have one component");
    for (vtkIdType i = 0; i < held->GetNumberOfTuples(); ++i)
    {
      const double f = held->GetTuple1(i);
      if (!(f >= 0 && f < faces && f == std::floor(f)))
        bad("HeldFaces names face " + number(f) + ", not one of 0.." + std::to_string(faces - 1));
      r.heldFaces.push_back(static_cast<int>(f));
    }
    std::sort(r.heldFaces.begin(), r.heldFaces.end());
    r.heldFaces.erase(std::unique(r.heldFaces.begin(), r.heldFaces.end()), r.heldFaces.end());
  }
  if (vtkDataArray* settings = d->GetFieldData()->GetArray("SurfaceFitSettings"))
  {
    if (settings->GetNumberOfComponents() != 4 || settings->GetNumberOfTuples() != 1)
      bad("SurfaceFitSettings must be one tuple of 4 (λs, μs, correction rounds, reach)");
    const double* v = settings->GetTuple4(0);
    // SurfaceFit's own ranges (its property clamps).
    if (!(v[0] >= 0 && v[0] <= 1 && v[1] >= 0 && v[1] <= 1 && v[2] >= 0 && v[2] <= 10 &&
          v[2] == std::floor(v[2]) && v[3] >= 1e-4 && v[3] <= 1))
      bad("SurfaceFitSettings out of SurfaceFit's ranges");
    r.lambdaS = v[0];
    r.muS = v[1];
    r.parameterCorrection = static_cast<int>(v[2]);
    r.correctionReach = v[3];
  }
  return r;
}

} // namespace

vtkPillowFitFilter::vtkPillowFitFilter()
{
  pillow::vtk::markEmptyOutputs(this);
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  const pillow::PillowFitOptions o;
  this->Validity = o.validity == pillow::PillowValidity::Certified;
  this->MaxIterations = o.maxIterations;
  this->WeightSearch = o.weightSearch == pillow::GFDWeightSearch::ViolatingPoints;
}

int vtkPillowFitFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  return 1;
}

int vtkPillowFitFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (pillow::vtk::passEmptyInput(this, inputVector, outputVector))
    return 1; // the stage above failed and said why
  vtkMultiBlockDataSet* input = vtkMultiBlockDataSet::GetData(inputVector[0]);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector);
  const std::string stage = this->GetStageName();
  this->StageError.clear();
  try
  {
    // 1. What the previous stage handed on: the partition, and the solids after the first stage.
    pillow::PillowPartitionResult partition;
    std::string error;
    vtkDataObject* partitionData = this->StartsFromPartition() ? input : input->GetBlock(1);
    vtkDataObject* solidsData = this->StartsFromPartition() ? nullptr : input->GetBlock(0);
    if (!this->StartsFromPartition() && (!partitionData || !solidsData))
      throw std::runtime_error("input is not the output of a fitting stage (no Solids/Partition blocks)");
    if (!pillow::vtk::partitionFromVTK(partitionData, partition, error))
      throw std::runtime_error(error);

    pillow::PillowFitOptions options;
    options.validity = this->Validity ? pillow::PillowValidity::Certified : pillow::PillowValidity::Paper;
    options.maxIterations = this->MaxIterations;
    options.weightSearch =
      this->WeightSearch ? pillow::GFDWeightSearch::ViolatingPoints : pillow::GFDWeightSearch::AllPoints;
    options.progress = [this](double f) { this->UpdateProgress(f); };
    this->ConfigureOptions(options);

    std::string seconds = fieldString(solidsData, "StageSeconds");
    std::string weights = fieldString(solidsData, "Weights");
    pillow::PillowFit fit;
    auto clock = std::chrono::steady_clock::now();
    auto lap = [&](const std::string& name) {
      const auto now = std::chrono::steady_clock::now();
      seconds = jsonAppend(seconds.empty() ? "{}" : seconds, name,
        number(std::chrono::duration<double>(now - clock).count()));
      clock = now;
    };
    if (this->StartsFromPartition())
    {
      fit = pillow::pillowInitialSolids(partition, options);
      lap("initial");
    }
    else
    {
      if (!pillow::vtk::fromDataObject(solidsData, fit.solids, error))
        throw std::runtime_error(error);
      fit.topology = pillow::topologyOfSolids(fit.solids);
      fit.log = fieldString(solidsData, "Log");
      fit.surfaceStage = surfaceStage(solidsData, static_cast<int>(fit.topology.faces.size()));
      std::copy(fit.topology.grid.begin(), fit.topology.grid.end(), options.grid.begin());
      options.degree = fit.topology.degree;
    }

    // 2. The stage itself.
    this->RunStage(fit, partition, options);
    lap(stage);

    // 3. Measures of the result and the output blocks.
    std::vector<Eigen::VectorXd> vertexError;
    const pillow::FitError fe = pillow::pillowFittingError(fit.solids, partition, &vertexError);
    const pillow::MultiPatch topology = pillow::computeTopology(fit.solids);
    const pillow::KinkStats kinks = pillow::g1Kinks(topology);
    // The mesh side is the parametric upper bound (BoundaryDistance.h), the price of measuring
    // it after every stage; its seconds add up over the stages for the report.
    const auto distanceStart = std::chrono::steady_clock::now();
    std::vector<Eigen::VectorXd> vertexDistance;
    const pillow::TwoSidedDistance boundary = pillow::pillowBoundaryDistance(topology, partition, &vertexDistance);
    const double distanceSeconds = fieldDouble(solidsData, "BoundaryDistanceSeconds") +
      std::chrono::duration<double>(std::chrono::steady_clock::now() - distanceStart).count();

    auto solids = pillow::vtk::toMultiBlock(fit.solids);
    setString(solids, "Stage", stage);
    setString(solids, "StageSeconds", seconds);
    setString(solids, "Log", fit.log);
    setSurfaceStage(solids, fit.surfaceStage);
    std::ostringstream w;
    w.precision(17);
    const auto& o = options.weights;
    w << "{\"lambda_c\": " << o.lambdaC << ", \"lambda_s\": " << o.lambdaS << ", \"mu_s\": " << o.muS
      << ", \"lambda_h\": " << o.lambdaH << ", \"mu_h\": " << o.muH << ", \"lambda_f\": " << o.lambdaF
      << "}";
    setString(solids, "Weights", w.str());
    vtkNew<vtkIntArray> grid;
    grid->SetName("Grid");
    grid->SetNumberOfComponents(4);
    grid->InsertNextTypedTuple(fit.topology.grid.data());
    solids->GetFieldData()->AddArray(grid);
    pillow::vtk::addFitMeasures(solids, fit.topology.degree, fe, kinks, boundary, distanceSeconds);

    output->SetNumberOfBlocks(2);
    output->SetBlock(0, solids);
    output->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "Solids");
    output->SetBlock(1, withVertexFields(vtkMultiBlockDataSet::SafeDownCast(partitionData),
      { { "BoundaryDistance", &vertexDistance }, { "FitError", &vertexError } }));
    output->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "Partition");
  }
  catch (const std::exception& e)
  {
    this->StageError = stage + " stage: " + e.what();
    vtkErrorMacro(<< this->StageError);
    output->Initialize();
  }
  return 1;
}

void vtkPillowFitFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Validity: " << this->Validity << " (" << (this->Validity ? "certified" : "paper") << ")\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "WeightSearch: " << this->WeightSearch << " ("
     << (this->WeightSearch ? "violating points" : "all points") << ")\n";
}
