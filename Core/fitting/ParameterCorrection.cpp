#include "fitting/ParameterCorrection.h"

#include <algorithm>

namespace pillow
{
namespace
{
// Off the surface Gauss–Newton converges linearly (about distance × curvature per step); it
// stops earlier once a step no longer helps or moves below 1e-13.
constexpr int kMaxSteps = 20;

// Foot-point search shared by curves and surfaces: evaluate(p, x, J) gives the point x and
// the 3×k Jacobian J at parameters p (k = 1 or 2), lo/hi the domain.
template <int K, typename Evaluate>
int correct(const Evaluate& evaluate, const Eigen::Matrix<double, K, 1>& lo,
  const Eigen::Matrix<double, K, 1>& hi, const Eigen::MatrixX3d& points, Eigen::MatrixXd& params,
  double reach)
{
  using Param = Eigen::Matrix<double, K, 1>;
  using Jacobian = Eigen::Matrix<double, 3, K>;
  int moved = 0;
  for (Eigen::Index i = 0; i < points.rows(); ++i)
  {
    const Eigen::Vector3d v = points.row(i).transpose();
    Param p = params.row(i).transpose();
    Eigen::Vector3d x;
    Jacobian J;
    evaluate(p, x, J);
    double best = (x - v).squaredNorm();
    double slope = (J.transpose() * (x - v)).norm();
    bool changed = false;
    for (int s = 0; s < kMaxSteps && slope > 0; ++s)
    {
      const Eigen::Matrix<double, K, K> JtJ = J.transpose() * J;
      if (!(JtJ.determinant() > 1e-300))
        break;
      // Gauss–Newton step, clipped to the domain; halved until the point comes closer (or,
      // once the distance no longer changes in double precision, until its normal equation
      // residual Jᵀ(x − v) falls).
      const Param step = -JtJ.ldlt().solve(J.transpose() * (x - v));
      if (step.norm() < 1e-13)
        break;
      bool improved = false;
      for (double h = 1; h > 1.0 / 16 && !improved; h *= 0.5)
      {
        const Param q = (p + h * step).cwiseMax(lo).cwiseMin(hi);
        Eigen::Vector3d xq;
        Jacobian Jq;
        evaluate(q, xq, Jq);
        const double d = (xq - v).squaredNorm();
        const double slopeQ = (Jq.transpose() * (xq - v)).norm();
        if (d < best || (d <= best * (1 + 1e-14) && slopeQ < slope))
        {
          p = q;
          x = xq;
          J = Jq;
          best = std::min(best, d);
          slope = slopeQ;
          improved = changed = true;
        }
      }
      if (!improved)
        break;
    }
    if (changed && best <= reach * reach)
    {
      params.row(i) = p.transpose();
      ++moved;
    }
  }
  return moved;
}
} // namespace

int correctParameters(const BSplineCurve& curve, const Eigen::MatrixX3d& points,
  Eigen::MatrixXd& params, double reach)
{
  using P1 = Eigen::Matrix<double, 1, 1>;
  auto evaluate = [&curve](const P1& p, Eigen::Vector3d& x, Eigen::Matrix<double, 3, 1>& J) {
    const Eigen::MatrixX3d d = evaluateCurve(curve, p[0], 1);
    x = d.row(0).transpose();
    J = d.row(1).transpose();
  };
  return correct<1>(evaluate, P1::Constant(curve.basis.front()), P1::Constant(curve.basis.back()),
    points, params, reach);
}

int correctParameters(const BSplineSurface& surface, const Eigen::MatrixX3d& points,
  Eigen::MatrixXd& params, double reach)
{
  auto evaluate = [&surface](const Eigen::Vector2d& p, Eigen::Vector3d& x, Eigen::Matrix<double, 3, 2>& J) {
    const Eigen::Matrix3d d = evaluateSurface(surface, p[0], p[1]);
    x = d.row(0).transpose();
    J.col(0) = d.row(1).transpose();
    J.col(1) = d.row(2).transpose();
  };
  return correct<2>(evaluate, Eigen::Vector2d(surface.basis[0].front(), surface.basis[1].front()),
    Eigen::Vector2d(surface.basis[0].back(), surface.basis[1].back()), points, params, reach);
}

} // namespace pillow
