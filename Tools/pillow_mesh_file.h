// The mesh of `pillow check --mesh`: read with VTK's readers by file extension, validated like
// the pipeline's input, reduced to what the boundary distance is measured on — the boundary
// surface (of a tet mesh, or the repaired closed surface `run` would mesh).
#pragma once

#include "mesh/TetMesh.h"

#include <string>

namespace pillow
{

/// false and a one-line reason when the file cannot be read or is not a valid input mesh (its
/// header checked first: io/MeshFileHeader.h).
bool readMeshBoundary(const std::string& path, TriMesh& boundary, std::string& error);

} // namespace pillow
