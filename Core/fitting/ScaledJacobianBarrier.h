// Beyond the paper: a barrier energy on low scaled Jacobian, for raising the worst elements of
// valid solids by moving their control points (JacobianPass.h, pillowRaiseJacobian). At the
// samples q of a lattice in each solid, per direction and element the abscissae of the quality
// report (Quality.h): {0, 1/2, 1} and the gaussPoints Gauss–Legendre nodes, so the lattice
// holds every sample of the report (and their mixed tensor products),
//   E_SJ(X) = Σ_q φ(SJ_q / t),  φ(r) = r − 1 − ln r for r < 1, 0 for r >= 1, +∞ for r <= 0,
// SJ = det J / (|H_u| |H_v| |H_w|) (Quality.h) and t the target. φ is C¹ at r = 1 and grows like
// −ln r as SJ → 0: the energy sees only the samples below the target, and the worst dominate.
// H_d = (N'_d ⊗ N_e ⊗ N_f) P by sum factorization on each solid's grid; the gradient from the
// samples below the target, dSJ/dH_u = (H_v × H_w) / (|H_u||H_v||H_w|) − SJ H_u / |H_u|², etc.,
// and the Gauss–Newton curvature φ'' ∇SJ ∇SJᵀ (φ'' = 1/SJ²) per control point: a 3×3 block
// whose inverse turns the gradient into a Newton step on the worst samples (SJ roughly doubles).
// The solids are evaluated side by side (WorkerPool), each into its own share, and the shares
// summed in solid order: the result does not depend on the schedule or the number of threads.
#pragma once

#include "base/WorkerPool.h"
#include "spline/BSpline.h"
#include "spline/ControlGrid.h"

#include <memory>
#include <mutex>
#include <vector>

namespace pillow
{

class ScaledJacobianBarrier
{
public:
  /// solids give the knot vectors; solid s has local point l at row grids[s].point(...) of the
  /// point array. target in (0, 1]; gaussPoints >= 1 (the report's QualityOptions::gaussPoints).
  /// threads: workers over the solids (WorkerPool; the results do not depend on it).
  ScaledJacobianBarrier(const std::vector<BSplineSolid>& solids, const std::vector<ControlGrid>& grids,
    double target, int gaussPoints = 4, int threads = 0);

  /// weight · E_SJ(X); adds weight · ∇E_SJ to *grad when given, and sets *curvature (one per
  /// row of X) to weight times the Gauss–Newton diagonal blocks (+∞ if a sample has SJ <= 0).
  /// The samples below the target are kept from one call to the next: the GFD asks for the
  /// gradient at the point its line search has just valued, which then costs no lattice pass.
  double value(const ControlPoints& X, double weight, ControlPoints* grad,
    std::vector<Eigen::Matrix3d>* curvature = nullptr) const;
  /// The smallest SJ over the samples.
  double minimum(const ControlPoints& X) const;
  int numSamples() const;

private:
  struct Solid
  {
    ControlGrid grid;
    std::array<Eigen::MatrixXd, 3> values, derivatives; // samples × control points, per direction
    std::array<std::vector<int>, 3> first;              // per sample: its first non-zero column
  };
  // A sample below the target: its lattice indices and {H_u, H_v, H_w}.
  struct LowSample
  {
    std::array<int, 3> t;
    std::array<Eigen::Vector3d, 3> H;
  };
  // One solid's samples below the target, in lattice order, and E_SJ (without the weight) from
  // them; +∞ (and the list cut there) if a sample has SJ <= 0.
  struct Lows
  {
    double energy = 0;
    std::vector<LowSample> samples;
  };
  // One solid's gradient and curvature on its own points (local index).
  struct Share
  {
    ControlPoints grad;
    std::vector<Eigen::Matrix3d> curvature;
  };
  // f(t, {H_u, H_v, H_w}) at every sample t of solid s (lattice indices, first fastest) until f
  // returns false.
  template <class F>
  void forEachSample(const Solid& s, const ControlPoints& X, F&& f) const;
  void findLows(const Solid& s, const ControlPoints& X, Lows& out) const;
  void share(const Solid& s, const Lows& lows, double weight, bool grad, bool curvature, Share& out) const;

  std::vector<Solid> solids_;
  double target_;
  std::unique_ptr<WorkerPool> pool_;
  // The last call's X and its samples below the target, per solid; value() holds the mutex.
  mutable std::mutex lastMutex_;
  mutable ControlPoints lastX_;
  mutable std::vector<Lows> lastLows_;
};

} // namespace pillow
