// Certified sign of det J on Bézier elements. det J = H_u · (H_v × H_w) of an element of degree
// (p0, p1, p2) is a polynomial of degree (3p0-1, 3p1-1, 3p2-1); its exact Bernstein
// coefficients bound it (convex hull property): all > 0 proves det J > 0 on the element, a
// corner coefficient (an exact value) <= 0 proves the opposite, otherwise de Casteljau
// subdivision tightens the bounds. This goes beyond the paper's sufficient control-net
// condition (Proposition 3): it is exact in the limit and also detects non-positivity.
#pragma once

#include "spline/BezierOperators.h"

#include <vector>

namespace pillow
{

/// Bernstein coefficients of H_u, H_v, H_w on the element (derivatives with respect to the
/// solid's parameters, not the local [0,1] ones); D[d] has degree p - e_d, same row index.
std::array<ControlPoints, 3> derivativeBernstein(const BezierElement& e);

/// The degrees of the derivative along local direction d of a polynomial of degrees p.
std::array<int, 3> derivativeDegree(const std::array<int, 3>& p, int d);

/// Largest norms of the Bernstein coefficients of H_u, H_v, H_w on the element. A Bernstein
/// coefficient of a product is a convex combination of products of the factors' coefficients,
/// so products of these bound the coefficients of det J and of its changes.
Eigen::Vector3d derivativeBounds(const BezierElement& e);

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

/// det J coefficients of elements of one degree with the index tables built once and the
/// scratch kept between calls: for the validity checks, which certify elements many times.
/// Same arithmetic as jacobianDeterminantBernstein (bit-identical); one kernel per thread.
class JacobianKernel
{
public:
  explicit JacobianKernel(const std::array<int, 3>& elementDegree);
  const std::array<int, 3>& degree() const { return N_; } // of det J: 3p - 1
  int numCoefs() const { return static_cast<int>(divisor_.size()); }
  /// det J coefficients into out[0, numCoefs) of the element with Bernstein points P
  /// ((p+1)^3 rows) over a parameter box of the given widths.
  void determinant(const ControlPoints& P, const Eigen::Vector3d& width, double* out);
  /// The same from the derivative nets of derivativeBernstein.
  void determinant(const std::array<ControlPoints, 3>& D, double* out);
  /// The cross products H_v×H_w, H_w×H_u, H_u×H_v of the element (crossSize() values into
  /// cross), the part of det J that one point's move does not change; for pointChange.
  void crossProducts(const ControlPoints& P, const Eigen::Vector3d& width, double* cross);
  int crossSize() const { return 3 * (crossCount_[0] + crossCount_[1] + crossCount_[2]); }
  /// The change of the det J coefficients (into out) when the element's Bernstein points move
  /// by w[0][a] w[1][b] w[2][c] d (one control point's share, w its extraction weights, p+1
  /// per direction): exactly ΔH_u·(H_v×H_w) + ΔH_v·(H_w×H_u) + ΔH_w·(H_u×H_v), since the
  /// terms with d twice vanish. O(p^4) per direction against the determinant's O(p^6).
  void pointChange(const double* cross, const std::array<const double*, 3>& w, const Eigen::Vector3d& d,
    const Eigen::Vector3d& width, double* out);

private:
  void loadDerivatives(const ControlPoints& P, const Eigen::Vector3d& width);
  void scaleDerivative(int d, int comp, const double* derivative);
  void convolve(double* out);

  std::array<int, 3> p_, N_;
  std::array<std::array<int, 3>, 3> q_;          // degrees of H_u, H_v, H_w
  std::array<std::vector<int>, 3> source_;       // per derivative coefficient: its lower point
  std::array<int, 3> step_;                      // index step of direction d in the element
  std::array<std::vector<std::array<double, 3>>, 3> binomials_; // per coefficient: C(q,a), C(q,b), C(q,c)
  std::vector<int> offV_, rowsW_, offU_, rowsX_;
  std::vector<double> divisor_;                  // binomial products of degree N
  std::array<std::array<std::vector<double>, 3>, 3> H_; // scaled components of H_u, H_v, H_w
  std::array<std::vector<double>, 3> X_;         // H_v × H_w, scaled basis
  std::vector<double> derivative_;               // one component of one derivative net
  std::array<std::array<int, 3>, 3> crossDegree_; // of H_v×H_w, H_w×H_u, H_u×H_v
  std::array<int, 3> crossCount_;
  std::array<std::vector<double>, 2> line_;       // pointChange scratch
  std::vector<std::vector<double>> lineBinomials_; // C(q, a) for q = 0..max p
  std::vector<double> filter_;                    // pointChange: one axis' factor
};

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
/// at most maxDepth splits on any path (so at most 2^maxDepth leaves). positiveOnly: for callers
/// that only ask whether the sign is Positive, stop at the first undecided leaf (the sign is
/// then not Positive either way; the bounds cover only the pieces examined).
ElementCertificate certifyJacobian(const JacobianPolynomial& detJ, int maxDepth,
  bool positiveOnly = false);

/// One element: certifyJacobian(jacobianDeterminantBernstein(e), maxDepth). For local checks
/// after moving a control point use extractElement and elementsOfControlPoint.
ElementCertificate certifyElement(const BezierElement& e, int maxDepth = 6);

/// Every element of h, element index 0 fastest (the order of extractBezier).
std::vector<ElementCertificate> certifySolid(const BSplineSolid& h, int maxDepth = 6);

} // namespace pillow
