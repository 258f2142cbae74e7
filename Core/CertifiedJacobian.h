// Certified sign of det J on Bézier elements. det J = H_u · (H_v × H_w) of an element of degree
// (p0, p1, p2) is a polynomial of degree (3p0-1, 3p1-1, 3p2-1); its exact Bernstein
// coefficients bound it (convex hull property): all > 0 proves det J > 0 on the element, a
// corner coefficient (an exact value) <= 0 proves the opposite, otherwise de Casteljau
// subdivision tightens the bounds. This goes beyond the paper's sufficient control-net
// condition (Proposition 3): it is exact in the limit and also detects non-positivity.
#pragma once

#include "BezierOperators.h"

#include <vector>

namespace pillow
{

/// Bernstein coefficients of H_u, H_v, H_w on the element (derivatives with respect to the
/// solid's parameters, not the local [0,1] ones); D[d] has degree p - e_d, same row index.
std::array<ControlPoints, 3> derivativeBernstein(const BezierElement& e);

/// det J of an element as a tensor Bernstein polynomial over the element's local [0,1]^3:
/// coefs index a + (N0+1)*(b + (N1+1)*c), degree N = 3p - 1 per direction.
struct JacobianPolynomial
{
  std::array<int, 3> degree{};
  Eigen::VectorXd coefs;
};
JacobianPolynomial jacobianDeterminantBernstein(const BezierElement& e);
/// The same from derivativeBernstein(e) (for callers that also need the derivatives).
JacobianPolynomial jacobianDeterminantBernstein(const std::array<ControlPoints, 3>& D,
  const std::array<int, 3>& elementDegree);

enum class JacobianSign
{
  Positive,    // det J > 0 proven on the whole element
  NonPositive, // a point with det J <= 0 was found (minPoint)
  Undecided    // neither within the subdivision depth
};

struct ElementCertificate
{
  JacobianSign sign = JacobianSign::Undecided;
  double lowerBound = 0; // min of the Bernstein coefficients over the final pieces: det J >= it
  double minValue = 0;   // lowest exact det J value met (at a piece corner)
  Eigen::Vector3d minPoint = Eigen::Vector3d::Zero(); // its local coordinates in [0,1]^3
  int depth = 0;         // deepest subdivision used (number of binary splits on a path)
  int pieces = 0;        // pieces examined
};

/// Certificate of det J >= 0 by subdivision: each split halves one direction, the one where the
/// coefficients' second differences (the gap between coefficients and values) are largest;
/// at most maxDepth splits on any path (so at most 2^maxDepth leaves).
ElementCertificate certifyJacobian(const JacobianPolynomial& detJ, int maxDepth);

/// One element: certifyJacobian(jacobianDeterminantBernstein(e), maxDepth). For local checks
/// after moving a control point use extractElement and elementsOfControlPoint.
ElementCertificate certifyElement(const BezierElement& e, int maxDepth = 6);

/// Every element of h, element index 0 fastest (the order of extractBezier).
std::vector<ElementCertificate> certifySolid(const BSplineSolid& h, int maxDepth = 6);

} // namespace pillow
