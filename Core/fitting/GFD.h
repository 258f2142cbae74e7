// The Geometric Feasible Direction algorithm (paper §4, Algorithm 1): one engine for curves,
// surfaces and solids. Each iteration takes the gradient (9), the per-point directions (10),
// gives each point the largest weight τ_i in {0, 1/n, .., 1} keeping (1) the validity
// constraints with that point moved and (2) −D·∇E/(|D||∇E|) > δ_d, then an Armijo step along
// D (11); it stops on the relative energy change (12). Fixed points never move; the accepted
// configuration is re-checked in full (a combined move that breaks validity is backtracked).
#pragma once

#include "validity/ValidityConstraint.h"

#include <functional>
#include <string>

namespace pillow
{

enum class GFDDirection
{
  Gradient,      // the paper: D_i = −∂E/∂P_i (10), scaled so the largest move is
                 // gradientMoveFraction × the characteristic length
  Preconditioned // D = −M⁻¹∇E with the problem's SPD M (the least-squares Hessian): its first
                 // step heads for the least-squares solution; falls back to Gradient when it
                 // misses the angle condition
};

enum class GFDWeightSearch
{
  AllPoints,      // the paper (Algorithm 1, lines 4-7): τ_i searched for every point
  ViolatingPoints // when the whole move (all τ_i = 1) is refused, only the points of the
                  // conditions it violates are searched; the others keep τ_i = 1. Each search
                  // re-certifies every element around its point, so this skips almost all of
                  // them; the Armijo step still backtracks until the combined move is valid
};

struct GFDOptions
{
  double epsilon = 1e-5;   // ε_e of (12)
  int tauSteps = 20;       // n: τ_i in {0, 1/n, ..., 1}
  double deltaD = 0.3;     // δ_d
  int maxIterations = 200;
  double armijoSigma = 1e-4, armijoBeta = 0.5;
  int maxArmijoSteps = 30;
  GFDDirection direction = GFDDirection::Preconditioned;
  GFDWeightSearch weightSearch = GFDWeightSearch::ViolatingPoints;
  double gradientMoveFraction = 0.25;
};

struct GFDProblem
{
  /// E(X); adds ∇E to *grad when given (grad is zeroed by the caller).
  std::function<double(const ControlPoints& X, ControlPoints* grad)> energy;
  /// Optional: M⁻¹ r for the Preconditioned direction (fixed rows of the result ignored).
  std::function<ControlPoints(const ControlPoints& r)> precondition;
  std::vector<char> fixed;                  // per point; empty: none fixed
  ValidityConstraint* validity = nullptr;   // optional constraints (8)
  double characteristicLength = 1;          // typical control-point spacing (Gradient scaling)
};

struct GFDResult
{
  ControlPoints X;
  double initialEnergy = 0, energy = 0;
  int iterations = 0;
  bool converged = false;      // (12) reached
  bool heldByValidity = false; // stopped with no feasible descent step, and in that last
                               // iteration the validity constraint refused one that descends
                               // (an Armijo step, or the angle of the unweighted direction)
  int relaxedConditions = 0;   // conditions violated by the start, not enforced
  int violatedConditions = 0;  // conditions violated by the result (relaxed ones only)
  std::string stopReason;
};

/// Runs Algorithm 1 from X0. Deterministic (points are visited in row order).
GFDResult minimizeGFD(const GFDProblem& problem, const ControlPoints& X0, const GFDOptions& options);

} // namespace pillow
