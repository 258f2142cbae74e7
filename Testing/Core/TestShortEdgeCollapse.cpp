// Short-edge collapse before meshing: needles cut into an icosphere vanish and give back the
// icosphere's counts, closed and with its volume; a collapse that would change the topology
// (the tetrahedron's) is refused.
#include "ShortEdgeCollapse.h"
#include "SurfaceRepair.h"
#include "TestSurfaces.h"

#include <gtest/gtest.h>

#include <map>

using namespace pillow;

namespace
{
// Splits edge (a, b) at a + s (b − a) in both its triangles, keeping their orientation.
void splitEdge(TriMesh& m, int a, int b, double s)
{
  const int n = static_cast<int>(m.vertices.rows());
  m.vertices.conservativeResize(n + 1, 3);
  m.vertices.row(n) = m.vertices.row(a) + s * (m.vertices.row(b) - m.vertices.row(a));
  std::vector<std::array<int, 3>> tris;
  for (Eigen::Index t = 0; t < m.triangles.rows(); ++t)
  {
    std::array<int, 3> f = { m.triangles(t, 0), m.triangles(t, 1), m.triangles(t, 2) };
    int at = -1;
    for (int c = 0; c < 3; ++c)
      if ((f[c] == a && f[(c + 1) % 3] == b) || (f[c] == b && f[(c + 1) % 3] == a))
        at = c;
    if (at < 0)
    {
      tris.push_back(f);
      continue;
    }
    const int p = f[at], q = f[(at + 1) % 3], r = f[(at + 2) % 3];
    tris.push_back({ p, n, r });
    tris.push_back({ n, q, r });
  }
  m.triangles.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t t = 0; t < tris.size(); ++t)
    for (int c = 0; c < 3; ++c)
      m.triangles(static_cast<Eigen::Index>(t), c) = tris[t][c];
}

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
  TriMesh needles = sphere;
  // Five edges of distinct triangles split at 1e-4 of their length: ten needle triangles.
  int made = 0;
  std::map<int, int> used;
  for (Eigen::Index t = 0; t < sphere.triangles.rows() && made < 5; t += 37)
  {
    const int a = sphere.triangles(t, 0), b = sphere.triangles(t, 1);
    if (used[a]++ || used[b]++)
      continue;
    splitEdge(needles, a, b, 1e-4);
    ++made;
  }
  ASSERT_EQ(made, 5);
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
  // By default (share 0) the needles stay.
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
