// CertifiedValidity's searches along a line of one point's moves (firstAcceptedWeight(s)): safe
// weights below which an element needs no determinant, and det J on the line interpolated from
// the reference's and the full move's coefficients.
#include "validity/CertifiedValidity.h"

#include <algorithm>
#include <limits>

namespace pillow
{

// With point i moved by τ d, H_u of element id changes by τ a d (a: the Bernstein coefficients
// of the u-derivative of point i's basis function), likewise H_v, H_w; the terms with d twice
// vanish, so det J changes by τ [a d·(H_v×H_w) + b d·(H_w×H_u) + c d·(H_u×H_v)], and by the
// convex-combination bound each coefficient by at most τ |d| (|a| n_v n_w + |b| n_w n_u +
// |c| n_u n_v). Below the returned τ every coefficient stays positive: the element is certified
// at depth 0 without its determinant. 0 when the reference's own coefficients are not all
// clear of rounding (1e-9 n_u n_v n_w, far above the determinant's rounding error).
double CertifiedValidity::safeWeight(int i, int id, const Eigen::Vector3d& d) const
{
  const Element& e = elements_[id];
  const auto p = solids_[e.solid].degrees();
  const Eigen::Vector3d& nb = bounds_[id];
  const double room = minDet_[id] - 1e-9 * nb.prod();
  if (!(room > 0))
    return 0;
  double growth = 0;
  std::array<int, 3> j;
  if (pointInElement(i, id, j))
  {
    const Eigen::Vector3d width = elementWidth(id);
    double value[3], slope[3];
    for (int dir = 0; dir < 3; ++dir)
    {
      const int k = e.index[dir] * (p[dir] + 1) + j[dir];
      value[dir] = weightMax_[e.solid][dir][k];
      slope[dir] = p[dir] / width[dir] * weightDiffMax_[e.solid][dir][k];
    }
    growth = slope[0] * value[1] * value[2] * nb[1] * nb[2] + value[0] * slope[1] * value[2] * nb[2] * nb[0] +
      value[0] * value[1] * slope[2] * nb[0] * nb[1];
  }
  const double rate = growth * d.norm();
  return rate > 0 ? room / rate : std::numeric_limits<double>::infinity();
}

// The same as moveDeterminants(i, reference + d, ..) for element id, from the reference's
// coefficients (fresh) and the exact change of a one-point move (JacobianKernel::pointChange),
// with the cross products of the element's reference derivatives, kept until the element
// changes: made here if missing (where no other worker may need them: else crossReady first).
void CertifiedValidity::pointMoveDeterminant(int worker, int i, const Eigen::Vector3d& d, int id, double* out)
{
  const Element& e = elements_[id];
  JacobianKernel& kernel = scratch_[worker].kernels[e.solid];
  if (cross_[id].empty())
    crossProductsOf(worker, id);
  std::array<int, 3> j{};
  pointInElement(i, id, j); // id is an element around point i
  std::array<const double*, 3> w{};
  for (int dir = 0; dir < 3; ++dir)
    w[dir] = ops_[e.solid][dir].C[e.index[dir]].col(j[dir]).data();
  kernel.pointChange(cross_[id].data(), w, d, elementWidth(id), out);
  const double* ref = det_.data() + static_cast<size_t>(id) * stride_;
  for (int r = 0; r < kernel.numCoefs(); ++r)
    out[r] += ref[r];
}

void CertifiedValidity::crossProductsOf(int worker, int id)
{
  const Element& e = elements_[id];
  JacobianKernel& kernel = scratch_[worker].kernels[e.solid];
  const BezierElement el = extractElement(solids_[e.solid], ops_[e.solid], e.index);
  cross_[id].resize(kernel.crossSize());
  kernel.crossProducts(el.coefs, elementWidth(id), cross_[id].data());
}

// Makes the cross products of the elements ids (distinct) ready for pointMoveDeterminant.
void CertifiedValidity::crossReady(const std::vector<int>& ids)
{
  std::vector<int> missing;
  for (int id : ids)
    if (cross_[id].empty())
      missing.push_back(id);
  pool_->run(static_cast<int>(missing.size()), [&](int worker, int q) { crossProductsOf(worker, missing[q]); });
}

CertifiedValidity::PointMoveModel CertifiedValidity::pointMoveModel(int i, double step)
{
  std::vector<char> mark(elements_.size(), 0);
  std::vector<int> ids;
  elementsOfPoint(i, mark, ids);
  const size_t n = ids.size() * stride_;
  std::vector<double> base(n), moved(n);
  const Eigen::Vector3d p = reference_.row(i).transpose();
  moveDeterminants(i, p, ids, false, base.data());
  std::vector<size_t> used; // the slots of real coefficients (an element may have fewer than stride_)
  for (size_t q = 0; q < ids.size(); ++q)
    for (int k = 0; k < kernelOf(ids[q]).numCoefs(); ++k)
      used.push_back(q * stride_ + k);
  PointMoveModel model;
  model.value.resize(used.size());
  model.gradient.resize(used.size(), 3);
  for (size_t k = 0; k < used.size(); ++k)
    model.value(k) = base[used[k]];
  for (int d = 0; d < 3; ++d)
  {
    moveDeterminants(i, p + step * Eigen::Vector3d::Unit(d), ids, false, moved.data());
    for (size_t k = 0; k < used.size(); ++k)
      model.gradient(k, d) = (moved[used[k]] - base[used[k]]) / step;
  }
  return model;
}

// The enforced elements around point i that its move by the largest of the weights times d
// may break (the others are certified by their safe weight), each with its safe weight.
void CertifiedValidity::lineSearchOf(int i, const Eigen::Vector3d& d, const std::vector<double>& weights,
  LineSearch& line) const
{
  line.point = i;
  line.d = d;
  line.ids.clear();
  line.safe.clear();
  const double largest = *std::max_element(weights.begin(), weights.end());
  for (int id : enforcedElementsOfPoint(i))
  {
    const double s = safeWeight(i, id, d);
    if (!(largest < s))
    {
      line.ids.push_back(id);
      line.safe.push_back(s);
    }
  }
}

// det J is affine in the weight of a one-point move, so the element's coefficients at weight w
// are (1 - w) c_reference + w c_full, c_full those of the full move (line.full).
bool CertifiedValidity::certifiedOnLine(int worker, LineSearch& line, int q, double w)
{
  if (w < line.safe[q])
    return true;
  double* full = line.full + static_cast<size_t>(q) * stride_;
  if (!line.ready[q])
  {
    pointMoveDeterminant(worker, line.point, line.d, line.ids[q], full);
    line.ready[q] = 1;
  }
  const double* ref = det_.data() + static_cast<size_t>(line.ids[q]) * stride_;
  std::vector<double>& det = scratch_[worker].line;
  det.resize(stride_);
  for (int r = 0; r < stride_; ++r)
    det[r] = (1 - w) * ref[r] + w * full[r];
  return certified(worker, line.ids[q], det.data());
}

int CertifiedValidity::firstAcceptedWeight(int i, const Eigen::Vector3d& from,
  const Eigen::Vector3d& d, const std::vector<double>& weights)
{
  if (!loaded_ || from.transpose() != reference_.row(i) || weights.empty())
    return ValidityConstraint::firstAcceptedWeight(i, from, d, weights);
  LineSearch& line = line_;
  lineSearchOf(i, d, weights, line);
  refreshDeterminants(line.ids);
  return firstCertifiedWeight(0, line, weights, lineDet_);
}

// One line on one worker: the weights in order until every element certifies one. The element
// that rejected the previous weight goes first (it mostly rejects the next one too); which
// element rejects steers only the order, so the answer is that of any order and any worker.
int CertifiedValidity::firstCertifiedWeight(int worker, LineSearch& line, const std::vector<double>& weights,
  std::vector<double>& fullBuffer)
{
  const int n = static_cast<int>(line.ids.size());
  fullBuffer.resize(static_cast<size_t>(n) * stride_);
  line.full = fullBuffer.data();
  line.ready.assign(n, 0);
  int first = 0;
  for (size_t k = 0; k < weights.size(); ++k)
  {
    bool all = n == 0 || certifiedOnLine(worker, line, first, weights[k]);
    for (int q = 0; q < n && all; ++q)
      if (q != first && !certifiedOnLine(worker, line, q, weights[k]))
      {
        all = false;
        first = q;
      }
    if (all)
      return static_cast<int>(k);
  }
  return -1;
}

// The points side by side, each searched whole by one worker: first the determinants and cross
// products of every element any of them needs (each element once), then the lines, which only
// read those and write their own scratch. The safe weights are taken again once the
// determinants are fresh (their exact minima certify more elements than the bounds they
// replace, as the elements refreshed for earlier points do one by one).
std::vector<int> CertifiedValidity::firstAcceptedWeights(const std::vector<int>& points, const ControlPoints& X,
  const ControlPoints& D, const std::vector<double>& weights)
{
  bool atReference = loaded_ && !weights.empty();
  for (size_t q = 0; q < points.size() && atReference; ++q)
    atReference = X.row(points[q]) == reference_.row(points[q]);
  if (!atReference)
    return ValidityConstraint::firstAcceptedWeights(points, X, D, weights);
  std::vector<LineSearch> lines;
  auto searchLines = [&] {
    lines.clear();
    std::vector<char> mark(elements_.size(), 0);
    std::vector<int> needed;
    for (int i : points)
    {
      lines.emplace_back();
      lineSearchOf(i, D.row(i).transpose(), weights, lines.back());
      for (int id : lines.back().ids)
        if (!mark[id])
        {
          mark[id] = 1;
          needed.push_back(id);
        }
    }
    return needed;
  };
  refreshDeterminants(searchLines());
  crossReady(searchLines());
  std::vector<int> accepted(points.size(), -1);
  pool_->run(static_cast<int>(lines.size()), [&](int worker, int p) {
    accepted[p] = firstCertifiedWeight(worker, lines[p], weights, scratch_[worker].full);
  });
  return accepted;
}

} // namespace pillow
