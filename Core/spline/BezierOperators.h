// Local Bézier extraction operators (Borden, Scott, Evans, Hughes 2011): per element of a knot
// vector the matrix taking the B-spline coefficients active there to Bernstein coefficients,
// and the extraction of single elements of a solid from their (p+1)^3 control points — local
// and cheap, for re-checking the elements touched by one moved control point.
#pragma once

#include "spline/BezierExtraction.h"

#include <vector>

namespace pillow
{

/// Elements (non-empty knot spans, increasing) of a knot vector of degree p and their
/// operators: element e spans knots[span[e]] .. knots[span[e] + 1], the B-spline functions
/// active there are span[e]-p .. span[e], and bernstein = C[e] * local (C[e] is (p+1)×(p+1),
/// the transpose of Borden's C^e, whose rows express basis functions: N^e = C^e B).
struct KnotExtraction
{
  int degree = 0;
  std::vector<int> span;
  std::vector<Eigen::MatrixXd> C;
  int numElements() const { return static_cast<int>(span.size()); }
};
KnotExtraction bezierExtractionOperators(const KnotVector& kv);

/// The operators of the three directions of a solid.
using SolidExtraction = std::array<KnotExtraction, 3>;
SolidExtraction bezierExtractionOperators(const BSplineSolid& h);

/// Rows of a tensor-indexed array (row i0 + s0*(i1 + s1*i2), s = sizes) transformed along
/// direction dir: out[.., q, ..] = sum_i T(q, i) in[.., i, ..]; sizes[dir] becomes T.rows().
Eigen::MatrixXd applyAlongDirection(const Eigen::MatrixXd& in, std::array<int, 3>& sizes, int dir,
  const Eigen::MatrixXd& T);

/// Element (e0, e1, e2) of h in Bernstein form, from its (p+1)^3 control points only:
/// O(p^4) work, independent of the solid's size. ops = bezierExtractionOperators(h).
BezierElement extractElement(const BSplineSolid& h, const SolidExtraction& ops,
  const std::array<int, 3>& element);

/// Per direction the first and last element index whose shape depends on control point
/// (i, j, k): after moving it only these elements change.
std::array<std::array<int, 2>, 3> elementsOfControlPoint(const SolidExtraction& ops,
  const std::array<int, 3>& ijk);

} // namespace pillow
