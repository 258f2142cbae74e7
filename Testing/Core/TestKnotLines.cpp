// Knot lines with known answers: an affine solid's knot lines are straight segments through the
// mapped break points, and the counts of lines and points follow from the knot vectors.
#include "spline/KnotLines.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace pillow;

namespace
{
KnotVector knots(int degree, std::vector<double> inner)
{
  KnotVector kv;
  kv.degree = degree;
  kv.knots.assign(degree + 1, 0.0);
  kv.knots.insert(kv.knots.end(), inner.begin(), inner.end());
  kv.knots.insert(kv.knots.end(), degree + 1, 1.0);
  return kv;
}
} // namespace

TEST(KnotLines, AffineSolidGivesStraightLinesThroughMappedBreaks)
{
  // Breaks u: 0, 0.2, 0.7, 1 (a double knot: still one break); v: 0, 0.5, 1; w: 0, 1.
  const std::array<KnotVector, 3> basis = { knots(3, { 0.2, 0.7, 0.7 }), knots(2, { 0.5 }),
    knots(1, {}) };
  Eigen::Matrix3d A;
  A << 2, 0.5, 0, -1, 1, 0.25, 0.3, 0, 3;
  const Eigen::Vector3d b(1, -2, 0.5);
  const BSplineSolid h = affineSolid(basis, A, b);
  const int pointsPerEdge = 5;
  const std::vector<KnotLine> lines = knotLines(h, pointsPerEdge);

  const std::array<std::vector<double>, 3> br = { { { 0, 0.2, 0.7, 1 }, { 0, 0.5, 1 }, { 0, 1 } } };
  // Lines per direction: the product of the other two directions' break counts.
  ASSERT_EQ(lines.size(), 3u * 2 + 4u * 2 + 4u * 3);
  size_t n = 0;
  for (int d = 0; d < 3; ++d)
  {
    const int a = d == 0 ? 1 : 0, c = d == 2 ? 1 : 2;
    const int elements = static_cast<int>(br[d].size()) - 1;
    for (size_t jc = 0; jc < br[c].size(); ++jc)
      for (size_t ja = 0; ja < br[a].size(); ++ja, ++n)
      {
        const KnotLine& line = lines[n];
        EXPECT_EQ(line.direction, d);
        EXPECT_EQ(line.breaks[0], static_cast<int>(ja));
        EXPECT_EQ(line.breaks[1], static_cast<int>(jc));
        ASSERT_EQ(line.points.rows(), elements * (pointsPerEdge - 1) + 1);
        Eigen::Vector3d uvw;
        uvw[a] = br[a][ja];
        uvw[c] = br[c][jc];
        for (int e = 0; e < elements; ++e)
          for (int s = 0; s < pointsPerEdge; ++s)
          {
            // Evenly spaced in each element: element ends are the mapped break points.
            uvw[d] = br[d][e] + (br[d][e + 1] - br[d][e]) * s / (pointsPerEdge - 1);
            const Eigen::Vector3d expected = A * uvw + b;
            const Eigen::Vector3d got = line.points.row(e * (pointsPerEdge - 1) + s).transpose();
            EXPECT_LT((got - expected).norm(), 1e-12) << "direction " << d << " element " << e;
          }
      }
  }
}

TEST(KnotLines, CountsFollowTheKnotVectors)
{
  const KnotVector kv = KnotVector::uniformClamped(3, 7); // 5 breaks, 4 elements
  const BSplineSolid h = affineSolid({ kv, KnotVector::uniformClamped(2, 3), kv },
    Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()); // v: 2 breaks, 1 element
  const std::vector<KnotLine> lines = knotLines(h, 16);
  std::array<int, 3> perDirection{}, points{};
  for (const KnotLine& line : lines)
  {
    ++perDirection[line.direction];
    points[line.direction] += static_cast<int>(line.points.rows());
  }
  EXPECT_EQ(perDirection, (std::array<int, 3>{ 2 * 5, 5 * 5, 5 * 2 }));
  EXPECT_EQ(points, (std::array<int, 3>{ 10 * (4 * 15 + 1), 25 * (1 * 15 + 1), 10 * (4 * 15 + 1) }));
}

TEST(KnotLines, RejectsFewerThanTwoPointsPerEdge)
{
  const KnotVector kv = KnotVector::uniformClamped(1, 2);
  const BSplineSolid h = affineSolid({ kv, kv, kv }, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  EXPECT_THROW(knotLines(h, 1), std::invalid_argument);
  EXPECT_EQ(knotLines(h, 2).size(), 12u); // the 12 edges of the single element
}
