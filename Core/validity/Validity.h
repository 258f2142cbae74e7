// The validity conditions of paper §3.1 on unit difference vectors of control grids —
// Proposition 1 (curves), 2 (surfaces), 3 (solids) — on single sets and on whole grids, and
// as constraint sets for the GFD algorithm (GFD.h) that re-test only what a move touches.
// A certified alternative for solids (det J > 0 proven from Bernstein coefficients on every
// Bézier element, CertifiedJacobian.h) implements the same interface.
#pragma once

#include "base/WorkerPool.h"
#include "spline/BezierOperators.h"
#include "spline/BSpline.h"
#include "spline/ControlGrid.h"
#include "validity/CertifiedJacobian.h"

#include <array>
#include <memory>
#include <unordered_map>
#include <utility>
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

/// Settings of the cone conditions.
struct ConeValidityOptions
{
  double maxAperture = kHalfPi;           // Prop. 1
  Prop2Test prop2 = Prop2Test::NormalSide;
  Prop3Test prop3 = Prop3Test::Fast;
};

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

using EdgeList = std::vector<std::pair<int, int>>; // (from, to): unit vector of X[to] - X[from]

/// Propositions 1-3 as conditions on sets of unit difference vectors. A condition of kind
/// 1, 2 or 3 has that many sets; each set holds edges of the point array and fixed unit
/// vectors (already fitted neighbours: the compatibility conditions of eqs. 16 and 20).
class ConeValidity final : public ValidityConstraint
{
public:
  ConeValidity(int numPoints, const ConeValidityOptions& options = {});

  void addCondition(int proposition, const std::array<EdgeList, 3>& edges,
    const std::array<Vectors, 3>& fixed = {});
  /// Prop. `dim` on every span / sub-control-polygon / sub-grid of the grid.
  void addGridConditions(const ControlGrid& grid);

  bool trySetReference(const ControlPoints& X) override;
  bool accepts(const ControlPoints& X) override;
  int relaxViolated(const ControlPoints& X) override;
  bool acceptsMove(int i, const Eigen::Vector3d& p) override;
  std::vector<char> pointsOfViolations(const ControlPoints& X) override;
  int countViolations(const ControlPoints& X) override;
  int numConditions() const override { return static_cast<int>(conds_.size()); }
  /// Per condition whether it holds at X.
  std::vector<char> holdsAt(const ControlPoints& X);

private:
  struct Condition
  {
    int kind = 3;
    bool enforced = true;
    std::array<int, 4> edge{};  // edge ids of set s: edgeIds_[edge[s] .. edge[s+1])
    std::array<int, 4> fixed{}; // fixed vectors of set s: fixedVecs_[fixed[s] .. fixed[s+1])
  };
  struct Cone // an enclosing circular cone of one set, for the Prop. 3 shortcut
  {
    Eigen::Vector3d axis;
    double cosine;
  };

  int edgeId(int from, int to);
  void finalize();
  void unitVectors(const ControlPoints& X, std::vector<Eigen::Vector3d>& T) const;
  void gatherSets(const Condition& c, const std::vector<Eigen::Vector3d>& T,
    std::array<Vectors, 3>& sets) const;
  bool evaluate(const Condition& c, const std::array<Vectors, 3>& sets, Cone* cones) const;
  bool evaluateMove(int ci, const std::vector<std::pair<int, Eigen::Vector3d>>& changed);
  bool fullCheck(const ControlPoints& X, std::vector<char>& holds, std::vector<Eigen::Vector3d>& T,
    std::vector<Cone>& cones) const;

  int numPoints_;
  ConeValidityOptions opt_;
  std::vector<int> edgeFrom_, edgeTo_;
  std::unordered_map<long long, int> edgeLookup_;
  std::vector<Condition> conds_;
  std::vector<int> edgeIds_;
  Vectors fixedVecs_;
  bool finalized_ = false;
  std::vector<int> pointEdgeStart_, pointEdges_, edgeCondStart_, edgeConds_;
  // Reference state.
  ControlPoints X_;
  std::vector<Eigen::Vector3d> T_;
  std::vector<Cone> cones_; // 3 per condition
  // Scratch for acceptsMove.
  std::vector<int> stamp_, changedSlot_;
  int stampValue_ = 0;
};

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

/// Whole objects (their grids' conditions in one go).
bool curveSatisfiesProp1(const BSplineCurve& c, double maxAperture = kHalfPi);
bool surfaceSatisfiesProp2(const BSplineSurface& s, Prop2Test test = Prop2Test::NormalSide);
/// Number of sub-grids of h violating Prop. 3 (0: h satisfies Proposition 3).
int prop3Violations(const BSplineSolid& h, Prop3Test test = Prop3Test::Fast);

/// The grid of a curve, surface or solid (offset 0).
ControlGrid gridOf(const BSplineCurve& c);
ControlGrid gridOf(const BSplineSurface& s);
ControlGrid gridOf(const BSplineSolid& h);

} // namespace pillow
