#include "spline/MultiPatch.h"

#include <algorithm>
#include <limits>

namespace pillow
{

namespace
{

// One side of one patch with its four corner control points, corner q = qa + 2·qb where qa, qb
// are the corner's parameters (0 or 1) along the side's tangential directions t[0] < t[1].
struct SideCorners
{
  PatchSide ps;
  int normal = 0;
  bool upper = false;
  std::array<int, 2> t{};
  std::array<Eigen::Vector3d, 4> corner;
  Eigen::Vector3d centroid;
};

SideCorners sideCorners(const BSplineSolid& h, int patch, int side)
{
  SideCorners s;
  s.ps = { patch, side };
  s.normal = (side - 1) / 2;
  s.upper = (side - 1) % 2 == 1;
  s.t = { s.normal == 0 ? 1 : 0, s.normal == 2 ? 1 : 2 };
  const auto n = h.sizes();
  s.centroid.setZero();
  for (int q = 0; q < 4; ++q)
  {
    std::array<int, 3> ijk;
    ijk[s.normal] = s.upper ? n[s.normal] - 1 : 0;
    ijk[s.t[0]] = (q & 1) ? n[s.t[0]] - 1 : 0;
    ijk[s.t[1]] = (q & 2) ? n[s.t[1]] - 1 : 0;
    s.corner[q] = h.coefs.row(h.index(ijk[0], ijk[1], ijk[2])).transpose();
    s.centroid += 0.25 * s.corner[q];
  }
  return s;
}

// The interface gluing side a to side b when their corners coincide (within eps) under a
// map of the square onto itself; the normal direction follows G+Smo's boundaryInterface
// (dirMap(normal) = other normal, orientation = both sides at the same parameter end).
bool matchSides(const SideCorners& a, const SideCorners& b, double eps, PatchInterface& out)
{
  std::array<int, 4> image{};
  for (int q = 0; q < 4; ++q)
  {
    int found = -1;
    for (int r = 0; r < 4; ++r)
      if ((a.corner[q] - b.corner[r]).norm() <= eps)
      {
        if (found >= 0)
          return false; // collapsed side: the correspondence is ambiguous
        found = r;
      }
    if (found < 0)
      return false;
    image[q] = found;
  }
  out.first = a.ps;
  out.second = b.ps;
  out.dirMap[a.normal] = b.normal;
  out.dirOrientation[a.normal] = a.upper == b.upper;
  // Corner 0 and its neighbours along t[0] (corner 1) and t[1] (corner 2) fix the map.
  const int r0 = image[0];
  for (int k = 0; k < 2; ++k)
  {
    const int diff = r0 ^ image[1 << k];
    if (diff != 1 && diff != 2)
      return false;
    const int kb = diff == 1 ? 0 : 1;
    out.dirMap[a.t[k]] = b.t[kb];
    out.dirOrientation[a.t[k]] = ((r0 >> kb) & 1) == 0;
  }
  // The opposite corner must land where the map sends it (a bijection of the square).
  return image[3] == (image[1] ^ image[2] ^ r0);
}

bool lexLess(const PatchSide& x, const PatchSide& y)
{
  return x.patch < y.patch || (x.patch == y.patch && x.side < y.side);
}

} // namespace

MultiPatch computeTopology(std::vector<BSplineSolid> patches, double tol)
{
  MultiPatch mp;
  mp.patches = std::move(patches);
  if (mp.patches.empty())
    return mp;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& h : mp.patches)
    if (h.coefs.rows() > 0)
    {
      lo = lo.cwiseMin(h.coefs.colwise().minCoeff().transpose());
      hi = hi.cwiseMax(h.coefs.colwise().maxCoeff().transpose());
    }
  const double eps = tol * (hi - lo).norm();

  // Sides in (patch, side) order; candidates found through a sweep over the centroids' x,
  // since coinciding corners imply centroids within eps.
  std::vector<SideCorners> sides;
  for (int p = 0; p < static_cast<int>(mp.patches.size()); ++p)
    for (int s = 1; s <= 6; ++s)
      sides.push_back(sideCorners(mp.patches[p], p, s));
  std::vector<int> byX(sides.size());
  for (size_t i = 0; i < sides.size(); ++i)
    byX[i] = static_cast<int>(i);
  std::sort(byX.begin(), byX.end(), [&](int i, int j) {
    return sides[i].centroid.x() < sides[j].centroid.x() ||
      (sides[i].centroid.x() == sides[j].centroid.x() && i < j);
  });
  std::vector<char> matched(sides.size(), 0);
  for (size_t i = 0; i < sides.size(); ++i)
  {
    if (matched[i])
      continue;
    const double x = sides[i].centroid.x();
    auto it = std::lower_bound(byX.begin(), byX.end(), x - eps,
      [&](int j, double v) { return sides[j].centroid.x() < v; });
    int best = -1;
    PatchInterface bestIf, candidate;
    for (; it != byX.end() && sides[*it].centroid.x() <= x + eps; ++it)
    {
      const int j = *it;
      if (static_cast<size_t>(j) == i || matched[j] || (best >= 0 && j > best))
        continue;
      if (matchSides(sides[i], sides[j], eps, candidate))
      {
        best = j;
        bestIf = candidate;
      }
    }
    if (best < 0)
      continue;
    matched[i] = matched[best] = 1;
    mp.interfaces.push_back(bestIf);
  }
  for (size_t i = 0; i < sides.size(); ++i)
    if (!matched[i])
      mp.boundaries.push_back(sides[i].ps);
  // Deterministic order: by first side (the lexicographically smaller side of each pair).
  std::sort(mp.interfaces.begin(), mp.interfaces.end(),
    [](const PatchInterface& x, const PatchInterface& y) { return lexLess(x.first, y.first); });
  return mp;
}

} // namespace pillow
