// Quality of B-spline solids: det J and scaled Jacobian, the certified sign of det J on every
// Bézier element, and the statistics of the contract's `quality` object.
#pragma once

#include "BSpline.h"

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
};

struct QualityReport
{
  double minScaledJacobian = 0;  // sampled: element corners, face centres, Gauss points
  double avgScaledJacobian = 0;  // volume-weighted (Gauss quadrature of SJ·|det J|)
  double lowSJVolumeRatio = 0;   // share of volume with SJ in (0, 0.2]
  double volume = 0;             // total volume (∫|det J|)
  bool certifiedPositive = false; // det J > 0 proven on every Bézier element
  int elements = 0;
  int uncertifiedElements = 0;   // elements where positivity could not be proven
  int negativeElements = 0;      // elements with a point where det J <= 0 was found
  std::string sampling;          // how minScaledJacobian was sampled
};

QualityReport assessQuality(const std::vector<BSplineSolid>& patches,
  const QualityOptions& options = {});

/// The report as the contract's JSON `quality` object (one line).
std::string qualityJson(const QualityReport& q);

} // namespace pillow
