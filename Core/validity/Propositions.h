// The validity conditions of paper §3.1 on unit difference vectors of control grids —
// Proposition 1 (curves), 2 (surfaces), 3 (solids) — on single sets of vectors. ConeValidity
// enforces them as constraints of the GFD algorithm; ObjectPropositions checks whole objects.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <vector>

namespace pillow
{

using Vectors = std::vector<Eigen::Vector3d>;
constexpr double kHalfPi = 1.5707963267948966;

/// How Proposition 3 is evaluated. Both give the paper's decision (all triples positive).
enum class Prop3Test
{
  Exhaustive, // the paper's form: every triple (T^u, T^v, T^w) of the sub-grid
  Fast        // a rigorous circular-cone lower bound first, else triples of extreme rays only
};

/// How Proposition 2 is evaluated on a sub-control-polygon (U, V the minimum cones' axes).
enum class Prop2Test
{
  Paper,     // T^u·U > T^u·V >= 0 and T^v·V > T^v·U >= 0, as stated
  NormalSide // the proof's conclusion: (T^u × T^v)·(U × V) > 0 for every pair. Implied by the
             // paper's inequalities, also sufficient for a non-zero normal, and it accepts
             // trapezoidal nets (fanning u- or v-lines), which the stated form rejects
};

/// Prop. 1 on one span: aperture (full opening angle) of the minimum circular cone of the d
/// difference vectors < maxAperture (π/2 in the paper; π is the exact non-vanishing limit).
bool prop1Holds(const Vectors& T, double maxAperture = kHalfPi);

/// Prop. 2 on one sub-control-polygon, from its u- and v- unit difference vectors.
bool prop2Holds(const Vectors& Tu, const Vectors& Tv, Prop2Test test = Prop2Test::NormalSide);

/// Prop. 3 on one sub-grid: T^u·(T^v × T^w) > 0 for all triples of its unit difference vectors.
bool prop3Holds(const std::array<Vectors, 3>& T, Prop3Test test = Prop3Test::Fast);

/// min over all triples of T^u·(T^v × T^w) (the exhaustive form; equals the minimum over the
/// extreme rays whenever it is positive).
double minTripleProduct(const std::array<Vectors, 3>& T);

/// An enclosing circular cone of one set of unit vectors: its axis and the cosine of the
/// largest angle between the axis and a vector of the set.
struct SetCone
{
  Eigen::Vector3d axis;
  double cosine;
};

/// prop3Holds(T, test), and, when cones is given and every set is non-empty without a zero
/// vector, the enclosing cone of each set (sumCone) in cones[0..2]: ConeValidity keeps them
/// to re-test moves of the sub-grid's points.
bool prop3WithCones(const std::array<Vectors, 3>& T, Prop3Test test, SetCone* cones);

} // namespace pillow
