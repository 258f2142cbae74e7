#include "ScaledJacobianBarrier.h"

#include "BezierOperators.h"
#include "GaussLegendre.h"
#include "Quality.h"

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
  const std::vector<ControlGrid>& grids, double target, int gaussPoints)
  : target_(target)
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

std::array<Eigen::MatrixXd, 3> ScaledJacobianBarrier::jacobians(const Solid& s, const ControlPoints& X) const
{
  const ControlGrid& g = s.grid;
  Eigen::MatrixXd P(g.numPoints(), 3);
  for (int k = 0; k < g.sizes[2]; ++k)
    for (int j = 0; j < g.sizes[1]; ++j)
      for (int i = 0; i < g.sizes[0]; ++i)
        P.row(g.local(i, j, k)) = X.row(g.point(i, j, k));
  std::array<Eigen::MatrixXd, 3> H;
  for (int d = 0; d < 3; ++d)
  {
    std::array<int, 3> sizes = g.sizes;
    H[d] = P;
    for (int dir = 0; dir < 3; ++dir)
      H[d] = applyAlongDirection(H[d], sizes, dir, dir == d ? s.derivatives[dir] : s.values[dir]);
  }
  return H;
}

double ScaledJacobianBarrier::value(const ControlPoints& X, double weight, ControlPoints* grad,
  std::vector<Eigen::Matrix3d>* curvature) const
{
  if (curvature)
    curvature->assign(X.rows(), Eigen::Matrix3d::Zero());
  double E = 0;
  for (const Solid& s : solids_)
  {
    const std::array<Eigen::MatrixXd, 3> H = jacobians(s, X);
    const int m0 = static_cast<int>(s.values[0].rows()), m1 = static_cast<int>(s.values[1].rows());
    const std::array<int, 3> p = s.grid.degrees;
    for (Eigen::Index q = 0; q < H[0].rows(); ++q)
    {
      const Eigen::Vector3d a = H[0].row(q), b = H[1].row(q), c = H[2].row(q);
      const double na = a.norm(), nb = b.norm(), nc = c.norm(), n = na * nb * nc;
      const Eigen::Vector3d bc = b.cross(c);
      const double sj = n > 0 ? a.dot(bc) / n : 0.0;
      if (!(sj > 0))
        return std::numeric_limits<double>::infinity();
      const double r = sj / target_;
      if (r >= 1)
        continue;
      E += r - 1 - std::log(r);
      if (!grad && !curvature)
        continue;
      const double d1 = weight * (1 - 1 / r) / target_, d2 = weight / (sj * sj); // φ', φ'' in SJ
      const std::array<Eigen::Vector3d, 3> dH = { bc / n - sj * a / (na * na),
        c.cross(a) / n - sj * b / (nb * nb), a.cross(b) / n - sj * c / (nc * nc) };
      // The sample's (p+1)^3 control points: dSJ/dP = Σ_d (∂_d of P's basis function) dSJ/dH_d.
      const int t[3] = { static_cast<int>(q % m0), static_cast<int>((q / m0) % m1), static_cast<int>(q / (m0 * m1)) };
      for (int k = s.first[2][t[2]]; k <= s.first[2][t[2]] + p[2]; ++k)
        for (int j = s.first[1][t[1]]; j <= s.first[1][t[1]] + p[1]; ++j)
          for (int i = s.first[0][t[0]]; i <= s.first[0][t[0]] + p[0]; ++i)
          {
            const double v0 = s.values[0](t[0], i), v1 = s.values[1](t[1], j), v2 = s.values[2](t[2], k);
            const Eigen::Vector3d dS = s.derivatives[0](t[0], i) * v1 * v2 * dH[0] +
              v0 * s.derivatives[1](t[1], j) * v2 * dH[1] + v0 * v1 * s.derivatives[2](t[2], k) * dH[2];
            const int row = s.grid.point(i, j, k);
            if (grad)
              grad->row(row) += d1 * dS.transpose();
            if (curvature)
              (*curvature)[row] += d2 * dS * dS.transpose();
          }
    }
  }
  return weight * E;
}

double ScaledJacobianBarrier::minimum(const ControlPoints& X) const
{
  double m = std::numeric_limits<double>::infinity();
  for (const Solid& s : solids_)
  {
    const std::array<Eigen::MatrixXd, 3> H = jacobians(s, X);
    for (Eigen::Index q = 0; q < H[0].rows(); ++q)
    {
      Eigen::Matrix3d J;
      for (int d = 0; d < 3; ++d)
        J.col(d) = H[d].row(q).transpose();
      m = std::min(m, scaledJacobian(J));
    }
  }
  return m;
}

} // namespace pillow
