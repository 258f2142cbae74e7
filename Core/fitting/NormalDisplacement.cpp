#include "fitting/NormalDisplacement.h"

#include "base/GaussLegendre.h"

#include <stdexcept>

namespace pillow
{

NormalDisplacement::NormalDisplacement(const std::vector<BSplineSurface>& surfaces,
  const std::vector<std::vector<int>>& rows, int numRows, int gaussPoints)
  : blocks_(static_cast<size_t>(numRows), Eigen::Matrix3d::Zero())
{
  if (surfaces.size() != rows.size())
    throw std::invalid_argument("NormalDisplacement: one row list per surface");
  const GaussRule rule = gaussLegendre(gaussPoints);
  std::array<std::vector<Eigen::Triplet<double>>, 3> entries;
  std::vector<double> offset;
  for (size_t f = 0; f < surfaces.size(); ++f)
  {
    const BSplineSurface& s = surfaces[f];
    const int n0 = s.basis[0].numBasis(), p = s.basis[0].degree, q = s.basis[1].degree;
    if (static_cast<int>(rows[f].size()) != s.coefs.rows())
      throw std::invalid_argument("NormalDisplacement: one row per control point");
    const std::vector<double> bu = s.basis[0].breaks(), bv = s.basis[1].breaks();
    for (size_t ev = 0; ev + 1 < bv.size(); ++ev)
      for (double gv : rule.nodes)
      {
        const double v = bv[ev] + gv * (bv[ev + 1] - bv[ev]);
        const int sv = s.basis[1].findSpan(v);
        const Eigen::MatrixXd Nv = s.basis[1].basisDerivs(sv, v, 0);
        for (size_t eu = 0; eu + 1 < bu.size(); ++eu)
          for (double gu : rule.nodes)
          {
            const double u = bu[eu] + gu * (bu[eu + 1] - bu[eu]);
            const int su = s.basis[0].findSpan(u);
            const Eigen::MatrixXd Nu = s.basis[0].basisDerivs(su, u, 0);
            const Eigen::Matrix3d S = evaluateSurface(s, u, v); // rows S, S_u, S_v
            const Eigen::Vector3d x = S.row(0).transpose(), xu = S.row(1).transpose(), xv = S.row(2).transpose();
            const Eigen::Vector3d c = xu.cross(xv);
            // A degenerate sample (a collapsed edge) has no normal to hold.
            if (!(c.norm() > 1e-12 * xu.norm() * xv.norm()))
              continue;
            const Eigen::Vector3d n = c.normalized();
            const int sample = static_cast<int>(offset.size());
            offset.push_back(n.dot(x));
            for (int b = 0; b <= q; ++b)
              for (int a = 0; a <= p; ++a)
              {
                const int row = rows[f][(su - p + a) + n0 * (sv - q + b)];
                const double N = Nu(0, a) * Nv(0, b);
                for (int k = 0; k < 3; ++k)
                  entries[k].emplace_back(sample, row, N * n[k]);
                blocks_[row] += 2 * N * N * n * n.transpose();
              }
          }
      }
  }
  offset_ = Eigen::Map<const Eigen::VectorXd>(offset.data(), static_cast<Eigen::Index>(offset.size()));
  for (int k = 0; k < 3; ++k)
  {
    B_[k].resize(static_cast<Eigen::Index>(offset.size()), numRows);
    B_[k].setFromTriplets(entries[k].begin(), entries[k].end());
  }
}

double NormalDisplacement::value(const ControlPoints& X, double weight, ControlPoints* grad) const
{
  Eigen::VectorXd d = -offset_;
  for (int k = 0; k < 3; ++k)
    d += B_[k] * X.col(k);
  if (grad)
    for (int k = 0; k < 3; ++k)
      grad->col(k) += 2 * weight * (B_[k].transpose() * d);
  return weight * d.squaredNorm();
}

std::vector<Eigen::Matrix3d> NormalDisplacement::curvature(double weight) const
{
  std::vector<Eigen::Matrix3d> out(blocks_);
  for (Eigen::Matrix3d& m : out)
    m *= weight;
  return out;
}

} // namespace pillow
