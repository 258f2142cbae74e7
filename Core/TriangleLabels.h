// Labels of one triangle surface carried to another with the same triangles: each target
// triangle takes the label of the labelled triangle whose three vertices sit at exactly the
// same positions (a PatchId surface written from a mesh's boundary, or drawn on the surface
// the mesh was made of).
#pragma once

#include "TetMesh.h"

#include <vector>

namespace pillow
{

/// labels: one per triangle of `labelled`. Returns per triangle of `target` the label of its
/// twin in `labelled` (-1 where none) and, in `matched`, how many have one; the two surfaces
/// correspond one to one when matched equals both triangle counts.
std::vector<int> labelsByVertexPositions(const TriMesh& labelled, const std::vector<int>& labels,
  const TriMesh& target, int& matched);

} // namespace pillow
