// Quality of B-spline solids: det J and scaled Jacobian, the certified sign of det J on every
// Bézier element, the certified minimum scaled Jacobian (analysis/CertifiedScaledJacobian) and
// the statistics of the contract's `quality` object.
#pragma once

#include "spline/BSpline.h"

#include <string>
#include <vector>

namespace pillow
{

/// det J = H_u · (H_v × H_w) for a Jacobian with columns H_u, H_v, H_w.
double jacobianDeterminant(const Eigen::Matrix3d& J);

/// Scaled Jacobian det J / (|H_u| |H_v| |H_w|) in [-1, 1]; 0 where a column vanishes.
double scaledJacobian(const Eigen::Matrix3d& J);

struct QualityOptions
{
  int maxSubdivision = 6;  // de Casteljau subdivision depth per element for the certificate
  int gaussPoints = 4;     // Gauss–Legendre points per direction per element
  int threads = 0;         // worker threads over elements; 0: std::thread::hardware_concurrency()
  double scaledJacobianGap = 0.005; // the certified min SJ: best - lower <= this
  int scaledJacobianMaxDepth = 30;  // binary splits of an element's boxes in that search
  int scaledJacobianMaxBoxes = 20000; // boxes per element in that search (then the gap may stay wider)
};

struct QualityReport
{
  double minScaledJacobian = 0;  // the least SJ found (attained at minScaledJacobianAt)
  double minScaledJacobianLower = 0; // certified: SJ >= this everywhere, within the gap of the min
  int minScaledJacobianPatch = 0;
  std::array<int, 3> minScaledJacobianElement{}; // element index per direction in that patch
  Eigen::Vector3d minScaledJacobianAt = Eigen::Vector3d::Zero(); // the patch's parameters
  double sampledMinScaledJacobian = 0; // the least SJ at the samples alone (as reported before)
  int scaledJacobianRefinedElements = 0; // elements whose boxes the certified search subdivided
  long long scaledJacobianBoxes = 0;     // sub-boxes it examined
  double scaledJacobianSeconds = 0;    // time of the certified search (not in qualityJson)
  double avgScaledJacobian = 0;  // volume-weighted (Gauss quadrature of SJ·|det J|)
  double lowSJVolumeRatio = 0;   // share of volume with SJ in (0, 0.2] (Gauss quadrature)
  double volume = 0;             // ∫|det J|: exact on certified elements, else Gauss
  bool certifiedPositive = false; // det J > 0 proven on every Bézier element
  int elements = 0;
  int uncertifiedElements = 0;   // elements where positivity could not be proven
  int negativeElements = 0;      // elements with a point where det J <= 0 was found
  std::string sampling;          // how the minimum and the statistics were found
  double jacobianLowerBound = 0; // certified: det J >= this everywhere (min over all elements)
  int maxCertificateDepth = 0;   // deepest subdivision the certificate needed
  // Per Bézier element, patches in order and element index 0 fastest within a patch (the cells
  // of the ScaledJacobian filter), so a viewer can find the worst elements:
  std::vector<double> elementMinScaledJacobian; // the least SJ found on it (minScaledJacobian on its element)
  std::vector<int> elementCertified;            // 1 where det J > 0 is proven on it
  // Shares of the volume by scaled Jacobian (Gauss quadrature, as avgScaledJacobian): bin k holds
  // SJ in [-1 + k w, -1 + (k + 1) w), w = 2 / kScaledJacobianBins, the last one SJ = 1 too.
  static constexpr int kScaledJacobianBins = 40;
  std::vector<double> scaledJacobianHistogram;
};

/// Quality of a set of solids (every Bézier element of every patch, in parallel; the result does
/// not depend on the thread count). Throws std::invalid_argument on an inconsistent patch.
QualityReport assessQuality(const std::vector<BSplineSolid>& patches,
  const QualityOptions& options = {});

/// The report as the contract's JSON `quality` object (one line).
std::string qualityJson(const QualityReport& q);

} // namespace pillow
