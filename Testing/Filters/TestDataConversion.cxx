// PillowDataConversion: control nets <-> B-spline solids, exact Bézier hexahedra, and the
// per-node scaled Jacobian, against the Core evaluation of the same solids.
#include "PillowDataConversion.h"

#include "analysis/Quality.h"
#include "layout/PillowLayout.h"
#include "spline/BezierExtraction.h"
#include "spline/BSpline.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkGenericCell.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace pillow;

namespace
{
// A cubic solid on [0,1]^3 with the given interior knots per direction, bent by moving every
// control point along a smooth field: a non-polynomial-looking but valid map.
BSplineSolid bentCubicSolid(const std::array<std::vector<double>, 3>& interior)
{
  std::array<KnotVector, 3> basis;
  for (int d = 0; d < 3; ++d)
  {
    basis[d].degree = 3;
    basis[d].knots = { 0, 0, 0, 0 };
    basis[d].knots.insert(basis[d].knots.end(), interior[d].begin(), interior[d].end());
    basis[d].knots.insert(basis[d].knots.end(), { 1, 1, 1, 1 });
  }
  BSplineSolid h = affineSolid(basis, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  for (int i = 0; i < h.numCoefs(); ++i)
  {
    const Eigen::RowVector3d x = h.coefs.row(i);
    h.coefs.row(i) += 0.15 * Eigen::RowVector3d(std::sin(3 * x[1]), x[0] * x[2], std::cos(2 * x[0]) * x[1]);
  }
  return h;
}

std::vector<double> pointData(vtkUnstructuredGrid* ug, const char* name)
{
  vtkDataArray* a = ug->GetPointData()->GetArray(name);
  std::vector<double> v;
  if (a)
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
      v.push_back(a->GetComponent(i, 0));
  return v;
}
} // namespace

TEST(DataConversion, ControlNetsRoundTripThroughMultiBlock)
{
  const std::vector<BSplineSolid> cube = pillowedUnitCube();
  const auto mb = pillow::vtk::toMultiBlock(cube);
  ASSERT_EQ(mb->GetNumberOfBlocks(), 7u);
  EXPECT_STREQ(mb->GetMetaData(3u)->Get(vtkCompositeDataSet::NAME()), "Patch 3");
  auto* net = vtkStructuredGrid::SafeDownCast(mb->GetBlock(5));
  ASSERT_NE(net, nullptr);
  EXPECT_EQ(vtkIntArray::SafeDownCast(net->GetFieldData()->GetArray("PatchId"))->GetValue(0), 5);

  std::vector<BSplineSolid> back;
  std::string error;
  ASSERT_TRUE(pillow::vtk::fromDataObject(mb, back, error)) << error;
  ASSERT_EQ(back.size(), cube.size());
  for (size_t p = 0; p < cube.size(); ++p)
  {
    EXPECT_EQ(back[p].coefs, cube[p].coefs);
    for (int d = 0; d < 3; ++d)
    {
      EXPECT_EQ(back[p].basis[d].degree, cube[p].basis[d].degree);
      EXPECT_EQ(back[p].basis[d].knots, cube[p].basis[d].knots);
    }
  }
}

TEST(DataConversion, RejectsNetsWithoutArraysNaNsOrZeroDegree)
{
  std::vector<BSplineSolid> patches;
  std::string error;

  vtkNew<vtkStructuredGrid> bare;
  bare->SetDimensions(2, 2, 2);
  EXPECT_FALSE(pillow::vtk::fromDataObject(bare, patches, error));
  EXPECT_NE(error.find("'Degrees'"), std::string::npos) << error;

  vtkNew<vtkMultiBlockDataSet> empty;
  EXPECT_FALSE(pillow::vtk::fromDataObject(empty, patches, error));
  EXPECT_NE(error.find("no B-spline control net"), std::string::npos) << error;

  BSplineSolid h = pillowedUnitCube()[0];
  h.coefs(3, 1) = std::nan("");
  EXPECT_FALSE(pillow::vtk::fromDataObject(pillow::vtk::toControlNet(h, 0), patches, error));
  EXPECT_NE(error.find("NaN"), std::string::npos) << error;

  // Degree 0 in w: two constant layers, no Jacobian.
  BSplineSolid flat = pillowedUnitCube()[0];
  flat.basis[2].degree = 0;
  flat.basis[2].knots = { 0, 0.5, 1 };
  EXPECT_FALSE(pillow::vtk::fromDataObject(pillow::vtk::toControlNet(flat, 0), patches, error));
  EXPECT_NE(error.find("degree must be at least 1"), std::string::npos) << error;
}

// VTK's own evaluation of the Bézier cells (its node order, its Bernstein basis) reproduces
// the B-spline solid exactly on every element.
TEST(DataConversion, BezierHexahedraReproduceTheSolid)
{
  const BSplineSolid h = bentCubicSolid({ { { 0.5 }, {}, { 0.3, 0.6 } } });
  const std::vector<BezierElement> elements = extractBezier(h);
  const auto ug = pillow::vtk::toBezierHexahedra({ h });
  ASSERT_EQ(ug->GetNumberOfCells(), 6);
  ASSERT_EQ(elements.size(), 6u);
  ASSERT_NE(ug->GetCellData()->GetHigherOrderDegrees(), nullptr);

  vtkNew<vtkGenericCell> cell;
  std::vector<double> weights(64);
  const double samples[4][3] = { { 0.1, 0.2, 0.3 }, { 0.9, 0.5, 0.05 }, { 0, 1, 0.5 },
    { 0.77, 0.33, 1 } };
  for (vtkIdType c = 0; c < ug->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(ug->GetCellType(c), VTK_BEZIER_HEXAHEDRON);
    double q[3];
    ug->GetCellData()->GetArray("HigherOrderDegrees")->GetTuple(c, q);
    EXPECT_EQ(q[0], 3);
    EXPECT_EQ(q[2], 3);
    ug->GetCell(c, cell);
    const BezierElement& e = elements[c];
    for (const auto& s : samples)
    {
      double pc[3] = { s[0], s[1], s[2] };
      double x[3];
      int subId = 0;
      cell->EvaluateLocation(subId, pc, x, weights.data());
      const Eigen::Vector3d uvw = e.lo + (e.hi - e.lo).cwiseProduct(Eigen::Vector3d(s[0], s[1], s[2]));
      const Eigen::Vector3d expected = evaluateSolid(h, uvw, 0).x;
      EXPECT_NEAR((Eigen::Vector3d(x[0], x[1], x[2]) - expected).norm(), 0.0, 1e-12)
        << "cell " << c << " at " << uvw.transpose();
    }
  }
}

// An affine map has the constant scaled Jacobian det A / (|a1| |a2| |a3|) at every node.
TEST(DataConversion, ScaledJacobianOfAnAffineSolidIsConstant)
{
  Eigen::Matrix3d A;
  A << 2, 0.5, 0, 0, 1, 0.3, 0.2, 0, 1.5;
  std::array<KnotVector, 3> basis;
  for (int d = 0; d < 3; ++d)
    basis[d] = KnotVector::uniformClamped(2 + d % 2, 5);
  const BSplineSolid h = affineSolid(basis, A, Eigen::Vector3d(1, -2, 0.5));
  const auto ug = pillow::vtk::toBezierHexahedra({ h });
  pillow::vtk::addScaledJacobian(ug);
  const double expected = A.determinant() / (A.col(0).norm() * A.col(1).norm() * A.col(2).norm());
  const std::vector<double> sj = pointData(ug, "ScaledJacobian");
  ASSERT_EQ(static_cast<vtkIdType>(sj.size()), ug->GetNumberOfPoints());
  for (double v : sj)
    EXPECT_NEAR(v, expected, 1e-12);
  EXPECT_STREQ(ug->GetPointData()->GetScalars()->GetName(), "ScaledJacobian");
}

// On a single-element solid every node's value is the solid's scaled Jacobian at the node's
// parameters (a/3, b/3, c/3).
TEST(DataConversion, NodeScaledJacobianIsTheSolidsAtTheNode)
{
  const BSplineSolid h = bentCubicSolid({});
  const auto ug = pillow::vtk::toBezierHexahedra({ h });
  pillow::vtk::addScaledJacobian(ug);
  const std::vector<double> sj = pointData(ug, "ScaledJacobian");
  ASSERT_EQ(sj.size(), 64u);
  // toBezierHexahedra stores the nodes lexicographically (a fastest).
  for (int c = 0; c <= 3; ++c)
    for (int b = 0; b <= 3; ++b)
      for (int a = 0; a <= 3; ++a)
      {
        const Eigen::Vector3d uvw(a / 3.0, b / 3.0, c / 3.0);
        const double expected = scaledJacobian(evaluateSolid(h, uvw, 1).jacobian);
        EXPECT_NEAR(sj[a + 4 * (b + 4 * c)], expected, 1e-12) << uvw.transpose();
      }
}

// Pillowed unit cube: SJ = 1 in the core; a frustum's SJ is 1/sqrt((1-2a)^2 + (1-2b)^2 + 1)
// (independent of the layer coordinate), 1/sqrt(3) at all eight of its corners.
TEST(DataConversion, PillowedCubeNodeScaledJacobian)
{
  const auto ug = pillow::vtk::toBezierHexahedra(pillowedUnitCube());
  pillow::vtk::addScaledJacobian(ug);
  ASSERT_EQ(ug->GetNumberOfCells(), 7);
  const std::vector<double> sj = pointData(ug, "ScaledJacobian");
  ASSERT_EQ(sj.size(), 56u);
  vtkDataArray* pid = ug->GetCellData()->GetArray("PatchId");
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < 7; ++c)
  {
    EXPECT_EQ(pid->GetComponent(c, 0), c);
    ug->GetCellPoints(c, ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
      EXPECT_NEAR(sj[ids->GetId(i)], c == 0 ? 1.0 : 1.0 / std::sqrt(3.0), 1e-14);
  }
}
