// Distance to the solids' boundary (BoundaryDistance.h, `pillow check --mesh`): exact distances
// to the pillowed unit cube (faces, edges, corners, inside), points offset along the normals of
// the warped sample solids, and the relative fitting error of a point set.
#include "analysis/BoundaryDistance.h"
#include "io/GismoXml.h"
#include "layout/PillowLayout.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pillow;

namespace
{
Eigen::VectorXd distancesTo(const MultiPatch& mp, const std::vector<Eigen::Vector3d>& points)
{
  Eigen::MatrixX3d p(points.size(), 3);
  for (size_t i = 0; i < points.size(); ++i)
    p.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  return distancesToBoundary(mp, p);
}
} // namespace

TEST(BoundaryDistance, PillowedUnitCube)
{
  const MultiPatch mp = computeTopology(pillowedUnitCube());
  ASSERT_EQ(mp.boundaries.size(), 6u);
  const std::vector<Eigen::Vector3d> points = { { 0.3, 0.6, 1.25 }, { 0.5, 0.5, 0.9 },
    { 1.2, 0.5, -0.1 }, { 1.1, 1.2, 1.3 }, { 0.25, 0.0, 0.75 }, { -0.5, 0.3, 0.7 }, { 0.2, 0.5, 0.5 } };
  const std::vector<double> expected = { 0.25, 0.1, std::sqrt(0.05), std::sqrt(0.14), 0.0, 0.5, 0.2 };
  const Eigen::VectorXd d = distancesTo(mp, points);
  for (size_t i = 0; i < points.size(); ++i)
    EXPECT_NEAR(d[static_cast<Eigen::Index>(i)], expected[i], 1e-12) << "point " << i;
}

TEST(BoundaryDistance, PointsAlongTheNormalsOfWarpedSolids)
{
  const MultiPatch mp = readGismoXml(std::string(PILLOW_SOURCE_DIR) + "/Data/sample_solids.xml");
  ASSERT_FALSE(mp.boundaries.empty());
  std::vector<Eigen::Vector3d> points;
  std::vector<double> offsets;
  for (const PatchSide& side : mp.boundaries)
  {
    const BSplineSurface s = boundarySurface(mp.patches[side.patch], side.side);
    for (double u : { 0.3, 0.55, 0.8 })
      for (double offset : { -0.004, 0.002, 0.006 })
      {
        const Eigen::Matrix3d e = evaluateSurface(s, u, 1.1 - u);
        const Eigen::Vector3d n = e.row(1).cross(e.row(2)).normalized();
        points.push_back(e.row(0).transpose() + offset * n);
        offsets.push_back(std::abs(offset));
      }
  }
  const Eigen::VectorXd d = distancesTo(mp, points);
  for (size_t i = 0; i < points.size(); ++i)
    EXPECT_NEAR(d[static_cast<Eigen::Index>(i)], offsets[i], 1e-10) << "point " << i;
}

TEST(BoundaryDistance, RelativeErrorOverTheBoundingBoxDiagonal)
{
  const MultiPatch mp = computeTopology(pillowedUnitCube());
  Eigen::MatrixX3d points(2, 3);
  points << 1.5, 1.0, 1.0, 0.0, 0.0, 0.0; // distances 0.5 and 0; diagonal |(1.5, 1, 1)|
  const FitError e = boundaryFittingError(mp, points);
  const double diag = std::sqrt(1.5 * 1.5 + 2.0);
  EXPECT_NEAR(e.rmsRel, std::sqrt(0.125) / diag, 1e-14);
  EXPECT_NEAR(e.maxRel, 0.5 / diag, 1e-14);
}
