// The mesh of `pillow check --mesh`: read with VTK's readers by file extension, validated like
// the pipeline's input, reduced to the points the fitting error is measured at — the vertices
// of the boundary surface (of a tet mesh, or the repaired closed surface `run` would mesh).
#pragma once

#include <Eigen/Dense>

#include <string>

namespace pillow
{

/// false and a one-line reason when the file cannot be read or is not a valid input mesh.
bool readMeshBoundaryPoints(const std::string& path, Eigen::MatrixX3d& points, std::string& error);

} // namespace pillow
