// The polycube of a solid found from its shape alone: the solid deformed towards a polycube
// (PolycubeDeformation.h), each boundary triangle labelled with the axis direction its deformed
// normal is nearest to, the labels made compact (a boundary-length term, iterated conditional
// modes, as the graph-cut labellings of PolyCut, Livesu et al. 2013), charts too small for a
// face and islands merged into a neighbour, edges between opposite directions and vertices
// where the charts do not meet as at a polycube corner repaired, each repair kept only where it
// lowers the defects around it; then
// the polycube of the labels (PolycubeFromLabels.h) with its planes from the deformed surface,
// where a finger, turned to an axis, is a bar and gets its own chain of cells.
//
//   AutomaticPolycube a = automaticPolycube(mesh, boundaryOfTetMesh(mesh));
//   a.labels      per boundary triangle 0..5, a labelling run --patches would take as given
//   a.polycube    its cells and the domain boundary the map onto it needs
#pragma once

#include "mesh/BoundarySurface.h"
#include "segmentation/PolycubeDeformation.h"
#include "segmentation/PolycubeFromLabels.h"

#include <vector>

namespace pillow
{

struct AutomaticPolycubeOptions
{
  PolycubeDeformationOptions deformation;
  double smoothness = 1.0;         // weight of chart-boundary length against normal deviation
  double smallChartShare = 0.002;  // charts below this share of the boundary's area are merged
  int repairRounds = 2000;         // merges and repairs at most (each lowers a bounded count)
};

struct AutomaticPolycube
{
  std::vector<int> labels;
  LabelledPolycube polycube;
  PolycubeDeformation deformation;
};

/// Per triangle the direction (0..5: -X +X -Y +Y -Z +Z) its normal is nearest to: a polycube
/// surface's own labelling.
std::vector<int> nearestDirectionLabels(const TriMesh& surface);

/// Labels 0..5 of the deformed surface's triangles, nearest directions compacted and repaired;
/// they may still give no polycube (polycubeFromLabels says why).
std::vector<int> polycubeLabelsOfDeformed(const TriMesh& deformed, const AutomaticPolycubeOptions& options);

/// The compacting and the repairs of polycubeLabelsOfDeformed on any labels of the surface.
std::vector<int> repairPolycubeLabels(const TriMesh& surface, std::vector<int> labels,
  const AutomaticPolycubeOptions& options);

/// mesh: positively oriented tets; boundary: boundaryOfTetMesh(mesh). Throws
/// std::runtime_error with a one-line message where the labels give no polycube.
AutomaticPolycube automaticPolycube(const TetMesh& mesh, const TetBoundary& boundary,
  const AutomaticPolycubeOptions& options = {});

} // namespace pillow
