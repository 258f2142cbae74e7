// Tangential relaxation: shape and nearest-point identities; needles cut into an icosphere
// relax to even triangles with every vertex still on the input surface; repairSurface relaxes
// only a surface with more than its share of needles.
#include "mesh/SurfaceDistance.h"
#include "mesh/SurfaceRepair.h"
#include "mesh/TangentialRelaxation.h"
#include "TestSurfaces.h"

#include <gtest/gtest.h>

using namespace pillow;

TEST(TangentialRelaxation, TriangleShapeAndNearestPoints)
{
  const Eigen::Vector3d o(0, 0, 0), x(1, 0, 0), y(0, 1, 0);
  EXPECT_NEAR(triangleShape(o, x, Eigen::Vector3d(0.5, std::sqrt(3.0) / 2, 0)), 1.0, 1e-15);
  EXPECT_NEAR(triangleShape(o, x, y), std::sqrt(3.0) / 2, 1e-15);
  EXPECT_EQ(triangleShape(o, x, Eigen::Vector3d(2, 0, 0)), 0.0);
  // Face, corner, edge and (degenerate triangle) segment regions.
  EXPECT_EQ(closestPointOnTriangle(Eigen::Vector3d(0.25, 0.25, 5), o, x, y), Eigen::Vector3d(0.25, 0.25, 0));
  EXPECT_EQ(closestPointOnTriangle(Eigen::Vector3d(2, -1, 0), o, x, y), x);
  EXPECT_EQ(closestPointOnTriangle(Eigen::Vector3d(0.5, -3, 1), o, x, y), Eigen::Vector3d(0.5, 0, 0));
  EXPECT_EQ(closestPointOnTriangle(Eigen::Vector3d(1, 1, 0), o, x, y), Eigen::Vector3d(0.5, 0.5, 0));
  EXPECT_EQ(closestPointOnTriangle(Eigen::Vector3d(1.5, 1, 0), o, x, Eigen::Vector3d(2, 0, 0)), Eigen::Vector3d(1.5, 0, 0));
  EXPECT_EQ(pointTriangleDistance(Eigen::Vector3d(0.25, 0.25, -2), o, x, y), 2.0);
}

TEST(TangentialRelaxation, NeedlesOfAnIcosphereRelaxOnItsSurface)
{
  const TriMesh sphere = testsurfaces::icosphere(2);
  const TriMesh needles = testsurfaces::icosphereWithNeedles();
  ASSERT_EQ(needles.triangles.rows(), 330);
  EXPECT_NEAR(poorTriangleShare(needles, 0.05), 10.0 / 330, 1e-15);

  TriMesh relaxed = needles;
  const TangentialRelaxationReport r = relaxTangentially(relaxed);
  EXPECT_LT(r.minShapeBefore, 1e-3);
  EXPECT_GT(r.minShapeAfter, 0.5);
  EXPECT_EQ(poorTriangleShare(relaxed, 0.05), 0.0);
  EXPECT_GT(r.movedVertices, 5);
  EXPECT_LT(r.maxMove, 0.5); // an edge is about 0.3 long: vertices slide, they do not travel
  EXPECT_EQ(relaxed.triangles, needles.triangles);
  EXPECT_TRUE(validateSurface(relaxed).ok);
  // Every vertex is on the input polyhedron (the icosphere's). Off its corners they cut
  // chords into its faces: at this coarse level (an edge subtends 18°) that costs 0.35% of
  // the volume.
  const Eigen::VectorXd off = SurfaceDistance(needles).distances(relaxed.vertices);
  EXPECT_LT(off.maxCoeff(), 1e-14);
  EXPECT_LT(enclosedVolume(relaxed), enclosedVolume(sphere));
  EXPECT_GT(enclosedVolume(relaxed), 0.995 * enclosedVolume(sphere));
}

TEST(TangentialRelaxation, RepairRelaxesOnlyWhereNeedlesAbound)
{
  const TriMesh needles = testsurfaces::icosphereWithNeedles(); // 3% needles, over the default 1%
  TriMesh out;
  ValidationResult r = repairSurface(needles, out);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_EQ(r.notes[0].rfind("relaxed ", 0), 0u) << r.notes[0];
  EXPECT_NE(r.notes[0].find("(3% of the triangles had a shape below 0.05; worst shape"), std::string::npos) << r.notes[0];
  EXPECT_GT(poorTriangleShare(needles, 0.05), 0.0);
  EXPECT_EQ(poorTriangleShare(out, 0.05), 0.0);

  SurfaceRepairOptions never;
  never.relaxation = SurfaceRelaxation::never;
  r = repairSurface(needles, out, never);
  ASSERT_TRUE(r.ok && r.notes.empty());
  EXPECT_EQ(out.vertices, needles.vertices);

  SurfaceRepairOptions fewer; // 3% is not above a 5% share
  fewer.needleShare = 0.05;
  r = repairSurface(needles, out, fewer);
  ASSERT_TRUE(r.ok && r.notes.empty());
  EXPECT_EQ(out.vertices, needles.vertices);

  const TriMesh sphere = testsurfaces::icosphere(2); // no needle at all
  r = repairSurface(sphere, out);
  ASSERT_TRUE(r.ok && r.notes.empty());
  EXPECT_EQ(out.vertices, sphere.vertices);
  SurfaceRepairOptions always;
  always.relaxation = SurfaceRelaxation::always;
  r = repairSurface(sphere, out, always);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_LT(SurfaceDistance(sphere).distances(out.vertices).maxCoeff(), 1e-14);
}
