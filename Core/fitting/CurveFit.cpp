#include "fitting/CurveFit.h"

#include "fitting/GridFit.h"

#include <stdexcept>

namespace pillow
{

CurveFitResult fitCurve(const BSplineCurve& initial, const Eigen::VectorXd& t,
  const Eigen::MatrixX3d& points, const std::vector<CurveCompatibility>& compatibility,
  const CurveFitOptions& o)
{
  const int n = initial.basis.numBasis(), d = initial.basis.degree;
  if (n <= d || initial.coefs.rows() != n)
    throw std::invalid_argument("fitCurve: the curve needs more control points than its degree");
  ConeValidityOptions vo;
  vo.maxAperture = o.maxAperture;
  vo.prop2 = o.compatibility;
  ConeValidity validity(n, vo);
  validity.addGridConditions(gridOf(initial));
  for (const auto& c : compatibility)
  {
    std::array<EdgeList, 3> edges;
    for (int q = 0; q < d; ++q)
    {
      const int i = c.atEnd ? n - 1 - d + q : q;
      edges[0].emplace_back(c.reversed ? i + 1 : i, c.reversed ? i : i + 1);
    }
    validity.addCondition(2, edges, { Vectors{}, c.neighbour, Vectors{} });
  }
  GridFitSetup s;
  s.bases = { initial.basis };
  s.initial = initial.coefs;
  s.params = t;
  s.points = points;
  s.fixed.assign(n, 0);
  s.fixed[0] = s.fixed[n - 1] = 1;
  s.lambda = o.lambdaC;
  s.validity = &validity;
  s.gfd = o.gfd;
  s.preconditionerFairness = o.preconditionerFairness;
  CurveFitResult r;
  r.report = solveGridFit(s);
  r.curve = initial;
  r.curve.coefs = r.report.X;
  return r;
}

} // namespace pillow
