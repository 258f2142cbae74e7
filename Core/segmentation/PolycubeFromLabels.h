// The polycube of a boundary labelled with the six directions ±X, ±Y, ±Z (a polycube
// labelling), and what the map onto it needs (DomainBoundary.h). The charts, connected regions
// of one label, become the polycube's faces, each on a plane of its axis; where three charts
// meet is a corner, where two meet a chain along the edge between two corners. Each chart's
// plane is the mean of its triangles' coordinate along its axis, quantized per axis: the planes
// in their order, consecutive ones a whole number of cells apart (the gap over the median gap
// of all axes, rounded, 1 to kMaxCellsPerGap), so a long part gets a chain of cells. The cells
// are the unit cubes inside the charts (ray parity); the labelling is refused where charts of
// one axis meet, more or fewer than three charts meet at a corner, two charts meet along a
// loop, or the quantized charts do not bound the cells.
#pragma once

#include "layout/PillowedPolycube.h"
#include "mesh/TetMesh.h"
#include "segmentation/DomainBoundary.h"

#include <vector>

namespace pillow
{

constexpr int kMaxCellsPerGap = 4;

struct LabelledPolycube
{
  PolycubeCells cells;
  DomainBoundary boundary;         // its squares the charts (squareOfTriangle: the chart)
  std::vector<double> fittedPlane; // per chart: its triangles' mean coordinate along its axis
};

/// surface: a closed, oriented boundary surface; label: per triangle 0..5 (-X +X -Y +Y -Z +Z).
/// Throws std::runtime_error with a one-line message where the labels give no polycube.
LabelledPolycube polycubeFromLabels(const TriMesh& surface, const std::vector<int>& label);

} // namespace pillow
