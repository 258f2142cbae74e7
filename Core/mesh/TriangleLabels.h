// Labels of one triangle surface carried to another with the same triangles: each target
// triangle takes the label of the labelled triangle whose three vertices sit at exactly the
// same positions (a PatchId surface written from a mesh's boundary, or drawn on the surface
// the mesh was made of).
#pragma once

#include "mesh/TetMesh.h"

#include <vector>

namespace pillow
{

struct CarriedLabels
{
  std::vector<int> labels; // per triangle of the target, its twin's label (-1 where none)
  int matched = 0;         // target triangles with a twin
  bool oneToOne = false;   // every triangle of both surfaces has its twin
};

/// labels: one per triangle of `labelled`; the target triangles take them from their twins.
CarriedLabels labelsByVertexPositions(const TriMesh& labelled, const std::vector<int>& labels,
  const TriMesh& target);

} // namespace pillow
