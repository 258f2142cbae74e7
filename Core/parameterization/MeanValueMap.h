// The convex-combination map of a disk-like triangle patch with fixed boundary values, with
// Floater's mean-value weights (CAGD 20 (2003)): w_ij = (tan(α/2) + tan(β/2)) / |x_i - x_j|,
// α, β the angles at x_i of the two triangles at edge ij. The weights are positive, so with a
// convex boundary polygon the map is bijective (Tutte–Floater), and they reproduce linear
// functions on planar patches (a planar patch onto a plane is mapped by the identity).
#pragma once

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace pillow
{

/// x: positions of all vertices; triangles: the patch (ids into x); fixed[v] != 0 marks the
/// vertices whose value u.row(v) is given. Sets u.row(v) of every free vertex of the patch.
/// pull, when given (one per row of x), divides each weight w_ij by pull[j] > 0: still a
/// convex combination, so still bijective (StretchMinimizingMap.h reweights this way).
void meanValueMap(const Eigen::MatrixX3d& x, const std::vector<std::array<int, 3>>& triangles,
  const std::vector<char>& fixed, Eigen::MatrixX3d& u, const std::vector<double>* pull = nullptr);

} // namespace pillow
