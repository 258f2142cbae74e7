#include "analysis/CertifiedScaledJacobian.h"

#include "base/WorkerPool.h"
#include "spline/Bernstein.h"
#include "validity/CertifiedJacobian.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace pillow
{

double scaledJacobianLowerBound(const Eigen::VectorXd& det, const std::array<ControlPoints, 3>& D)
{
  const double detMin = det.minCoeff();
  if (detMin > 0)
  {
    double norms = 1;
    for (const ControlPoints& H : D)
      norms *= H.rowwise().norm().maxCoeff();
    return std::min(1.0, detMin / norms);
  }
  // SJ >= detMin / (|H_u| |H_v| |H_w|) >= detMin / (n_u n_v n_w) for lower bounds n_d > 0 of
  // the norms: |H| >= H·c for a unit c, and H·c >= its least coefficient.
  double norms = 1;
  for (const ControlPoints& H : D)
  {
    const Eigen::RowVector3d mean = H.colwise().mean();
    if (!(mean.norm() > 0))
      return -1;
    norms *= std::max(0.0, (H * (mean / mean.norm()).transpose()).minCoeff());
  }
  return norms > 0 ? std::max(-1.0, detMin / norms) : -1.0;
}

namespace
{
// Elements refined side by side between two updates of the best value: fixed, so that the
// order of updates (and the result) does not depend on the thread count.
constexpr int kBatch = 32;

std::array<int, 3> twice(const std::array<int, 3>& N) { return { 2 * N[0], 2 * N[1], 2 * N[2] }; }

// A sub-box [lo, lo + size] of an element's local [0,1]^3 with det J and H_u, H_v, H_w in
// Bernstein form over it, and det J^2 and |H_u|^2 |H_v|^2 |H_w|^2 (both of degree 2N, twice
// det J's).
struct Box
{
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), size = Eigen::Vector3d::Ones();
  int depth = 0;
  double bound = -1;
  Eigen::VectorXd det, det2, norms2;
  std::array<ControlPoints, 3> D;
};

// |H_u|^2 |H_v|^2 |H_w|^2 in Bernstein form from the nets D of an element of degree p.
Eigen::VectorXd squaredNormProduct(const std::array<ControlPoints, 3>& D, const std::array<int, 3>& p)
{
  Eigen::VectorXd product = Eigen::VectorXd::Ones(1);
  std::array<int, 3> degree{ 0, 0, 0 };
  for (int d = 0; d < 3; ++d)
  {
    const std::array<int, 3> q = derivativeDegree(p, d);
    Eigen::VectorXd square = Eigen::VectorXd::Zero((2 * q[0] + 1) * (2 * q[1] + 1) * (2 * q[2] + 1));
    for (int c = 0; c < 3; ++c)
      square += multiplyBernstein3(D[d].col(c), q, D[d].col(c), q);
    product = multiplyBernstein3(product, degree, square, twice(q));
    for (int k = 0; k < 3; ++k)
      degree[k] += 2 * q[k];
  }
  return product;
}

// The box's bound: scaledJacobianLowerBound, or where det J > 0 and the norms' product has
// positive coefficients the tighter SJ^2 = det J^2 / (|H_u|^2 |H_v|^2 |H_w|^2) >= the least
// ratio of their coefficients (a weighted mean of those ratios; as the box shrinks this bound
// approaches the minimum quadratically, the other only linearly).
double boxBound(const Box& box)
{
  const double simple = scaledJacobianLowerBound(box.det, box.D);
  if (!(box.det.minCoeff() > 0) || !(box.norms2.minCoeff() > 0))
    return simple;
  const double ratio = box.det2.cwiseQuotient(box.norms2).minCoeff();
  return std::max(simple, std::min(1.0, std::sqrt(std::max(0.0, ratio))));
}

// SJ of the nets D (element degree p) at local coordinates s of their box.
double scaledJacobianAt(const std::array<ControlPoints, 3>& D, const std::array<int, 3>& p,
  const Eigen::Vector3d& s)
{
  Eigen::Matrix3d J;
  for (int d = 0; d < 3; ++d)
    J.col(d) = evaluateBernstein3(D[d], derivativeDegree(p, d), s).transpose();
  return scaledJacobian(J);
}

// SJ at corner (s0, s1, s2) in {0,1}^3 of the box: the nets' corner coefficients are values.
double scaledJacobianAtCorner(const std::array<ControlPoints, 3>& D, const std::array<int, 3>& p,
  const std::array<int, 3>& s)
{
  Eigen::Matrix3d J;
  for (int d = 0; d < 3; ++d)
  {
    const auto q = derivativeDegree(p, d);
    J.col(d) = D[d].row(s[0] * q[0] + (q[0] + 1) * (s[1] * q[1] + (q[1] + 1) * s[2] * q[2])).transpose();
  }
  return scaledJacobian(J);
}

// The direction whose split tightens the box's bound most: where det J and the norms of H_u,
// H_v, H_w vary most relative to their size (the bound's gap to the values is of that order).
// Where nothing varies, the longest side.
int splitDirection(const Box& box, const std::array<int, 3>& p, const std::array<int, 3>& N)
{
  std::array<double, 3> score{ 0, 0, 0 };
  auto add = [&score](const Eigen::VectorXd& x, const std::array<int, 3>& degree) {
    const double scale = x.cwiseAbs().maxCoeff();
    if (!(scale > 0))
      return;
    const std::array<double, 3> change = largestBernsteinDifferences(x.data(), degree, 1);
    for (int d = 0; d < 3; ++d)
      score[d] += change[d] / scale;
  };
  add(box.det, N);
  for (int d = 0; d < 3; ++d)
    add(box.D[d].rowwise().norm(), derivativeDegree(p, d));
  const Eigen::Vector3d& rank = *std::max_element(score.begin(), score.end()) > 0
    ? Eigen::Vector3d(score[0], score[1], score[2]) : box.size;
  int dir = 0;
  for (int d = 1; d < 3; ++d)
    if (rank[d] > rank[dir])
      dir = d;
  return dir;
}

// The least SJ found on one element and its local coordinates, and the least bound of the
// final boxes (which cover the element).
struct ElementSearch
{
  double best = 1;
  Eigen::Vector3d bestAt = Eigen::Vector3d::Zero();
  double bestBoxSize = 1; // the largest side of the box where best was found
  double lower = 1;
  long long boxes = 0;
};

// Depth first over the element's boxes: a box is final once its bound is within gap of the
// least value known (threshold, or lower on this element), or at the depth limit, else split
// in half (splitDirection). Each box contributes its corners and centre as values. Past the
// box budget the pending boxes stay as they are: their bounds still bound the element.
ElementSearch searchElement(const BezierElement& e, const ElementScaledJacobian& start,
  double threshold, const QualityOptions& options)
{
  const std::array<int, 3>& p = e.degree;
  ElementSearch r;
  r.best = start.sampled;
  r.bestAt = start.sampledAt;
  r.lower = std::numeric_limits<double>::infinity();
  auto consider = [&r](double value, const Box& box, const Eigen::Vector3d& s) {
    if (value < r.best)
    {
      r.best = value;
      r.bestAt = box.lo + box.size.cwiseProduct(s);
      r.bestBoxSize = box.size.maxCoeff();
    }
  };
  Box root;
  root.D = derivativeBernstein(e);
  const JacobianPolynomial det = jacobianDeterminantBernstein(root.D, p);
  const std::array<int, 3> N = det.degree;
  root.det = det.coefs;
  root.det2 = multiplyBernstein3(det.coefs, N, det.coefs, N);
  root.norms2 = squaredNormProduct(root.D, p);
  root.bound = boxBound(root);
  std::vector<Box> stack;
  stack.push_back(std::move(root));
  while (!stack.empty())
  {
    if (r.boxes >= options.scaledJacobianMaxBoxes)
    {
      for (const Box& pending : stack)
        r.lower = std::min(r.lower, pending.bound);
      break;
    }
    Box box = std::move(stack.back());
    stack.pop_back();
    ++r.boxes;
    for (int corner = 0; corner < 8; ++corner)
    {
      const std::array<int, 3> s = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
      consider(scaledJacobianAtCorner(box.D, p, s), box, Eigen::Vector3d(s[0], s[1], s[2]));
    }
    const Eigen::Vector3d centre = Eigen::Vector3d::Constant(0.5);
    consider(scaledJacobianAt(box.D, p, centre), box, centre);
    if (box.bound >= std::min(threshold, r.best) - options.scaledJacobianGap ||
      box.depth >= options.scaledJacobianMaxDepth)
    {
      r.lower = std::min(r.lower, box.bound);
      continue;
    }
    const int dir = splitDirection(box, p, N);
    std::array<Box, 2> half;
    for (auto [part, degree] : { std::pair(&Box::det, N), std::pair(&Box::det2, twice(N)),
           std::pair(&Box::norms2, twice(N)) })
    {
      auto h = subdivideBernstein3(box.*part, degree, dir);
      half[0].*part = std::move(h.first);
      half[1].*part = std::move(h.second);
    }
    for (int d = 0; d < 3; ++d)
    {
      auto h = subdivideBernstein3(box.D[d], derivativeDegree(p, d), dir);
      half[0].D[d] = std::move(h.first);
      half[1].D[d] = std::move(h.second);
    }
    for (int k = 0; k < 2; ++k)
    {
      half[k].size = box.size;
      half[k].size[dir] *= 0.5;
      half[k].lo = box.lo;
      half[k].lo[dir] += k * half[k].size[dir];
      half[k].depth = box.depth + 1;
      half[k].bound = boxBound(half[k]);
    }
    // The half with the lower bound is examined first: it more likely holds the minimum.
    const int first = half[1].bound < half[0].bound ? 1 : 0;
    stack.push_back(std::move(half[1 - first]));
    stack.push_back(std::move(half[first]));
  }
  return r;
}

// Compass search from the best point inside its element: steps along the axes, halved when
// none lowers SJ; a cheap local refinement of the attained value (never raises it).
void polishMinimum(const BezierElement& e, double stepStart, double& best, Eigen::Vector3d& at)
{
  const std::array<ControlPoints, 3> D = derivativeBernstein(e);
  int evaluations = 0;
  for (double step = 0.5 * stepStart; step > 1e-9 && evaluations < 400; step *= 0.5)
  {
    bool moved = true;
    while (moved && evaluations < 400)
    {
      moved = false;
      for (int d = 0; d < 3; ++d)
        for (double sign : { -1.0, 1.0 })
        {
          Eigen::Vector3d s = at;
          s[d] = std::clamp(s[d] + sign * step, 0.0, 1.0);
          const double value = scaledJacobianAt(D, e.degree, s);
          ++evaluations;
          if (value < best)
          {
            best = value;
            at = s;
            moved = true;
          }
        }
    }
  }
}
} // namespace

ScaledJacobianMinimum certifyMinimumScaledJacobian(const std::vector<BSplineSolid>& patches,
  const std::vector<SolidExtraction>& ops, const std::vector<ElementScaledJacobian>& elements,
  const QualityOptions& options)
{
  ScaledJacobianMinimum m;
  if (elements.empty())
    return m;
  // Lowest sample first (ties: the given order): the first batches find a low best value, so
  // that later elements are settled by their root bound.
  std::vector<int> order(elements.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [&elements](int a, int b) { return elements[a].sampled < elements[b].sampled; });
  int bestElement = order[0];
  Eigen::Vector3d bestAt = elements[bestElement].sampledAt;
  double bestBoxSize = 1;
  m.best = elements[bestElement].sampled;
  double lower = std::numeric_limits<double>::infinity();
  auto extract = [&](int i) {
    return extractElement(patches[elements[i].patch], ops[elements[i].patch], elements[i].element);
  };

  WorkerPool pool(options.threads);
  std::vector<int> active;
  std::vector<ElementSearch> results;
  for (size_t begin = 0; begin < order.size(); begin += kBatch)
  {
    const double threshold = m.best;
    active.clear();
    for (size_t k = begin; k < std::min(order.size(), begin + kBatch); ++k)
    {
      const ElementScaledJacobian& el = elements[order[k]];
      if (el.lowerBound >= threshold - options.scaledJacobianGap)
        lower = std::min(lower, el.lowerBound);
      else
        active.push_back(order[k]);
    }
    results.assign(active.size(), {});
    pool.run(static_cast<int>(active.size()), [&](int, int k) {
      results[k] = searchElement(extract(active[k]), elements[active[k]], threshold, options);
    });
    for (size_t k = 0; k < active.size(); ++k)
    {
      const ElementSearch& r = results[k];
      lower = std::min(lower, r.lower);
      m.boxes += r.boxes;
      if (r.best < m.best)
      {
        m.best = r.best;
        bestElement = active[k];
        bestAt = r.bestAt;
        bestBoxSize = r.bestBoxSize;
      }
    }
    m.refinedElements += static_cast<int>(active.size());
  }
  const BezierElement e = extract(bestElement);
  polishMinimum(e, bestBoxSize, m.best, bestAt);
  // Rounding aside, every value is >= the bound; keep the interval ordered.
  m.lower = std::min(lower, m.best);
  m.patch = elements[bestElement].patch;
  m.element = elements[bestElement].element;
  m.at = e.lo + (e.hi - e.lo).cwiseProduct(bestAt);
  return m;
}

} // namespace pillow
