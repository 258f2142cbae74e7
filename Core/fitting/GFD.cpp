#include "fitting/GFD.h"

#include <algorithm>
#include <cmath>
#include <vector>
#include <stdexcept>

namespace pillow
{

namespace
{

void zeroFixed(ControlPoints& M, const std::vector<char>& fixed)
{
  for (size_t i = 0; i < fixed.size(); ++i)
    if (fixed[i])
      M.row(i).setZero();
}

double cosine(double dot, double normD2, double normG)
{
  return normD2 > 0 && normG > 0 ? dot / (std::sqrt(normD2) * normG) : -1;
}

struct WeightedDirection
{
  double cosine;            // of the final D with −∇E
  bool cutByValidity;       // the full move met the angle, so only the validity cut τ
};

// Algorithm 1, lines 4-7: the largest τ_i keeping requirement 1) (validity with P_i alone
// moved to P_i + τ_i D_i) and 2) (the angle of D with −∇E), points in order, τ_j = 1 for the
// points not yet visited.
WeightedDirection feasibleWeights(ControlPoints& D, const ControlPoints& X, const ControlPoints& g,
  const std::vector<char>& fixed, ValidityConstraint* validity, const GFDOptions& o)
{
  const double gn = g.norm();
  double dot = -(D.array() * g.array()).sum(), nn = D.squaredNorm();
  // Beyond the paper, for speed: when moving every point by its full D_i (all τ_i = 1) is
  // feasible as a whole, those are the largest weights; the point-by-point search below runs
  // only when it is not. With ViolatingPoints the validity part of that search (the costly
  // part: it re-tests every condition around the point) is kept for the points of the
  // conditions the full move violates; every point still gets requirement 2).
  std::vector<char> search(static_cast<size_t>(D.rows()), validity ? 1 : 0);
  bool angleHolds = false;
  if (validity)
  {
    const ControlPoints full = X + D;
    angleHolds = cosine(dot, nn, gn) > o.deltaD;
    if (o.weightSearch == GFDWeightSearch::ViolatingPoints)
    {
      // One full check: it tells both whether the whole move is valid and where it is not.
      search = validity->pointsOfViolations(full);
      if (angleHolds && std::find(search.begin(), search.end(), 1) == search.end())
        return { cosine(dot, nn, gn), false };
    }
    else if (angleHolds && validity->accepts(full))
      return { cosine(dot, nn, gn), false };
  }
  const int n = o.tauSteps;
  std::vector<double> grid; // {1, (n-1)/n, ..., 1/n}
  for (int t = n; t >= 1; --t)
    grid.push_back(static_cast<double>(t) / n);
  // Requirement 1) does not depend on the order (each point moves alone from X), so a
  // constraint that searches side by side gets the next points to search in chunks: for each,
  // the largest weight of the grid it accepts, valid[i]. The largest keeping both requirements
  // is then valid[i] where it keeps 2), else one below it. A chunk is asked for only when the
  // walk below needs its first point, so at most one chunk is searched in vain.
  constexpr size_t kChunk = 32;
  const bool sideBySide = validity && validity->searchesSideBySide();
  std::vector<int> searched;
  for (Eigen::Index i = 0; i < D.rows() && sideBySide; ++i)
    if (search[i] && !fixed[i] && D.row(i).squaredNorm() > 0)
      searched.push_back(static_cast<int>(i));
  std::vector<double> valid(static_cast<size_t>(D.rows()), -1.0); // -1: not searched yet
  size_t next = 0; // first point of searched without valid
  auto validWeight = [&](int i) {
    if (valid[i] < 0)
    {
      while (searched[next] != i)
        ++next;
      const std::vector<int> chunk(searched.begin() + next, searched.begin() + std::min(searched.size(), next + kChunk));
      const std::vector<int> k = validity->firstAcceptedWeights(chunk, X, D, grid);
      for (size_t q = 0; q < chunk.size(); ++q)
        valid[chunk[q]] = k[q] >= 0 ? grid[k[q]] : 0.0;
      next += chunk.size();
    }
    return valid[i];
  };
  std::vector<double> taus; // the weights keeping requirement 2), largest first
  taus.reserve(n);
  for (Eigen::Index i = 0; i < D.rows(); ++i)
  {
    if (fixed[i] || D.row(i).squaredNorm() == 0)
      continue;
    const double di = -D.row(i).dot(g.row(i)), ni = D.row(i).squaredNorm();
    taus.clear();
    for (double tau : grid)
      if (cosine(dot - (1 - tau) * di, nn - (1 - tau * tau) * ni, gn) > o.deltaD)
        taus.push_back(tau);
    int k = taus.empty() ? -1 : 0;
    if (search[i] && k == 0 && !sideBySide)
      k = validity->firstAcceptedWeight(static_cast<int>(i), X.row(i).transpose(), D.row(i).transpose(), taus);
    else if (search[i] && k == 0)
    {
      // The weights above valid[i] break validity; valid[i] itself, if it keeps 2), is the one.
      const double v = validWeight(static_cast<int>(i));
      while (k < static_cast<int>(taus.size()) && taus[k] > v)
        ++k;
      if (k == static_cast<int>(taus.size()))
        k = -1;
      else if (taus[k] < v)
      {
        const std::vector<double> below(taus.begin() + k, taus.end());
        const int b = validity->firstAcceptedWeight(static_cast<int>(i), X.row(i).transpose(), D.row(i).transpose(), below);
        k = b >= 0 ? k + b : -1;
      }
    }
    const double chosen = k >= 0 ? taus[k] : 0.0;
    if (chosen < 1)
    {
      dot -= (1 - chosen) * di;
      nn -= (1 - chosen * chosen) * ni;
      D.row(i) *= chosen;
    }
  }
  return { cosine(dot, nn, gn), angleHolds };
}

} // namespace

GFDResult minimizeGFD(const GFDProblem& problem, const ControlPoints& X0, const GFDOptions& o)
{
  if (!problem.energy)
    throw std::invalid_argument("GFD: no energy");
  if (o.tauSteps < 1 || !(o.armijoBeta > 0 && o.armijoBeta < 1))
    throw std::invalid_argument("GFD: tauSteps >= 1 and 0 < armijoBeta < 1 needed");
  std::vector<char> fixed = problem.fixed;
  fixed.resize(X0.rows(), 0);
  GFDResult r;
  r.X = X0;
  ValidityConstraint* validity = problem.validity;
  if (validity)
    r.relaxedConditions = validity->relaxViolated(r.X);
  ControlPoints g = ControlPoints::Zero(X0.rows(), 3);
  double E = problem.energy(r.X, &g);
  r.initialEnergy = E;
  r.stopReason = "iteration limit";
  int waitPreconditioned = 0, backoff = 1;
  for (int k = 0; k < o.maxIterations; ++k)
  {
    zeroFixed(g, fixed);
    if (g.squaredNorm() == 0 || E == 0)
    {
      r.converged = true;
      r.stopReason = "stationary";
      break;
    }
    // Direction candidates: the preconditioned one first (if asked and available), except
    // in the iterations after it was refused: it mostly is again (its weight search costs as
    // much as the gradient's), so the next 1, 3, 7, then 15 iterations try the gradient first.
    std::vector<GFDDirection> tries = { GFDDirection::Gradient };
    if (o.direction == GFDDirection::Preconditioned && problem.precondition)
      tries.insert(waitPreconditioned > 0 ? tries.end() : tries.begin(), GFDDirection::Preconditioned);
    bool accepted = false;
    bool refusedByValidity = false; // a descent step this iteration that only validity refused
    GFDDirection acceptedDirection = GFDDirection::Gradient;
    ControlPoints Xt;
    double Et = E;
    for (GFDDirection dir : tries)
    {
      ControlPoints D;
      if (dir == GFDDirection::Preconditioned)
        D = -problem.precondition(g);
      else
      {
        const double gmax = g.rowwise().norm().maxCoeff();
        D = g * (-o.gradientMoveFraction * problem.characteristicLength / gmax);
      }
      zeroFixed(D, fixed);
      if (!D.allFinite())
        continue;
      const WeightedDirection w = feasibleWeights(D, r.X, g, fixed, validity, o);
      if (w.cosine <= o.deltaD)
      {
        refusedByValidity |= w.cutByValidity;
        continue;
      }
      // Algorithm 1, lines 8-9: Armijo step, backtracked also while the combined move of all
      // points breaks validity.
      const double slope = (g.array() * D.array()).sum();
      double alpha = 1;
      for (int m = 0; m < o.maxArmijoSteps && !accepted; ++m, alpha *= o.armijoBeta)
      {
        Xt = r.X + alpha * D;
        Et = problem.energy(Xt, nullptr);
        const bool decreases = Et <= E + o.armijoSigma * alpha * slope;
        accepted = decreases && (!validity || validity->trySetReference(Xt));
        refusedByValidity |= decreases && !accepted;
      }
      if (accepted)
      {
        acceptedDirection = dir;
        break;
      }
    }
    if (tries.front() == GFDDirection::Preconditioned)
    {
      const bool taken = accepted && acceptedDirection == GFDDirection::Preconditioned;
      backoff = taken ? 1 : std::min(2 * backoff, 16);
      waitPreconditioned = taken ? 0 : backoff;
    }
    waitPreconditioned = std::max(0, waitPreconditioned - 1);
    if (!accepted)
    {
      r.converged = true; // no feasible descent left: a constrained stationary point
      r.heldByValidity = refusedByValidity;
      r.stopReason = "no feasible descent step";
      break;
    }
    const double rel = std::abs(Et - E) / std::max(std::abs(E), 1e-300);
    r.X = Xt;
    g.setZero();
    E = problem.energy(r.X, &g);
    r.iterations = k + 1;
    if (rel < o.epsilon)
    {
      r.converged = true;
      r.stopReason = "relative energy change below epsilon";
      break;
    }
  }
  r.energy = E;
  if (validity)
    r.violatedConditions = validity->countViolations(r.X);
  return r;
}

} // namespace pillow
