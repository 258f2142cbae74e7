#include "fitting/InterfaceEdgePairs.h"

#include "validity/ObjectGrid.h"

#include <stdexcept>

namespace pillow
{

std::vector<ControlGrid> concatenatedGrids(const std::vector<BSplineSolid>& solids)
{
  std::vector<ControlGrid> grids;
  int offset = 0;
  for (const auto& h : solids)
  {
    ControlGrid g = gridOf(h);
    g.offset = offset;
    offset += g.numPoints();
    grids.push_back(g);
  }
  return grids;
}

std::vector<EdgePair> interfaceEdgePairs(const MultiPatch& mp)
{
  const auto grids = concatenatedGrids(mp.patches);
  std::vector<EdgePair> pairs;
  for (const auto& f : mp.interfaces)
  {
    const int p = f.first.patch, q = f.second.patch;
    if (p < 0 || q < 0 || p >= static_cast<int>(grids.size()) || q >= static_cast<int>(grids.size()))
      throw std::invalid_argument("interfaceEdgePairs: interface names a missing patch");
    const ControlGrid &gp = grids[p], &gq = grids[q];
    const int dp = (f.first.side - 1) / 2, dq = (f.second.side - 1) / 2;
    const bool up = (f.first.side - 1) % 2 == 1, uq = (f.second.side - 1) % 2 == 1;
    for (int d = 0; d < 3; ++d)
      if (d != dp && gp.sizes[d] != gq.sizes[f.dirMap[d]])
        throw std::invalid_argument("interfaceEdgePairs: the two faces' control grids differ");
    if (gp.sizes[dp] < 2 || gq.sizes[dq] < 2)
      throw std::invalid_argument("interfaceEdgePairs: a patch has one layer of control points");
    std::array<int, 3> a{ 0, 0, 0 }, hi = gp.sizes;
    hi[dp] = 1;
    for (a[2] = 0; a[2] < hi[2]; ++a[2])
      for (a[1] = 0; a[1] < hi[1]; ++a[1])
        for (a[0] = 0; a[0] < hi[0]; ++a[0])
        {
          std::array<int, 3> face = a, inner = a, fq{}, iq{};
          face[dp] = up ? gp.sizes[dp] - 1 : 0;
          inner[dp] = up ? gp.sizes[dp] - 2 : 1;
          for (int d = 0; d < 3; ++d)
            if (d != dp)
            {
              const int e = f.dirMap[d];
              fq[e] = f.dirOrientation[d] ? a[d] : gq.sizes[e] - 1 - a[d];
            }
          iq = fq;
          fq[dq] = uq ? gq.sizes[dq] - 1 : 0;
          iq[dq] = uq ? gq.sizes[dq] - 2 : 1;
          // Both edges point from the first patch into the second (Prop. 4).
          pairs.push_back({ { gp.point(inner[0], inner[1], inner[2]), gp.point(face[0], face[1], face[2]) },
            { gq.point(fq[0], fq[1], fq[2]), gq.point(iq[0], iq[1], iq[2]) } });
        }
  }
  return pairs;
}

} // namespace pillow
