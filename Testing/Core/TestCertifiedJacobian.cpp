// Exact Bernstein coefficients of det J and the subdivision certificate of its sign.
#include "QualityTestSolids.h"
#include "spline/Bernstein.h"
#include "validity/CertifiedJacobian.h"

#include <gtest/gtest.h>

using namespace pillow;
using namespace pillow::testing;

TEST(CertifiedJacobian, BernsteinProductIsExact)
{
  srand(5);
  for (const std::array<int, 3>& p : { std::array<int, 3>{ 3, 3, 3 }, { 1, 2, 3 }, { 1, 1, 1 } })
  {
    const BSplineSolid h = randomSolid(p);
    const SolidExtraction ops = bezierExtractionOperators(h);
    for (const std::array<int, 3>& el : { std::array<int, 3>{ 0, 0, 0 }, { 2, 1, 3 }, { 3, 3, 2 } })
    {
      const BezierElement e = extractElement(h, ops, el);
      const JacobianPolynomial det = jacobianDeterminantBernstein(e);
      EXPECT_EQ(det.degree, (std::array<int, 3>{ 3 * p[0] - 1, 3 * p[1] - 1, 3 * p[2] - 1 }));
      EXPECT_EQ(det.coefs.size(), 3 * p[0] * 3 * p[1] * 3 * p[2]); // 729 for cubics, 8 trilinear
      for (int s = 0; s < 20; ++s)
      {
        const Eigen::Vector3d loc = 0.5 * (Eigen::Vector3d::Random() + Eigen::Vector3d::Ones());
        const Eigen::Matrix3d J = evaluateSolid(h, e.lo + loc.cwiseProduct(e.hi - e.lo)).jacobian;
        const double exact = J.determinant();
        EXPECT_NEAR(evaluateBernstein3(det.coefs, det.degree, loc)(0), exact, 1e-12 * (1 + std::abs(exact)));
      }
    }
  }
}

TEST(CertifiedJacobian, AffineCoefficientsAllEqualDetA)
{
  srand(9);
  const Eigen::Matrix3d A = Eigen::Matrix3d::Identity() + 0.4 * Eigen::Matrix3d::Random();
  const double detA = A.determinant();
  ASSERT_GT(detA, 0.1);
  const BSplineSolid h = affineSolid({ nonUniformKnots(3), nonUniformKnots(2),
    knotsWithInterior(1, { 0.3, 0.8 }, 0.0, 2.0) }, A, Eigen::Vector3d(0.5, -1, 2));
  const SolidExtraction ops = bezierExtractionOperators(h);
  const BezierElement e = extractElement(h, ops, { 3, 1, 2 });
  const JacobianPolynomial det = jacobianDeterminantBernstein(e);
  EXPECT_LT((det.coefs.array() - detA).abs().maxCoeff(), 1e-12 * detA);
  const std::vector<ElementCertificate> certs = certifySolid(h);
  ASSERT_EQ(certs.size(), 4u * 4u * 3u);
  for (const ElementCertificate& c : certs)
  {
    EXPECT_EQ(c.sign, JacobianSign::Positive);
    EXPECT_EQ(c.depth, 0);
    EXPECT_NEAR(c.lowerBound, detA, 1e-12 * detA);
  }
}

TEST(CertifiedJacobian, SubdivisionHalvesAreThePolynomialOnEachSide)
{
  // de Casteljau at t along each direction: the halves, reparameterized to [0,1], take the
  // polynomial's values on [0,t] and [t,1]; the buffer form (the certificate's) gives the
  // same bits as the matrix form, column by column.
  srand(3);
  const std::array<int, 3> p{ 3, 2, 4 };
  const Eigen::MatrixXd c = Eigen::MatrixXd::Random(4 * 3 * 5, 2);
  std::vector<double> scratch;
  for (int dir = 0; dir < 3; ++dir)
  {
    const double t = dir == 1 ? 0.3 : 0.5;
    const auto [left, right] = subdivideBernstein3(c, p, dir, t);
    Eigen::VectorXd l(c.rows()), r(c.rows());
    subdivideBernstein3(c.col(1).data(), p, dir, t, l.data(), r.data(), scratch);
    EXPECT_EQ(l, left.col(1));
    EXPECT_EQ(r, right.col(1));
    for (int k = 0; k < 10; ++k)
    {
      const Eigen::Vector3d s = 0.5 * (Eigen::Vector3d::Random() + Eigen::Vector3d::Ones());
      Eigen::Vector3d sl = s, sr = s;
      sl[dir] = t * s[dir];
      sr[dir] = t + (1 - t) * s[dir];
      EXPECT_LT((evaluateBernstein3(left, p, s) - evaluateBernstein3(c, p, sl)).norm(), 1e-13);
      EXPECT_LT((evaluateBernstein3(right, p, s) - evaluateBernstein3(c, p, sr)).norm(), 1e-13);
    }
  }
}

TEST(CertifiedJacobian, ProductOfBernsteinPolynomialsIsExact)
{
  // The product's value is the product of the factors' values, and the differences of a
  // polynomial constant along a direction vanish there.
  srand(4);
  const std::array<int, 3> p{ 3, 1, 2 }, q{ 2, 4, 0 };
  const Eigen::VectorXd a = Eigen::VectorXd::Random(4 * 2 * 3), b = Eigen::VectorXd::Random(3 * 5 * 1);
  const std::array<int, 3> n{ 5, 5, 2 };
  const Eigen::VectorXd c = multiplyBernstein3(a, p, b, q);
  ASSERT_EQ(c.size(), 6 * 6 * 3);
  for (int k = 0; k < 20; ++k)
  {
    const Eigen::Vector3d s = 0.5 * (Eigen::Vector3d::Random() + Eigen::Vector3d::Ones());
    EXPECT_NEAR(evaluateBernstein3(c, n, s)(0), evaluateBernstein3(a, p, s)(0) * evaluateBernstein3(b, q, s)(0), 1e-13);
  }
  const std::array<double, 3> change = largestBernsteinDifferences(b.data(), q, 1);
  EXPECT_GT(change[0], 0.0);
  EXPECT_EQ(change[2], 0.0);
}

TEST(CertifiedJacobian, SubdivisionProvesPositivity)
{
  const double eps = 0.01;
  const BSplineSolid h = quadraticJacobianSolid(eps);
  const BezierElement e = extractBezier(h).front();
  const JacobianPolynomial det = jacobianDeterminantBernstein(e);
  EXPECT_EQ(det.degree, (std::array<int, 3>{ 8, 2, 2 }));
  // Depth 0: the coefficients k(k-1)/56 - k/8 + 1/4 + eps dip below 0 at k = 4.
  const ElementCertificate none = certifyJacobian(det, 0);
  EXPECT_EQ(none.sign, JacobianSign::Undecided);
  EXPECT_NEAR(none.lowerBound, eps - 1.0 / 28, 1e-14);
  EXPECT_NEAR(none.minValue, 0.25 + eps, 1e-14); // the corner values
  // One split at u = 1/2 leaves (1-s)^2/4 + eps and s^2/4 + eps: coefficients >= eps.
  const ElementCertificate cert = certifyJacobian(det, 6);
  EXPECT_EQ(cert.sign, JacobianSign::Positive);
  EXPECT_EQ(cert.depth, 1);
  EXPECT_EQ(cert.pieces, 3);
  EXPECT_NEAR(cert.lowerBound, eps, 1e-14);
  EXPECT_NEAR(cert.minValue, eps, 1e-14); // det J(1/2, ., .) = eps, a corner of both halves
}

TEST(CertifiedJacobian, SubdivisionFindsNegativeValue)
{
  const double eps = -0.01;
  const ElementCertificate cert = certifyElement(extractBezier(quadraticJacobianSolid(eps)).front());
  EXPECT_EQ(cert.sign, JacobianSign::NonPositive);
  EXPECT_NEAR(cert.minValue, eps, 1e-14);
  EXPECT_NEAR(cert.minPoint.x(), 0.5, 1e-15);
  EXPECT_NEAR(cert.lowerBound, eps, 1e-14); // both halves dip to eps at u = 1/2
}

TEST(CertifiedJacobian, LocalRecheckAfterMovingOnePoint)
{
  // The GFD use: move one control point, re-certify only the elements it touches.
  BSplineSolid h = warpedSolid();
  const SolidExtraction ops = bezierExtractionOperators(h);
  const std::array<int, 3> moved = { 1, 2, 2 };
  h.coefs(h.index(1, 2, 2), 0) = -1.0; // through the face u = 0
  const std::vector<ElementCertificate> all = certifySolid(h);
  const auto range = elementsOfControlPoint(ops, moved);
  int negative = 0;
  for (int c = range[2][0]; c <= range[2][1]; ++c)
    for (int b = range[1][0]; b <= range[1][1]; ++b)
      for (int a = range[0][0]; a <= range[0][1]; ++a)
      {
        const ElementCertificate local = certifyElement(extractElement(h, ops, { a, b, c }));
        const ElementCertificate& global = all[a + 4 * (b + 4 * c)];
        EXPECT_EQ(local.sign, global.sign);
        EXPECT_EQ(local.lowerBound, global.lowerBound);
        negative += local.sign == JacobianSign::NonPositive;
      }
  int negativeAll = 0;
  for (const ElementCertificate& c : all)
    negativeAll += c.sign == JacobianSign::NonPositive;
  EXPECT_GT(negative, 0);
  EXPECT_EQ(negative, negativeAll); // nothing outside the touched elements went wrong
}

TEST(CertifiedJacobian, OnePointChangeIsTheDeterminantsDifference)
{
  // det J after one control point's move = before + pointChange (affine in the move), on
  // random solids of mixed degrees, every element around the point, any move.
  srand(9);
  for (const std::array<int, 3>& p : { std::array<int, 3>{ 3, 3, 3 }, { 1, 2, 3 }, { 2, 2, 1 } })
  {
    const BSplineSolid h = randomSolid(p);
    const SolidExtraction ops = bezierExtractionOperators(h);
    JacobianKernel kernel(p);
    const std::array<int, 3> point = { 2, 1, 3 };
    const Eigen::Vector3d d = Eigen::Vector3d::Random();
    BSplineSolid moved = h;
    moved.coefs.row(h.index(point[0], point[1], point[2])) += d.transpose();
    const auto range = elementsOfControlPoint(ops, point);
    for (int c = range[2][0]; c <= range[2][1]; ++c)
      for (int b = range[1][0]; b <= range[1][1]; ++b)
        for (int a = range[0][0]; a <= range[0][1]; ++a)
        {
          const std::array<int, 3> el = { a, b, c };
          const BezierElement before = extractElement(h, ops, el), after = extractElement(moved, ops, el);
          const Eigen::Vector3d width = before.hi - before.lo;
          std::vector<double> detBefore(kernel.numCoefs()), detAfter(kernel.numCoefs()), change(kernel.numCoefs());
          std::vector<double> cross(kernel.crossSize());
          kernel.determinant(before.coefs, width, detBefore.data());
          kernel.determinant(after.coefs, width, detAfter.data());
          kernel.crossProducts(before.coefs, width, cross.data());
          std::array<const double*, 3> w;
          for (int dir = 0; dir < 3; ++dir)
            w[dir] = ops[dir].C[el[dir]].col(point[dir] - (ops[dir].span[el[dir]] - p[dir])).data();
          kernel.pointChange(cross.data(), w, d, width, change.data());
          double scale = 0, worst = 0;
          for (int r = 0; r < kernel.numCoefs(); ++r)
          {
            scale = std::max(scale, std::abs(detAfter[r]));
            worst = std::max(worst, std::abs(detBefore[r] + change[r] - detAfter[r]));
          }
          EXPECT_LT(worst, 1e-12 * scale) << "degree " << p[0] << p[1] << p[2] << " element " << a << b << c;
        }
  }
}
