#include "parameterization/Untangle.h"

#include <algorithm>
#include <cmath>

namespace pillow
{

namespace
{
using Tets = Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>;

Eigen::Matrix3d edgeMatrix(const Eigen::MatrixX3d& x, const Tets& tets, int t)
{
  Eigen::Matrix3d e;
  for (int k = 0; k < 3; ++k)
    e.col(k) = (x.row(tets(t, k + 1)) - x.row(tets(t, 0))).transpose();
  return e;
}

// Cofactor matrix: d det(S) / dS, defined also for singular S.
Eigen::Matrix3d cofactor(const Eigen::Matrix3d& s)
{
  Eigen::Matrix3d c;
  c.col(0) = s.col(1).cross(s.col(2));
  c.col(1) = s.col(2).cross(s.col(0));
  c.col(2) = s.col(0).cross(s.col(1));
  return c;
}

struct Problem
{
  const Tets& tets;
  const std::vector<Eigen::Matrix3d>& inverseReference; // M_t: S = P_t M_t
  Eigen::MatrixX3d& x;
  const std::vector<GuardTriangle>& guards;
  std::vector<double> guardSign;           // orientation on entry (0: not guarded)
  std::vector<std::vector<int>> vertexTets;
  std::vector<std::vector<int>> vertexGuards;
  double delta = 0;

  double sigma(int t) const { return (edgeMatrix(x, tets, t) * inverseReference[t]).determinant(); }

  bool guardsHold(int v) const
  {
    for (int g : vertexGuards[v])
      if (guardOrientation(x, guards[g]) * guardSign[g] <= 0)
        return false;
    return true;
  }

  // Energy of the tets around v and its gradient with respect to x(v); infinite where a
  // guard triangle of v has flipped.
  double energy(int v, Eigen::Vector3d* grad) const
  {
    double e = 0;
    if (grad)
      grad->setZero();
    if (!guardsHold(v))
      return HUGE_VAL;
    for (int t : vertexTets[v])
    {
      const Eigen::Matrix3d& m = inverseReference[t];
      const Eigen::Matrix3d s = edgeMatrix(x, tets, t) * m;
      const double sg = s.determinant();
      const double root = std::sqrt(sg * sg + 4.0 * delta * delta);
      const double h = 0.5 * (sg + root);
      if (h <= 0)
        return HUGE_VAL;
      const double f2 = s.squaredNorm();
      const double h23 = std::cbrt(h * h);
      e += f2 / (3.0 * h23);
      if (!grad)
        continue;
      const double dh = h / root; // h'(σ)
      const Eigen::Matrix3d gs = (2.0 / (3.0 * h23)) * s - (2.0 / 9.0) * f2 / (h23 * h) * dh * cofactor(s);
      const Eigen::Matrix3d gp = gs * m.transpose();
      int local = 0;
      while (tets(t, local) != v)
        ++local;
      *grad += local == 0 ? Eigen::Vector3d(-gp.rowwise().sum()) : Eigen::Vector3d(gp.col(local - 1));
    }
    return e;
  }

  // A few damped Newton steps on the free coordinates of x(v) (Hessian by central
  // differences of the gradient; the fixed coordinates' rows and columns are the identity
  // with a zero gradient, so the step leaves them).
  void relax(int v, double scale, char axes)
  {
    for (int it = 0; it < 4; ++it)
    {
      Eigen::Vector3d g;
      const double e0 = energy(v, &g);
      if (!std::isfinite(e0))
        return;
      const double hfd = 1e-5 * scale;
      Eigen::Matrix3d hess = Eigen::Matrix3d::Identity();
      const Eigen::RowVector3d x0 = x.row(v);
      for (int k = 0; k < 3; ++k)
      {
        if (!(axes >> k & 1))
        {
          g[k] = 0;
          continue;
        }
        Eigen::Vector3d gp, gm;
        x(v, k) = x0[k] + hfd;
        energy(v, &gp);
        x(v, k) = x0[k] - hfd;
        energy(v, &gm);
        x(v, k) = x0[k];
        hess.col(k) = (gp - gm) / (2.0 * hfd);
      }
      for (int k = 0; k < 3; ++k)
        if (!(axes >> k & 1))
        {
          hess.row(k).setZero();
          hess.col(k).setZero();
          hess(k, k) = 1;
        }
      hess = 0.5 * (hess + hess.transpose()).eval();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(hess);
      Eigen::Vector3d lambda = eig.eigenvalues();
      const double floor = std::max(1e-12, 1e-6 * lambda.cwiseAbs().maxCoeff());
      lambda = lambda.cwiseAbs().cwiseMax(floor);
      Eigen::Vector3d step = -(eig.eigenvectors() * (eig.eigenvectors().transpose() * g).cwiseQuotient(lambda));
      for (int k = 0; k < 3; ++k)
        if (!(axes >> k & 1))
          step[k] = 0; // exactly: a face vertex stays in its face
      if (!step.allFinite())
        return;
      // Newton steps longer than the local size are not trusted.
      if (step.norm() > scale)
        step *= scale / step.norm();
      double alpha = 1;
      bool improved = false;
      for (int ls = 0; ls < 30 && !improved; ++ls, alpha *= 0.5)
      {
        x.row(v) = x0 + alpha * step.transpose();
        improved = energy(v, nullptr) < e0;
      }
      if (!improved)
      {
        x.row(v) = x0;
        return;
      }
      if (alpha * step.norm() < 1e-9 * scale)
        return;
    }
  }
};
} // namespace

double guardOrientation(const Eigen::MatrixX3d& x, const GuardTriangle& g)
{
  const Eigen::RowVector3d a = x.row(g.vertices[0]);
  return (x.row(g.vertices[1]) - a).cross(x.row(g.vertices[2]) - a)[g.axis];
}

UntangleReport untangleTets(const Tets& tets, Eigen::MatrixX3d& x,
  const std::vector<char>& freeAxes, const UntangleOptions& options, const std::vector<GuardTriangle>& guards)
{
  const int nt = static_cast<int>(tets.rows());
  const int nv = static_cast<int>(x.rows());
  UntangleReport report;

  // Target of each tet: the regular tet (mean ratio: a shape measure) of the local size,
  // the mean |volume| of the tets around its vertices on entry. σ is relative to that local
  // size, so δ regularizes alike where the map compresses strongly and where it does not
  // (a global scale would make the barrier soft for tets much smaller than average).
  std::vector<double> absVolume(nt), vertexSize(nv, 0.0);
  std::vector<int> vertexCount(nv, 0);
  for (int t = 0; t < nt; ++t)
  {
    absVolume[t] = std::abs(edgeMatrix(x, tets, t).determinant());
    for (int k = 0; k < 4; ++k)
    {
      vertexSize[tets(t, k)] += absVolume[t];
      ++vertexCount[tets(t, k)];
    }
  }
  Eigen::Matrix3d regular;
  regular << 1, 0.5, 0.5, 0, std::sqrt(3.0) / 2, std::sqrt(3.0) / 6, 0, 0, std::sqrt(2.0 / 3.0);
  regular /= std::cbrt(regular.determinant()); // det 1
  std::vector<Eigen::Matrix3d> inverseReference(nt);
  for (int t = 0; t < nt; ++t)
    if (!options.referenceEdges.empty())
      inverseReference[t] = options.referenceEdges[t].inverse();
    else
    {
      double size = 0;
      for (int k = 0; k < 4; ++k)
        size += vertexSize[tets(t, k)] / vertexCount[tets(t, k)] / 4.0;
      inverseReference[t] = (std::cbrt(std::max(size, 1e-300)) * regular).inverse();
    }

  Problem pb{ tets, inverseReference, x, guards, std::vector<double>(guards.size()),
    std::vector<std::vector<int>>(nv), std::vector<std::vector<int>>(nv), 0.0 };
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 4; ++k)
      pb.vertexTets[tets(t, k)].push_back(t);
  for (size_t g = 0; g < guards.size(); ++g)
  {
    const double o = guardOrientation(x, guards[g]);
    pb.guardSign[g] = o > 0 ? 1.0 : (o < 0 ? -1.0 : 0.0);
    if (o != 0)
      for (int v : guards[g].vertices)
        pb.vertexGuards[v].push_back(static_cast<int>(g));
  }
  const Eigen::MatrixX3d entry = x;

  auto isFree = [&](int t) {
    for (int k = 0; k < 4; ++k)
      if (freeAxes[tets(t, k)])
        return true;
    return false;
  };
  // Tets below the target, and the minimum σ among them.
  auto poorTets = [&](double* minSigma) {
    std::vector<int> poor;
    *minSigma = HUGE_VAL;
    for (int t = 0; t < nt; ++t)
    {
      if (!isFree(t))
        continue; // frozen tets must not set δ: nothing here can change them
      const double s = pb.sigma(t);
      *minSigma = std::min(*minSigma, s);
      if (s < options.targetVolumeRatio)
        poor.push_back(t);
    }
    return poor;
  };
  auto countInverted = [&]() {
    int n = 0;
    for (int t = 0; t < nt; ++t)
      n += edgeMatrix(x, tets, t).determinant() <= 0;
    return n;
  };

  report.invertedBefore = countInverted();
  Eigen::MatrixX3d fewestInverted = options.keepFewestInverted ? x : Eigen::MatrixX3d();
  int fewest = report.invertedBefore;
  double minSigma = 0;
  std::vector<int> poor = poorTets(&minSigma);
  std::vector<char> active(nv, 0);
  int rings = 0, stalled = 0;
  size_t bestPoor = poor.size();
  for (int sweep = 0; sweep < options.maxSweeps && !poor.empty(); ++sweep)
  {
    // δ after Escobar et al.: large enough to make the energy finite and smooth over the
    // inverted tets, vanishing as the worst tet approaches the target.
    const double eps = options.targetVolumeRatio;
    pb.delta = minSigma < eps ? std::sqrt(eps * (eps - minSigma)) : 1e-3 * eps;

    std::fill(active.begin(), active.end(), 0);
    for (int t : poor)
      for (int k = 0; k < 4; ++k)
        active[tets(t, k)] = 1;
    // Grow the active region by `rings` vertex rings when the poor set stops shrinking.
    for (int r = 0; r < rings; ++r)
    {
      std::vector<char> grown = active;
      for (int v = 0; v < nv; ++v)
        if (active[v])
          for (int t : pb.vertexTets[v])
            for (int k = 0; k < 4; ++k)
              grown[tets(t, k)] = 1;
      active.swap(grown);
    }
    for (int v = 0; v < nv; ++v)
    {
      if (!active[v] || !freeAxes[v])
        continue;
      double size = 0;
      for (int t : pb.vertexTets[v])
        for (int k = 0; k < 4; ++k)
          size = std::max(size, (x.row(tets(t, k)) - x.row(v)).norm());
      if (size > 0)
        pb.relax(v, size, freeAxes[v]);
    }
    report.sweeps = sweep + 1;
    poor = poorTets(&minSigma);
    if (options.keepFewestInverted)
      if (const int inverted = countInverted(); inverted < fewest)
      {
        fewest = inverted;
        fewestInverted = x;
      }
    if (poor.size() < bestPoor)
    {
      bestPoor = poor.size();
      stalled = 0;
    }
    else if (rings < options.maxRings)
      ++rings;
    else if (++stalled >= options.patience)
      break; // no progress with the widest active region: give up on the target
  }

  report.invertedAfter = countInverted();
  if (options.keepFewestInverted && report.invertedAfter > fewest)
  {
    x.swap(fewestInverted);
    report.invertedAfter = fewest;
    poor = poorTets(&minSigma);
  }
  for (int v = 0; v < nv; ++v)
    report.slidVertices += freeAxes[v] != kFixedVertex && freeAxes[v] != kFreeVertex && x.row(v) != entry.row(v);
  report.poorAfter = static_cast<int>(poor.size());
  for (int t = 0; t < nt; ++t)
    report.frozenInverted += edgeMatrix(x, tets, t).determinant() <= 0 && !isFree(t);
  report.minVolumeRatio = nt ? minSigma : 0;
  return report;
}

} // namespace pillow
