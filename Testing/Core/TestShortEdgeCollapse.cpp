// Short-edge collapse before meshing: needles cut into an icosphere vanish and give back the
// icosphere's counts, closed and with its volume; a collapse that would change the topology
// (the tetrahedron's) is refused.
#include "mesh/ShortEdgeCollapse.h"
#include "mesh/SurfaceRepair.h"
#include "TestSurfaces.h"

#include <gtest/gtest.h>

using namespace pillow;

namespace
{
double shortestEdge(const TriMesh& m)
{
  double l = INFINITY;
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c)
      l = std::min(l, (m.vertices.row(m.triangles(t, c)) - m.vertices.row(m.triangles(t, (c + 1) % 3))).norm());
  return l;
}
} // namespace

TEST(ShortEdgeCollapse, NeedlesInAnIcosphereVanish)
{
  const TriMesh sphere = testsurfaces::icosphere(2);
  const TriMesh needles = testsurfaces::icosphereWithNeedles();
  ASSERT_EQ(needles.triangles.rows(), 330);
  ASSERT_TRUE(validateSurface(needles).ok);
  ASSERT_LT(shortestEdge(needles), 1e-3 * shortestEdge(sphere));

  SurfaceRepairOptions collapse;
  collapse.shortEdgeShare = 0.05;
  TriMesh out;
  const ValidationResult r = repairSurface(needles, out, collapse);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_EQ(r.notes[0], "collapsed 5 edges shorter than 0.05 of the mean edge length");
  EXPECT_EQ(out.vertices.rows(), sphere.vertices.rows());
  EXPECT_EQ(out.triangles.rows(), sphere.triangles.rows());
  EXPECT_TRUE(validateSurface(out).ok);
  EXPECT_GT(shortestEdge(out), 0.99 * shortestEdge(sphere));
  // Each collapsed vertex sits at its needle's midpoint, 0.5e-4 of an edge from the sphere's.
  EXPECT_NEAR(enclosedVolume(out), enclosedVolume(sphere), 1e-4 * enclosedVolume(sphere));
  // By default (share 0) the needles stay (relaxed, not collapsed).
  TriMesh kept;
  ASSERT_TRUE(repairSurface(needles, kept).ok);
  EXPECT_EQ(kept.triangles.rows(), needles.triangles.rows());
}

TEST(ShortEdgeCollapse, ACollapseThatChangesTheTopologyIsRefused)
{
  // The tetrahedron: collapsing any edge leaves a doubled triangle, not a surface.
  TriMesh tet = testsurfaces::fromLists({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1e-3 } },
    { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } });
  const TriMesh before = tet;
  std::vector<int> kept;
  EXPECT_EQ(collapseShortEdges(tet, 0.5, &kept), 0);
  EXPECT_EQ(tet.vertices, before.vertices);
  EXPECT_EQ(tet.triangles, before.triangles);
  EXPECT_EQ(kept, (std::vector<int>{ 0, 1, 2, 3 }));
}
