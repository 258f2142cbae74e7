#include "fitting/ScaledJacobianBarrier.h"

#include "analysis/Quality.h"
#include "base/GaussLegendre.h"
#include "spline/BezierOperators.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pillow
{

namespace
{
// Basis values and first derivatives of kv at the lattice abscissae (rows) of its spans, and per
// abscissa the first of its p + 1 non-zero functions.
void latticeTables(const KnotVector& kv, int gaussPoints, Eigen::MatrixXd& values,
  Eigen::MatrixXd& derivatives, std::vector<int>& first)
{
  std::vector<double> local = gaussLegendre(gaussPoints).nodes;
  local.push_back(0.0);
  local.push_back(0.5);
  std::sort(local.begin(), local.end());
  local.erase(std::unique(local.begin(), local.end()), local.end());
  const std::vector<double> breaks = kv.breaks();
  std::vector<double> t;
  for (size_t e = 0; e + 1 < breaks.size(); ++e)
    for (double x : local)
      t.push_back(breaks[e] + (breaks[e + 1] - breaks[e]) * x);
  t.push_back(breaks.back());
  const int n = kv.numBasis(), p = kv.degree;
  values = Eigen::MatrixXd::Zero(t.size(), n);
  derivatives = Eigen::MatrixXd::Zero(t.size(), n);
  for (size_t q = 0; q < t.size(); ++q)
  {
    const int span = kv.findSpan(t[q]);
    const Eigen::MatrixXd N = kv.basisDerivs(span, t[q], 1);
    for (int j = 0; j <= p; ++j)
    {
      values(q, span - p + j) = N(0, j);
      derivatives(q, span - p + j) = N(1, j);
    }
    first.push_back(span - p);
  }
}
} // namespace

ScaledJacobianBarrier::ScaledJacobianBarrier(const std::vector<BSplineSolid>& solids,
  const std::vector<ControlGrid>& grids, double target, int gaussPoints, int threads)
  : target_(target)
  , pool_(std::make_unique<WorkerPool>(threads))
{
  if (solids.size() != grids.size())
    throw std::invalid_argument("ScaledJacobianBarrier: one grid per solid needed");
  if (!(target > 0 && target <= 1) || gaussPoints < 1)
    throw std::invalid_argument("ScaledJacobianBarrier: target in (0, 1] and gaussPoints >= 1 needed");
  for (size_t s = 0; s < solids.size(); ++s)
  {
    if (!solids[s].isConsistent() || grids[s].sizes != solids[s].sizes())
      throw std::invalid_argument("ScaledJacobianBarrier: grid and solid sizes differ");
    Solid sol;
    sol.grid = grids[s];
    for (int d = 0; d < 3; ++d)
      latticeTables(solids[s].basis[d], gaussPoints, sol.values[d], sol.derivatives[d], sol.first[d]);
    solids_.push_back(std::move(sol));
  }
}

int ScaledJacobianBarrier::numSamples() const
{
  int n = 0;
  for (const Solid& s : solids_)
    n += static_cast<int>(s.values[0].rows() * s.values[1].rows() * s.values[2].rows());
  return n;
}

// The first two directions by sum factorization on the grid; the third, the widest pass (it
// takes the lattice from n2 to m2 layers), per sample from the p + 1 layers its row of the table
// has, in the order of applyAlongDirection (so the same values). The samples' H are then never
// stored: that pass over the whole lattice, bound by memory, was most of the barrier's time.
template <class F>
void ScaledJacobianBarrier::forEachSample(const Solid& s, const ControlPoints& X, F&& f) const
{
  const ControlGrid& g = s.grid;
  Eigen::MatrixXd P(g.numPoints(), 3);
  for (int k = 0; k < g.sizes[2]; ++k)
    for (int j = 0; j < g.sizes[1]; ++j)
      for (int i = 0; i < g.sizes[0]; ++i)
        P.row(g.local(i, j, k)) = X.row(g.point(i, j, k));
  std::array<Eigen::MatrixXd, 3> G; // H_d before the third direction: m0 × m1 × n2 rows
  for (int d = 0; d < 3; ++d)
  {
    std::array<int, 3> sizes = g.sizes;
    G[d] = P;
    for (int dir = 0; dir < 2; ++dir)
      G[d] = applyAlongDirection(G[d], sizes, dir, dir == d ? s.derivatives[dir] : s.values[dir]);
  }
  const int m0 = static_cast<int>(s.values[0].rows()), m1 = static_cast<int>(s.values[1].rows());
  const int m2 = static_cast<int>(s.values[2].rows()), p2 = g.degrees[2];
  const Eigen::Index layer = static_cast<Eigen::Index>(m0) * m1;
  std::array<Eigen::Vector3d, 3> H;
  for (int t2 = 0; t2 < m2; ++t2)
  {
    const int k0 = s.first[2][t2];
    for (int t1 = 0; t1 < m1; ++t1)
      for (int t0 = 0; t0 < m0; ++t0)
      {
        for (Eigen::Vector3d& h : H)
          h.setZero();
        for (int k = k0; k <= k0 + p2; ++k)
        {
          const double v = s.values[2](t2, k), dv = s.derivatives[2](t2, k);
          const Eigen::Index row = t0 + m0 * t1 + layer * k;
          for (int c = 0; c < 3; ++c)
          {
            H[0](c) += v * G[0](row, c);
            H[1](c) += v * G[1](row, c);
            H[2](c) += dv * G[2](row, c);
          }
        }
        if (!f(std::array<int, 3>{ t0, t1, t2 }, H))
          return;
      }
  }
}

void ScaledJacobianBarrier::findLows(const Solid& s, const ControlPoints& X, Lows& out) const
{
  out = Lows();
  forEachSample(s, X, [&](const std::array<int, 3>& t, const std::array<Eigen::Vector3d, 3>& H) {
    const Eigen::Vector3d &a = H[0], &b = H[1], &c = H[2];
    const double det = a.dot(b.cross(c));
    // Most samples are far above the target. det² >= t² |a|² |b|² |c|² (with a margin far beyond
    // rounding, so the exact test below would decide alike) tells so without square roots.
    if (det > 0 && det * det >= (1 + 1e-12) * target_ * target_ * a.squaredNorm() * b.squaredNorm() * c.squaredNorm())
      return true;
    const double n = a.norm() * b.norm() * c.norm();
    const double sj = n > 0 ? det / n : 0.0;
    if (!(sj > 0))
    {
      out.energy = std::numeric_limits<double>::infinity();
      return false;
    }
    const double r = sj / target_;
    if (r >= 1)
      return true;
    out.energy += r - 1 - std::log(r);
    out.samples.push_back({ t, H });
    return true;
  });
}

void ScaledJacobianBarrier::share(const Solid& s, const Lows& lows, double weight, bool grad,
  bool curvature, Share& out) const
{
  if (grad)
    out.grad = ControlPoints::Zero(s.grid.numPoints(), 3);
  if (curvature)
    out.curvature.assign(s.grid.numPoints(), Eigen::Matrix3d::Zero());
  const std::array<int, 3> p = s.grid.degrees;
  for (const LowSample& low : lows.samples)
  {
    const std::array<int, 3>& t = low.t;
    const Eigen::Vector3d &a = low.H[0], &b = low.H[1], &c = low.H[2];
    const Eigen::Vector3d bc = b.cross(c);
    const double na = a.norm(), nb = b.norm(), nc = c.norm(), n = na * nb * nc;
    const double sj = a.dot(bc) / n, r = sj / target_;
    const double d1 = weight * (1 - 1 / r) / target_, d2 = weight / (sj * sj); // φ', φ'' in SJ
    const std::array<Eigen::Vector3d, 3> dH = { bc / n - sj * a / (na * na),
      c.cross(a) / n - sj * b / (nb * nb), a.cross(b) / n - sj * c / (nc * nc) };
    // The sample's (p+1)^3 control points: dSJ/dP = Σ_d (∂_d of P's basis function) dSJ/dH_d.
    for (int k = s.first[2][t[2]]; k <= s.first[2][t[2]] + p[2]; ++k)
      for (int j = s.first[1][t[1]]; j <= s.first[1][t[1]] + p[1]; ++j)
        for (int i = s.first[0][t[0]]; i <= s.first[0][t[0]] + p[0]; ++i)
        {
          const double v0 = s.values[0](t[0], i), v1 = s.values[1](t[1], j), v2 = s.values[2](t[2], k);
          const Eigen::Vector3d dS = s.derivatives[0](t[0], i) * v1 * v2 * dH[0] +
            v0 * s.derivatives[1](t[1], j) * v2 * dH[1] + v0 * v1 * s.derivatives[2](t[2], k) * dH[2];
          const int l = s.grid.local(i, j, k);
          if (grad)
            out.grad.row(l) += d1 * dS.transpose();
          if (curvature)
            out.curvature[l] += d2 * dS * dS.transpose();
        }
  }
}

double ScaledJacobianBarrier::value(const ControlPoints& X, double weight, ControlPoints* grad,
  std::vector<Eigen::Matrix3d>* curvature) const
{
  std::lock_guard<std::mutex> lock(lastMutex_);
  const bool known = lastX_.rows() == X.rows() && (lastX_.array() == X.array()).all();
  if (!known)
  {
    lastX_ = X;
    lastLows_.assign(solids_.size(), Lows());
  }
  const bool derivatives = grad != nullptr || curvature != nullptr;
  std::vector<Share> shares(solids_.size());
  pool_->run(static_cast<int>(solids_.size()), [&](int, int s) {
    if (!known)
      findLows(solids_[s], X, lastLows_[s]);
    if (derivatives && std::isfinite(lastLows_[s].energy))
      share(solids_[s], lastLows_[s], weight, grad != nullptr, curvature != nullptr, shares[s]);
  });
  double E = 0;
  for (const Lows& l : lastLows_)
    E += l.energy;
  if (curvature)
    curvature->assign(X.rows(), Eigen::Matrix3d::Zero());
  if (!std::isfinite(E))
    return std::numeric_limits<double>::infinity();
  for (size_t s = 0; s < solids_.size(); ++s)
  {
    const ControlGrid& g = solids_[s].grid;
    for (int k = 0; k < g.sizes[2]; ++k)
      for (int j = 0; j < g.sizes[1]; ++j)
        for (int i = 0; i < g.sizes[0]; ++i)
        {
          const int l = g.local(i, j, k), row = g.point(i, j, k);
          if (grad)
            grad->row(row) += shares[s].grad.row(l);
          if (curvature)
            (*curvature)[row] += shares[s].curvature[l];
        }
  }
  return weight * E;
}

double ScaledJacobianBarrier::minimum(const ControlPoints& X) const
{
  std::vector<double> least(solids_.size(), std::numeric_limits<double>::infinity());
  pool_->run(static_cast<int>(solids_.size()), [&](int, int s) {
    forEachSample(solids_[s], X, [&](const std::array<int, 3>&, const std::array<Eigen::Vector3d, 3>& H) {
      Eigen::Matrix3d J;
      J << H[0], H[1], H[2];
      least[s] = std::min(least[s], scaledJacobian(J));
      return true;
    });
  });
  double m = std::numeric_limits<double>::infinity();
  for (double v : least)
    m = std::min(m, v);
  return m;
}

} // namespace pillow
