// Edges of a control-point array, each giving one unit difference vector: the sets of the cone
// conditions (ConeValidity) and of the cone energies of the fits are lists of them.
#pragma once

#include <utility>
#include <vector>

namespace pillow
{

using EdgeList = std::vector<std::pair<int, int>>; // (from, to): unit vector of X[to] - X[from]

} // namespace pillow
