#include "validity/TripleProducts.h"

#include <algorithm>
#include <cmath>

namespace pillow
{

// An enclosing cone of a set: the normalized sum as axis (the paper's T^u of eq. 19/23), the
// smallest dot product as cosine.
SetCone sumCone(const Vectors& v)
{
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (const auto& x : v)
    s += x;
  SetCone c{ Eigen::Vector3d::UnitX(), -1.0 };
  if (s.norm() == 0)
    return c;
  c.axis = s.normalized();
  c.cosine = 1;
  for (const auto& x : v)
    c.cosine = std::min(c.cosine, c.axis.dot(x));
  return c;
}

// Lower bound of a·(b×c) over all unit a, b, c within the three cones: with a = α + δa,
// |δa| <= ρ_A = sqrt(2 - 2 cos θ_A) and |x·(y×z)| <= |x||y||z|, expanding the trilinear form
// gives det(α,β,γ) - ρ_A|β×γ| - ρ_B|γ×α| - ρ_C|α×β| - ρ_Aρ_B - ρ_Aρ_C - ρ_Bρ_C - ρ_Aρ_Bρ_C.
double coneBound(const SetCone* k)
{
  double rho[3];
  for (int s = 0; s < 3; ++s)
  {
    if (k[s].cosine <= 0)
      return -1;
    rho[s] = std::sqrt(std::max(0.0, 2 - 2 * k[s].cosine));
  }
  const Eigen::Vector3d &a = k[0].axis, &b = k[1].axis, &c = k[2].axis;
  return a.dot(b.cross(c)) - rho[0] * b.cross(c).norm() - rho[1] * c.cross(a).norm() -
    rho[2] * a.cross(b).norm() - rho[0] * rho[1] - rho[0] * rho[2] - rho[1] * rho[2] -
    rho[0] * rho[1] * rho[2];
}

// Every t in `vs` (vectors of set s) against all pairs of `others[0] x others[1]` (sets s+1,
// s+2 cyclically): t·(b×c) > 0 is the triple product with t in its own slot.
bool triplesPositive(const Vectors& vs, const Vectors& b, const Vectors& c)
{
  std::vector<Eigen::Vector3d> cr;
  cr.reserve(b.size() * c.size());
  for (const auto& y : b)
    for (const auto& z : c)
      cr.push_back(y.cross(z));
  for (const auto& t : vs)
    for (const auto& x : cr)
      if (t.dot(x) <= 0)
        return false;
  return true;
}

Vectors select(const Vectors& v, const std::vector<int>& idx)
{
  Vectors out;
  out.reserve(idx.size());
  for (int i : idx)
    out.push_back(v[i]);
  return out;
}

} // namespace pillow
