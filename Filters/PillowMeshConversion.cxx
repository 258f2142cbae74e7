#include "PillowMeshConversion.h"

#include "mesh/TriangleLabels.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCellTypes.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <array>
#include <cctype>
#include <stdexcept>
#include <string>
#include <vector>

namespace pillow
{
namespace vtk
{

namespace
{
vtkSmartPointer<vtkPoints> toPoints(const Eigen::MatrixX3d& v)
{
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(v.rows());
  for (Eigen::Index i = 0; i < v.rows(); ++i)
    pts->SetPoint(i, v(i, 0), v(i, 1), v(i, 2));
  return pts;
}

// One cell per row of an index matrix (tets or triangles).
template <int N>
vtkSmartPointer<vtkCellArray> toCells(const Eigen::Matrix<int, Eigen::Dynamic, N, Eigen::RowMajor>& ids)
{
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->AllocateExact(ids.rows(), N * ids.rows());
  vtkIdType cell[N];
  for (Eigen::Index r = 0; r < ids.rows(); ++r)
  {
    for (int k = 0; k < N; ++k)
      cell[k] = ids(r, k);
    cells->InsertNextCell(N, cell);
  }
  return cells;
}

Eigen::MatrixX3d fromPoints(vtkDataSet* data)
{
  Eigen::MatrixX3d v(data->GetNumberOfPoints(), 3);
  double p[3];
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    data->GetPoint(i, p);
    v.row(i) << p[0], p[1], p[2];
  }
  return v;
}

// "vtkHexahedron" -> "hexahedron"
std::string cellTypeName(int type)
{
  const char* name = vtkCellTypes::GetClassNameFromTypeId(type);
  std::string s = name ? name : "unknown cell";
  if (s.rfind("vtk", 0) == 0)
    s = s.substr(3);
  if (!s.empty())
    s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
  return s;
}
} // namespace

bool fromPolyData(vtkPolyData* poly, TriMesh& mesh, std::string& error)
{
  std::vector<std::array<int, 3>> tris;
  vtkCellArray* polys = poly ? poly->GetPolys() : nullptr;
  if (polys)
  {
    auto it = ::vtk::TakeSmartPointer(polys->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType k = 1; k + 1 < n; ++k)
        tris.push_back({ static_cast<int>(ids[0]), static_cast<int>(ids[k]), static_cast<int>(ids[k + 1]) });
    }
  }
  if (tris.empty())
  {
    error = poly && poly->GetNumberOfCells() > 0
      ? "input surface has no polygons (" + std::to_string(poly->GetNumberOfCells()) +
        " cells that are lines, vertices or strips)"
      : "input surface is empty";
    return false;
  }
  mesh.vertices = fromPoints(poly);
  mesh.triangles.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t t = 0; t < tris.size(); ++t)
    for (int c = 0; c < 3; ++c)
      mesh.triangles(static_cast<Eigen::Index>(t), c) = tris[t][c];
  return true;
}

bool patchIdsFromPolyData(vtkPolyData* poly, TriMesh& mesh, std::vector<int>& patchIds, std::string& error)
{
  if (!fromPolyData(poly, mesh, error))
  {
    error = "patch surface: " + error;
    return false;
  }
  vtkDataArray* ids = poly->GetCellData()->GetArray("PatchId");
  if (!ids || ids->GetNumberOfComponents() != 1)
    error = "patch surface: no cell array PatchId (one component)";
  else if (mesh.triangles.rows() != poly->GetNumberOfCells())
    error = "patch surface: every cell must be a triangle";
  else
  {
    patchIds.resize(static_cast<size_t>(mesh.triangles.rows()));
    for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
      patchIds[t] = static_cast<int>(ids->GetComponent(t, 0));
    return true;
  }
  return false;
}

void checkRunMemory(vtkDataSet* data, RunSize size)
{
  size.vertices = data ? static_cast<double>(data->GetNumberOfPoints()) : 0;
  size.tets = data ? static_cast<double>(data->GetNumberOfCells()) : 0;
  const std::string shortfall = runMemoryShortfall(size);
  if (!shortfall.empty())
    throw std::runtime_error(shortfall);
}

bool fromDataSet(vtkDataSet* data, TetMesh& mesh, std::string& error)
{
  const vtkIdType n = data ? data->GetNumberOfCells() : 0;
  vtkIdType others = 0, firstOther = -1;
  for (vtkIdType c = 0; c < n; ++c)
    if (data->GetCellType(c) != VTK_TETRA)
    {
      if (firstOther < 0)
        firstOther = c;
      others++;
    }
  if (others > 0)
  {
    error = "input is not a tetrahedral mesh: " + std::to_string(others) + " of " +
      std::to_string(n) + " cells are not tetrahedra (cell " + std::to_string(firstOther) +
      " is a " + cellTypeName(data->GetCellType(firstOther)) + ")";
    return false;
  }
  mesh.vertices = data ? fromPoints(data) : Eigen::MatrixX3d();
  mesh.tets.resize(n, 4);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < n; ++c)
  {
    data->GetCellPoints(c, ids);
    for (int k = 0; k < 4; ++k)
      mesh.tets(c, k) = static_cast<int>(ids->GetId(k));
  }
  return true;
}

vtkSmartPointer<vtkUnstructuredGrid> toUnstructuredGrid(const TetMesh& mesh)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(toPoints(mesh.vertices));
  grid->SetCells(VTK_TETRA, toCells(mesh.tets));
  return grid;
}

vtkSmartPointer<vtkPolyData> toPolyData(const TriMesh& mesh)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(toPoints(mesh.vertices));
  poly->SetPolys(toCells(mesh.triangles));
  return poly;
}

std::vector<int> boundaryLabelsFromSurface(vtkPolyData* poly, const TetBoundary& boundary)
{
  TriMesh surface;
  std::vector<int> ids;
  std::string error;
  if (!patchIdsFromPolyData(poly, surface, ids, error))
    throw std::runtime_error(error);
  CarriedLabels carried = labelsByVertexPositions(surface, ids, boundary.surface);
  if (!carried.oneToOne)
    throw std::runtime_error("patch surface does not match the mesh boundary (" + std::to_string(carried.matched) +
      " of " + std::to_string(carried.labels.size()) + " boundary triangles found; TetGenMesh's repairs and relaxation move "
      "vertices: give it the patch surface too and take its Boundary output, as run --patches does)");
  return std::move(carried.labels);
}

} // namespace vtk
} // namespace pillow
