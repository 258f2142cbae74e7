#include "parameterization/FoldoverFreeMap.h"

#include "base/WorkerPool.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace pillow
{

namespace
{
using Tets = Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>;

// χ(D, ε) and its derivative; for D < 0 in the form without cancellation.
double chi(double d, double eps)
{
  const double root = std::sqrt(eps * eps + d * d);
  return d >= 0 ? 0.5 * (d + root) : 0.5 * eps * eps / (root - d);
}

template <int D>
Eigen::Matrix<double, D, D> cofactor(const Eigen::Matrix<double, D, D>& j)
{
  Eigen::Matrix<double, D, D> c;
  if constexpr (D == 2)
    c << j(1, 1), -j(1, 0), -j(0, 1), j(0, 0);
  else
  {
    c.col(0) = j.col(1).cross(j.col(2));
    c.col(1) = j.col(2).cross(j.col(0));
    c.col(2) = j.col(0).cross(j.col(1));
  }
  return c;
}

// One simplex of the energy: a tet (D = 3, coordinates 0 1 2) or a guard triangle (D = 2, the
// two coordinates of its face plane).
template <int D>
struct Simplex
{
  std::array<int, D + 1> v;
  std::array<int, D> axes;
  Eigen::Matrix<double, D, D> inverseReference;
  double weight;

  Eigen::Matrix<double, D, D> edges(const Eigen::MatrixX3d& x) const
  {
    Eigen::Matrix<double, D, D> p;
    for (int k = 0; k < D; ++k)
      for (int r = 0; r < D; ++r)
        p(r, k) = x(v[k + 1], axes[r]) - x(v[0], axes[r]);
    return p;
  }

  double det(const Eigen::MatrixX3d& x) const { return (edges(x) * inverseReference).determinant(); }

  // The element's energy; with gp, its gradient with respect to its edge matrix (addGradient
  // turns it into one with respect to x).
  double energy(const Eigen::MatrixX3d& x, double eps, double theta, Eigen::Matrix<double, D, D>* gp) const
  {
    const Eigen::Matrix<double, D, D> j = edges(x) * inverseReference;
    const double d = j.determinant();
    const double c = chi(d, eps);
    const double f = j.squaredNorm();
    const double power = std::pow(c, 2.0 / D); // of both terms
    const double shape = f / power;
    const double volume = (d * d + 1.0) / c;
    if (gp)
    {
      const double dchi = c / std::sqrt(eps * eps + d * d);
      const double ddet = (1 - theta) * (-2.0 / D) * shape / c * dchi + theta * (2.0 * d / c - volume / c * dchi);
      const Eigen::Matrix<double, D, D> gj =
        weight * ((1 - theta) * 2.0 / power * j + ddet * cofactor<D>(j));
      *gp = gj * inverseReference.transpose();
    }
    return weight * ((1 - theta) * shape + theta * volume);
  }

  void addGradient(const Eigen::Matrix<double, D, D>& gp, Eigen::MatrixX3d& grad) const
  {
    for (int r = 0; r < D; ++r)
      for (int k = 0; k < D; ++k)
      {
        grad(v[k + 1], axes[r]) += gp(r, k);
        grad(v[0], axes[r]) -= gp(r, k);
      }
  }
};

// The terms of one kind of simplex: computed side by side into their own slots, then summed
// into e and scattered into grad in simplex order, so the sums are those of one loop, bit for
// bit, whatever the workers.
template <int D>
struct Terms
{
  std::vector<Simplex<D>> simplices;
  mutable std::vector<double> value;
  mutable std::vector<Eigen::Matrix<double, D, D>> gradient;

  void add(WorkerPool& pool, const Eigen::MatrixX3d& x, double eps, double theta, double& e,
    Eigen::MatrixX3d* grad) const
  {
    constexpr int kChunk = 256;
    const int n = static_cast<int>(simplices.size());
    value.resize(n);
    gradient.resize(grad ? n : 0);
    pool.run((n + kChunk - 1) / kChunk, [&](int, int c) {
      for (int t = c * kChunk; t < std::min(n, (c + 1) * kChunk); ++t)
        value[t] = simplices[t].energy(x, eps, theta, grad ? &gradient[t] : nullptr);
    });
    for (int t = 0; t < n; ++t)
    {
      e += value[t];
      if (grad)
        simplices[t].addGradient(gradient[t], *grad);
    }
  }

  double minDet(const Eigen::MatrixX3d& x) const
  {
    double m = HUGE_VAL;
    for (const auto& s : simplices)
      m = std::min(m, s.det(x));
    return m;
  }
};

struct Energy
{
  Terms<3> tets;
  Terms<2> triangles;
  double theta;
  WorkerPool* pool;

  double operator()(const Eigen::MatrixX3d& x, double eps, Eigen::MatrixX3d* grad) const
  {
    if (grad)
      grad->setZero(x.rows(), 3);
    double e = 0;
    tets.add(*pool, x, eps, theta, e, grad);
    triangles.add(*pool, x, eps, theta, e, grad);
    return e;
  }

  double minDet(const Eigen::MatrixX3d& x) const { return std::min(tets.minDet(x), triangles.minDet(x)); }
};

// The free coordinates of x as one vector, and back.
struct Unknowns
{
  std::vector<std::pair<int, int>> coords; // (vertex, axis)

  Eigen::VectorXd gather(const Eigen::MatrixX3d& m) const
  {
    Eigen::VectorXd z(static_cast<Eigen::Index>(coords.size()));
    for (size_t i = 0; i < coords.size(); ++i)
      z[i] = m(coords[i].first, coords[i].second);
    return z;
  }
  void scatter(const Eigen::VectorXd& z, Eigen::MatrixX3d& m) const
  {
    for (size_t i = 0; i < coords.size(); ++i)
      m(coords[i].first, coords[i].second) = z[i];
  }
};

// L-BFGS (memory 10) with a backtracking Armijo line search on the energy at a fixed ε.
void minimize(const Energy& energy, const Unknowns& u, Eigen::MatrixX3d& x, double eps, int maxIterations)
{
  Eigen::MatrixX3d g3;
  Eigen::VectorXd z = u.gather(x);
  double e = energy(x, eps, &g3);
  Eigen::VectorXd g = u.gather(g3);
  std::deque<std::pair<Eigen::VectorXd, Eigen::VectorXd>> memory; // (s, y)
  for (int it = 0; it < maxIterations; ++it)
  {
    Eigen::VectorXd q = -g;
    std::vector<double> alpha(memory.size());
    for (size_t k = memory.size(); k-- > 0;)
    {
      alpha[k] = memory[k].first.dot(q) / memory[k].second.dot(memory[k].first);
      q -= alpha[k] * memory[k].second;
    }
    if (!memory.empty())
      q *= memory.back().first.dot(memory.back().second) / memory.back().second.squaredNorm();
    for (size_t k = 0; k < memory.size(); ++k)
      q += (alpha[k] - memory[k].second.dot(q) / memory[k].second.dot(memory[k].first)) * memory[k].first;
    double slope = g.dot(q);
    if (!(slope < 0))
    {
      memory.clear(); // not a descent direction: restart from the gradient
      q = -g;
      slope = -g.squaredNorm();
    }
    if (slope == 0)
      return;
    double step = memory.empty() ? std::min(1.0, 1.0 / std::sqrt(g.squaredNorm())) : 1.0;
    double eNew = e;
    Eigen::VectorXd zNew;
    bool accepted = false;
    for (int ls = 0; ls < 40 && !accepted; ++ls, step *= 0.5)
    {
      zNew = z + step * q;
      u.scatter(zNew, x);
      eNew = energy(x, eps, nullptr);
      accepted = eNew <= e + 1e-4 * step * slope;
    }
    if (!accepted)
    {
      u.scatter(z, x);
      return;
    }
    const double eOld = e;
    e = energy(x, eps, &g3);
    const Eigen::VectorXd gNew = u.gather(g3);
    const Eigen::VectorXd s = zNew - z, y = gNew - g;
    if (s.dot(y) > 1e-12 * s.norm() * y.norm())
    {
      memory.emplace_back(s, y);
      if (memory.size() > 10)
        memory.pop_front();
    }
    z = zNew;
    g = gNew;
    if (eOld - e <= 1e-12 * std::abs(eOld))
      return;
  }
}
} // namespace

FoldoverFreeReport foldoverFreeMap(const Tets& tets, const Eigen::MatrixX3d& physical, Eigen::MatrixX3d& x,
  const std::vector<char>& freeAxes, const std::vector<GuardTriangle>& guards, const FoldoverFreeOptions& options)
{
  FoldoverFreeReport report;
  const auto countInverted = [&]() {
    int n = 0;
    for (Eigen::Index t = 0; t < tets.rows(); ++t)
    {
      Eigen::Matrix3d e;
      for (int k = 0; k < 3; ++k)
        e.col(k) = (x.row(tets(t, k + 1)) - x.row(tets(t, 0))).transpose();
      n += e.determinant() <= 0;
    }
    return n;
  };
  report.invertedBefore = countInverted();

  // Reference shapes: the physical tets scaled to the volume the map's boundary encloses
  // (the sum of signed tet volumes, whatever folds), so det J = 1 is the mean volume ratio.
  double physicalVolume = 0, mapVolume = 0;
  WorkerPool pool(options.threads);
  Energy energy;
  energy.theta = options.theta;
  energy.pool = &pool;
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
  {
    Simplex<3> s;
    s.axes = { 0, 1, 2 };
    for (int k = 0; k < 4; ++k)
      s.v[k] = tets(t, k);
    Eigen::Matrix3d ref, cur;
    for (int k = 0; k < 3; ++k)
    {
      ref.col(k) = (physical.row(s.v[k + 1]) - physical.row(s.v[0])).transpose();
      cur.col(k) = (x.row(s.v[k + 1]) - x.row(s.v[0])).transpose();
    }
    s.weight = ref.determinant() / 6.0;
    s.inverseReference = ref;
    physicalVolume += s.weight;
    mapVolume += cur.determinant() / 6.0;
    energy.tets.simplices.push_back(s);
  }
  const double scale = std::cbrt(mapVolume / physicalVolume);
  for (auto& s : energy.tets.simplices)
  {
    s.inverseReference = (scale * s.inverseReference).inverse().eval();
    s.weight *= scale * scale * scale;
  }

  // Guard triangles: the physical triangle in its own plane, oriented as the triangle is in
  // its face on entry, scaled alike; weighted so a mean triangle counts as much as a mean tet.
  std::vector<double> entrySign;
  double triangleArea = 0;
  for (const GuardTriangle& gt : guards)
  {
    const double o = guardOrientation(x, gt);
    entrySign.push_back(o > 0 ? 1.0 : (o < 0 ? -1.0 : 0.0));
    if (o == 0)
      continue; // already flat: nothing to keep
    Simplex<2> s;
    s.v = { gt.vertices[0], gt.vertices[1], gt.vertices[2] };
    s.axes = { (gt.axis + 1) % 3, (gt.axis + 2) % 3 }; // (a1 × a2) is the axis: right-handed
    if (o < 0)
      std::swap(s.v[1], s.v[2]);
    const Eigen::Vector3d e1 = (physical.row(s.v[1]) - physical.row(s.v[0])).transpose();
    const Eigen::Vector3d e2 = (physical.row(s.v[2]) - physical.row(s.v[0])).transpose();
    const Eigen::Vector3d along = e1.normalized();
    const Eigen::Vector3d across = e1.cross(e2).cross(e1).normalized();
    Eigen::Matrix2d ref;
    ref << e1.norm(), e2.dot(along), 0, e2.dot(across);
    s.inverseReference = (scale * ref).inverse();
    s.weight = scale * scale * ref.determinant() / 2.0;
    triangleArea += s.weight;
    energy.triangles.simplices.push_back(s);
  }
  if (!energy.triangles.simplices.empty())
  {
    const double w = (mapVolume / energy.tets.simplices.size()) / (triangleArea / energy.triangles.simplices.size());
    for (auto& s : energy.triangles.simplices)
      s.weight *= w;
  }

  // The region: the vertices within options.rings vertex rings of the seed tets. Only
  // their free coordinates are unknowns and only the simplices touching one of them enter the
  // energy (the others' terms are constant), so a few inverted tets in a large mesh cost
  // little.
  std::vector<char> region(static_cast<size_t>(x.rows()), 0);
  for (const auto& s : energy.tets.simplices)
    if (s.det(x) <= options.seedDet)
      for (int v : s.v)
        region[v] = 1;
  for (int ring = 0; ring < options.rings; ++ring)
  {
    std::vector<char> grown = region;
    for (const auto& s : energy.tets.simplices)
      if (std::any_of(s.v.begin(), s.v.end(), [&](int v) { return region[v]; }))
        for (int v : s.v)
          grown[v] = 1;
    region.swap(grown);
  }
  Unknowns unknowns;
  for (Eigen::Index v = 0; v < x.rows(); ++v)
    for (int k = 0; k < 3; ++k)
      if (region[v] && freeAxes[v] >> k & 1)
        unknowns.coords.emplace_back(static_cast<int>(v), k);
  const auto constant = [&](const auto& s) {
    return std::none_of(s.v.begin(), s.v.end(), [&](int v) { return region[v] && freeAxes[v]; });
  };
  auto& tets3 = energy.tets.simplices;
  auto& tris = energy.triangles.simplices;
  tets3.erase(std::remove_if(tets3.begin(), tets3.end(), constant), tets3.end());
  tris.erase(std::remove_if(tris.begin(), tris.end(), constant), tris.end());

  // ε after Garanzha et al.: large enough on entry to make the inverted tets' energy smooth,
  // then shrunk by how much the last solve lowered the energy, towards the worst det J. On a
  // valid map, options.validEps (0: a barrier, χ = 0 at det J <= 0, the energy infinite).
  double minDet = energy.minDet(x);
  const bool valid = report.invertedBefore == 0 && minDet > 0;
  double eps = valid ? options.validEps : std::sqrt(1e-8 + 0.04 * std::pow(std::min(minDet, 0.0), 2));
  // The map returned is the one with the fewest inverted tets; the solves stop when that
  // number has not dropped for options.patience solves. From a valid map, the first one
  // valid again (the entry map if none is).
  Eigen::MatrixX3d best = x;
  int fewest = report.invertedBefore, sinceFewest = 0;
  for (int solve = 0; solve < options.maxSolves && !unknowns.coords.empty(); ++solve)
  {
    const double before = energy(x, eps, nullptr);
    minimize(energy, unknowns, x, eps, options.maxIterations);
    const double after = energy(x, eps, nullptr);
    minDet = energy.minDet(x);
    report.solves = solve + 1;
    const int inverted = countInverted();
    if (inverted < fewest || (valid && minDet > 0)) // valid again
    {
      fewest = inverted;
      best = x;
      sinceFewest = 0;
    }
    else if (++sinceFewest == options.patience)
      break;
    if (minDet > 0 && inverted == 0)
      break;
    const double sigma = std::max(1.0 - after / before, 0.1);
    const double mu = (1.0 - sigma) * chi(minDet, eps);
    eps = minDet < mu ? 2.0 * std::sqrt(mu * (mu - minDet)) : 1e-10;
  }
  x.swap(best);

  report.invertedAfter = countInverted();
  for (size_t g = 0; g < guards.size(); ++g)
    report.flippedGuards += guardOrientation(x, guards[g]) * entrySign[g] <= 0 && entrySign[g] != 0;
  report.minDet = energy.minDet(x);
  return report;
}

} // namespace pillow
