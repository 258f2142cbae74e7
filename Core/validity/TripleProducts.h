// Triple products a·(b×c) of unit vectors drawn from three sets: the pieces of the Proposition 3
// tests (prop3Holds) and of ConeValidity's re-tests of a move. An enclosing cone per set, a
// lower bound of every triple product over three cones, and the exact test of all triples.
#pragma once

#include "validity/Propositions.h"

#include <vector>

namespace pillow
{

// The circular-cone bound must clear this to count as a proof.
constexpr double kBoundMargin = 1e-12;

/// The enclosing cone of a set whose axis is the set's normalized sum (axis UnitX, cosine -1
/// when the sum vanishes).
SetCone sumCone(const Vectors& v);

/// Lower bound of a·(b×c) over all unit a, b, c within the cones k[0], k[1], k[2] (-1 when a
/// cone is not within an open hemisphere).
double coneBound(const SetCone* k);

/// True when t·(y×z) > 0 for every t of vs, y of b and z of c.
bool triplesPositive(const Vectors& vs, const Vectors& b, const Vectors& c);

/// The vectors v[i] for i in idx, in that order.
Vectors select(const Vectors& v, const std::vector<int>& idx);

} // namespace pillow
