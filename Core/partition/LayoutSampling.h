// The sub-volumes of a layout's blocks (BlockLayout.h) sampled through a map of the domain into
// the solid: each block's local cube as a lattice of n×n×n cubes of 6 tets (CubeLattice.h),
// every lattice vertex at its domain point (the block map) and its physical point (the map).
// Neighbouring blocks' lattices meet in the same domain points, since their block maps agree on
// the common face, so curves and faces are conforming by construction.
//
// Why, for a pillowed polycube, not a cut of the tet mesh as the pillow's (PillowPartition.h):
// across a concave edge the block faces are bilinear, not planar, and a cut along them by
// inserting one surface at a time leaves the vertices where two cuts cross on chords, off the
// faces; the sampled lattice puts every face vertex on its face exactly.
//
//   PillowPartitionResult p = partitionMappedMesh(mesh, domainCoords, polycube.layout);
#pragma once

#include "layout/BlockLayout.h"
#include "mesh/TetMesh.h"
#include "partition/PillowPartitionTypes.h"

#include <functional>

namespace pillow
{

/// n lattice cubes per block edge; physicalAt(domain point) the solid's point.
PillowPartitionResult sampleLayoutBlocks(const BlockLayout& layout, int n,
  const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& physicalAt);

/// Lattice cubes per block edge so that the blocks' lattice vertices are about as many as the
/// mesh's vertices, at most 32 and at least 12: fewer data points along a block edge than its
/// control points leave the fit to the fairness term (a coarse mesh on many blocks).
int layoutSamplesPerEdge(const TetMesh& mesh, const BlockLayout& layout);

/// mesh: positively oriented tets; domain: per vertex its domain point, a map without inverted
/// tets onto the layout's domain (for a polycube: boundary onto its boundary). The blocks
/// sampled through the map's piecewise-linear interpolation, n lattice cubes per block edge
/// (0: layoutSamplesPerEdge). Throws std::runtime_error with a one-line message where the map
/// has inverted tets or does not cover a block.
PillowPartitionResult partitionMappedMesh(const TetMesh& mesh, const Eigen::MatrixX3d& domain,
  const BlockLayout& layout, int n = 0);

} // namespace pillow
