// Certified validity of solids as validity constraints of the GFD algorithm: det J > 0 proven
// from Bernstein coefficients on every Bézier element (CertifiedJacobian.h), re-certifying only
// the elements a move touches. Its line searches (firstAcceptedWeight(s)) and the point-move
// model are in CertifiedLineSearch.cpp.
#pragma once

#include "base/WorkerPool.h"
#include "spline/BezierOperators.h"
#include "spline/BSpline.h"
#include "spline/ControlGrid.h"
#include "validity/CertifiedJacobian.h"
#include "validity/ValidityConstraint.h"

#include <array>
#include <memory>
#include <utility>
#include <vector>

namespace pillow
{

/// Certified validity of solids: det J > 0 proven (certifyJacobian) on every Bézier element.
/// The certified sign of every element at the reference is kept, so every check re-certifies
/// only the elements whose control points differ from the reference.
class CertifiedValidity final : public ValidityConstraint
{
public:
  /// solids give the knot vectors; solid s has local point r at row grids[s].point(...) of
  /// the point array. maxDepth: subdivision depth of the certificate (Undecided = rejected).
  /// threads: workers over elements (WorkerPool; the results do not depend on it).
  CertifiedValidity(const std::vector<BSplineSolid>& solids, const std::vector<ControlGrid>& grids,
    int numPoints, int maxDepth = 4, int threads = 0);

  bool trySetReference(const ControlPoints& X) override;
  bool accepts(const ControlPoints& X) override;
  int relaxViolated(const ControlPoints& X) override;
  bool acceptsMove(int i, const Eigen::Vector3d& p) override;
  /// det J is affine in the weight of a one-point move (the terms with the move vector twice
  /// vanish), so its coefficients on a line are interpolated from the reference's and the
  /// full move's: one determinant per element for all the weights.
  int firstAcceptedWeight(int i, const Eigen::Vector3d& from, const Eigen::Vector3d& d,
    const std::vector<double>& weights) override;
  std::vector<int> firstAcceptedWeights(const std::vector<int>& points, const ControlPoints& X,
    const ControlPoints& D, const std::vector<double>& weights) override;
  bool searchesSideBySide() const override { return pool_->size() > 1; }
  std::vector<char> pointsOfViolations(const ControlPoints& X) override;
  int countViolations(const ControlPoints& X) override;
  int numConditions() const override;

  /// The det J coefficients of the elements around point i of the reference as exact affine
  /// functions of its move d: value[k] + gradient.row(k) d, coefficients of the elements in
  /// order, each element's in its own order. step: the length of the probing moves.
  struct PointMoveModel
  {
    Eigen::VectorXd value;
    Eigen::MatrixX3d gradient;
  };
  PointMoveModel pointMoveModel(int i, double step);

private:
  struct Element
  {
    int solid;
    std::array<int, 3> index;
  };
  struct Check // certificates of the elements that differ between a configuration and the reference
  {
    ControlPoints X;
    std::vector<int> elements;
    std::vector<char> positive; // per entry of elements
    std::vector<double> det;    // per entry of elements, its det J coefficients (stride_)
    std::vector<char> fresh;    // per entry of elements: det was computed (else bounded only)
    std::vector<double> minDet; // per entry of elements: min of det, or a lower bound of it
    std::vector<Eigen::Vector3d> bounds; // per entry of elements, derivativeBounds
    bool valid = false;         // every enforced element among them is positive
  };

  struct Scratch // per worker
  {
    std::vector<JacobianKernel> kernels; // per solid
    JacobianPolynomial detJ;
    std::vector<double> line;            // det J coefficients at one weight of a line
    std::vector<double> full;            // firstAcceptedWeights: LineSearch::full of its point
  };

  void elementDeterminant(int worker, const BSplineSolid& h, int id, double* out);
  /// Per direction the index (0..p) of point i among element id's control points; false
  /// when the element does not depend on point i.
  bool pointInElement(int i, int id, std::array<int, 3>& j) const;
  Eigen::Vector3d elementWidth(int id) const; // its knot span per direction
  double safeWeight(int i, int id, const Eigen::Vector3d& d) const;
  void certifyChanged(int worker, int id, Check& c, int q);
  void refreshDeterminants(const std::vector<int>& ids);
  bool certified(int worker, int id, const double* det);
  const JacobianKernel& kernelOf(int id) const;
  std::vector<int> enforcedElementsOfPoint(int row) const;
  bool moveDeterminants(int i, const Eigen::Vector3d& p, const std::vector<int>& ids, bool certify,
    double* out);
  void pointMoveDeterminant(int worker, int i, const Eigen::Vector3d& d, int id, double* out);
  void crossProductsOf(int worker, int id);
  void crossReady(const std::vector<int>& ids);
  struct LineSearch // one point's move by weights times d: the elements it may break
  {
    int point = 0;
    Eigen::Vector3d d;
    std::vector<int> ids;      // enforced elements around the point not certified by their safe weight
    std::vector<double> safe;  // their safe weights
    double* full = nullptr;    // their det J coefficients at the full move (stride_ each)...
    std::vector<char> ready;   // ...where made: each only when a weight at or above its safe
                               // weight is tried, which the weight accepted may never need
  };
  void lineSearchOf(int i, const Eigen::Vector3d& d, const std::vector<double>& weights, LineSearch& line) const;
  bool certifiedOnLine(int worker, LineSearch& line, int q, double w);
  // fullBuffer: where line.full's determinants go (resized to the line's elements).
  int firstCertifiedWeight(int worker, LineSearch& line, const std::vector<double>& weights,
    std::vector<double>& fullBuffer);
  void elementsOfPoint(int row, std::vector<char>& mark, std::vector<int>& out) const;
  std::vector<int> elementsMovedBy(const ControlPoints& X) const;
  Check check(const ControlPoints& X, bool stopAtFailure);
  void commit(Check& c);
  std::vector<char> holdsAt(const ControlPoints& X);
  void load(const ControlPoints& X, std::vector<BSplineSolid>& solids) const;

  std::vector<BSplineSolid> solids_; // coefs = the reference configuration
  std::vector<BSplineSolid> trial_;  // scratch configuration of the checks
  std::vector<ControlGrid> grids_;
  std::vector<SolidExtraction> ops_;
  std::unique_ptr<WorkerPool> pool_;
  std::vector<Scratch> scratch_;        // per worker
  int stride_ = 0;                      // det J coefficients per element (the most of any solid)
  std::vector<double> det_;             // per element: det J coefficients at the reference
  std::vector<char> fresh_;             // per element: det_ holds them (else stale)
  std::vector<double> minDet_;          // per element: their minimum, or a lower bound of it
  std::vector<Eigen::Vector3d> bounds_; // per element: derivativeBounds at the reference
  // Per solid and direction, per element e and local function j (index e (p+1) + j): the
  // largest |entry| and |difference of consecutive entries| of column j of the extraction
  // operator, i.e. of the Bernstein coefficients of that function and of its derivative.
  std::vector<std::array<std::vector<double>, 3>> weightMax_, weightDiffMax_;
  LineSearch line_;                     // firstAcceptedWeight's, its buffers kept
  std::vector<double> lineDet_;         // scratch of acceptsMove, and line_.full
  std::vector<std::vector<double>> cross_; // per element: JacobianKernel::crossProducts at the reference, or empty
  std::vector<int> elementStart_;       // per solid, first element id
  std::vector<Element> elements_;
  std::vector<char> enforced_;
  std::vector<char> positive_;          // per element: certified at the reference
  std::vector<std::vector<std::pair<int, int>>> pointRefs_; // per point: (solid, local index)
  ControlPoints reference_;
  Check pending_;                       // the last successful accepts
  int maxDepth_;
  bool loaded_ = false; // the reference and positive_ are set (incremental checks)
};

} // namespace pillow
