// Bézier extraction, global (extractBezier) and local (operators per knot vector, one element
// from its own control points), against B-spline evaluation: exact up to rounding.
#include "QualityTestSolids.h"
#include "spline/BezierOperators.h"

#include <gtest/gtest.h>

using namespace pillow;
using namespace pillow::testing;

namespace
{
// Max distance between the pieces and the solid at random local points of every element.
double maxExtractionError(const BSplineSolid& h, const std::vector<BezierElement>& elements)
{
  double err = 0;
  for (const BezierElement& e : elements)
    for (int s = 0; s < 10; ++s)
    {
      const Eigen::Vector3d loc = 0.5 * (Eigen::Vector3d::Random() + Eigen::Vector3d::Ones());
      const Eigen::Vector3d u = e.lo + loc.cwiseProduct(e.hi - e.lo);
      err = std::max(err, (evaluateBezier(e, loc) - evaluateSolid(h, u, 0).x).norm());
    }
  return err;
}

std::vector<BezierElement> extractAllLocally(const BSplineSolid& h)
{
  const SolidExtraction ops = bezierExtractionOperators(h);
  std::vector<BezierElement> out;
  for (int c = 0; c < ops[2].numElements(); ++c)
    for (int b = 0; b < ops[1].numElements(); ++b)
      for (int a = 0; a < ops[0].numElements(); ++a)
        out.push_back(extractElement(h, ops, { a, b, c }));
  return out;
}
} // namespace

TEST(BezierExtraction, UniformCubicOperatorsAreKnown)
{
  // Interior element of a uniform cubic: Bézier points (P0+4P1+P2)/6, (2P1+P2)/3, ...
  const KnotExtraction ops = bezierExtractionOperators(KnotVector::uniformClamped(3, 10));
  ASSERT_EQ(ops.numElements(), 7);
  EXPECT_EQ(ops.span[3], 6);
  Eigen::Matrix4d known;
  known << 1, 4, 1, 0, 0, 4, 2, 0, 0, 2, 4, 0, 0, 1, 4, 1;
  known /= 6.0;
  EXPECT_LT((ops.C[3] - known).norm(), 1e-14);
  // Clamped ends interpolate the end control points.
  EXPECT_LT((ops.C[0].row(0) - Eigen::RowVector4d(1, 0, 0, 0)).norm(), 1e-15);
  EXPECT_LT((ops.C[6].row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm(), 1e-15);
  // Rows of every operator sum to 1 (partition of unity).
  for (const auto& C : ops.C)
    EXPECT_LT((C.rowwise().sum() - Eigen::Vector4d::Ones()).norm(), 1e-14);
}

TEST(BezierExtraction, GlobalAndLocalReproduceNonUniformCubic)
{
  srand(7);
  const BSplineSolid h = randomSolid({ 3, 3, 3 });
  const std::vector<BezierElement> global = extractBezier(h);
  const std::vector<BezierElement> local = extractAllLocally(h);
  ASSERT_EQ(global.size(), 64u); // 4 elements per direction (one double knot)
  ASSERT_EQ(local.size(), global.size());
  EXPECT_LT(maxExtractionError(h, global), 1e-12);
  EXPECT_LT(maxExtractionError(h, local), 1e-12);
  for (size_t i = 0; i < global.size(); ++i)
  {
    EXPECT_EQ(local[i].element, global[i].element);
    EXPECT_LT((local[i].lo - global[i].lo).norm() + (local[i].hi - global[i].hi).norm(), 1e-15);
    EXPECT_LT((local[i].coefs - global[i].coefs).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(BezierExtraction, LocalReproducesMixedDegrees)
{
  srand(11);
  const BSplineSolid h = randomSolid({ 1, 2, 3 });
  const std::vector<BezierElement> local = extractAllLocally(h);
  ASSERT_EQ(local.size(), 64u);
  EXPECT_EQ(local[0].coefs.rows(), 2 * 3 * 4);
  EXPECT_LT(maxExtractionError(h, local), 1e-12);
}

TEST(BezierExtraction, MovedControlPointChangesOnlyItsElements)
{
  srand(3);
  BSplineSolid h = randomSolid({ 3, 2, 3 });
  const SolidExtraction ops = bezierExtractionOperators(h);
  // Uniform cubic: basis function 4 lives on spans 4..7, the elements 1..4.
  const auto uni = elementsOfControlPoint(
    { bezierExtractionOperators(KnotVector::uniformClamped(3, 10)), ops[1], ops[2] }, { 4, 0, 0 });
  EXPECT_EQ(uni[0][0], 1);
  EXPECT_EQ(uni[0][1], 4);
  const std::array<int, 3> moved = { 4, 3, 2 };
  const auto range = elementsOfControlPoint(ops, moved);
  const std::vector<BezierElement> before = extractAllLocally(h);
  h.coefs.row(h.index(moved[0], moved[1], moved[2])) += Eigen::RowVector3d(0.3, -0.2, 0.1);
  const std::vector<BezierElement> after = extractAllLocally(h);
  int changed = 0;
  for (size_t i = 0; i < before.size(); ++i)
  {
    bool inside = true;
    for (int d = 0; d < 3; ++d)
      inside = inside && before[i].element[d] >= range[d][0] && before[i].element[d] <= range[d][1];
    const bool differs = (before[i].coefs - after[i].coefs).cwiseAbs().maxCoeff() > 0;
    EXPECT_EQ(inside, differs) << "element " << i;
    changed += differs;
  }
  EXPECT_GT(changed, 0);
}
