#include "segmentation/DomainBoundary.h"

namespace pillow
{

DomainBoundary cubeDomainBoundary(const CubeSegmentation& s)
{
  DomainBoundary d;
  d.squareOfTriangle = s.patchOfTriangle;
  for (int p = 0; p < 6; ++p)
  {
    d.squareLabel.push_back(p);
    d.squarePlane.push_back(p % 2);
  }
  for (int c = 0; c < 8; ++c)
  {
    d.cornerVertex.push_back(s.cornerVertex[c]);
    d.cornerPoint.emplace_back(c & 1, (c >> 1) & 1, (c >> 2) & 1);
  }
  const auto edges = cubeEdgeCorners();
  for (int e = 0; e < 12; ++e)
  {
    d.chains.push_back(s.edgeChain[e]);
    d.chainCorners.push_back(edges[e]);
  }
  return d;
}

} // namespace pillow
