#include "spline/KnotLines.h"

#include <stdexcept>

namespace pillow
{

std::vector<KnotLine> knotLines(const BSplineSolid& h, int pointsPerEdge)
{
  if (pointsPerEdge < 2)
    throw std::invalid_argument("knotLines: pointsPerEdge must be at least 2");
  const std::array<std::vector<double>, 3> br = { h.basis[0].breaks(), h.basis[1].breaks(),
    h.basis[2].breaks() };
  const int steps = pointsPerEdge - 1;
  std::vector<KnotLine> lines;
  for (int d = 0; d < 3; ++d)
  {
    const int a = d == 0 ? 1 : 0, b = d == 2 ? 1 : 2; // the other two directions, in order
    const int elements = static_cast<int>(br[d].size()) - 1;
    for (int jb = 0; jb < static_cast<int>(br[b].size()); ++jb)
      for (int ja = 0; ja < static_cast<int>(br[a].size()); ++ja)
      {
        KnotLine line;
        line.direction = d;
        line.breaks = { ja, jb };
        line.points.resize(elements * steps + 1, 3);
        Eigen::Vector3d uvw;
        uvw[a] = br[a][ja];
        uvw[b] = br[b][jb];
        for (int e = 0; e < elements; ++e)
          for (int s = 0; s < steps; ++s)
          {
            // Interpolating inside each element puts its end points exactly on the breaks.
            const double t = static_cast<double>(s) / steps;
            uvw[d] = (1 - t) * br[d][e] + t * br[d][e + 1];
            line.points.row(e * steps + s) = evaluateSolid(h, uvw, 0).x;
          }
        uvw[d] = br[d].back();
        line.points.row(elements * steps) = evaluateSolid(h, uvw, 0).x;
        lines.push_back(std::move(line));
      }
  }
  return lines;
}

} // namespace pillow
