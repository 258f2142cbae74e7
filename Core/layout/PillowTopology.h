// The control-net topology of the 7 pillow solids for a grid M,N,K,L and a degree: which
// control points of different blocks are one and the same (they sample the same cube point),
// and the 32 block edges (curves) and 24 block faces (surfaces) fitted before the solids
// (paper §5.2-5.3). Control points are sampled at the Greville abscissae of clamped knot
// vectors, one per cube axis and one across the pillow layer, so shared curves and faces get
// one shared grid.
#pragma once

#include "layout/PillowLayout.h"
#include "spline/KnotVector.h"

#include <array>
#include <vector>

namespace pillow
{

/// One block edge or face as seen from the block it is taken from.
struct PillowEntity
{
  int block = 0;               // the block whose local parameters describe it
  std::array<int, 3> fixedAt{ -1, -1, -1 }; // per local direction: -1 free, else 0 or 1 (side)
  std::vector<int> free;       // the free local directions, in order (1 for a curve, 2 for a face)
  std::vector<int> globalIds;  // control points, first free direction fastest
  std::array<int, 2> sizes{ 1, 1 };
  bool outer = false;          // on the boundary of the cube (the solid's outer surface)
};

struct PillowTopology
{
  int degree = 3;
  std::array<int, 4> grid{};
  // Knot vectors along the cube axes x, y, z and across the pillow layer (the frusta's third
  // local axis); every block's are among them (blockKnots). Uniform for a grid alone.
  std::array<KnotVector, 4> knots;
  std::array<std::array<int, 3>, kPillowBlocks> sizes{};
  std::array<std::vector<int>, kPillowBlocks> globalId; // per block: local index -> global id
  int numGlobal = 0;
  std::vector<PillowEntity> curves; // the 32 block edges
  std::vector<PillowEntity> faces;  // the 24 block faces
};

/// Uniform knot vectors for a grid (x, y, z, layer); throws std::invalid_argument for a grid
/// too small for the degree.
std::array<KnotVector, 4> uniformPillowKnots(const std::array<int, 4>& grid, int degree);

/// Builds the topology on uniformPillowKnots(grid, degree).
PillowTopology buildPillowTopology(const std::array<int, 4>& grid, int degree);

/// The same on given knot vectors (x, y, z, layer: clamped on [0,1], one degree); throws
/// std::invalid_argument otherwise.
PillowTopology buildPillowTopology(const std::array<KnotVector, 4>& knots);

/// The knot vectors of a block's three local axes, taken from the topology's four.
std::array<KnotVector, 3> blockKnots(const PillowTopology& topo, int block);

} // namespace pillow
