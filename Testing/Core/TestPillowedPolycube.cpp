// The pillowed polycube layout: the unit cube is the 7-block pillow; a 2×1×1 box and an L-shaped
// polycube give conforming blocks that tile the domain (exact volumes, certified right-handed
// blocks) and the control-net topology that the cell complex's counts predict.
#include "analysis/Quality.h"
#include "layout/PillowedPolycube.h"
#include "layout/PillowTopology.h"

#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <set>

using namespace pillow;

namespace
{
// Per distinct block side (its control points as a set): how many blocks have it.
std::map<std::set<int>, int> sideCounts(const PillowTopology& t)
{
  std::map<std::set<int>, int> count;
  for (int b = 0; b < t.numBlocks(); ++b)
  {
    const auto& n = t.sizes[b];
    for (int d = 0; d < 3; ++d)
      for (int s = 0; s < 2; ++s)
      {
        std::set<int> ids;
        for (int k = 0; k < n[2]; ++k)
          for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i)
            {
              const int ijk[3] = { i, j, k };
              if (ijk[d] == (s ? n[d] - 1 : 0))
                ids.insert(t.globalId[b][i + n[0] * (j + n[1] * k)]);
            }
        ++count[ids];
      }
  }
  return count;
}

// What a pillowed polycube must be, from the counts of its cell complex (V vertices, E edges,
// F faces, C blocks, B boundary squares) and n control points per direction class.
void expectPillowedPolycube(const PolycubeCells& cells, int classes, int V, int E, int F, int B)
{
  const PillowedPolycube p = pillowPolycube(cells);
  const int C = static_cast<int>(cells.size()) + B;
  ASSERT_EQ(p.layout.numBlocks(), C);
  EXPECT_EQ(p.cores, static_cast<int>(cells.size()));
  EXPECT_EQ(p.layout.numClasses, classes);
  EXPECT_EQ(V - E + F - C, 1); // a ball

  // The blocks tile the polycube: their volumes sum to the number of cells, each certified
  // right-handed.
  const QualityReport q = assessQuality(layoutSolids(p.layout));
  EXPECT_TRUE(q.certifiedPositive);
  EXPECT_NEAR(q.volume, static_cast<double>(cells.size()), 1e-12);
  EXPECT_GT(q.minScaledJacobian, 0.0);

  const int n = 5;
  const PillowTopology t =
    buildTopology(p.layout, std::vector<KnotVector>(classes, KnotVector::uniformClamped(3, n)));
  EXPECT_EQ(static_cast<int>(t.faces.size()), F);
  EXPECT_EQ(static_cast<int>(t.curves.size()), E);
  int outer = 0;
  for (const PillowEntity& f : t.faces)
    outer += f.outer;
  EXPECT_EQ(outer, B);
  // Every point once: the cell complex's vertices, the inner points of its edges, faces, blocks.
  EXPECT_EQ(t.numGlobal, V + E * (n - 2) + F * (n - 2) * (n - 2) + C * (n - 2) * (n - 2) * (n - 2));
  // Conforming: every side is one block's outer square or shared by exactly two blocks.
  int shared = 0, single = 0;
  for (const auto& [ids, count] : sideCounts(t))
  {
    EXPECT_LE(count, 2);
    (count == 2 ? shared : single) += 1;
  }
  EXPECT_EQ(single, B);
  EXPECT_EQ(shared, F - B);
}
} // namespace

TEST(PillowedPolycube, OneCubeIsThePillow)
{
  const PillowedPolycube p = pillowPolycube({ { 0, 0, 0 } });
  const BlockLayout pillow = pillowLayout();
  ASSERT_EQ(p.layout.numBlocks(), kPillowBlocks);
  EXPECT_EQ(p.layout.numClasses, pillow.numClasses);
  EXPECT_EQ(p.layout.axisClass, pillow.axisClass);
  EXPECT_EQ(p.layout.outerSide, pillow.outerSide);
  for (int b = 0; b < kPillowBlocks; ++b)
    for (int c = 0; c < 8; ++c)
    {
      const Eigen::Vector3d s(c & 1, (c >> 1) & 1, c >> 2);
      EXPECT_LT((p.layout.toDomain(b, s) - blockToCube(b, s)).norm(), 1e-15) << b << " " << c;
      // Inside too: both maps are the same trilinear blend.
      const Eigen::Vector3d m = 0.25 * s + Eigen::Vector3d(0.3, 0.2, 0.1);
      EXPECT_LT((p.layout.toDomain(b, m) - blockToCube(b, m)).norm(), 1e-15) << b << " " << c;
    }
  const std::array<KnotVector, 4> knots = uniformPillowKnots({ 6, 7, 8, 5 }, 3);
  const PillowTopology a = buildPillowTopology(knots);
  const PillowTopology b = buildTopology(p.layout, std::vector<KnotVector>(knots.begin(), knots.end()));
  EXPECT_EQ(a.globalId, b.globalId);
  EXPECT_EQ(a.numGlobal, b.numGlobal);
  ASSERT_EQ(a.faces.size(), b.faces.size());
  for (size_t f = 0; f < a.faces.size(); ++f)
    EXPECT_EQ(a.faces[f].globalIds, b.faces[f].globalIds);
  EXPECT_EQ(a.curves.size(), 32u);
}

TEST(PillowedPolycube, TwoByOneByOneBox)
{
  // Vertices: 12 on the box and their 12 copies; classes: x of each cell, y, z, the layer.
  expectPillowedPolycube({ { 0, 0, 0 }, { 1, 0, 0 } }, 5, 24, 52, 41, 10);
}

TEST(PillowedPolycube, LShape)
{
  // Three cells around a concave edge: 16 vertices on the boundary and their copies, 14
  // boundary squares; classes: x of the column and of the arm, y of the row and of the arm,
  // z, the layer.
  expectPillowedPolycube({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, 6, 32, 72, 58, 14);
}

// Blocks of every shape of cell complex keep their corners convex, concave edges and corners
// included (the copies there move half the offset): the least scaled Jacobian of the blocks
// stays well above 0, and they tile the polycube.
TEST(PillowedPolycube, ConcaveEdgesAndCornersKeepTheBlocksConvex)
{
  const std::vector<std::pair<const char*, PolycubeCells>> shapes = {
    { "L", { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } } },
    { "T", { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 1, 1, 0 } } },
    { "U", { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 0, 1, 0 }, { 2, 1, 0 } } },
    { "stair", { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 0, 1 }, { 2, 0, 1 } } },
    { "cube less a corner", { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 0, 1, 1 } } },
    { "arm on a box", { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 }, { 1, 1, 1 }, { 1, 1, 2 } } },
  };
  for (const auto& [name, cells] : shapes)
  {
    const PillowedPolycube p = pillowPolycube(cells);
    const QualityReport q = assessQuality(layoutSolids(p.layout));
    std::cout << name << ": " << p.layout.numBlocks() << " blocks, min SJ " << q.minScaledJacobian << "\n";
    EXPECT_TRUE(q.certifiedPositive) << name;
    EXPECT_NEAR(q.volume, static_cast<double>(cells.size()), 1e-12) << name;
    EXPECT_GT(q.minScaledJacobian, 0.2) << name;
  }
}

TEST(PillowedPolycube, RejectsWhatIsNotAManifoldPolycube)
{
  EXPECT_THROW(pillowPolycube({}), std::invalid_argument);
  EXPECT_THROW(pillowPolycube({ { 0, 0, 0 }, { 0, 0, 0 } }), std::invalid_argument);
  EXPECT_THROW(pillowPolycube({ { 0, 0, 0 }, { 1, 1, 0 } }), std::invalid_argument); // an edge only
  EXPECT_THROW(pillowPolycube({ { 0, 0, 0 } }, 0.5), std::invalid_argument);
}

TEST(PillowTopology, RejectsKnotsNotOnePerDirectionClass)
{
  EXPECT_THROW(buildTopology(pillowLayout(), { KnotVector::uniformClamped(3, 5) }), std::invalid_argument);
}
