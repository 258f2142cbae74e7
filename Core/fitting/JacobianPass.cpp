#include "fitting/JacobianPass.h"

#include "fitting/InitialSolids.h"
#include "fitting/NormalDisplacement.h"
#include "fitting/ScaledJacobianBarrier.h"
#include "fitting/StageProblem.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

namespace pillow
{

namespace
{

// μ of the quality pass's proximity term (pillowRaiseJacobian): a mean squared move of one
// control-net edge costs as much as a mean barrier of μ.
constexpr double kJacobianProximity = 0.01;

// E_n of the quality pass (NormalDisplacement.h) on the solids' outer boundary as it is now: the
// outer faces of the topology, each the side of its block whose local coordinate d is fixedAt[d]
// (for the pillow, frustum b's side w = 0), its points in the order of boundarySurface's.
std::shared_ptr<NormalDisplacement> outerSurfaceHold(const PillowFit& fit)
{
  std::vector<BSplineSurface> surfaces;
  std::vector<std::vector<int>> rows;
  for (const PillowEntity& f : fit.topology.faces)
  {
    if (!f.outer)
      continue;
    const int d = f.fixedAt[0] >= 0 ? 0 : f.fixedAt[1] >= 0 ? 1 : 2;
    surfaces.push_back(boundarySurface(fit.solids[f.block], 1 + 2 * d + f.fixedAt[d]));
    rows.push_back(f.globalIds);
  }
  return std::make_shared<NormalDisplacement>(surfaces, rows, fit.topology.numGlobal);
}

} // namespace

void pillowRaiseJacobian(PillowFit& fit, const PillowFitOptions& options)
{
  if (!(options.jacobianTarget > 0))
    return;
  const auto start = std::chrono::steady_clock::now();
  ControlPoints X = gatherGlobal(fit.topology, fit.solids);
  auto validity = solidsConstraint(fit, options);
  const auto grids = solidGrids(fit.topology);
  StageProblem sp;
  sp.fixed = cubeCornerMask(fit.topology); // the 8 outer cube corners stay in any case
  for (const PillowEntity& f : fit.topology.faces)
    if (f.outer && !options.jacobianMovesBoundary)
      for (int id : f.globalIds)
        sp.fixed[id] = 1;
  auto barrier = std::make_shared<ScaledJacobianBarrier>(fit.solids, grids, options.jacobianTarget);
  const double weight = 1.0 / barrier->numSamples(); // a mean, like the normalized energies
  auto curvature = std::make_shared<std::vector<Eigen::Matrix3d>>();
  sp.terms.push_back([barrier, weight, curvature](const ControlPoints& Y, ControlPoints* g) {
    return barrier->value(Y, weight, g, g ? curvature.get() : nullptr);
  });
  GFDProblem p;
  p.fixed = sp.fixed;
  p.validity = validity.get();
  p.characteristicLength = 0;
  for (const ControlGrid& g : grids)
    for (int d = 0; d < 3; ++d)
      p.characteristicLength += meanEdgeLength(X, gridEdges(g, d)) / 21.0;
  // Proximity to the smooth stage's result, μ/(N h²) Σ‖X_i − X0_i‖² over the N free points (h
  // the mean control-net edge): the pass moves what the barrier asks for and leaves the rest.
  const double free = static_cast<double>(std::count(sp.fixed.begin(), sp.fixed.end(), 0));
  const double mu = kJacobianProximity / (std::max(free, 1.0) * std::pow(p.characteristicLength, 2));
  const ControlPoints X0 = X;
  sp.terms.push_back([X0, mu](const ControlPoints& Y, ControlPoints* g) {
    const ControlPoints R = Y - X0;
    if (g)
      *g += 2 * mu * R;
    return mu * R.squaredNorm();
  });
  // With the surface held (beyond the earlier pass), the outer points move freely and E_n keeps
  // the outer surface where the surfaces stage left it: κ/(S h²) Σ_s d_s² over its S samples, so
  // a normal shift of the whole boundary by one control-net edge h costs κ.
  std::shared_ptr<NormalDisplacement> hold;
  double holdMu = 0;
  if (options.jacobianSurfaceHold > 0 && options.jacobianMovesBoundary)
  {
    hold = outerSurfaceHold(fit);
    holdMu = options.jacobianSurfaceHold / (std::max(hold->numSamples(), 1) * std::pow(p.characteristicLength, 2));
    sp.terms.push_back([hold, holdMu](const ControlPoints& Y, ControlPoints* g) { return hold->value(Y, holdMu, g); });
  }
  const auto holdBlocks = std::make_shared<const std::vector<Eigen::Matrix3d>>(
    hold ? hold->curvature(holdMu) : std::vector<Eigen::Matrix3d>());
  // Else (SurfaceHold 0) the outer points slide in the surface: their gradients and directions
  // are projected into the tangent plane (normal of the first outer face that has them, from its
  // control net). Held or fixed, there is nothing to project and `normal` stays empty.
  std::vector<Eigen::Vector3d> normal;
  if (options.jacobianMovesBoundary && !hold)
    normal.assign(fit.topology.numGlobal, Eigen::Vector3d::Zero());
  for (const PillowEntity& f : fit.topology.faces)
    if (f.outer && !normal.empty())
    {
      const int n0 = f.sizes[0], n1 = f.sizes[1];
      auto at = [&](int a, int b) { return Eigen::Vector3d(X.row(f.globalIds[a + n0 * b])); };
      for (int b = 0; b < n1; ++b)
        for (int a = 0; a < n0; ++a)
        {
          Eigen::Vector3d& n = normal[f.globalIds[a + n0 * b]];
          if (n.squaredNorm() == 0)
            n = (at(std::min(a + 1, n0 - 1), b) - at(std::max(a - 1, 0), b))
                  .cross(at(a, std::min(b + 1, n1 - 1)) - at(a, std::max(b - 1, 0)))
                  .normalized();
        }
    }
  auto tangential = [normal](ControlPoints& M) {
    for (size_t i = 0; i < normal.size(); ++i)
      if (normal[i].squaredNorm() > 0)
      {
        const auto row = static_cast<Eigen::Index>(i);
        M.row(row) -= M.row(row).dot(normal[i].transpose()) * normal[i].transpose();
      }
  };
  p.energy = [&sp, tangential](const ControlPoints& Y, ControlPoints* grad) {
    double e = 0;
    for (const auto& t : sp.terms)
      e += t(Y, grad);
    if (grad)
      tangential(*grad);
    return e;
  };
  // Block-Jacobi preconditioner: per point the barrier's Gauss–Newton block (at the configuration
  // of the last gradient: GFD takes gradients only at accepted configurations, where it then asks
  // for the direction), the proximity's 2μ and E_n's constant Hessian block.
  p.precondition = [curvature, mu, tangential, holdBlocks](const ControlPoints& r) {
    ControlPoints d = ControlPoints::Zero(r.rows(), 3);
    for (Eigen::Index i = 0; i < r.rows(); ++i)
    {
      Eigen::Matrix3d M = Eigen::Matrix3d::Identity() * 2 * mu;
      if (static_cast<Eigen::Index>(curvature->size()) == r.rows())
        M += (*curvature)[i];
      if (static_cast<Eigen::Index>(holdBlocks->size()) == r.rows())
        M += (*holdBlocks)[i];
      d.row(i) = M.ldlt().solve(r.row(i).transpose()).transpose();
    }
    tangential(d);
    return d;
  };
  const double before = barrier->minimum(X);
  GFDOptions o = gfdOptions(options, 1e-4); // the worst samples are up after a few dozen iterations
  o.deltaD = 0.01;
  const GFDResult r = minimizeGFD(p, X, o);
  X = r.X;
  scatterGlobal(fit.topology, X, fit.solids);
  std::ostringstream s;
  s << "jacobian: min scaled Jacobian at " << barrier->numSamples() << " samples " << before << " -> "
    << barrier->minimum(X) << " (target " << options.jacobianTarget << "), " << r.iterations
    << " GFD iterations (" << r.stopReason << "), "
    << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s";
  logLine(fit, s.str());
}

} // namespace pillow
