// The control-net topology of the solids of a block layout (BlockLayout.h) for knot vectors per
// direction class: which control points of different blocks are one and the same (they sample
// the same domain point), and the distinct block edges (curves) and block faces (surfaces)
// fitted before the solids (paper §5.2-5.3). Control points are sampled at the Greville
// abscissae of clamped knot vectors, one per direction class, so shared curves and faces get
// one shared grid. For the pillow (PillowLayout.h, grid M,N,K,L): 7 solids, 32 curves, 24 faces.
#pragma once

#include "layout/BlockLayout.h"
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
  bool outer = false;          // on the domain's boundary (the solid's outer surface)
};

struct PillowTopology
{
  int degree = 3;
  std::vector<int> grid; // control points per direction class (the pillow's M, N, K, L)
  // Knot vectors per direction class (the pillow's: the cube axes x, y, z and across the
  // layer); every block's are among them (blockKnots). Uniform for a grid alone.
  std::vector<KnotVector> knots;
  std::vector<std::array<int, 3>> axisClass;  // per block: the layout's direction classes
  std::vector<std::array<int, 3>> sizes;      // per block: control points per local axis
  std::vector<std::vector<int>> globalId;     // per block: local index -> global id
  int numGlobal = 0;
  std::vector<PillowEntity> curves; // the distinct block edges
  std::vector<PillowEntity> faces;  // the distinct block faces

  int numBlocks() const { return static_cast<int>(globalId.size()); }
};

/// Uniform knot vectors for a grid (x, y, z, layer); throws std::invalid_argument for a grid
/// too small for the degree.
std::array<KnotVector, 4> uniformPillowKnots(const std::array<int, 4>& grid, int degree);

/// Builds the topology on uniformPillowKnots(grid, degree).
PillowTopology buildPillowTopology(const std::array<int, 4>& grid, int degree);

/// The same on given knot vectors (x, y, z, layer: clamped on [0,1], one degree); throws
/// std::invalid_argument otherwise.
PillowTopology buildPillowTopology(const std::array<KnotVector, 4>& knots);

/// The topology of any block layout on knot vectors per direction class (clamped on [0,1], one
/// degree; throws std::invalid_argument otherwise).
PillowTopology buildTopology(const BlockLayout& layout, const std::vector<KnotVector>& classKnots);

/// The knot vectors of a block's three local axes, taken from the topology's four.
std::array<KnotVector, 3> blockKnots(const PillowTopology& topo, int block);

} // namespace pillow
