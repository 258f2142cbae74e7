#include "PillowDataConversion.h"

#include "analysis/Quality.h"
#include "spline/Bernstein.h"
#include "spline/BezierExtraction.h"
#include "spline/KnotLines.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkHigherOrderHexahedron.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStaticCleanUnstructuredGrid.h>
#include <vtkStructuredGrid.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <limits>

namespace pillow
{
namespace vtk
{

namespace
{
const char* const knotNames[3] = { "KnotsU", "KnotsV", "KnotsW" };
}

vtkSmartPointer<vtkStructuredGrid> toControlNet(const BSplineSolid& h, int patchId)
{
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  const auto n = h.sizes();
  grid->SetDimensions(n[0], n[1], n[2]);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(h.numCoefs());
  for (int i = 0; i < h.numCoefs(); ++i)
    pts->SetPoint(i, h.coefs(i, 0), h.coefs(i, 1), h.coefs(i, 2));
  grid->SetPoints(pts);
  vtkNew<vtkIntArray> deg;
  deg->SetName("Degrees");
  for (int d = 0; d < 3; ++d)
    deg->InsertNextValue(h.basis[d].degree);
  grid->GetFieldData()->AddArray(deg);
  for (int d = 0; d < 3; ++d)
  {
    vtkNew<vtkDoubleArray> k;
    k->SetName(knotNames[d]);
    for (double t : h.basis[d].knots)
      k->InsertNextValue(t);
    grid->GetFieldData()->AddArray(k);
  }
  vtkNew<vtkIntArray> pid;
  pid->SetName("PatchId");
  pid->InsertNextValue(patchId);
  grid->GetFieldData()->AddArray(pid);
  return grid;
}

bool fromControlNet(vtkStructuredGrid* grid, BSplineSolid& h, std::string& error)
{
  vtkFieldData* fd = grid->GetFieldData();
  auto* deg = vtkIntArray::SafeDownCast(fd->GetArray("Degrees"));
  if (!deg || deg->GetNumberOfTuples() * deg->GetNumberOfComponents() != 3)
  {
    error = "control net has no field array 'Degrees' with 3 values";
    return false;
  }
  for (int d = 0; d < 3; ++d)
  {
    vtkDataArray* k = fd->GetArray(knotNames[d]);
    if (!k)
    {
      error = std::string("control net has no field array '") + knotNames[d] + "'";
      return false;
    }
    h.basis[d].degree = deg->GetValue(d);
    h.basis[d].knots.resize(k->GetNumberOfTuples());
    for (vtkIdType i = 0; i < k->GetNumberOfTuples(); ++i)
      h.basis[d].knots[i] = k->GetComponent(i, 0);
  }
  int dims[3];
  grid->GetDimensions(dims);
  h.coefs.resize(grid->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    double x[3];
    grid->GetPoint(i, x);
    h.coefs.row(i) = Eigen::RowVector3d(x[0], x[1], x[2]);
  }
  if (h.basis[0].degree < 1 || h.basis[1].degree < 1 || h.basis[2].degree < 1)
  {
    error = "control net: every degree must be at least 1 (a solid needs a Jacobian)";
    return false;
  }
  if (!h.coefs.allFinite())
  {
    error = "control net: a control point has a NaN or infinite coordinate";
    return false;
  }
  if (!h.isConsistent() || h.sizes() != std::array<int, 3>{ dims[0], dims[1], dims[2] })
  {
    error = "control net: knot vectors, degrees and grid dimensions do not match";
    return false;
  }
  return true;
}

vtkSmartPointer<vtkMultiBlockDataSet> toMultiBlock(const std::vector<BSplineSolid>& patches)
{
  auto mb = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  mb->SetNumberOfBlocks(static_cast<unsigned>(patches.size()));
  for (size_t p = 0; p < patches.size(); ++p)
  {
    mb->SetBlock(static_cast<unsigned>(p), toControlNet(patches[p], static_cast<int>(p)));
    mb->GetMetaData(static_cast<unsigned>(p))
      ->Set(vtkCompositeDataSet::NAME(), ("Patch " + std::to_string(p)).c_str());
  }
  return mb;
}

bool fromDataObject(vtkDataObject* data, std::vector<BSplineSolid>& patches, std::string& error)
{
  patches.clear();
  auto take = [&](vtkDataObject* obj) {
    auto* grid = vtkStructuredGrid::SafeDownCast(obj);
    if (!grid)
      return true;
    BSplineSolid h;
    if (!fromControlNet(grid, h, error))
      return false;
    patches.push_back(std::move(h));
    return true;
  };
  if (auto* cds = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cds->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      if (!take(it->GetCurrentDataObject()))
        return false;
  }
  else if (!take(data))
    return false;
  if (patches.empty())
  {
    error = "input holds no B-spline control net (vtkStructuredGrid with 'Degrees' and knots)";
    return false;
  }
  return true;
}

vtkSmartPointer<vtkUnstructuredGrid> toBezierHexahedra(const std::vector<BSplineSolid>& patches)
{
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIntArray> degrees;
  degrees->SetName("HigherOrderDegrees");
  degrees->SetNumberOfComponents(3);
  vtkNew<vtkIntArray> pid;
  pid->SetName("PatchId");
  for (size_t p = 0; p < patches.size(); ++p)
    for (const BezierElement& e : extractBezier(patches[p]))
    {
      const auto& q = e.degree;
      const vtkIdType nPts = (q[0] + 1) * (q[1] + 1) * (q[2] + 1);
      std::vector<vtkIdType> ids(nPts);
      const vtkIdType base = pts->GetNumberOfPoints();
      for (int c = 0; c <= q[2]; ++c)
        for (int b = 0; b <= q[1]; ++b)
          for (int a = 0; a <= q[0]; ++a)
          {
            const Eigen::RowVector3d x = e.coefs.row(a + (q[0] + 1) * (b + (q[1] + 1) * c));
            const int vtkIndex = vtkHigherOrderHexahedron::PointIndexFromIJK(a, b, c, q.data());
            pts->InsertNextPoint(x[0], x[1], x[2]);
            ids[vtkIndex] = base + (a + (q[0] + 1) * (b + (q[1] + 1) * c));
          }
      cells->InsertNextCell(nPts, ids.data());
      degrees->InsertNextTuple3(q[0], q[1], q[2]);
      pid->InsertNextValue(static_cast<int>(p));
    }
  ug->SetPoints(pts);
  ug->SetCells(VTK_BEZIER_HEXAHEDRON, cells);
  ug->GetCellData()->AddArray(degrees);
  ug->GetCellData()->SetHigherOrderDegrees(degrees);
  ug->GetCellData()->AddArray(pid);
  return ug;
}

vtkSmartPointer<vtkPolyData> toKnotLines(const std::vector<BSplineSolid>& patches, int pointsPerEdge)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> pid, direction;
  pid->SetName("PatchId");
  direction->SetName("Direction");
  vtkNew<vtkIdTypeArray> cells;
  cells->SetName("BezierCells");
  cells->SetNumberOfComponents(4);
  const int steps = pointsPerEdge - 1;
  vtkIdType firstCell = 0; // of the patch, in toBezierHexahedra's order (element 0 fastest)
  for (size_t p = 0; p < patches.size(); ++p)
  {
    std::array<int, 3> elements;
    for (int d = 0; d < 3; ++d)
      elements[d] = static_cast<int>(patches[p].basis[d].breaks().size()) - 1;
    for (const KnotLine& line : knotLines(patches[p], pointsPerEdge))
    {
      const int d = line.direction;
      const int a = d == 0 ? 1 : 0, b = d == 2 ? 1 : 2;
      const vtkIdType base = pts->GetNumberOfPoints();
      for (Eigen::Index r = 0; r < line.points.rows(); ++r)
        pts->InsertNextPoint(line.points(r, 0), line.points(r, 1), line.points(r, 2));
      for (int e = 0; e < elements[d]; ++e)
      {
        lines->InsertNextCell(pointsPerEdge);
        for (int s = 0; s <= steps; ++s)
          lines->InsertCellPoint(base + e * steps + s);
        pid->InsertNextValue(static_cast<int>(p));
        direction->InsertNextValue(d);
        // The elements on either side of the edge in the two other directions.
        vtkIdType adjacent[4] = { -1, -1, -1, -1 };
        int n = 0;
        for (int eb : { line.breaks[1] - 1, line.breaks[1] })
          for (int ea : { line.breaks[0] - 1, line.breaks[0] })
          {
            if (ea < 0 || ea >= elements[a] || eb < 0 || eb >= elements[b])
              continue;
            std::array<int, 3> ijk;
            ijk[d] = e;
            ijk[a] = ea;
            ijk[b] = eb;
            adjacent[n++] = firstCell + ijk[0] + elements[0] * (ijk[1] + elements[1] * ijk[2]);
          }
        cells->InsertNextTypedTuple(adjacent);
      }
    }
    firstCell += static_cast<vtkIdType>(elements[0]) * elements[1] * elements[2];
  }
  out->SetPoints(pts);
  out->SetLines(lines);
  out->GetCellData()->AddArray(pid);
  out->GetCellData()->AddArray(direction);
  out->GetCellData()->AddArray(cells);
  return out;
}

namespace
{
// The three first-derivative polynomials (hodographs) of a tensor Bézier map: in direction d,
// degree p_d - 1 with coefficients p_d (P_{i+e_d} - P_i). The derivatives are with respect to
// the cell's local coordinates; the scaled Jacobian is invariant under the positive scaling to
// the patch's parameters, so no rescaling is needed.
struct Hodographs
{
  std::array<Eigen::MatrixXd, 3> coefs;
  std::array<std::array<int, 3>, 3> degree;
};

Hodographs hodographs(const Eigen::MatrixXd& P, const std::array<int, 3>& p)
{
  Hodographs h;
  for (int d = 0; d < 3; ++d)
  {
    std::array<int, 3> r = p;
    r[d] -= 1;
    std::array<int, 3> step{ 0, 0, 0 };
    step[d] = 1;
    h.degree[d] = r;
    h.coefs[d].resize((r[0] + 1) * (r[1] + 1) * (r[2] + 1), 3);
    auto flat = [&](int a, int b, int c) { return a + (p[0] + 1) * (b + (p[1] + 1) * c); };
    for (int c = 0; c <= r[2]; ++c)
      for (int b = 0; b <= r[1]; ++b)
        for (int a = 0; a <= r[0]; ++a)
          h.coefs[d].row(a + (r[0] + 1) * (b + (r[1] + 1) * c)) = p[d] *
            (P.row(flat(a + step[0], b + step[1], c + step[2])) - P.row(flat(a, b, c)));
  }
  return h;
}
} // namespace

void addScaledJacobian(vtkUnstructuredGrid* ug)
{
  vtkNew<vtkDoubleArray> sj;
  sj->SetName("ScaledJacobian");
  sj->SetNumberOfTuples(ug->GetNumberOfPoints());
  sj->Fill(0.0);
  vtkDataArray* degrees = ug->GetCellData()->GetHigherOrderDegrees();
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < ug->GetNumberOfCells(); ++cell)
  {
    if (ug->GetCellType(cell) != VTK_BEZIER_HEXAHEDRON || !degrees)
      continue;
    double q[3];
    degrees->GetTuple(cell, q);
    const std::array<int, 3> p{ static_cast<int>(q[0]), static_cast<int>(q[1]),
      static_cast<int>(q[2]) };
    if (p[0] < 1 || p[1] < 1 || p[2] < 1)
      continue;
    ug->GetCellPoints(cell, ids);
    // Cell points in lexicographic (a fastest) order from VTK's node order.
    Eigen::MatrixXd P((p[0] + 1) * (p[1] + 1) * (p[2] + 1), 3);
    std::vector<vtkIdType> lexIds(P.rows());
    for (int c = 0; c <= p[2]; ++c)
      for (int b = 0; b <= p[1]; ++b)
        for (int a = 0; a <= p[0]; ++a)
        {
          const int lex = a + (p[0] + 1) * (b + (p[1] + 1) * c);
          lexIds[lex] = ids->GetId(vtkHigherOrderHexahedron::PointIndexFromIJK(a, b, c, p.data()));
          double x[3];
          ug->GetPoint(lexIds[lex], x);
          P.row(lex) << x[0], x[1], x[2];
        }
    const Hodographs h = hodographs(P, p);
    for (int c = 0; c <= p[2]; ++c)
      for (int b = 0; b <= p[1]; ++b)
        for (int a = 0; a <= p[0]; ++a)
        {
          const Eigen::Vector3d s(double(a) / p[0], double(b) / p[1], double(c) / p[2]);
          Eigen::Matrix3d J;
          for (int d = 0; d < 3; ++d)
            J.col(d) = evaluateBernstein3(h.coefs[d], h.degree[d], s).transpose();
          sj->SetValue(lexIds[a + (p[0] + 1) * (b + (p[1] + 1) * c)], scaledJacobian(J));
        }
  }
  ug->GetPointData()->AddArray(sj);
  ug->GetPointData()->SetActiveScalars("ScaledJacobian");
}

vtkSmartPointer<vtkUnstructuredGrid> mergeSharedNodes(vtkUnstructuredGrid* ug)
{
  vtkNew<vtkStaticCleanUnstructuredGrid> clean;
  clean->SetInputData(ug);
  clean->ToleranceIsAbsoluteOff();
  clean->SetTolerance(1e-9);
  clean->RemoveUnusedPointsOff();
  clean->ProduceMergeMapOn();
  clean->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  clean->Update();
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(clean->GetOutput());
  vtkDataArray* map = out->GetFieldData()->GetArray("PointMergeMap");
  vtkDataArray* sj = ug->GetPointData()->GetArray("ScaledJacobian");
  if (map && sj)
  {
    vtkNew<vtkDoubleArray> least;
    least->SetName("ScaledJacobian");
    least->SetNumberOfTuples(out->GetNumberOfPoints());
    least->Fill(std::numeric_limits<double>::infinity());
    for (vtkIdType i = 0; i < map->GetNumberOfTuples(); ++i)
    {
      const auto to = static_cast<vtkIdType>(map->GetTuple1(i));
      least->SetValue(to, std::min(least->GetValue(to), sj->GetTuple1(i)));
    }
    out->GetPointData()->RemoveArray("ScaledJacobian");
    out->GetPointData()->AddArray(least);
    out->GetPointData()->SetActiveScalars("ScaledJacobian");
  }
  out->GetFieldData()->RemoveArray("PointMergeMap");
  return out;
}

void addBoundaryDistance(vtkDataObject* d, const TwoSidedDistance& distance, double seconds)
{
  auto add = [d](const char* name, const double* values, int components) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(components);
    a->InsertNextTuple(values);
    d->GetFieldData()->AddArray(a);
  };
  add("BoundaryDistanceMeshToSolid", &distance.meshToSolidMax, 1);
  add("BoundaryDistanceSolidToMesh", &distance.solidToMeshMax, 1);
  add("BoundaryDistanceSolidToMeshRMS", &distance.solidToMeshRms, 1);
  add("BoundaryDistanceMeshToSolidAt", distance.meshToSolidAt.data(), 3);
  add("BoundaryDistanceSolidToMeshAt", distance.solidToMeshAt.data(), 3);
  add("BoundaryDistanceSeconds", &seconds, 1);
}

void addFitMeasures(vtkDataObject* d, int degree, const FitError& fit, const KinkStats& kinks,
  const TwoSidedDistance& distance, double distanceSeconds)
{
  const auto add = [d](const char* name, double value) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    d->GetFieldData()->AddArray(a);
  };
  add("Degree", degree);
  add("FittingErrorRMS", fit.rmsRel);
  add("FittingErrorMax", fit.maxRel);
  add("G1KinkMean", kinks.meanDeg);
  add("G1KinkMax", kinks.maxDeg);
  addBoundaryDistance(d, distance, distanceSeconds);
}

} // namespace vtk
} // namespace pillow
