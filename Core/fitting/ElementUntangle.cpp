#include "fitting/ElementUntangle.h"

#include "validity/CertifiedValidity.h"

#include <algorithm>

namespace pillow
{

namespace
{
constexpr double kMarginShare = 0.02; // target of the coefficients: this share of the largest

// Sum of the squared shortfalls below margin of the coefficients value + t gradient·d.
double shortfall(const CertifiedValidity::PointMoveModel& m, double margin, const Eigen::Vector3d& d, double t)
{
  const Eigen::VectorXd c = m.value + t * (m.gradient * d);
  double sum = 0;
  for (Eigen::Index k = 0; k < c.size(); ++k)
    if (c(k) < margin)
      sum += (margin - c(k)) * (margin - c(k));
  return sum;
}
} // namespace

int untangleElements(const std::vector<BSplineSolid>& solids, const std::vector<ControlGrid>& grids,
  const std::vector<int>& points, const std::vector<double>& steps, ControlPoints& X, int sweeps,
  int certifyDepth)
{
  int bad = 0;
  for (int sweep = 0; sweep < sweeps; ++sweep)
  {
    // A fresh constraint each sweep: it enforces exactly the elements certified now.
    CertifiedValidity validity(solids, grids, static_cast<int>(X.rows()), certifyDepth);
    bad = validity.relaxViolated(X);
    if (bad == 0)
      return 0;
    bool moved = false;
    for (size_t q = 0; q < points.size(); ++q)
    {
      const int i = points[q];
      const CertifiedValidity::PointMoveModel m = validity.pointMoveModel(i, steps[q]);
      if (m.value.size() == 0)
        continue;
      const double margin = kMarginShare * m.value.cwiseAbs().maxCoeff();
      Eigen::Vector3d descent = Eigen::Vector3d::Zero();
      for (Eigen::Index k = 0; k < m.value.size(); ++k)
        if (m.value(k) < margin)
          descent += (margin - m.value(k)) * m.gradient.row(k).transpose();
      if (descent.squaredNorm() == 0)
        continue;
      descent.normalize();
      double best = shortfall(m, margin, descent, 0), bestT = 0;
      for (double t = steps[q]; t > steps[q] / 40; t /= 2)
      {
        const double f = shortfall(m, margin, descent, t);
        if (f < best)
          best = f, bestT = t;
      }
      if (bestT == 0)
        continue;
      const Eigen::RowVector3d from = X.row(i);
      X.row(i) += bestT * descent.transpose();
      if (validity.trySetReference(X))
        moved = true;
      else
        X.row(i) = from;
    }
    if (!moved)
      break;
  }
  CertifiedValidity validity(solids, grids, static_cast<int>(X.rows()), certifyDepth);
  return validity.relaxViolated(X);
}

} // namespace pillow
