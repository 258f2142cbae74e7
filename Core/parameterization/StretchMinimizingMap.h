// Beyond ref. [20]: the stretch-minimizing reweighting of a convex-combination map (Yoshizawa,
// Belyaev, Seidel, "A fast and simple stretch-minimizing mesh parameterization", SMI 2004).
// The mean-value map crowds protrusions (a wing, a finger) into a tiny part of the face, far
// below one knot span of the solids. With σ(v) the L2 stretch (Sander et al. 2001) of the map
// from the parameter plane to the surface, area-averaged over the triangles at v, each round
// divides the weights w_ij by σ(v_j) and solves again: vertices move away from where the
// parameterization is stretched, towards equal 3D area per parameter area. The weights stay
// positive, so every round is bijective onto a convex boundary.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace pillow
{

struct StretchMinimizingReport
{
  int rounds = 0;            // reweighted solves kept
  double stretchBefore = 0;  // area-weighted L2 stretch of the mean-value map, relative to
  double stretchAfter = 0;   // the isometric value sqrt(area(x) / area(u)) (1: no distortion)
};

/// As meanValueMap (MeanValueMap.h), then at most maxRounds reweighted solves, kept while the
/// total L2 stretch decreases. axis: the coordinate of u that is constant on the patch (the
/// map lies in the other two). Sets u.row(v) of every free vertex of the patch.
StretchMinimizingReport stretchMinimizingMap(const Eigen::MatrixX3d& x,
  const std::vector<std::array<int, 3>>& triangles, const std::vector<char>& fixed, int axis,
  int maxRounds, Eigen::MatrixX3d& u);

} // namespace pillow
