#include "spline/BezierExtraction.h"

#include "spline/Bernstein.h"

namespace pillow
{

std::vector<BezierElement> extractBezier(const BSplineSolid& h)
{
  BSplineSolid r = h;
  for (int d = 0; d < 3; ++d)
  {
    const int p = r.basis[d].degree;
    const std::vector<double> br = h.basis[d].breaks();
    for (size_t i = 1; i + 1 < br.size(); ++i)
      for (int m = r.basis[d].multiplicity(br[i]); m < p; ++m)
        insertKnot(r, d, br[i]);
  }
  const auto p = r.degrees();
  std::array<std::vector<double>, 3> br;
  for (int d = 0; d < 3; ++d)
    br[d] = r.basis[d].breaks();
  std::vector<BezierElement> out;
  for (size_t ec = 0; ec + 1 < br[2].size(); ++ec)
    for (size_t eb = 0; eb + 1 < br[1].size(); ++eb)
      for (size_t ea = 0; ea + 1 < br[0].size(); ++ea)
      {
        BezierElement e;
        e.element = { int(ea), int(eb), int(ec) };
        e.degree = p;
        e.lo = Eigen::Vector3d(br[0][ea], br[1][eb], br[2][ec]);
        e.hi = Eigen::Vector3d(br[0][ea + 1], br[1][eb + 1], br[2][ec + 1]);
        e.coefs.resize((p[0] + 1) * (p[1] + 1) * (p[2] + 1), 3);
        for (int c = 0; c <= p[2]; ++c)
          for (int b = 0; b <= p[1]; ++b)
            for (int a = 0; a <= p[0]; ++a)
              e.coefs.row(a + (p[0] + 1) * (b + (p[1] + 1) * c)) =
                r.coefs.row(r.index(int(ea) * p[0] + a, int(eb) * p[1] + b, int(ec) * p[2] + c));
        out.push_back(std::move(e));
      }
  return out;
}

Eigen::Vector3d evaluateBezier(const BezierElement& e, const Eigen::Vector3d& s)
{
  return evaluateBernstein3(e.coefs, e.degree, s).transpose();
}

} // namespace pillow
