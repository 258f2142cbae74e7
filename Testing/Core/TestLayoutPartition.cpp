// The sub-volumes of a tet mesh mapped onto a polycube, one per block of its pillowed polycube
// (partition/LayoutSampling.h): on tet meshes of the polycubes themselves, their map the
// identity and the solid an affine image, every lattice vertex lands on the affine image of its
// block-map point exactly (the piecewise-linear map reproduces an affine one), the blocks'
// lattices meet in the same points, and planar blocks keep their volumes.
#include "analysis/Quality.h"
#include "layout/PillowTopology.h"
#include "layout/PillowedPolycube.h"
#include "partition/LayoutSampling.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <iostream>
#include <set>

using namespace pillow;

namespace
{
const Eigen::Matrix3d kA = (Eigen::Matrix3d() << 1.3, 0.2, -0.1, 0.1, 0.8, 0.3, -0.2, 0.1, 1.1).finished();
const Eigen::Vector3d kT(0.4, -0.7, 2.0);

Eigen::Vector3d affineImage(const Eigen::Vector3d& x) { return kA * x + kT; }

struct SampledPolycube
{
  double maxPlacementError = 0; // of lattice vertices from the affine image of their domain point
  double domainVolume = 0;      // of all blocks' lattices
  double maxPlanarVolumeError = 0; // of blocks with planar faces, against the trilinear block's
  int distinctPoints = 0;       // lattice points, shared ones once
  int sharedPoints = 0;         // ... the topology's count on the same lattice
};

SampledPolycube sample(const PolycubeCells& cells, int meshCells, int n, const std::set<int>& planarBlocks)
{
  const PillowedPolycube p = pillowPolycube(cells);
  const TetMesh domainMesh = test::polycubeTetMesh(cells, meshCells);
  const PillowPartitionResult r = partitionMappedMesh(test::placedMesh(domainMesh, affineImage), domainMesh.vertices, p.layout, n);
  EXPECT_EQ(static_cast<int>(r.blocks.size()), p.layout.numBlocks());
  SampledPolycube s;
  const std::vector<BSplineSolid> exact = layoutSolids(p.layout);
  std::set<std::array<long long, 3>> points;
  for (int b = 0; b < p.layout.numBlocks(); ++b)
  {
    const PillowSubVolume& sv = r.blocks[b];
    EXPECT_EQ(sv.blockCoords, cubeLatticeTetMesh(n).vertices);
    for (Eigen::Index v = 0; v < sv.cubeCoords.rows(); ++v)
    {
      const Eigen::Vector3d x = sv.cubeCoords.row(v).transpose();
      EXPECT_EQ(x, p.layout.toDomain(b, sv.blockCoords.row(v).transpose()));
      s.maxPlacementError = std::max(s.maxPlacementError, (sv.mesh.vertices.row(v).transpose() - affineImage(x)).norm());
      points.insert({ std::llround(x[0] * 1e9), std::llround(x[1] * 1e9), std::llround(x[2] * 1e9) });
    }
    const double v = test::tetMeshVolume(sv.cubeCoords, sv.mesh);
    s.domainVolume += v;
    if (planarBlocks.count(b))
      s.maxPlanarVolumeError = std::max(s.maxPlanarVolumeError, std::abs(v - assessQuality({ exact[b] }).volume));
    EXPECT_EQ(sv.foldedTets, 0);
  }
  s.distinctPoints = static_cast<int>(points.size());
  s.sharedPoints = buildTopology(p.layout, std::vector<KnotVector>(p.layout.numClasses, KnotVector::uniformClamped(1, n + 1))).numGlobal;
  return s;
}
} // namespace

// The 2×1×1 box (2 cores, 10 frusta): every block face planar, so every block's lattice fills
// its trilinear block, and the blocks the box.
TEST(LayoutSampling, AffineImageOfAPillowedBox)
{
  std::set<int> all;
  for (int b = 0; b < 12; ++b)
    all.insert(b);
  const SampledPolycube s = sample({ { 0, 0, 0 }, { 1, 0, 0 } }, 5, 6, all);
  std::cout << "placement " << s.maxPlacementError << ", volume " << s.domainVolume << ", points "
            << s.distinctPoints << "\n";
  EXPECT_LT(s.maxPlacementError, 1e-12);
  EXPECT_NEAR(s.domainVolume, 2.0, 1e-12);
  EXPECT_LT(s.maxPlanarVolumeError, 1e-12);
  EXPECT_EQ(s.distinctPoints, s.sharedPoints);
}

// The L-shape (3 cores, 14 frusta) and a corner cell with a cell on three of its faces, where
// concave edges of two axes meet: faces across a concave edge are bilinear, yet the lattices
// meet in the same points (the same triangles too: the lattices tile the polycube), and the
// affine image is reproduced.
TEST(LayoutSampling, AffineImagesOfPolycubesWithConcaveEdges)
{
  const SampledPolycube l = sample({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, 4, 5, {});
  std::cout << "L: placement " << l.maxPlacementError << ", volume " << l.domainVolume << "\n";
  EXPECT_LT(l.maxPlacementError, 1e-12);
  EXPECT_NEAR(l.domainVolume, 3.0, 1e-12);
  EXPECT_EQ(l.distinctPoints, l.sharedPoints);
  const SampledPolycube c = sample({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }, 3, 4, {});
  std::cout << "corner: placement " << c.maxPlacementError << ", volume " << c.domainVolume << "\n";
  EXPECT_LT(c.maxPlacementError, 1e-12);
  EXPECT_NEAR(c.domainVolume, 4.0, 1e-12);
  EXPECT_EQ(c.distinctPoints, c.sharedPoints);
}

// As many lattice vertices as mesh vertices, within bounds.
TEST(LayoutSampling, SamplesFollowTheMeshDensity)
{
  const PillowedPolycube p = pillowPolycube({ { 0, 0, 0 }, { 1, 0, 0 } });
  EXPECT_EQ(layoutSamplesPerEdge(test::polycubeTetMesh({ { 0, 0, 0 }, { 1, 0, 0 } }, 2), p.layout), 12);
  TetMesh many;
  many.vertices.resize(12 * 21 * 21 * 21, 3);
  EXPECT_EQ(layoutSamplesPerEdge(many, p.layout), 20);
  many.vertices.resize(12 * 100 * 100 * 100, 3);
  EXPECT_EQ(layoutSamplesPerEdge(many, p.layout), 32);
}

// A map that is not onto the polycube is refused with one line: inverted tets, a map that
// leaves part of the domain uncovered, a domain point per vertex missing.
TEST(LayoutSampling, RefusesMapsNotOntoTheDomain)
{
  const PillowedPolycube p = pillowPolycube({ { 0, 0, 0 } });
  const TetMesh mesh = test::polycubeTetMesh({ { 0, 0, 0 } }, 2);
  Eigen::MatrixX3d flipped = mesh.vertices;
  flipped.col(0) = 1.0 - flipped.col(0).array();
  EXPECT_THROW(partitionMappedMesh(mesh, flipped, p.layout, 4), std::runtime_error);
  const Eigen::MatrixX3d shrunk = 0.5 * mesh.vertices;
  EXPECT_THROW(partitionMappedMesh(mesh, shrunk, p.layout, 4), std::runtime_error);
  EXPECT_THROW(partitionMappedMesh(mesh, mesh.vertices.topRows(3), p.layout, 4), std::runtime_error);
}
