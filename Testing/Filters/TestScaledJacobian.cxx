// vtkScaledJacobian: statistics of known solids (pillowed unit cube, its core, a folded cube),
// the outputs, the knot lines of two cells, and bad input (one error, empty outputs).
#include "vtkScaledJacobian.h"

#include "layout/PillowLayout.h"
#include "PillowDataConversion.h"

#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStructuredGrid.h>
#include <vtkTable.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

using namespace pillow;

namespace
{
// Collects the error messages of an algorithm (instead of printing them).
class ErrorLog : public vtkCommand
{
public:
  static ErrorLog* New() { return new ErrorLog; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    messages += static_cast<const char*>(data);
    ++count;
  }
  std::string messages;
  int count = 0;
};

double stat(vtkTable* t, const char* name)
{
  vtkAbstractArray* a = t->GetColumnByName(name);
  return a ? vtkDataArray::SafeDownCast(a)->GetComponent(0, 0) : std::nan("");
}

double fieldStat(vtkUnstructuredGrid* ug, const char* name)
{
  vtkDataArray* a = ug->GetFieldData()->GetArray(name);
  return a ? a->GetComponent(0, 0) : std::nan("");
}

// The trilinear unit cube with its corner (1,1,1) pulled to (0.2,0.2,0.2): at that corner the
// Jacobian columns are (0.2,-0.8,-0.8), (-0.8,0.2,-0.8), (-0.8,-0.8,0.2), det J = -1.4.
BSplineSolid foldedCube()
{
  std::array<KnotVector, 3> basis;
  for (auto& b : basis)
    b = KnotVector::uniformClamped(1, 2);
  BSplineSolid h = affineSolid(basis, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  h.coefs.row(h.index(1, 1, 1)) << 0.2, 0.2, 0.2;
  return h;
}

const double kFoldedCornerSJ = -1.4 / std::pow(1.32, 1.5);

struct FilterRun
{
  vtkNew<vtkScaledJacobian> filter;
  vtkNew<ErrorLog> errors;
  vtkUnstructuredGrid* grid = nullptr;
  vtkTable* table = nullptr;

  explicit FilterRun(vtkDataObject* input, int gaussPoints = 4)
  {
    filter->AddObserver(vtkCommand::ErrorEvent, errors);
    filter->SetInputDataObject(input);
    filter->SetGaussPoints(gaussPoints);
    filter->Update();
    grid = vtkUnstructuredGrid::SafeDownCast(filter->GetOutputDataObject(0));
    table = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
  }
};
} // namespace

// Pillowed unit cube (paper Fig. 3(b)). Core: SJ = 1. Frustum (-Z face, the others alike):
// H = ((1-2c/3)a + c/3, (1-2c/3)b + c/3, c/3), det J = (1-2c/3)^2/3,
// SJ = 1/sqrt((1-2a)^2 + (1-2b)^2 + 1) >= 1/sqrt(3) (at its corners); volumes 1/27 and 13/81.
// Volume-weighted average: (3 + 78 f)/81 with f = (1/4) ∫∫_{[-1,1]^2} dx dy / sqrt(1+x²+y²)
// = 2 ln((1+√3)/√2) − π/6.
TEST(ScaledJacobian, PillowedUnitCube)
{
  const double f = 2 * std::log((1 + std::sqrt(3.0)) / std::sqrt(2.0)) - M_PI / 6;
  const double avg = (3 + 78 * f) / 81;
  FilterRun run(pillow::vtk::toMultiBlock(pillowedUnitCube()), 10);
  EXPECT_EQ(run.errors->count, 0) << run.errors->messages;
  ASSERT_NE(run.grid, nullptr);
  ASSERT_NE(run.table, nullptr);
  ASSERT_EQ(run.table->GetNumberOfRows(), 1);
  EXPECT_NEAR(stat(run.table, "MinScaledJacobian"), 1 / std::sqrt(3.0), 1e-9);
  // The certified bound below it, and where it is: a frustum (patches 1..6), element (0, 0, 0).
  EXPECT_LE(stat(run.table, "MinScaledJacobianLower"), 1 / std::sqrt(3.0) + 1e-12);
  EXPECT_GE(stat(run.table, "MinScaledJacobianLower"), 1 / std::sqrt(3.0) - 0.005);
  EXPECT_GE(stat(run.table, "MinScaledJacobianPatch"), 1);
  vtkDataArray* element = vtkDataArray::SafeDownCast(run.table->GetColumnByName("MinScaledJacobianElement"));
  ASSERT_NE(element, nullptr);
  ASSERT_EQ(element->GetNumberOfComponents(), 3);
  for (int d = 0; d < 3; ++d)
    EXPECT_EQ(element->GetComponent(0, d), 0.0);
  vtkDataArray* at = vtkDataArray::SafeDownCast(run.table->GetColumnByName("MinScaledJacobianAt"));
  ASSERT_NE(at, nullptr);
  EXPECT_EQ(at->GetNumberOfComponents(), 3);
  // The frustum integrand is not polynomial: 10-point Gauss leaves ~4e-9.
  EXPECT_NEAR(stat(run.table, "AvgScaledJacobian"), avg, 1e-8);
  EXPECT_EQ(stat(run.table, "LowSJVolumeRatio"), 0.0);
  EXPECT_NEAR(stat(run.table, "Volume"), 1.0, 1e-12);
  EXPECT_EQ(stat(run.table, "CertifiedPositive"), 1);
  EXPECT_EQ(stat(run.table, "Elements"), 7);
  EXPECT_EQ(stat(run.table, "UncertifiedElements"), 0);
  EXPECT_EQ(stat(run.table, "NegativeElements"), 0);

  // Output 0: the same statistics as field data, 7 Bézier cells sharing their 16 nodes.
  EXPECT_EQ(run.grid->GetNumberOfCells(), 7);
  EXPECT_EQ(run.grid->GetNumberOfPoints(), 16);
  EXPECT_NEAR(fieldStat(run.grid, "MinScaledJacobian"), 1 / std::sqrt(3.0), 1e-9);
  EXPECT_LE(fieldStat(run.grid, "MinScaledJacobianLower"), 1 / std::sqrt(3.0) + 1e-12);
  EXPECT_EQ(fieldStat(run.grid, "CertifiedPositive"), 1);
  EXPECT_NE(run.grid->GetCellData()->GetArray("PatchId"), nullptr);
  EXPECT_NE(run.grid->GetCellData()->GetHigherOrderDegrees(), nullptr);
  vtkDataArray* sj = run.grid->GetPointData()->GetArray("ScaledJacobian");
  ASSERT_NE(sj, nullptr);
  double range[2];
  sj->GetRange(range);
  // Every node is a frustum's, and takes the least SJ of the cells there: the frusta's 1/sqrt(3).
  EXPECT_NEAR(range[0], 1 / std::sqrt(3.0), 1e-14);
  EXPECT_NEAR(range[1], 1 / std::sqrt(3.0), 1e-14);
  // Per element: the core's 1, each frustum's 1/sqrt(3); all certified.
  vtkDataArray* least = run.grid->GetCellData()->GetArray("MinScaledJacobian");
  vtkDataArray* certified = run.grid->GetCellData()->GetArray("Certified");
  ASSERT_NE(least, nullptr);
  ASSERT_NE(certified, nullptr);
  EXPECT_NEAR(least->GetTuple1(0), 1.0, 1e-12);
  for (vtkIdType c = 1; c < 7; ++c)
    EXPECT_NEAR(least->GetTuple1(c), 1 / std::sqrt(3.0), 1e-9) << c;
  certified->GetRange(range);
  EXPECT_EQ(range[0], 1);
  EXPECT_EQ(range[1], 1);
}

// The core block alone, given as one control net (not a multiblock): the cube [1/3,2/3]^3.
TEST(ScaledJacobian, SingleControlNet)
{
  FilterRun run(pillow::vtk::toControlNet(pillowedUnitCube()[0], 0));
  EXPECT_EQ(run.errors->count, 0) << run.errors->messages;
  EXPECT_NEAR(stat(run.table, "Volume"), 1.0 / 27, 1e-14);
  EXPECT_NEAR(stat(run.table, "MinScaledJacobian"), 1.0, 1e-14);
  EXPECT_NEAR(stat(run.table, "AvgScaledJacobian"), 1.0, 1e-14);
  EXPECT_EQ(stat(run.table, "CertifiedPositive"), 1);
  EXPECT_EQ(run.grid->GetNumberOfCells(), 1);
}

TEST(ScaledJacobian, FoldedCubeIsNotCertified)
{
  const BSplineSolid h = foldedCube();
  FilterRun run(pillow::vtk::toMultiBlock({ h }));
  EXPECT_EQ(run.errors->count, 0) << run.errors->messages;
  EXPECT_EQ(stat(run.table, "CertifiedPositive"), 0);
  EXPECT_EQ(stat(run.table, "NegativeElements"), 1);
  EXPECT_EQ(stat(run.table, "Elements"), 1);
  // The corner (1,1,1) is a sample point of the minimum.
  EXPECT_LE(stat(run.table, "MinScaledJacobian"), kFoldedCornerSJ + 1e-12);
  vtkDataArray* sj = run.grid->GetPointData()->GetArray("ScaledJacobian");
  ASSERT_NE(sj, nullptr);
  // toBezierHexahedra numbers the nodes lexicographically: (1,1,1) is node 7.
  EXPECT_NEAR(sj->GetComponent(7, 0), kFoldedCornerSJ, 1e-14);
  EXPECT_NEAR(sj->GetComponent(0, 0), 1.0, 1e-14);
}

TEST(ScaledJacobian, BadInputGivesOneErrorAndEmptyOutputs)
{
  vtkNew<vtkStructuredGrid> bare;
  bare->SetDimensions(2, 2, 2);
  FilterRun noArrays(bare);
  EXPECT_EQ(noArrays.errors->count, 1);
  EXPECT_NE(noArrays.errors->messages.find("no field array 'Degrees'"), std::string::npos)
    << noArrays.errors->messages;
  EXPECT_EQ(noArrays.grid->GetNumberOfCells(), 0);
  EXPECT_EQ(noArrays.table->GetNumberOfRows(), 0);

  BSplineSolid h = foldedCube();
  h.coefs(2, 0) = std::nan("");
  FilterRun nan(pillow::vtk::toMultiBlock({ h }));
  EXPECT_EQ(nan.errors->count, 1);
  EXPECT_NE(nan.errors->messages.find("NaN"), std::string::npos) << nan.errors->messages;
  EXPECT_EQ(nan.grid->GetNumberOfPoints(), 0);

  FilterRun badOption(pillow::vtk::toMultiBlock(pillowedUnitCube()), 0);
  EXPECT_EQ(badOption.errors->count, 1);
  EXPECT_NE(badOption.errors->messages.find("GaussPoints must be in 1..10, got 0"),
    std::string::npos)
    << badOption.errors->messages;
  EXPECT_EQ(badOption.grid->GetNumberOfCells(), 0);
  EXPECT_EQ(badOption.table->GetNumberOfColumns(), 0);

  vtkNew<vtkScaledJacobian> onePoint;
  vtkNew<ErrorLog> errors;
  onePoint->AddObserver(vtkCommand::ErrorEvent, errors);
  onePoint->SetInputDataObject(pillow::vtk::toMultiBlock(pillowedUnitCube()));
  onePoint->SetKnotLinePoints(1);
  onePoint->Update();
  EXPECT_EQ(errors->count, 1);
  EXPECT_NE(errors->messages.find("KnotLinePoints must be in 2..64, got 1"), std::string::npos)
    << errors->messages;
  EXPECT_EQ(vtkPolyData::SafeDownCast(onePoint->GetOutputDataObject(2))->GetNumberOfPoints(), 0);
}

TEST(ScaledJacobian, DefaultsAndPrintSelf)
{
  vtkNew<vtkScaledJacobian> filter;
  EXPECT_EQ(filter->GetMaxSubdivision(), 6);
  EXPECT_EQ(filter->GetGaussPoints(), 4);
  EXPECT_EQ(filter->GetKnotLinePoints(), 16);
  EXPECT_EQ(filter->GetNumberOfOutputPorts(), 4);
  filter->SetMaxSubdivision(3);
  std::ostringstream os;
  filter->Print(os);
  EXPECT_NE(os.str().find("MaxSubdivision: 3"), std::string::npos);
  EXPECT_NE(os.str().find("GaussPoints: 4"), std::string::npos);
  EXPECT_NE(os.str().find("KnotLinePoints: 16"), std::string::npos);
}

// Two unit cubes side by side in one solid (u: 2 elements): 20 element edges, 12 + 12 less the
// 4 of the shared face, which both cells have; every point on the edges of the boxes.
TEST(ScaledJacobian, KnotLinesOfTwoElements)
{
  BSplineSolid h = affineSolid({ KnotVector::uniformClamped(1, 3), KnotVector::uniformClamped(1, 2),
                                 KnotVector::uniformClamped(1, 2) },
    Eigen::Vector3d(2, 1, 1).asDiagonal(), Eigen::Vector3d::Zero());
  vtkNew<vtkScaledJacobian> filter;
  filter->SetInputDataObject(pillow::vtk::toMultiBlock({ h }));
  filter->SetKnotLinePoints(5);
  filter->Update();
  auto* lines = vtkPolyData::SafeDownCast(filter->GetOutputDataObject(2));
  ASSERT_NE(lines, nullptr);
  ASSERT_EQ(lines->GetNumberOfLines(), 20);
  vtkDataArray* cells = lines->GetCellData()->GetArray("BezierCells");
  vtkDataArray* direction = lines->GetCellData()->GetArray("Direction");
  ASSERT_NE(cells, nullptr);
  ASSERT_NE(direction, nullptr);
  ASSERT_NE(lines->GetCellData()->GetArray("PatchId"), nullptr);
  int shared = 0;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(lines->GetCell(c)->GetNumberOfPoints(), 5);
    const double* ids = cells->GetTuple4(c);
    EXPECT_TRUE(ids[0] == 0 || ids[0] == 1) << "edge " << c;
    EXPECT_EQ(ids[2], -1);
    shared += ids[1] >= 0;
    if (ids[1] >= 0)
      EXPECT_NE(direction->GetComponent(c, 0), 0); // the shared face's edges run in v and w
  }
  EXPECT_EQ(shared, 4);
  for (vtkIdType i = 0; i < lines->GetNumberOfPoints(); ++i)
  {
    double x[3];
    lines->GetPoint(i, x);
    const int onGrid = (x[0] == 0 || x[0] == 1 || x[0] == 2) + (x[1] == 0 || x[1] == 1) +
      (x[2] == 0 || x[2] == 1);
    EXPECT_GE(onGrid, 2) << "point " << i;
  }
}
