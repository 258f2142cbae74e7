// The certified minimum scaled Jacobian against known answers: a polynomial solid whose minimum
// lies inside its element away from every sample point (closed form and a dense lattice), affine
// solids and the pillowed unit cube (exact values), and the bound below dense samples on the
// committed multipatch and the shared test solids.
#include "analysis/Quality.h"
#include "io/GismoXml.h"
#include "layout/PillowLayout.h"
#include "spline/BezierExtraction.h"
#include "QualityTestSolids.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pillow;
using namespace pillow::testing;

namespace
{
constexpr double kGap = QualityOptions{}.scaledJacobianGap;

// phi(t) = K t (1 - t)^3 peaks at t = 1/4 with the value m: K = 256 m / 27. As a quintic
// integral g (g' = phi), its Bernstein coefficients are (0, 0, K/20, K/20, K/20, K/20).
double peakProfile(double t, double m) { return 256 * m / 27 * t * std::pow(1 - t, 3); }

// H(u, v, w) = (u, v + g(w), w + g(u) + g(v)), one quintic element over [0,1]^3, with
// g' = phi of peak m. Its columns (1, 0, a), (0, 1, b), (0, c, 1) with a = phi(u), b = phi(v),
// c = phi(w) give det J = 1 - bc and SJ = cos(atan a) cos(atan b + atan c): least where all
// three peak, at (1/4, 1/4, 1/4), with SJ = (1 - m^2) / (1 + m^2)^(3/2).
BSplineSolid interiorMinimumSolid(double m)
{
  BSplineSolid h;
  h.basis = { KnotVector::uniformClamped(5, 6), KnotVector::uniformClamped(5, 6),
    KnotVector::uniformClamped(5, 6) };
  const double K = 256 * m / 27;
  const double g[6] = { 0, 0, K / 20, K / 20, K / 20, K / 20 };
  h.coefs.resize(216, 3);
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i)
        h.coefs.row(h.index(i, j, k)) = Eigen::RowVector3d(i / 5.0, j / 5.0 + g[k], k / 5.0 + g[i] + g[j]);
  return h;
}

double interiorMinimumClosedForm(double m) { return (1 - m * m) / std::pow(1 + m * m, 1.5); }

// The least SJ at the n^3 lattice (corners included) of every Bézier element, by evaluateSolid.
double denseMinimum(const std::vector<BSplineSolid>& patches, int n)
{
  double least = 1;
  for (const BSplineSolid& h : patches)
    for (const BezierElement& e : extractBezier(h))
      for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i)
          {
            const Eigen::Vector3d s = Eigen::Vector3d(i, j, k) / (n - 1);
            least = std::min(least, scaledJacobian(evaluateSolid(h, e.lo + (e.hi - e.lo).cwiseProduct(s)).jacobian));
          }
  return least;
}
} // namespace

TEST(CertifiedScaledJacobian, InteriorMinimumAwayFromTheSamples)
{
  const double m = 0.5;
  const BSplineSolid h = interiorMinimumSolid(m);
  const double known = interiorMinimumClosedForm(m);
  ASSERT_NEAR(known, 0.75 / std::pow(1.25, 1.5), 1e-15);
  // The closed form of SJ at random points, then the lattice of step 1/40 (it holds 1/4).
  srand(5);
  for (int s = 0; s < 20; ++s)
  {
    const Eigen::Vector3d u = 0.5 * (Eigen::Vector3d::Random() + Eigen::Vector3d::Ones());
    const double a = peakProfile(u[0], m), b = peakProfile(u[1], m), c = peakProfile(u[2], m);
    EXPECT_NEAR(scaledJacobian(evaluateSolid(h, u).jacobian),
      std::cos(std::atan(a)) * std::cos(std::atan(b) + std::atan(c)), 1e-12);
  }
  EXPECT_NEAR(denseMinimum({ h }, 41), known, 1e-12);

  const QualityReport q = assessQuality({ h });
  EXPECT_LE(q.minScaledJacobianLower, known + 1e-12);
  EXPECT_LE(known, q.minScaledJacobian + 1e-12);
  EXPECT_LE(q.minScaledJacobian, q.minScaledJacobianLower + kGap);
  EXPECT_NEAR(q.minScaledJacobian, known, kGap);
  // The samples ({0, 1/2, 1}^3 and the 4^3 Gauss points) alone overstate it.
  EXPECT_GT(q.sampledMinScaledJacobian, known + 0.03);
  EXPECT_EQ(q.minScaledJacobianPatch, 0);
  EXPECT_EQ(q.minScaledJacobianElement, (std::array<int, 3>{ 0, 0, 0 }));
  EXPECT_LT((q.minScaledJacobianAt - Eigen::Vector3d::Constant(0.25)).norm(), 0.02);
  EXPECT_NEAR(scaledJacobian(evaluateSolid(h, q.minScaledJacobianAt).jacobian), q.minScaledJacobian, 1e-12);
  EXPECT_GT(q.scaledJacobianRefinedElements, 0);

  // A tighter gap closes in further.
  QualityOptions tight;
  tight.scaledJacobianGap = 1e-4;
  const QualityReport t = assessQuality({ h }, tight);
  EXPECT_LE(t.minScaledJacobianLower, known + 1e-12);
  EXPECT_LE(t.minScaledJacobian, t.minScaledJacobianLower + 1e-4);
}

TEST(CertifiedScaledJacobian, AffineSolidIsExact)
{
  srand(8);
  const Eigen::Matrix3d A = Eigen::Matrix3d::Identity() + 0.4 * Eigen::Matrix3d::Random();
  const double sjA = scaledJacobian(A);
  ASSERT_GT(sjA, 0.1);
  const BSplineSolid h = affineSolid({ nonUniformKnots(3), nonUniformKnots(2), nonUniformKnots(1) },
    A, Eigen::Vector3d(1, -2, 0.5));
  const QualityReport q = assessQuality({ h });
  EXPECT_NEAR(q.minScaledJacobian, sjA, 1e-12);
  EXPECT_NEAR(q.minScaledJacobianLower, sjA, 1e-12);
  // Every element's root bound is already exact: nothing to subdivide.
  EXPECT_EQ(q.scaledJacobianRefinedElements, 0);
}

TEST(CertifiedScaledJacobian, PillowedUnitCubeAtTheFrustumCorners)
{
  // Trilinear frusta: the least SJ, 1/sqrt(3), at their outer corners.
  const std::vector<BSplineSolid> cube = pillowedUnitCube();
  const QualityReport q = assessQuality(cube);
  EXPECT_NEAR(q.minScaledJacobian, 1 / std::sqrt(3.0), 1e-12);
  EXPECT_LE(q.minScaledJacobianLower, 1 / std::sqrt(3.0) + 1e-12);
  EXPECT_GE(q.minScaledJacobianLower, 1 / std::sqrt(3.0) - kGap);
  const BSplineSolid& h = cube[q.minScaledJacobianPatch];
  EXPECT_NEAR(scaledJacobian(evaluateSolid(h, q.minScaledJacobianAt).jacobian), q.minScaledJacobian, 1e-12);
}

TEST(CertifiedScaledJacobian, BoundBelowDenseSamples)
{
  const MultiPatch lshape = readGismoXml(std::string(PILLOW_SOURCE_DIR) + "/Testing/Data/pillowed_lshape.xml");
  const std::vector<std::pair<const char*, std::vector<BSplineSolid>>> cases = {
    { "pillowed L-shape", lshape.patches },
    { "warped", { warpedSolid(0.1), warpedSolid(0.25) } },
    { "quadratic Jacobian", { quadraticJacobianSolid(0.01) } },
    { "folded", { foldedSolid() } },
    { "random", { randomSolid({ 3, 2, 3 }) } },
  };
  for (const auto& [name, patches] : cases)
  {
    const double dense = denseMinimum(patches, 9);
    const QualityReport q = assessQuality(patches);
    EXPECT_LE(q.minScaledJacobianLower, dense + 1e-12) << name;
    EXPECT_LE(q.minScaledJacobian, dense + kGap) << name;
    EXPECT_LE(q.minScaledJacobianLower, q.minScaledJacobian) << name;
    EXPECT_LE(q.minScaledJacobian, q.sampledMinScaledJacobian) << name;
    EXPECT_LE(q.minScaledJacobian - q.minScaledJacobianLower, kGap) << name;
    // The location is a point where the value is attained.
    EXPECT_NEAR(scaledJacobian(evaluateSolid(patches[q.minScaledJacobianPatch], q.minScaledJacobianAt).jacobian),
      q.minScaledJacobian, 1e-9) << name;
  }
}

TEST(CertifiedScaledJacobian, SameResultForAnyThreadCount)
{
  const MultiPatch lshape = readGismoXml(std::string(PILLOW_SOURCE_DIR) + "/Testing/Data/pillowed_lshape.xml");
  std::vector<BSplineSolid> patches = lshape.patches;
  patches.push_back(interiorMinimumSolid(0.5));
  QualityOptions one, three;
  one.threads = 1;
  three.threads = 3;
  const QualityReport a = assessQuality(patches, one), b = assessQuality(patches, three);
  EXPECT_EQ(qualityJson(a), qualityJson(b));
  EXPECT_EQ(a.minScaledJacobianLower, b.minScaledJacobianLower);
}
