// vtkTetGenMesh: surfaces in, valid tet meshes out with the input as their exact boundary
// (TetGen switch Y), repairs reported in field data "InputNotes", tet meshes validated and
// normalized, bad input (the corpus Testing/Data/bad/*.vtu and in-memory cases) giving one
// error message and an empty output.
#include "../Core/TestSurfaces.h"
#include "mesh/MeshValidation.h"
#include "mesh/SurfaceRepair.h"
#include "PillowMeshConversion.h"
#include "vtkTetGenMesh.h"

#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace pillow;
namespace pv = pillow::vtk;

namespace
{
// Collects the messages of vtkErrorMacro (an observed ErrorEvent is not printed): the text
// after "ERROR: In file, line n\nclass (address): ", without the trailing newlines.
class ErrorCatcher : public vtkCommand
{
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    std::string text = static_cast<const char*>(data);
    const size_t start = text.find("): ");
    if (start != std::string::npos)
      text = text.substr(start + 3);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
      text.pop_back();
    messages.push_back(text);
  }
  std::vector<std::string> messages;
};

struct FilterRun
{
  vtkSmartPointer<vtkUnstructuredGrid> output;
  std::vector<std::string> errors;
  std::vector<std::string> notes;
};

FilterRun runFilter(vtkDataObject* input, bool repair = true)
{
  vtkNew<vtkTetGenMesh> filter;
  vtkNew<ErrorCatcher> catcher;
  filter->AddObserver(vtkCommand::ErrorEvent, catcher);
  filter->SetRepair(repair);
  filter->SetInputDataObject(input);
  filter->Update();
  FilterRun r;
  r.output = filter->GetOutput();
  r.errors = catcher->messages;
  if (auto* notes = vtkStringArray::SafeDownCast(r.output->GetFieldData()->GetAbstractArray("InputNotes")))
    for (vtkIdType i = 0; i < notes->GetNumberOfValues(); ++i)
      r.notes.push_back(notes->GetValue(i));
  return r;
}

double totalVolume(const TetMesh& m)
{
  double v = 0;
  for (int t = 0; t < m.tets.rows(); ++t)
    v += tetVolume(m, t);
  return v;
}

TetMesh toCore(vtkUnstructuredGrid* grid)
{
  TetMesh m;
  std::string error;
  EXPECT_TRUE(pv::fromDataSet(grid, m, error)) << error;
  return m;
}
} // namespace

TEST(TetGenMesh, SphereKeepsItsSurfaceAsBoundary)
{
  const TriMesh s = testsurfaces::icosphere(2); // 162 vertices, 320 triangles
  const FilterRun r = runFilter(pv::toPolyData(s));
  ASSERT_TRUE(r.errors.empty()) << r.errors[0];
  const TetMesh m = toCore(r.output);
  EXPECT_TRUE(validateTetMesh(m).ok);
  // A coarse surface gets an inside of about 20000 tets (automatic MaxVolume).
  EXPECT_GT(m.tets.rows(), 15000);
  // The first vertices are the surface's, the boundary is exactly its triangles.
  const TetBoundary b = boundaryOfTetMesh(m);
  ASSERT_EQ(b.surface.triangles.rows(), 320);
  ASSERT_EQ(b.surface.vertices.rows(), 162);
  for (Eigen::Index v = 0; v < 162; ++v)
    EXPECT_EQ(m.vertices.row(v), s.vertices.row(v));
  std::vector<std::array<int, 3>> in, out;
  for (Eigen::Index t = 0; t < 320; ++t)
  {
    std::array<int, 3> a = { s.triangles(t, 0), s.triangles(t, 1), s.triangles(t, 2) };
    std::array<int, 3> c = { b.tetVertex(b.surface.triangles(t, 0)),
      b.tetVertex(b.surface.triangles(t, 1)), b.tetVertex(b.surface.triangles(t, 2)) };
    // Same orientation: rotate each so its smallest index comes first.
    std::rotate(a.begin(), std::min_element(a.begin(), a.end()), a.end());
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    in.push_back(a);
    out.push_back(c);
  }
  std::sort(in.begin(), in.end());
  std::sort(out.begin(), out.end());
  EXPECT_EQ(in, out);
  // Same boundary, so the tets fill exactly the enclosed volume.
  EXPECT_NEAR(totalVolume(m), enclosedVolume(s), 1e-12 * enclosedVolume(s));
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_EQ(r.notes[0].rfind("TetGen (pYzQq1.5a", 0), 0u) << r.notes[0];
}

TEST(TetGenMesh, InwardTriangleSoupIsRepairedFirst)
{
  const TriMesh s = testsurfaces::icosphere(1); // 42 vertices, 80 triangles
  TriMesh soup;
  soup.vertices.resize(3 * 80, 3);
  soup.triangles.resize(80, 3);
  for (int t = 0; t < 80; ++t)
    for (int c = 0; c < 3; ++c)
    {
      soup.vertices.row(3 * t + c) = s.vertices.row(s.triangles(t, 2 - c));
      soup.triangles(t, c) = 3 * t + c;
    }
  const FilterRun off = runFilter(pv::toPolyData(soup), false);
  ASSERT_EQ(off.errors.size(), 1u);
  EXPECT_NE(off.errors[0].find("are at the same position"), std::string::npos) << off.errors[0];
  EXPECT_EQ(off.output->GetNumberOfCells(), 0);

  const FilterRun r = runFilter(pv::toPolyData(soup));
  ASSERT_TRUE(r.errors.empty()) << r.errors[0];
  ASSERT_EQ(r.notes.size(), 3u);
  EXPECT_EQ(r.notes[0], "merged 198 duplicated vertices"); // 240 - 42
  EXPECT_EQ(r.notes[1], "flipped all triangles to face outward");
  const TetMesh m = toCore(r.output);
  EXPECT_EQ(boundaryOfTetMesh(m).surface.vertices.rows(), 42);
  EXPECT_NEAR(totalVolume(m), enclosedVolume(s), 1e-12);
}

TEST(TetGenMesh, NegativeTetMeshIsFlippedAndPointDataKept)
{
  TetMesh cube;
  cube.vertices.resize(9, 3);
  cube.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1, 1, 1, 1, 7, 7, 7;
  cube.tets.resize(5, 4);
  // The 5-tet split of the unit cube, every tet negatively oriented; vertex 8 unused.
  cube.tets << 0, 2, 1, 4, 1, 7, 3, 2, 1, 4, 5, 7, 2, 7, 6, 4, 1, 7, 2, 4;
  for (int t = 0; t < 5; ++t)
    if (tetVolume(cube, t) > 0)
      std::swap(cube.tets(t, 1), cube.tets(t, 2));
  auto grid = pv::toUnstructuredGrid(cube);
  vtkNew<vtkDoubleArray> id;
  id->SetName("Id");
  for (int v = 0; v < 9; ++v)
    id->InsertNextValue(10 * v);
  grid->GetPointData()->AddArray(id);
  const FilterRun r = runFilter(grid);
  ASSERT_TRUE(r.errors.empty()) << r.errors[0];
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_EQ(r.notes[0], "removed 1 vertices not used by any tet");
  EXPECT_EQ(r.notes[1], "all 5 tets were negatively oriented; flipped them");
  const TetMesh m = toCore(r.output);
  EXPECT_EQ(m.vertices.rows(), 8);
  for (int t = 0; t < 5; ++t)
    EXPECT_GT(tetVolume(m, t), 0);
  EXPECT_NEAR(totalVolume(m), 1.0, 1e-14);
  auto* kept = vtkDoubleArray::SafeDownCast(r.output->GetPointData()->GetArray("Id"));
  ASSERT_NE(kept, nullptr);
  for (vtkIdType v = 0; v < 8; ++v)
  {
    const double* p = r.output->GetPoint(v);
    EXPECT_EQ(kept->GetValue(v), 10 * (p[0] + 2 * p[1] + 4 * p[2]));
  }
}

TEST(TetGenMesh, BadTetMeshCorpusNamesTheProblem)
{
  const std::map<std::string, std::string> expected = {
    { "empty.vtu", "input has no tetrahedra" },
    { "hexahedra.vtu", "cell 0 is a hexahedron" },
    { "triangles.vtu", "cell 0 is a triangle" },
    { "nan.vtu", "vertex 4 has a NaN coordinate" },
    { "inverted.vtu", "tet 17 is inverted" },
    { "flat.vtu", "tet 6 is degenerate (flat" },
    { "two_components.vtu", "input has 2 connected components (need 1)" },
    { "touching_vertex.vtu", "non-manifold" },
    { "touching_edge.vtu", "non-manifold" },
    { "pinched_edge.vtu", "boundary is non-manifold" },
    { "torus.vtu", "genus 1" },
    { "cavity.vtu", "cavity" },
    { "duplicated_tet.vtu", "shared by 3 tets" },
    { "index_out_of_range.vtu", "references vertex 99" },
  };
  for (const auto& [file, words] : expected)
  {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName((std::string(PILLOW_SOURCE_DIR) + "/Testing/Data/bad/" + file).c_str());
    reader->Update();
    const FilterRun r = runFilter(reader->GetOutput());
    ASSERT_EQ(r.errors.size(), 1u) << file;
    EXPECT_NE(r.errors[0].find(words), std::string::npos) << file << ": " << r.errors[0];
    EXPECT_EQ(r.errors[0].find('\n'), std::string::npos) << file;
    EXPECT_EQ(r.output->GetNumberOfCells(), 0) << file;
    EXPECT_EQ(r.output->GetNumberOfPoints(), 0) << file;
  }
}

TEST(TetGenMesh, BadSurfacesGiveOneErrorAndEmptyOutput)
{
  TriMesh open = testsurfaces::icosphere(1);
  open.triangles.conservativeResize(79, 3);
  FilterRun r = runFilter(pv::toPolyData(open));
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].find("surface is not closed"), std::string::npos) << r.errors[0];
  EXPECT_EQ(r.output->GetNumberOfCells(), 0);

  vtkNew<vtkTetGenMesh> filter;
  filter->SetMaxRadiusEdgeRatio(0.5);
  vtkNew<ErrorCatcher> catcher;
  filter->AddObserver(vtkCommand::ErrorEvent, catcher);
  filter->SetInputData(pv::toPolyData(testsurfaces::icosphere(1)));
  filter->Update();
  ASSERT_EQ(catcher->messages.size(), 1u);
  EXPECT_EQ(catcher->messages[0], "MaxRadiusEdgeRatio 0.5 is out of range (0 = off, or 1 to 10)");
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);

  r = runFilter(vtkNew<vtkPolyData>().GetPointer());
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0], "input surface is empty");
  EXPECT_EQ(r.output->GetNumberOfCells(), 0);
}
