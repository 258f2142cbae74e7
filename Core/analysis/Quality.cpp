#include "analysis/Quality.h"

#include "analysis/CertifiedScaledJacobian.h"
#include "base/GaussLegendre.h"
#include "base/JsonText.h"
#include "spline/Bernstein.h"
#include "validity/CertifiedJacobian.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace pillow
{

double jacobianDeterminant(const Eigen::Matrix3d& J)
{
  return J.col(0).dot(J.col(1).cross(J.col(2)));
}

double scaledJacobian(const Eigen::Matrix3d& J)
{
  const double n = J.col(0).norm() * J.col(1).norm() * J.col(2).norm();
  if (n == 0)
    return 0;
  // Hadamard's inequality bounds it by 1; the clamp only removes rounding.
  return std::clamp(jacobianDeterminant(J) / n, -1.0, 1.0);
}

namespace
{
// What one Bézier element contributes; summed in element order, so the report is the same for
// any number of threads.
struct ElementResult
{
  ElementScaledJacobian sj; // its least sampled SJ and its root bound, for the certified minimum
  double weightedDet = 0;   // Gauss: sum w |det J|
  double weightedSJ = 0;    // Gauss: sum w SJ |det J|
  double weightedLowSJ = 0; // Gauss: sum w |det J| over SJ in (0, 0.2]
  double volume = 0;        // exact where the sign is certified, else weightedDet
  ElementCertificate cert;
  std::array<double, QualityReport::kScaledJacobianBins> histogram{}; // Gauss: sum w per SJ bin
};

int histogramBin(double sj)
{
  constexpr int bins = QualityReport::kScaledJacobianBins;
  return std::clamp(static_cast<int>(std::floor((sj + 1.0) * 0.5 * bins)), 0, bins - 1);
}

// Bernstein basis values of degree n at the points t: rows points, columns functions.
Eigen::MatrixXd bernsteinTable(int n, const std::vector<double>& t)
{
  Eigen::MatrixXd T(t.size(), n + 1);
  for (size_t q = 0; q < t.size(); ++q)
  {
    double binom = 1.0;
    for (int i = 0; i <= n; ++i)
    {
      T(q, i) = binom * std::pow(t[q], i) * std::pow(1.0 - t[q], n - i);
      binom = binom * (n - i) / (i + 1);
    }
  }
  return T;
}

// Basis tables of degrees p and p-1 per direction at the abscissae of one tensor sample grid.
struct GridTables
{
  std::array<Eigen::MatrixXd, 3> values, derivatives;
};

// Per patch: its extraction operators and the tables of the two sample grids, the Gauss grid
// and the grid {0, 1/2, 1}^3 (corners, edge midpoints, face centres, centre).
struct PatchContext
{
  const BSplineSolid* solid = nullptr;
  SolidExtraction ops;
  GridTables gauss, nodes;
  int numElements() const
  {
    return ops[0].numElements() * ops[1].numElements() * ops[2].numElements();
  }
};

GridTables gridTables(const BSplineSolid& h, const std::vector<double>& t)
{
  GridTables g;
  for (int d = 0; d < 3; ++d)
  {
    g.values[d] = bernsteinTable(h.basis[d].degree, t);
    g.derivatives[d] = bernsteinTable(h.basis[d].degree - 1, t);
  }
  return g;
}

// H_u, H_v, H_w (rows: grid points, first abscissa fastest) by sum factorization.
std::array<Eigen::MatrixXd, 3> jacobianOnGrid(const std::array<ControlPoints, 3>& D,
  const std::array<int, 3>& p, const GridTables& g)
{
  std::array<Eigen::MatrixXd, 3> H;
  for (int d = 0; d < 3; ++d)
  {
    std::array<int, 3> sizes = { p[0] + 1, p[1] + 1, p[2] + 1 };
    --sizes[d];
    H[d] = D[d];
    for (int dir = 0; dir < 3; ++dir)
      H[d] = applyAlongDirection(H[d], sizes, dir, dir == d ? g.derivatives[dir] : g.values[dir]);
  }
  return H;
}

// A number as a reader writes it (6 significant digits), for the sampling text.
std::string shortNumber(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

Eigen::Matrix3d jacobianAt(const std::array<Eigen::MatrixXd, 3>& H, int q)
{
  Eigen::Matrix3d J;
  for (int d = 0; d < 3; ++d)
    J.col(d) = H[d].row(q).transpose();
  return J;
}

ElementResult assessElement(const PatchContext& pc, int flatElement, const GaussRule& gauss,
  int maxDepth)
{
  const std::array<int, 3> idx = { flatElement % pc.ops[0].numElements(),
    (flatElement / pc.ops[0].numElements()) % pc.ops[1].numElements(),
    flatElement / (pc.ops[0].numElements() * pc.ops[1].numElements()) };
  const BezierElement e = extractElement(*pc.solid, pc.ops, idx);
  const std::array<ControlPoints, 3> D = derivativeBernstein(e);
  const JacobianPolynomial det = jacobianDeterminantBernstein(D, e.degree);
  ElementResult r;
  r.cert = certifyJacobian(det, maxDepth);
  const double box = (e.hi - e.lo).prod();

  const std::array<Eigen::MatrixXd, 3> Hg = jacobianOnGrid(D, e.degree, pc.gauss);
  const int n = static_cast<int>(gauss.nodes.size());
  r.sj.element = idx;
  r.sj.sampled = std::numeric_limits<double>::infinity();
  auto sample = [&r](double sj, const Eigen::Vector3d& at) {
    if (sj < r.sj.sampled)
    {
      r.sj.sampled = sj;
      r.sj.sampledAt = at;
    }
  };
  for (int q2 = 0, q = 0; q2 < n; ++q2)
    for (int q1 = 0; q1 < n; ++q1)
      for (int q0 = 0; q0 < n; ++q0, ++q)
      {
        const Eigen::Matrix3d J = jacobianAt(Hg, q);
        const double sj = scaledJacobian(J);
        const double w = gauss.weights[q0] * gauss.weights[q1] * gauss.weights[q2] * box *
          std::abs(jacobianDeterminant(J));
        sample(sj, Eigen::Vector3d(gauss.nodes[q0], gauss.nodes[q1], gauss.nodes[q2]));
        r.weightedDet += w;
        r.weightedSJ += w * sj;
        r.histogram[static_cast<size_t>(histogramBin(sj))] += w;
        if (sj > 0 && sj <= 0.2)
          r.weightedLowSJ += w;
      }
  const std::array<Eigen::MatrixXd, 3> Hn = jacobianOnGrid(D, e.degree, pc.nodes);
  for (int q = 0; q < 27; ++q)
    sample(scaledJacobian(jacobianAt(Hn, q)), 0.5 * Eigen::Vector3d(q % 3, q / 3 % 3, q / 9));
  if (r.cert.sign == JacobianSign::NonPositive)
  {
    // The certificate's witness point joins the samples, so min SJ <= 0 whenever a negative
    // element is reported.
    Eigen::Matrix3d J;
    for (int d = 0; d < 3; ++d)
    {
      std::array<int, 3> deg = e.degree;
      --deg[d];
      J.col(d) = evaluateBernstein3(D[d], deg, r.cert.minPoint).transpose();
    }
    sample(scaledJacobian(J), r.cert.minPoint);
  }
  r.sj.lowerBound = scaledJacobianLowerBound(det.coefs, D);
  // Integral of a Bernstein polynomial over [0,1]^3: the mean of its coefficients.
  r.volume = r.cert.sign == JacobianSign::Positive ? det.coefs.mean() * box : r.weightedDet;
  return r;
}

} // namespace

QualityReport assessQuality(const std::vector<BSplineSolid>& patches, const QualityOptions& options)
{
  if (patches.empty())
    throw std::invalid_argument("assessQuality: no patches");
  if (options.gaussPoints < 1 || options.maxSubdivision < 0)
    throw std::invalid_argument("assessQuality: gaussPoints must be >= 1 and maxSubdivision >= 0");
  if (!(options.scaledJacobianGap >= 0) || options.scaledJacobianMaxDepth < 0 ||
    options.scaledJacobianMaxBoxes < 1)
    throw std::invalid_argument("assessQuality: scaledJacobianGap and scaledJacobianMaxDepth must be "
      ">= 0 and scaledJacobianMaxBoxes >= 1");
  for (size_t i = 0; i < patches.size(); ++i)
    if (!patches[i].isConsistent())
      throw std::invalid_argument("assessQuality: patch " + std::to_string(i) +
        " is not a consistent B-spline solid (knot vectors or control point count)");

  const GaussRule gauss = gaussLegendre(options.gaussPoints);
  std::vector<PatchContext> ctx(patches.size());
  std::vector<int> firstElement(patches.size() + 1, 0);
  for (size_t i = 0; i < patches.size(); ++i)
  {
    ctx[i].solid = &patches[i];
    ctx[i].ops = bezierExtractionOperators(patches[i]);
    ctx[i].gauss = gridTables(patches[i], gauss.nodes);
    ctx[i].nodes = gridTables(patches[i], { 0.0, 0.5, 1.0 });
    firstElement[i + 1] = firstElement[i] + ctx[i].numElements();
  }
  const int total = firstElement.back();
  std::vector<ElementResult> results(total);

  // Elements are handed out in chunks from a shared counter; each result lands in its slot.
  const int chunk = 64;
  std::atomic<int> next{ 0 };
  auto work = [&]() {
    for (int start = next.fetch_add(chunk); start < total; start = next.fetch_add(chunk))
      for (int g = start; g < std::min(total, start + chunk); ++g)
      {
        const int patch = static_cast<int>(
          std::upper_bound(firstElement.begin(), firstElement.end(), g) - firstElement.begin()) - 1;
        results[g] = assessElement(ctx[patch], g - firstElement[patch], gauss, options.maxSubdivision);
        results[g].sj.patch = patch;
      }
  };
  int nThreads = options.threads > 0 ? options.threads
                                     : static_cast<int>(std::thread::hardware_concurrency());
  nThreads = std::max(1, std::min(nThreads, (total + chunk - 1) / chunk));
  std::vector<std::thread> pool;
  for (int t = 1; t < nThreads; ++t)
    pool.emplace_back(work);
  work();
  for (auto& t : pool)
    t.join();

  QualityReport q;
  q.elements = total;
  q.sampledMinScaledJacobian = std::numeric_limits<double>::infinity();
  q.jacobianLowerBound = std::numeric_limits<double>::infinity();
  double weightedDet = 0, weightedSJ = 0, weightedLow = 0;
  std::vector<ElementScaledJacobian> elements;
  elements.reserve(results.size());
  q.scaledJacobianHistogram.assign(QualityReport::kScaledJacobianBins, 0.0);
  q.elementMinScaledJacobian.reserve(results.size());
  q.elementCertified.reserve(results.size());
  for (const ElementResult& r : results)
  {
    for (size_t k = 0; k < r.histogram.size(); ++k)
      q.scaledJacobianHistogram[k] += r.histogram[k];
    q.elementMinScaledJacobian.push_back(r.sj.sampled);
    q.elementCertified.push_back(r.cert.sign == JacobianSign::Positive ? 1 : 0);
    q.sampledMinScaledJacobian = std::min(q.sampledMinScaledJacobian, r.sj.sampled);
    elements.push_back(r.sj);
    q.jacobianLowerBound = std::min(q.jacobianLowerBound, r.cert.lowerBound);
    q.maxCertificateDepth = std::max(q.maxCertificateDepth, r.cert.depth);
    weightedDet += r.weightedDet;
    weightedSJ += r.weightedSJ;
    weightedLow += r.weightedLowSJ;
    q.volume += r.volume;
    if (r.cert.sign != JacobianSign::Positive)
      ++q.uncertifiedElements;
    if (r.cert.sign == JacobianSign::NonPositive)
      ++q.negativeElements;
  }
  // The paper's avgJac (§6, Table 2) is a mean over the physical volume, dx = |det J| du; the
  // low-SJ share is Table 1's ratio of the volume with SJ in (0, 0.2].
  q.avgScaledJacobian = weightedDet > 0 ? weightedSJ / weightedDet : 0.0;
  q.lowSJVolumeRatio = weightedDet > 0 ? weightedLow / weightedDet : 0.0;
  for (double& share : q.scaledJacobianHistogram)
    share = weightedDet > 0 ? share / weightedDet : 0.0;
  q.certifiedPositive = q.uncertifiedElements == 0;

  const auto start = std::chrono::steady_clock::now();
  std::vector<SolidExtraction> ops(patches.size());
  for (size_t i = 0; i < patches.size(); ++i)
    ops[i] = ctx[i].ops;
  const ScaledJacobianMinimum m = certifyMinimumScaledJacobian(patches, ops, elements, options);
  q.scaledJacobianSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  q.minScaledJacobian = m.best;
  q.minScaledJacobianLower = m.lower;
  q.minScaledJacobianPatch = m.patch;
  q.minScaledJacobianElement = m.element;
  q.minScaledJacobianAt = m.at;
  // The search's minimum lies inside its element, below that element's samples.
  const std::array<int, 3> n = { ctx[m.patch].ops[0].numElements(), ctx[m.patch].ops[1].numElements(),
    ctx[m.patch].ops[2].numElements() };
  double& worst = q.elementMinScaledJacobian[static_cast<size_t>(firstElement[m.patch] + m.element[0] +
    n[0] * (m.element[1] + n[1] * m.element[2]))];
  worst = std::min(worst, m.best);
  q.scaledJacobianRefinedElements = m.refinedElements;
  q.scaledJacobianBoxes = m.boxes;
  q.sampling = "min_scaled_jacobian: the least value found and min_scaled_jacobian_lower a "
    "certified bound below it (Bernstein coefficients of det J over bounds of |H_u||H_v||H_w|, "
    "and of det J^2 over |H_u|^2|H_v|^2|H_w|^2, on de Casteljau sub-boxes, refined until the "
    "two are within " + shortNumber(options.scaledJacobianGap) +
    "); the values at the sub-boxes' corners and centres and per Bezier element at the grid "
    "{0, 1/2, 1}^3, the " + std::to_string(options.gaussPoints) + "^3 Gauss-Legendre points and "
    "each point where the certificate found det J <= 0 (min_scaled_jacobian_sampled: these "
    "samples alone); avg_scaled_jacobian and low_sj_volume_ratio: the Gauss-Legendre quadrature";
  return q;
}

std::string qualityJson(const QualityReport& q)
{
  const std::array<int, 3>& el = q.minScaledJacobianElement;
  return std::string("{") + "\"min_scaled_jacobian\":" + jsonNumber(q.minScaledJacobian) +
    ",\"min_scaled_jacobian_lower\":" + jsonNumber(q.minScaledJacobianLower) +
    ",\"min_scaled_jacobian_at\":{\"patch\":" + std::to_string(q.minScaledJacobianPatch) +
    ",\"element\":[" + std::to_string(el[0]) + "," + std::to_string(el[1]) + "," + std::to_string(el[2]) +
    "],\"uvw\":[" + jsonNumber(q.minScaledJacobianAt[0]) + "," + jsonNumber(q.minScaledJacobianAt[1]) +
    "," + jsonNumber(q.minScaledJacobianAt[2]) + "]}" +
    ",\"min_scaled_jacobian_sampled\":" + jsonNumber(q.sampledMinScaledJacobian) +
    ",\"avg_scaled_jacobian\":" + jsonNumber(q.avgScaledJacobian) +
    ",\"low_sj_volume_ratio\":" + jsonNumber(q.lowSJVolumeRatio) +
    ",\"certified_positive\":" + (q.certifiedPositive ? "true" : "false") +
    ",\"uncertified_elements\":" + std::to_string(q.uncertifiedElements) +
    ",\"volume\":" + jsonNumber(q.volume) + ",\"elements\":" + std::to_string(q.elements) +
    ",\"negative_elements\":" + std::to_string(q.negativeElements) +
    ",\"sampling\":" + jsonString(q.sampling) + "}";
}

} // namespace pillow
