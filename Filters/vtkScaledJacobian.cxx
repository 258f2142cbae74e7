#include "vtkScaledJacobian.h"

#include "analysis/Quality.h"
#include "PillowDataConversion.h"
#include "PillowUpstream.h"

#include <vtkCellData.h>
#include <vtkDataObject.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkTable.h>
#include <vtkUnstructuredGrid.h>

#include <stdexcept>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkScaledJacobian);

namespace
{
// Accepted ranges of the properties (also the XML domains).
constexpr int kMaxSubdivisionRange[2] = { 0, 12 };
constexpr int kGaussPointsRange[2] = { 1, 10 };
constexpr int kKnotLinePointsRange[2] = { 2, 64 };
constexpr int kSurfaceSubdivisionRange[2] = { 0, 6 };

template <typename ArrayT, typename T>
void addColumn(vtkTable* table, const char* name, T value)
{
  vtkNew<ArrayT> a;
  a->SetName(name);
  a->InsertNextValue(value);
  table->AddColumn(a);
}

template <typename ArrayT, typename T>
void addTupleColumn(vtkTable* table, const char* name, const T (&value)[3])
{
  vtkNew<ArrayT> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->InsertNextTypedTuple(value);
  table->AddColumn(a);
}

// The contract's quality object (report.json `quality`) plus volume and element counts, and
// where the minimum is: its patch, element (index per direction) and parameters.
void fillStatistics(vtkTable* table, const pillow::QualityReport& q)
{
  addColumn<vtkDoubleArray>(table, "MinScaledJacobian", q.minScaledJacobian);
  addColumn<vtkDoubleArray>(table, "MinScaledJacobianLower", q.minScaledJacobianLower);
  addColumn<vtkIntArray>(table, "MinScaledJacobianPatch", q.minScaledJacobianPatch);
  const int element[3] = { q.minScaledJacobianElement[0], q.minScaledJacobianElement[1],
    q.minScaledJacobianElement[2] };
  addTupleColumn<vtkIntArray>(table, "MinScaledJacobianElement", element);
  const double at[3] = { q.minScaledJacobianAt[0], q.minScaledJacobianAt[1], q.minScaledJacobianAt[2] };
  addTupleColumn<vtkDoubleArray>(table, "MinScaledJacobianAt", at);
  addColumn<vtkDoubleArray>(table, "AvgScaledJacobian", q.avgScaledJacobian);
  addColumn<vtkDoubleArray>(table, "LowSJVolumeRatio", q.lowSJVolumeRatio);
  addColumn<vtkDoubleArray>(table, "Volume", q.volume);
  addColumn<vtkIntArray>(table, "CertifiedPositive", q.certifiedPositive ? 1 : 0);
  addColumn<vtkIntArray>(table, "Elements", q.elements);
  addColumn<vtkIntArray>(table, "UncertifiedElements", q.uncertifiedElements);
  addColumn<vtkIntArray>(table, "NegativeElements", q.negativeElements);
  vtkNew<vtkDoubleArray> histogram; // shares of the volume per SJ bin over [-1, 1]
  histogram->SetName("ScaledJacobianHistogram");
  histogram->SetNumberOfComponents(static_cast<int>(q.scaledJacobianHistogram.size()));
  histogram->InsertNextTypedTuple(q.scaledJacobianHistogram.data());
  table->AddColumn(histogram);
}

// Per cell (one per Bézier element, in assessQuality's order): its least scaled Jacobian and
// whether det J > 0 is proven on it, so Threshold finds the worst elements.
void addElementQuality(vtkUnstructuredGrid* grid, const pillow::QualityReport& q)
{
  if (static_cast<vtkIdType>(q.elementMinScaledJacobian.size()) != grid->GetNumberOfCells())
    return;
  vtkNew<vtkDoubleArray> least;
  least->SetName("MinScaledJacobian");
  vtkNew<vtkIntArray> certified;
  certified->SetName("Certified");
  for (size_t e = 0; e < q.elementMinScaledJacobian.size(); ++e)
  {
    least->InsertNextValue(q.elementMinScaledJacobian[e]);
    certified->InsertNextValue(q.elementCertified[e]);
  }
  grid->GetCellData()->AddArray(least);
  grid->GetCellData()->AddArray(certified);
}
} // namespace

vtkScaledJacobian::vtkScaledJacobian()
{
  pillow::vtk::markEmptyOutputs(this);
  this->SetNumberOfOutputPorts(4);
  const pillow::QualityOptions o;
  this->MaxSubdivision = o.maxSubdivision;
  this->GaussPoints = o.gaussPoints;
}

int vtkScaledJacobian::FillInputPortInformation(int, vtkInformation* info)
{
  // Any data object: fromDataObject checks for control nets and names what is missing, which
  // says more than the pipeline's generic type error.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

int vtkScaledJacobian::FillOutputPortInformation(int port, vtkInformation* info)
{
  static const char* const types[4] = { "vtkUnstructuredGrid", "vtkTable", "vtkPolyData", "vtkPolyData" };
  info->Set(vtkDataObject::DATA_TYPE_NAME(), types[port]);
  return 1;
}

int vtkScaledJacobian::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (pillow::vtk::passEmptyInput(this, inputVector, outputVector))
    return 1; // the stage above failed and said why
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* grid = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  vtkPolyData* knotLines = vtkPolyData::GetData(outputVector, 2);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 3);

  const auto outOfRange = [this](const char* name, int value, const int(&range)[2])
  {
    if (value >= range[0] && value <= range[1])
      return false;
    vtkErrorMacro(<< name << " must be in " << range[0] << ".." << range[1] << ", got " << value);
    return true;
  };
  if (outOfRange("MaxSubdivision", this->MaxSubdivision, kMaxSubdivisionRange) ||
    outOfRange("GaussPoints", this->GaussPoints, kGaussPointsRange) ||
    outOfRange("KnotLinePoints", this->KnotLinePoints, kKnotLinePointsRange) ||
    outOfRange("SurfaceSubdivision", this->SurfaceSubdivision, kSurfaceSubdivisionRange))
    return 1;

  std::vector<pillow::BSplineSolid> patches;
  std::string error;
  if (!input || !pillow::vtk::fromDataObject(input, patches, error))
  {
    vtkErrorMacro(<< (input ? error : std::string("no input")));
    return 1;
  }
  this->UpdateProgress(0.05);

  grid->ShallowCopy(pillow::vtk::toBezierHexahedra(patches));
  pillow::vtk::addScaledJacobian(grid);
  grid->ShallowCopy(pillow::vtk::mergeSharedNodes(grid));
  // The shared nodes make the surface filter find the outer faces only.
  vtkNew<vtkDataSetSurfaceFilter> outer;
  outer->SetInputData(grid);
  outer->SetNonlinearSubdivisionLevel(this->SurfaceSubdivision);
  outer->Update();
  surface->ShallowCopy(outer->GetOutput());
  surface->GetPointData()->SetActiveScalars("ScaledJacobian");
  knotLines->ShallowCopy(pillow::vtk::toKnotLines(patches, this->KnotLinePoints));
  this->UpdateProgress(0.2);

  pillow::QualityOptions options;
  options.maxSubdivision = this->MaxSubdivision;
  options.gaussPoints = this->GaussPoints;
  pillow::QualityReport quality;
  try
  {
    quality = pillow::assessQuality(patches, options);
  }
  catch (const std::exception& e)
  {
    grid->Initialize();
    knotLines->Initialize();
    surface->Initialize();
    vtkErrorMacro("quality assessment failed: " << e.what());
    return 1;
  }
  this->UpdateProgress(0.95);

  fillStatistics(table, quality);
  addElementQuality(grid, quality);
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
    grid->GetFieldData()->AddArray(table->GetColumn(c));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkScaledJacobian::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaxSubdivision: " << this->MaxSubdivision << "\n";
  os << indent << "GaussPoints: " << this->GaussPoints << "\n";
  os << indent << "KnotLinePoints: " << this->KnotLinePoints << "\n";
  os << indent << "SurfaceSubdivision: " << this->SurfaceSubdivision << "\n";
}
