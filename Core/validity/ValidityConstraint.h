// The validity constraints of a GFD problem (paper §4, constraints (8)) on the rows of a
// control-point array, re-testing only what a move touches. ConeValidity (Propositions 1-3 of
// §3.1) and CertifiedValidity (det J > 0 certified on every Bézier element) implement it.
#pragma once

#include "spline/BSpline.h"

#include <vector>

namespace pillow
{

/// Constraints of a GFD problem on the rows of a control-point array (one row per point).
class ValidityConstraint
{
public:
  virtual ~ValidityConstraint() = default;
  /// Makes X the reference of acceptsMove if every enforced condition holds at X (full check)
  /// and returns true; otherwise keeps the previous reference and returns false.
  virtual bool trySetReference(const ControlPoints& X) = 0;
  /// True when every enforced condition holds at X (full check); the reference stays. A
  /// following trySetReference(X) of the same X may reuse the work.
  virtual bool accepts(const ControlPoints& X) = 0;
  /// Stops enforcing the conditions violated at X (a start that is not feasible), makes X the
  /// reference and returns how many were relaxed.
  virtual int relaxViolated(const ControlPoints& X) = 0;
  /// True when the reference with point i moved to p satisfies every enforced condition; only
  /// the conditions involving point i are re-tested.
  virtual bool acceptsMove(int i, const Eigen::Vector3d& p) = 0;
  /// Index of the first weight w of `weights` (in their order) such that acceptsMove(i,
  /// from + w d), or -1; from is point i of the reference. Implementations may share work
  /// between the weights of one line.
  virtual int firstAcceptedWeight(int i, const Eigen::Vector3d& from, const Eigen::Vector3d& d,
    const std::vector<double>& weights);
  /// firstAcceptedWeight(i, X.row(i), D.row(i), weights) for every i of points (distinct rows),
  /// each point moved alone from the reference, so the answers do not depend on the order;
  /// implementations may search the points side by side.
  virtual std::vector<int> firstAcceptedWeights(const std::vector<int>& points, const ControlPoints& X,
    const ControlPoints& D, const std::vector<double>& weights);
  /// True when firstAcceptedWeights searches its points side by side (else it saves nothing
  /// over firstAcceptedWeight one point at a time).
  virtual bool searchesSideBySide() const { return false; }
  /// Per point (row) of X: whether it is a point of an enforced condition violated at X, so
  /// none is marked exactly when accepts(X) (and a following trySetReference(X) may reuse the
  /// work). The default marks every point when X is not accepted (no condition singled out).
  virtual std::vector<char> pointsOfViolations(const ControlPoints& X);
  /// Number of conditions (enforced or not) violated at X.
  virtual int countViolations(const ControlPoints& X) = 0;
  virtual int numConditions() const = 0;
};

} // namespace pillow
