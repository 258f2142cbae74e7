// Labels carried between two surfaces with the same triangles: found whatever the order of the
// triangles, of their corners and of the vertices, and across vertices split at one point; a
// moved vertex loses exactly its triangles.
#include "mesh/TriangleLabels.h"
#include "TestSurfaces.h"

#include <gtest/gtest.h>

using namespace pillow;

TEST(TriangleLabels, FoundByVertexPositionsWhateverTheOrder)
{
  const TriMesh sphere = testsurfaces::icosphere(1); // 42 vertices, 80 triangles
  const int nt = static_cast<int>(sphere.triangles.rows()), nv = static_cast<int>(sphere.vertices.rows());
  std::vector<int> labels(nt);
  for (int t = 0; t < nt; ++t)
    labels[t] = t % 6;

  // The same surface, vertices numbered backwards, triangles backwards, corners rotated.
  TriMesh target;
  target.vertices = sphere.vertices.colwise().reverse();
  target.triangles.resize(nt, 3);
  for (int t = 0; t < nt; ++t)
    for (int c = 0; c < 3; ++c)
      target.triangles(nt - 1 - t, c) = nv - 1 - sphere.triangles(t, (c + 1) % 3);
  const CarriedLabels carried = labelsByVertexPositions(sphere, labels, target);
  EXPECT_EQ(carried.matched, nt);
  EXPECT_TRUE(carried.oneToOne);
  for (int t = 0; t < nt; ++t)
    EXPECT_EQ(carried.labels[nt - 1 - t], labels[t]);

  // Vertex 0 split in two at one point (as an .obj splits vertices at texture seams): found.
  TriMesh split = sphere;
  split.vertices.conservativeResize(nv + 1, 3);
  split.vertices.row(nv) = sphere.vertices.row(0);
  for (int t = 0, moved = 0; t < nt && moved < 2; ++t)
    for (int c = 0; c < 3; ++c)
      if (split.triangles(t, c) == 0)
      {
        split.triangles(t, c) = nv;
        ++moved;
      }
  for (const CarriedLabels& c : { labelsByVertexPositions(sphere, labels, split), labelsByVertexPositions(split, labels, sphere) })
  {
    EXPECT_EQ(c.labels, labels);
    EXPECT_EQ(c.matched, nt);
    EXPECT_TRUE(c.oneToOne);
  }

  // Vertex 0 moved by 1e-12: its five triangles have no twin, the others keep their labels.
  TriMesh moved = sphere;
  moved.vertices(0, 0) += 1e-12;
  const CarriedLabels partial = labelsByVertexPositions(sphere, labels, moved);
  EXPECT_EQ(partial.matched, nt - 5);
  EXPECT_FALSE(partial.oneToOne);
  for (int t = 0; t < nt; ++t)
  {
    const bool usesVertex0 = (sphere.triangles.row(t).array() == 0).any();
    EXPECT_EQ(partial.labels[t], usesVertex0 ? -1 : labels[t]);
  }
}
