#include "validity/CertifiedValidity.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>

namespace pillow
{

namespace
{
// Per element e and local function j of one direction (index e (p+1) + j): the largest |entry|
// and |difference of consecutive entries| of column j of the element's extraction operator.
void extractionWeightMaxima(const KnotExtraction& ops, std::vector<double>& value,
  std::vector<double>& slope)
{
  for (const Eigen::MatrixXd& C : ops.C)
    for (Eigen::Index j = 0; j < C.cols(); ++j)
    {
      value.push_back(C.col(j).cwiseAbs().maxCoeff());
      const Eigen::Index m = C.rows() - 1;
      slope.push_back(m > 0 ? (C.col(j).tail(m) - C.col(j).head(m)).cwiseAbs().maxCoeff() : 0.0);
    }
}
} // namespace

CertifiedValidity::CertifiedValidity(const std::vector<BSplineSolid>& solids,
  const std::vector<ControlGrid>& grids, int numPoints, int maxDepth, int threads)
  : solids_(solids)
  , trial_(solids)
  , grids_(grids)
  , pool_(std::make_unique<WorkerPool>(threads))
  , scratch_(pool_->size())
  , pointRefs_(numPoints)
  , maxDepth_(maxDepth)
{
  if (solids.size() != grids.size())
    throw std::invalid_argument("CertifiedValidity: one grid per solid needed");
  for (size_t s = 0; s < solids_.size(); ++s)
  {
    ops_.push_back(bezierExtractionOperators(solids_[s]));
    for (Scratch& w : scratch_)
      w.kernels.emplace_back(solids_[s].degrees());
    elementStart_.push_back(static_cast<int>(elements_.size()));
    for (int c = 0; c < ops_[s][2].numElements(); ++c)
      for (int b = 0; b < ops_[s][1].numElements(); ++b)
        for (int a = 0; a < ops_[s][0].numElements(); ++a)
          elements_.push_back({ static_cast<int>(s), { a, b, c } });
    const auto n = solids_[s].sizes();
    if (grids_[s].numPoints() != n[0] * n[1] * n[2])
      throw std::invalid_argument("CertifiedValidity: grid and solid sizes differ");
    for (int l = 0; l < grids_[s].numPoints(); ++l)
    {
      const int i = l % n[0], j = (l / n[0]) % n[1], k = l / (n[0] * n[1]);
      const int row = grids_[s].point(i, j, k);
      if (row < 0 || row >= numPoints)
        throw std::invalid_argument("CertifiedValidity: grid outside the control-point array");
      pointRefs_[row].emplace_back(static_cast<int>(s), l);
    }
  }
  elementStart_.push_back(static_cast<int>(elements_.size()));
  enforced_.assign(elements_.size(), 1);
  positive_.assign(elements_.size(), 0);
  for (const JacobianKernel& k : scratch_[0].kernels)
    stride_ = std::max(stride_, k.numCoefs());
  det_.assign(elements_.size() * stride_, 0.0);
  fresh_.assign(elements_.size(), 0);
  cross_.assign(elements_.size(), {});
  minDet_.assign(elements_.size(), 0.0);
  bounds_.assign(elements_.size(), Eigen::Vector3d::Zero());
  for (const SolidExtraction& ops : ops_)
  {
    weightMax_.emplace_back();
    weightDiffMax_.emplace_back();
    for (int d = 0; d < 3; ++d)
      extractionWeightMaxima(ops[d], weightMax_.back()[d], weightDiffMax_.back()[d]);
  }
}

int CertifiedValidity::numConditions() const { return static_cast<int>(elements_.size()); }

void CertifiedValidity::load(const ControlPoints& X, std::vector<BSplineSolid>& solids) const
{
  if (X.rows() != static_cast<Eigen::Index>(pointRefs_.size()))
    throw std::invalid_argument("CertifiedValidity: control-point array of the wrong size");
  for (size_t r = 0; r < pointRefs_.size(); ++r)
    for (const auto& [s, l] : pointRefs_[r])
      solids[s].coefs.row(l) = X.row(r);
}

void CertifiedValidity::elementDeterminant(int worker, const BSplineSolid& h, int id, double* out)
{
  const Element& e = elements_[id];
  const BezierElement el = extractElement(h, ops_[e.solid], e.index);
  scratch_[worker].kernels[e.solid].determinant(el.coefs, el.hi - el.lo, out);
}

bool CertifiedValidity::pointInElement(int i, int id, std::array<int, 3>& j) const
{
  const Element& e = elements_[id];
  const auto p = solids_[e.solid].degrees();
  const auto n = solids_[e.solid].sizes();
  for (const auto& [s, l] : pointRefs_[i])
  {
    if (s != e.solid)
      continue;
    const int ijk[3] = { l % n[0], (l / n[0]) % n[1], l / (n[0] * n[1]) };
    bool inside = true;
    for (int dir = 0; dir < 3 && inside; ++dir)
    {
      j[dir] = ijk[dir] - (ops_[s][dir].span[e.index[dir]] - p[dir]);
      inside = j[dir] >= 0 && j[dir] <= p[dir];
    }
    return inside; // a point is at most once in a solid
  }
  return false;
}

Eigen::Vector3d CertifiedValidity::elementWidth(int id) const
{
  const Element& e = elements_[id];
  Eigen::Vector3d width;
  for (int dir = 0; dir < 3; ++dir)
  {
    const std::vector<double>& knots = solids_[e.solid].basis[dir].knots;
    const int span = ops_[e.solid][dir].span[e.index[dir]];
    width[dir] = knots[span + 1] - knots[span];
  }
  return width;
}

const JacobianKernel& CertifiedValidity::kernelOf(int id) const
{
  return scratch_[0].kernels[elements_[id].solid];
}

bool CertifiedValidity::certified(int worker, int id, const double* det)
{
  Scratch& w = scratch_[worker];
  const JacobianKernel& kernel = w.kernels[elements_[id].solid];
  w.detJ.degree = kernel.degree();
  w.detJ.coefs = Eigen::Map<const Eigen::VectorXd>(det, kernel.numCoefs());
  return certifyJacobian(w.detJ, maxDepth_, true).sign == JacobianSign::Positive;
}

// Appends the ids of the elements whose shape depends on point `row` and are not yet marked.
void CertifiedValidity::elementsOfPoint(int row, std::vector<char>& mark, std::vector<int>& out) const
{
  for (const auto& [s, l] : pointRefs_[row])
  {
    const auto n = solids_[s].sizes();
    const auto range = elementsOfControlPoint(ops_[s], { l % n[0], (l / n[0]) % n[1], l / (n[0] * n[1]) });
    const int n0 = ops_[s][0].numElements(), n1 = ops_[s][1].numElements();
    for (int c = range[2][0]; c <= range[2][1]; ++c)
      for (int b = range[1][0]; b <= range[1][1]; ++b)
        for (int a = range[0][0]; a <= range[0][1]; ++a)
        {
          const int id = elementStart_[s] + a + n0 * (b + n1 * c);
          if (!mark[id])
          {
            mark[id] = 1;
            out.push_back(id);
          }
        }
  }
}

std::vector<int> CertifiedValidity::elementsMovedBy(const ControlPoints& X) const
{
  std::vector<int> ids;
  if (!loaded_)
  {
    ids.resize(elements_.size());
    for (size_t id = 0; id < ids.size(); ++id)
      ids[id] = static_cast<int>(id);
    return ids;
  }
  std::vector<char> mark(elements_.size(), 0);
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    if (X.row(i) != reference_.row(i))
      elementsOfPoint(static_cast<int>(i), mark, ids);
  std::sort(ids.begin(), ids.end());
  return ids;
}

// Entry q of c (element id at the configuration in trial_). det J at X differs from the
// reference's by det(ΔH_u, H_v+ΔH_v, H_w+ΔH_w) + det(H_u, ΔH_v, H_w+ΔH_w) + det(H_u, H_v, ΔH_w),
// whose coefficients the products of the derivative bounds bound: when the reference's minimum
// coefficient exceeds that (by far more than rounding) every coefficient at X is positive and
// the element is certified without its determinant, which is then left for later.
void CertifiedValidity::certifyChanged(int worker, int id, Check& c, int q)
{
  const Element& e = elements_[id];
  const BezierElement el = extractElement(trial_[e.solid], ops_[e.solid], e.index);
  c.bounds[q] = derivativeBounds(el);
  if (loaded_ && minDet_[id] > 0)
  {
    BezierElement change = el;
    change.coefs -= extractElement(solids_[e.solid], ops_[e.solid], e.index).coefs;
    const Eigen::Vector3d n = bounds_[id], dn = derivativeBounds(change);
    const double low = minDet_[id] - (dn[0] * (n[1] + dn[1]) * (n[2] + dn[2]) +
      n[0] * dn[1] * (n[2] + dn[2]) + n[0] * n[1] * dn[2]);
    if (low > 1e-9 * c.bounds[q].prod())
    {
      c.positive[q] = 1;
      c.minDet[q] = low;
      return;
    }
  }
  double* det = c.det.data() + static_cast<size_t>(q) * stride_;
  scratch_[worker].kernels[e.solid].determinant(el.coefs, el.hi - el.lo, det);
  c.positive[q] = certified(worker, id, det);
  c.minDet[q] = *std::min_element(det, det + kernelOf(id).numCoefs());
  c.fresh[q] = 1;
}

// Certifies the elements that differ between X and the reference; with stopAtFailure it ends
// at the first enforced element that fails (the check is then invalid and incomplete).
CertifiedValidity::Check CertifiedValidity::check(const ControlPoints& X, bool stopAtFailure)
{
  Check c;
  c.elements = elementsMovedBy(X);
  load(X, trial_);
  const int n = static_cast<int>(c.elements.size());
  c.positive.assign(n, 0);
  c.fresh.assign(n, 0);
  c.minDet.assign(n, 0.0);
  c.det.resize(static_cast<size_t>(n) * stride_);
  c.bounds.resize(n);
  std::atomic<bool> failed{ false };
  pool_->run(n, [&](int worker, int q) {
    if (stopAtFailure && failed.load(std::memory_order_relaxed))
      return;
    certifyChanged(worker, c.elements[q], c, q);
    if (!c.positive[q] && enforced_[c.elements[q]])
      failed = true;
  });
  c.valid = !failed;
  c.X = X;
  return c;
}

// Computes the stale det J coefficients of the reference among ids.
void CertifiedValidity::refreshDeterminants(const std::vector<int>& ids)
{
  std::vector<int> stale;
  for (int id : ids)
    if (!fresh_[id])
      stale.push_back(id);
  pool_->run(static_cast<int>(stale.size()), [&](int worker, int q) {
    const int id = stale[q];
    double* det = det_.data() + static_cast<size_t>(id) * stride_;
    elementDeterminant(worker, solids_[elements_[id].solid], id, det);
    minDet_[id] = *std::min_element(det, det + kernelOf(id).numCoefs());
    fresh_[id] = 1;
  });
}

void CertifiedValidity::commit(Check& c)
{
  for (size_t q = 0; q < c.positive.size(); ++q)
  {
    const int id = c.elements[q];
    positive_[id] = c.positive[q];
    fresh_[id] = c.fresh[q];
    if (c.fresh[q])
      std::copy_n(c.det.begin() + q * stride_, stride_, det_.begin() + static_cast<size_t>(id) * stride_);
    minDet_[id] = c.minDet[q];
    bounds_[id] = c.bounds[q];
    std::vector<double>().swap(cross_[id]);
  }
  reference_ = std::move(c.X);
  load(reference_, solids_);
  loaded_ = true;
  pending_ = Check();
}

std::vector<char> CertifiedValidity::holdsAt(const ControlPoints& X)
{
  const Check c = check(X, false);
  std::vector<char> holds = positive_;
  for (size_t q = 0; q < c.elements.size(); ++q)
    holds[c.elements[q]] = c.positive[q];
  return holds;
}

bool CertifiedValidity::accepts(const ControlPoints& X)
{
  Check c = check(X, true);
  const bool ok = c.valid;
  if (ok)
    pending_ = std::move(c);
  return ok;
}

bool CertifiedValidity::trySetReference(const ControlPoints& X)
{
  if (pending_.valid && pending_.X.rows() == X.rows() && pending_.X == X)
  {
    commit(pending_);
    return true;
  }
  Check c = check(X, true);
  if (!c.valid)
    return false;
  commit(c);
  return true;
}

int CertifiedValidity::relaxViolated(const ControlPoints& X)
{
  Check c = check(X, false);
  int relaxed = 0;
  for (size_t q = 0; q < c.elements.size(); ++q)
    if (enforced_[c.elements[q]] && !c.positive[q])
    {
      enforced_[c.elements[q]] = 0;
      ++relaxed;
    }
  commit(c);
  return relaxed;
}

std::vector<char> CertifiedValidity::pointsOfViolations(const ControlPoints& X)
{
  Check c = check(X, false);
  std::vector<char> points(static_cast<size_t>(X.rows()), 0);
  if (c.valid)
  {
    pending_ = std::move(c); // as accepts(X) leaves it
    return points;
  }
  for (size_t q = 0; q < c.elements.size(); ++q)
  {
    if (c.positive[q] || !enforced_[c.elements[q]])
      continue;
    const Element& e = elements_[c.elements[q]];
    const auto p = solids_[e.solid].degrees();
    int first[3];
    for (int d = 0; d < 3; ++d)
      first[d] = ops_[e.solid][d].span[e.index[d]] - p[d];
    for (int k = 0; k <= p[2]; ++k)
      for (int j = 0; j <= p[1]; ++j)
        for (int i = 0; i <= p[0]; ++i)
          points[grids_[e.solid].point(first[0] + i, first[1] + j, first[2] + k)] = 1;
  }
  return points;
}

int CertifiedValidity::countViolations(const ControlPoints& X)
{
  const auto h = holdsAt(X);
  return static_cast<int>(std::count(h.begin(), h.end(), 0));
}

// det J coefficients into out (stride_ per element of ids) with point i of the reference moved
// to p; with certify, whether all are certified positive (stopping at the first that is not).
bool CertifiedValidity::moveDeterminants(int i, const Eigen::Vector3d& p, const std::vector<int>& ids,
  bool certify, double* out)
{
  if (!loaded_)
    throw std::logic_error("CertifiedValidity: a move before a reference was set");
  for (const auto& [s, l] : pointRefs_[i])
    solids_[s].coefs.row(l) = p.transpose();
  std::atomic<bool> failed{ false };
  pool_->run(static_cast<int>(ids.size()), [&](int worker, int q) {
    if (certify && failed.load(std::memory_order_relaxed))
      return;
    double* det = out + static_cast<size_t>(q) * stride_;
    elementDeterminant(worker, solids_[elements_[ids[q]].solid], ids[q], det);
    if (certify && !certified(worker, ids[q], det))
      failed = true;
  });
  for (const auto& [s, l] : pointRefs_[i])
    solids_[s].coefs.row(l) = reference_.row(i);
  return !failed;
}

std::vector<int> CertifiedValidity::enforcedElementsOfPoint(int row) const
{
  std::vector<char> mark(elements_.size(), 0);
  std::vector<int> ids;
  elementsOfPoint(row, mark, ids);
  ids.erase(std::remove_if(ids.begin(), ids.end(), [&](int id) { return !enforced_[id]; }), ids.end());
  return ids;
}

bool CertifiedValidity::acceptsMove(int i, const Eigen::Vector3d& p)
{
  const std::vector<int> ids = enforcedElementsOfPoint(i);
  lineDet_.resize(ids.size() * stride_);
  return moveDeterminants(i, p, ids, true, lineDet_.data());
}

} // namespace pillow
