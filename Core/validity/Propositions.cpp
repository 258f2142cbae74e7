#include "validity/Propositions.h"

#include "validity/MinimumCone.h"
#include "validity/TripleProducts.h"

#include <algorithm>
#include <limits>

namespace pillow
{

namespace
{

// Rounding allowance of the tests whose exact boundary value is 0 (a regular grid's T^u·V).
constexpr double kDotTol = 1e-12;

bool hasZero(const Vectors& v)
{
  for (const auto& x : v)
    if (x.squaredNorm() == 0)
      return true;
  return false;
}

} // namespace

bool prop1Holds(const Vectors& T, double maxAperture)
{
  if (T.empty() || hasZero(T))
    return T.empty();
  const CircularCone c = minimumEnclosingCone(T);
  return c.cosHalfAngle > 0 && c.aperture() < maxAperture;
}

bool prop2Holds(const Vectors& Tu, const Vectors& Tv, Prop2Test test)
{
  if (Tu.empty() || Tv.empty() || hasZero(Tu) || hasZero(Tv))
    return false;
  const Eigen::Vector3d U = minimumEnclosingCone(Tu).axis, V = minimumEnclosingCone(Tv).axis;
  if (test == Prop2Test::Paper)
  {
    for (const auto& t : Tu)
      if (!(t.dot(U) > t.dot(V) && t.dot(V) >= -kDotTol))
        return false;
    for (const auto& t : Tv)
      if (!(t.dot(V) > t.dot(U) && t.dot(U) >= -kDotTol))
        return false;
    return true;
  }
  const Eigen::Vector3d N = U.cross(V);
  for (const auto& a : Tu)
  {
    const Eigen::Vector3d w = a.cross(N); // (a×b)·N = b·(N×a) = -b·(a×N)
    for (const auto& b : Tv)
      if (-b.dot(w) <= 0)
        return false;
  }
  return true;
}

double minTripleProduct(const std::array<Vectors, 3>& T)
{
  double m = std::numeric_limits<double>::infinity();
  for (const auto& b : T[1])
    for (const auto& c : T[2])
    {
      const Eigen::Vector3d x = b.cross(c);
      for (const auto& a : T[0])
        m = std::min(m, a.dot(x));
    }
  return m;
}

bool prop3WithCones(const std::array<Vectors, 3>& T, Prop3Test test, SetCone* cones)
{
  for (const auto& s : T)
    if (s.empty() || hasZero(s))
      return false;
  SetCone local[3];
  SetCone* k = cones ? cones : local;
  for (int s = 0; s < 3; ++s)
    k[s] = sumCone(T[s]);
  if (test == Prop3Test::Exhaustive)
    return minTripleProduct(T) > 0;
  if (coneBound(k) > kBoundMargin)
    return true;
  // a·(b×c) is linear in each argument, so positivity on the extreme rays of the three cones
  // implies it on all their positive combinations: the same decision as all triples.
  std::array<std::vector<int>, 3> rays;
  for (int s = 0; s < 3; ++s)
    if (!extremeRays(T[s], rays[s]))
      return false;
  return triplesPositive(select(T[0], rays[0]), select(T[1], rays[1]), select(T[2], rays[2]));
}

bool prop3Holds(const std::array<Vectors, 3>& T, Prop3Test test)
{
  return prop3WithCones(T, test, nullptr);
}

} // namespace pillow
