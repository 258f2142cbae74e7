#include "PillowPartitionData.h"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkCompositeDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>

#include <string>

namespace pillow
{
namespace vtk
{

namespace
{
vtkSmartPointer<vtkDoubleArray> toArray(const Eigen::MatrixX3d& m, const char* name)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(m.rows());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    a->SetTuple3(i, m(i, 0), m(i, 1), m(i, 2));
  return a;
}

bool fromArray(vtkUnstructuredGrid* g, const char* name, Eigen::MatrixX3d& m)
{
  vtkDataArray* a = g->GetPointData()->GetArray(name);
  if (!a || a->GetNumberOfComponents() != 3 || a->GetNumberOfTuples() != g->GetNumberOfPoints())
    return false;
  m.resize(a->GetNumberOfTuples(), 3);
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    for (int c = 0; c < 3; ++c)
      m(i, c) = a->GetComponent(i, c);
  return true;
}
} // namespace

const char* pillowBlockName(int block)
{
  static const char* const names[kPillowBlocks] = { "Core", "-X", "+X", "-Y", "+Y", "-Z", "+Z" };
  return names[block];
}

vtkSmartPointer<vtkMultiBlockDataSet> partitionToVTK(const PillowPartitionResult& partition)
{
  auto mb = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  const int blocks = static_cast<int>(partition.blocks.size());
  mb->SetNumberOfBlocks(static_cast<unsigned>(blocks));
  for (int b = 0; b < blocks; ++b)
  {
    const PillowSubVolume& sub = partition.blocks[b];
    vtkNew<vtkUnstructuredGrid> g;
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    pts->SetNumberOfPoints(sub.mesh.vertices.rows());
    for (Eigen::Index i = 0; i < sub.mesh.vertices.rows(); ++i)
      pts->SetPoint(i, sub.mesh.vertices(i, 0), sub.mesh.vertices(i, 1), sub.mesh.vertices(i, 2));
    g->SetPoints(pts);
    vtkNew<vtkCellArray> cells;
    for (Eigen::Index t = 0; t < sub.mesh.tets.rows(); ++t)
    {
      const vtkIdType ids[4] = { sub.mesh.tets(t, 0), sub.mesh.tets(t, 1), sub.mesh.tets(t, 2),
        sub.mesh.tets(t, 3) };
      cells->InsertNextCell(4, ids);
    }
    g->SetCells(VTK_TETRA, cells);
    g->GetPointData()->AddArray(toArray(sub.blockCoords, "BlockCoords"));
    g->GetPointData()->AddArray(toArray(sub.cubeCoords, "CubeCoords"));
    mb->SetBlock(b, g);
    const std::string name = blocks == kPillowBlocks ? pillowBlockName(b) : "Block " + std::to_string(b);
    mb->GetMetaData(static_cast<unsigned>(b))->Set(vtkCompositeDataSet::NAME(), name.c_str());
  }
  return mb;
}

bool partitionFromVTK(vtkDataObject* data, PillowPartitionResult& partition, std::string& error)
{
  auto* mb = vtkMultiBlockDataSet::SafeDownCast(data);
  if (!mb || mb->GetNumberOfBlocks() != kPillowBlocks)
  {
    error = "input is not a pillow partition (a multiblock of 7 sub-volume tet meshes)";
    return false;
  }
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    auto* g = vtkUnstructuredGrid::SafeDownCast(mb->GetBlock(b));
    PillowSubVolume& sub = partition.blocks[b];
    if (!g || g->GetNumberOfCells() == 0)
    {
      error = std::string("partition block ") + pillowBlockName(b) + " is missing or empty";
      return false;
    }
    if (!fromArray(g, "BlockCoords", sub.blockCoords) || !fromArray(g, "CubeCoords", sub.cubeCoords))
    {
      error = std::string("partition block ") + pillowBlockName(b) +
        " lacks the point arrays BlockCoords and CubeCoords (3 components)";
      return false;
    }
    sub.mesh.vertices.resize(g->GetNumberOfPoints(), 3);
    for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i)
    {
      double x[3];
      g->GetPoint(i, x);
      sub.mesh.vertices.row(i) = Eigen::RowVector3d(x[0], x[1], x[2]);
    }
    sub.mesh.tets.resize(g->GetNumberOfCells(), 4);
    for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c)
    {
      if (g->GetCellType(c) != VTK_TETRA)
      {
        error = std::string("partition block ") + pillowBlockName(b) + " has a non-tetrahedral cell";
        return false;
      }
      vtkIdType n;
      const vtkIdType* ids;
      g->GetCellPoints(c, n, ids);
      for (int k = 0; k < 4; ++k)
        sub.mesh.tets(c, k) = static_cast<int>(ids[k]);
    }
  }
  return true;
}

} // namespace vtk
} // namespace pillow
