// Cones of unit vectors with apex at the origin (paper §3.1): the minimum circular cone
// enclosing a set (Propositions 1-2 use its aperture and axis) and the extreme rays of the
// convex cone a set spans (an exact reduction of the all-triples test of Proposition 3).
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace pillow
{

/// A circular cone: unit axis and the cosine of the half-angle between axis and generatrix.
struct CircularCone
{
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double cosHalfAngle = 1;
  double halfAngle() const;
  /// The aperture: the full opening angle, twice the half-angle.
  double aperture() const { return 2 * halfAngle(); }
};

/// The minimum circular cone enclosing the unit vectors v (non-empty), computed exactly (up to
/// rounding) by Welzl's incremental algorithm on the sphere: the optimal cone is fixed by 1, 2
/// or 3 of the vectors. cosHalfAngle is recomputed as min_i axis·v_i, so the cone always
/// contains every v_i; it is <= 0 exactly when the vectors lie in no open hemisphere.
CircularCone minimumEnclosingCone(const std::vector<Eigen::Vector3d>& v);

/// An axis a with a·v_i > 0 for all i (the normalized sum when that works, else the minimum
/// cone's axis); false when the vectors lie in no open hemisphere (or one is zero).
bool openHemisphereAxis(const std::vector<Eigen::Vector3d>& v, Eigen::Vector3d& axis);

/// Indices (into v) of the extreme rays of the pointed convex cone spanned by v: every v_i is a
/// non-negative combination of them. Found as the convex hull of the central (gnomonic)
/// projection of v onto a plane tangent to the unit sphere, which maps great circles to lines.
/// Returns false when the cone is not pointed (v lies in no open hemisphere).
bool extremeRays(const std::vector<Eigen::Vector3d>& v, std::vector<int>& rays);

} // namespace pillow
