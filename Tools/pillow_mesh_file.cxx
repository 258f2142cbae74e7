#include "pillow_mesh_file.h"

#include "io/MeshFileHeader.h"
#include "mesh/BoundarySurface.h"
#include "mesh/MeshValidation.h"
#include "mesh/SurfaceRepair.h"
#include "PillowMeshConversion.h"

#include <vtkDataSet.h>
#include <vtkDataSetReader.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkOutputWindow.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkStringOutputWindow.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace pillow
{

namespace
{

std::string lowerExtension(const std::string& path)
{
  const size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// The first error VTK logged into `window`, without its "ERROR: In file, line" header and
// "vtkClass (0x...): " prefix; empty when there was none.
std::string firstError(vtkStringOutputWindow* window)
{
  std::istringstream text(window->GetOutput());
  std::string line;
  bool inError = false;
  while (std::getline(text, line))
  {
    if (inError && !line.empty())
    {
      const size_t prefix = line.find("): ");
      return prefix == std::string::npos ? line : line.substr(prefix + 3);
    }
    inError = line.rfind("ERROR:", 0) == 0;
  }
  return "";
}

template <typename Reader>
vtkSmartPointer<vtkDataSet> readWith(const std::string& path, std::string& error)
{
  // Reader errors are multi-line texts on stderr (and in VTK's log); collect them instead, to
  // report the first in one line.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<vtkStringOutputWindow> window;
  vtkSmartPointer<vtkOutputWindow> previous = vtkOutputWindow::GetInstance();
  vtkOutputWindow::SetInstance(window);
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkOutputWindow::SetInstance(previous);
  error = firstError(window);
  vtkSmartPointer<vtkDataSet> out = vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  return error.empty() ? out : nullptr;
}

// The reader ParaView would pick for these extensions; nullptr and a reason otherwise.
vtkSmartPointer<vtkDataSet> readDataSet(const std::string& path, std::string& error)
{
  const std::string ext = lowerExtension(path);
  if (ext == ".vtu")
    return readWith<vtkXMLUnstructuredGridReader>(path, error);
  if (ext == ".vtp")
    return readWith<vtkXMLPolyDataReader>(path, error);
  if (ext == ".vtk")
    return readWith<vtkDataSetReader>(path, error);
  if (ext == ".stl")
    return readWith<vtkSTLReader>(path, error);
  if (ext == ".ply")
    return readWith<vtkPLYReader>(path, error);
  if (ext == ".obj")
    return readWith<vtkOBJReader>(path, error);
  error = "no mesh reader for this file type (.vtu .vtp .vtk .stl .ply .obj)";
  return nullptr;
}

bool repairedSurface(vtkPolyData* poly, TriMesh& boundary, std::string& error)
{
  TriMesh surface;
  if (!vtk::fromPolyData(poly, surface, error))
    return false;
  const ValidationResult r = repairSurface(surface, boundary);
  if (!r.ok)
  {
    error = r.message;
    return false;
  }
  return true;
}

bool tetMeshBoundary(vtkDataSet* data, TriMesh& boundary, std::string& error)
{
  TetMesh raw, mesh;
  std::vector<int> vertexMap;
  if (!vtk::fromDataSet(data, raw, error))
    return false;
  const ValidationResult r = prepareTetMesh(raw, mesh, vertexMap);
  if (!r.ok)
  {
    error = r.message;
    return false;
  }
  boundary = boundaryOfTetMesh(mesh).surface;
  return true;
}

} // namespace

bool readMeshBoundary(const std::string& path, TriMesh& boundary, std::string& error)
{
  if (!std::ifstream(path).good())
  {
    error = "cannot read the file";
    return false;
  }
  RunSize meshOnly;
  meshOnly.blocks = 0;
  error = meshFileShortfall(path, meshOnly);
  if (!error.empty())
    return false;
  const vtkSmartPointer<vtkDataSet> data = readDataSet(path, error);
  if (!data)
  {
    if (error.empty())
      error = "the reader gave no data set";
    return false;
  }
  if (auto* poly = vtkPolyData::SafeDownCast(data))
    return repairedSurface(poly, boundary, error);
  return tetMeshBoundary(data, boundary, error);
}

} // namespace pillow
