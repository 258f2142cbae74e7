// A layout of hexahedral blocks over a parameter domain, as data: the pillowed unit cube of paper
// §5.1 (PillowLayout.h) is its one-cube case, a pillowed polycube (a core block per cell, a
// frustum per boundary square) the general one. The control-net topology (PillowTopology.h) is
// built from it alone, so nothing downstream counts blocks, curves or faces itself.
//   - Each block maps its local [0,1]^3 into the domain, right-handed.
//   - Each local axis of a block belongs to a direction class: the block axes that must carry one
//     knot vector, because blocks meet face to face with them lined up (a shared face then gets
//     one shared control grid). A grid gives the number of control points per class.
//   - Each of a block's six sides lies inside the domain or on its boundary, the solid's outer
//     surface.
#pragma once

#include "spline/BSpline.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <vector>

namespace pillow
{

struct BlockLayout
{
  int numClasses = 0;
  std::vector<std::array<int, 3>> axisClass; // per block: the direction class of each local axis
  // Per block, local axis d and side s (local coordinate s along d): on the domain's boundary.
  std::vector<std::array<std::array<bool, 2>, 3>> outerSide;
  // The domain point of a block's local point; shared control points are found by it, so blocks
  // that meet must give the same point (to rounding) on their common face.
  std::function<Eigen::Vector3d(int block, const Eigen::Vector3d& local)> toDomain;

  int numBlocks() const { return static_cast<int>(axisClass.size()); }
};

/// The layout's blocks as trilinear solids: the images of its block maps' corners (for a layout
/// of trilinear blocks, such as a pillowed polycube, the blocks themselves).
std::vector<BSplineSolid> layoutSolids(const BlockLayout& layout);

} // namespace pillow
