// Clamped knot vectors and the B-spline basis on them (Cox–de Boor).
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace pillow
{

/// A clamped (open, "Bézier end condition") knot vector of a given degree.
/// knots has numBasis() + degree + 1 entries, the first and last degree + 1 equal.
struct KnotVector
{
  int degree = 0;
  std::vector<double> knots;

  int numBasis() const { return static_cast<int>(knots.size()) - degree - 1; }
  double front() const { return knots[degree]; }
  double back() const { return knots[knots.size() - degree - 1]; }

  /// Index s of the knot span [knots[s], knots[s+1]) holding t, with degree <= s < numBasis();
  /// t at the right end belongs to the last non-empty span.
  int findSpan(double t) const;

  /// Values (row 0) and derivatives up to order nDerivs (row r) of the degree + 1 basis
  /// functions N_{span-degree..span} at t. (The NURBS Book, A2.3.)
  Eigen::MatrixXd basisDerivs(int span, double t, int nDerivs) const;

  /// Greville abscissae: averages of degree consecutive interior knots, one per basis function.
  std::vector<double> greville() const;

  /// Distinct knot values (element break points), front() .. back().
  std::vector<double> breaks() const;

  /// Multiplicity of the knot value t (0 when t is not a knot).
  int multiplicity(double t) const;

  /// True when the vector is non-decreasing, clamped at both ends, with inner multiplicity <= degree.
  bool isValidClamped() const;

  /// Uniform clamped knot vector on [0,1] with nCoefs basis functions (nCoefs > degree).
  static KnotVector uniformClamped(int degree, int nCoefs);

  /// Clamped knot vector on [0,1] with the given interior knots (increasing, inside (0,1)).
  static KnotVector clamped(int degree, const std::vector<double>& interior);
};

/// Boehm knot insertion on a sequence of control points (rows of P, any dimension):
/// inserts t once into kv and returns the new control points; kv is updated.
Eigen::MatrixXd insertKnot(KnotVector& kv, const Eigen::MatrixXd& P, double t);

} // namespace pillow
