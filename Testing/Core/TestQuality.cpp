// det J, scaled Jacobian and the quality report against exact answers: affine maps (linear
// precision), the pillowed unit cube, a warped cubic solid checked by independent quadrature,
// a folded and a mirrored solid.
#include "analysis/Quality.h"
#include "base/GaussLegendre.h"
#include "layout/PillowLayout.h"
#include "QualityTestSolids.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pillow;
using namespace pillow::testing;

namespace
{
// Independent reference by evaluateSolid on every element (breaks of each direction): the volume
// by an n-point Gauss rule, the volume-weighted SJ mean by the report's rule, and the min SJ on
// the report's sample grid.
struct Reference
{
  double volume = 0, avgSJ = 0, minSJ = 1e300;
};
Reference referenceQuality(const BSplineSolid& h, int volumePoints, int sjPoints)
{
  const GaussRule gv = gaussLegendre(volumePoints), gs = gaussLegendre(sjPoints);
  std::vector<double> grid = gs.nodes;
  grid.insert(grid.end(), { 0.0, 0.5, 1.0 });
  const std::array<std::vector<double>, 3> br = { h.basis[0].breaks(), h.basis[1].breaks(),
    h.basis[2].breaks() };
  Reference r;
  double mass = 0;
  for (size_t c = 0; c + 1 < br[2].size(); ++c)
    for (size_t b = 0; b + 1 < br[1].size(); ++b)
      for (size_t a = 0; a + 1 < br[0].size(); ++a)
      {
        const Eigen::Vector3d lo(br[0][a], br[1][b], br[2][c]);
        const Eigen::Vector3d size = Eigen::Vector3d(br[0][a + 1], br[1][b + 1], br[2][c + 1]) - lo;
        auto jac = [&](double s, double t, double q) {
          return evaluateSolid(h, lo + size.cwiseProduct(Eigen::Vector3d(s, t, q))).jacobian;
        };
        for (size_t k = 0; k < gv.nodes.size(); ++k)
          for (size_t j = 0; j < gv.nodes.size(); ++j)
            for (size_t i = 0; i < gv.nodes.size(); ++i)
              r.volume += gv.weights[i] * gv.weights[j] * gv.weights[k] * size.prod() *
                std::abs(jac(gv.nodes[i], gv.nodes[j], gv.nodes[k]).determinant());
        for (size_t k = 0; k < grid.size(); ++k)
          for (size_t j = 0; j < grid.size(); ++j)
            for (size_t i = 0; i < grid.size(); ++i)
            {
              const Eigen::Matrix3d J = jac(grid[i], grid[j], grid[k]);
              r.minSJ = std::min(r.minSJ, scaledJacobian(J));
              if (i < gs.nodes.size() && j < gs.nodes.size() && k < gs.nodes.size())
              {
                const double w = gs.weights[i] * gs.weights[j] * gs.weights[k] * size.prod() *
                  std::abs(J.determinant());
                mass += w;
                r.avgSJ += w * scaledJacobian(J);
              }
            }
      }
  r.avgSJ /= mass;
  return r;
}

// The number after "key": in a JSON line.
double jsonField(const std::string& json, const std::string& key)
{
  const size_t at = json.find("\"" + key + "\":");
  if (at == std::string::npos)
    return std::nan("");
  return std::stod(json.substr(at + key.size() + 3));
}
} // namespace

TEST(Quality, DeterminantAndScaledJacobianOfKnownMatrices)
{
  EXPECT_EQ(jacobianDeterminant(Eigen::Vector3d(2, 3, 4).asDiagonal()), 24.0);
  EXPECT_EQ(scaledJacobian(Eigen::Vector3d(2, 3, 4).asDiagonal()), 1.0);
  EXPECT_EQ(scaledJacobian(Eigen::Vector3d(-2, 3, 4).asDiagonal()), -1.0);
  Eigen::Matrix3d shear;
  shear << 1, 1, 0, 0, 1, 0, 0, 0, 1;
  EXPECT_DOUBLE_EQ(jacobianDeterminant(shear), 1.0);
  EXPECT_NEAR(scaledJacobian(shear), 1 / std::sqrt(2.0), 1e-15);
  Eigen::Matrix3d flat = Eigen::Matrix3d::Identity();
  flat.col(2).setZero();
  EXPECT_EQ(scaledJacobian(flat), 0.0);
}

TEST(Quality, AffineSolidHasLinearPrecision)
{
  srand(21);
  const Eigen::Matrix3d A = Eigen::Matrix3d::Identity() + 0.3 * Eigen::Matrix3d::Random();
  const double sjA = scaledJacobian(A);
  ASSERT_GT(sjA, 0.2);
  // Parameter box [0,1] x [0,1] x [0,2], non-uniform knots of degrees 3, 2, 3.
  const BSplineSolid h = affineSolid({ nonUniformKnots(3), nonUniformKnots(2),
    knotsWithInterior(3, { 0.3, 0.5, 0.9 }, 0.0, 2.0) }, A, Eigen::Vector3d(1, 2, 3));
  for (int s = 0; s < 50; ++s)
  {
    const Eigen::Vector3d u = (Eigen::Vector3d::Random() + Eigen::Vector3d::Ones()).cwiseProduct(
      Eigen::Vector3d(0.5, 0.5, 1.0));
    EXPECT_NEAR(scaledJacobian(evaluateSolid(h, u).jacobian), sjA, 1e-12);
  }
  const QualityReport q = assessQuality({ h });
  EXPECT_EQ(q.elements, 4 * 4 * 4);
  EXPECT_NEAR(q.volume, 2 * std::abs(A.determinant()), 1e-12);
  EXPECT_NEAR(q.minScaledJacobian, sjA, 1e-12);
  EXPECT_NEAR(q.avgScaledJacobian, sjA, 1e-12);
  EXPECT_EQ(q.lowSJVolumeRatio, 0.0);
  EXPECT_NEAR(q.jacobianLowerBound, A.determinant(), 1e-12);
  EXPECT_TRUE(q.certifiedPositive);
  EXPECT_EQ(q.uncertifiedElements, 0);
  EXPECT_EQ(q.negativeElements, 0);
  EXPECT_EQ(q.maxCertificateDepth, 0);
}

TEST(Quality, PillowedUnitCube)
{
  const QualityReport q = assessQuality(pillowedUnitCube());
  EXPECT_EQ(q.elements, 7);
  // The outer corners of the frusta: H_c = (1/3, 1/3, 1/3) against two unit face edges.
  EXPECT_NEAR(q.minScaledJacobian, 1 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(q.volume, 1.0, 1e-12);
  EXPECT_TRUE(q.certifiedPositive);
  EXPECT_EQ(q.uncertifiedElements, 0);
  EXPECT_EQ(q.lowSJVolumeRatio, 0.0);
  const Reference ref = referenceQuality(pillowedUnitCube()[3], 4, 4);
  EXPECT_NEAR(assessQuality({ pillowedUnitCube()[3] }).avgScaledJacobian, ref.avgSJ, 1e-12);
}

TEST(Quality, WarpedCubicSolidAgainstIndependentQuadrature)
{
  const BSplineSolid h = warpedSolid(0.1);
  QualityOptions one;
  one.threads = 1;
  const QualityReport q = assessQuality({ h }, one);
  EXPECT_TRUE(q.certifiedPositive);
  EXPECT_EQ(q.elements, 64);
  EXPECT_GT(q.jacobianLowerBound, 0.0);
  // det J has degree 8 per direction: 5 Gauss points integrate it exactly, and so does the
  // report (mean of the Bernstein coefficients).
  const Reference ref = referenceQuality(h, 5, one.gaussPoints);
  EXPECT_NEAR(q.volume, ref.volume, 1e-12 * ref.volume);
  EXPECT_NEAR(q.avgScaledJacobian, ref.avgSJ, 1e-12);
  EXPECT_NEAR(q.minScaledJacobian, ref.minSJ, 1e-12);
  EXPECT_GT(q.minScaledJacobian, 0.5);
  // The warped map has volume 1 exactly (det J - 1 = (a pi)^3 cos cos cos integrates to 0);
  // the spline is its approximation.
  EXPECT_NEAR(q.volume, 1.0, 1e-3);
  // The same numbers, bit for bit, with one and two threads.
  QualityOptions two = one;
  two.threads = 2;
  const QualityReport q1 = assessQuality({ h, h }, one), q2 = assessQuality({ h, h }, two);
  EXPECT_EQ(q2.elements, 128);
  EXPECT_EQ(q2.minScaledJacobian, q1.minScaledJacobian);
  EXPECT_EQ(q2.avgScaledJacobian, q1.avgScaledJacobian);
  EXPECT_EQ(q2.volume, q1.volume);
  EXPECT_EQ(qualityJson(q2), qualityJson(q1));
}

TEST(Quality, FoldedSolidIsNotCertified)
{
  const QualityReport q = assessQuality({ foldedSolid() });
  EXPECT_FALSE(q.certifiedPositive);
  EXPECT_LT(q.minScaledJacobian, 0.0);
  EXPECT_GT(q.negativeElements, 0);
  EXPECT_LE(q.negativeElements, 4); // only the elements at u = 0 around (v, w) = (1/2, 1/2)
  EXPECT_GE(q.uncertifiedElements, q.negativeElements);
  EXPECT_LT(q.jacobianLowerBound, 0.0);
}

TEST(Quality, MirroredSolidIsNotCertified)
{
  const KnotVector kv = nonUniformKnots(3);
  const BSplineSolid h =
    affineSolid({ kv, kv, kv }, Eigen::Vector3d(-1, 1, 1).asDiagonal(), Eigen::Vector3d::Zero());
  const QualityReport q = assessQuality({ h });
  EXPECT_FALSE(q.certifiedPositive);
  EXPECT_EQ(q.negativeElements, q.elements);
  EXPECT_EQ(q.uncertifiedElements, q.elements);
  EXPECT_NEAR(q.minScaledJacobian, -1.0, 1e-12);
  EXPECT_NEAR(q.avgScaledJacobian, -1.0, 1e-12);
  EXPECT_NEAR(q.volume, 1.0, 1e-12);
}

TEST(Quality, JsonCarriesTheContractFields)
{
  const QualityReport q = assessQuality(pillowedUnitCube());
  const std::string json = qualityJson(q);
  EXPECT_EQ(json.find('\n'), std::string::npos);
  EXPECT_EQ(json.front(), '{');
  EXPECT_EQ(json.back(), '}');
  // 17 significant digits round-trip the doubles exactly.
  EXPECT_EQ(jsonField(json, "min_scaled_jacobian"), q.minScaledJacobian);
  EXPECT_EQ(jsonField(json, "avg_scaled_jacobian"), q.avgScaledJacobian);
  EXPECT_EQ(jsonField(json, "low_sj_volume_ratio"), 0.0);
  EXPECT_EQ(jsonField(json, "uncertified_elements"), 0.0);
  EXPECT_EQ(jsonField(json, "volume"), q.volume);
  EXPECT_EQ(jsonField(json, "elements"), 7.0);
  EXPECT_EQ(jsonField(json, "negative_elements"), 0.0);
  EXPECT_NE(json.find("\"certified_positive\":true"), std::string::npos);
  EXPECT_EQ(jsonField(json, "min_scaled_jacobian_lower"), q.minScaledJacobianLower);
  EXPECT_EQ(jsonField(json, "min_scaled_jacobian_sampled"), q.sampledMinScaledJacobian);
  EXPECT_EQ(jsonField(json, "patch"), q.minScaledJacobianPatch);
  EXPECT_NE(json.find("\"min_scaled_jacobian_at\":{\"patch\":"), std::string::npos);
  EXPECT_NE(json.find("\"sampling\":\"min_scaled_jacobian: the least value found"), std::string::npos);
}

TEST(Quality, InconsistentPatchIsRejected)
{
  BSplineSolid h = pillowedUnitCube()[0];
  h.coefs.conservativeResize(7, 3);
  try
  {
    assessQuality({ pillowedUnitCube()[1], h });
    FAIL() << "no exception";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("patch 1"), std::string::npos);
  }
  EXPECT_THROW(assessQuality({}), std::invalid_argument);
}
