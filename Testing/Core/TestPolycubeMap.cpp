// The map of a tet mesh onto a polycube from a labelling of its boundary with the polycube's
// squares (segmentation/PolycubeSegmentation.h, parameterizeDomain), and the whole chain on it:
// solids of shapes whose polycube is known, a curved L-shape and a ball with a long finger, their
// labels read off a bent tet mesh of the polycube (the square each triangle came from). The map
// is fold-free with every boundary vertex on its square's plane, so the mapped mesh fills the
// polycube; the blocks sampled through it fit to certified solids close to the mesh.
#include "analysis/FitMetrics.h"
#include "analysis/Quality.h"
#include "fitting/PillowFitting.h"
#include "layout/PillowTopology.h"
#include "layout/PillowedPolycube.h"
#include "mesh/BoundarySurface.h"
#include "parameterization/VolumeParameterization.h"
#include "partition/LayoutSampling.h"
#include "segmentation/PolycubeSegmentation.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>

using namespace pillow;

namespace
{
using Map = std::function<Eigen::Vector3d(const Eigen::Vector3d&)>;

// Per boundary triangle of a tet mesh of the polycube itself (vertices at their domain points),
// the boundary square it lies in.
std::vector<int> squaresOfTriangles(const TetBoundary& b, const PillowedPolycube& p)
{
  std::vector<int> square;
  for (Eigen::Index t = 0; t < b.surface.triangles.rows(); ++t)
  {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
      c += b.surface.vertices.row(b.surface.triangles(t, k)).transpose() / 3.0;
    int found = -1;
    for (int s = 0; s < static_cast<int>(p.frustumOf.size()) && found < 0; ++s)
    {
      const auto q = squareCorners(p, s);
      const int d = p.frustumOf[s][1] / 2;
      bool in = std::abs(c[d] - q[0][d]) < 1e-12;
      for (int e = 0; e < 3; ++e)
        if (e != d)
          in = in && c[e] > std::min(q[0][e], q[2][e]) && c[e] < std::max(q[0][e], q[2][e]);
      if (in)
        found = s;
    }
    square.push_back(found);
  }
  return square;
}

struct PolycubeChain
{
  VolumeParameterization map;
  double mappedVolume = 0;     // of the mapped mesh in the domain
  double offPlane = 0;         // of boundary vertices from their square's plane
  QualityReport quality;
  double fitRms = 0, fitMax = 0; // of the final solids against the sampled blocks
  double solidVolume = 0, meshVolume = 0;
  int blocks = 0;
};

// The shape: the polycube's tet mesh (n cells per unit) placed by `place`; its labels the squares.
PolycubeChain runChain(const PolycubeCells& cells, int n, const Map& place)
{
  const PillowedPolycube p = pillowPolycube(cells);
  const TetMesh reference = test::polycubeTetMesh(cells, n);
  const std::vector<int> squares = squaresOfTriangles(boundaryOfTetMesh(reference), p);
  const TetMesh solid = test::placedMesh(reference, place);
  const TetBoundary boundary = boundaryOfTetMesh(solid);
  PolycubeChain c;
  c.map = parameterizeDomain(solid, boundary, polycubeDomainBoundary(boundary.surface, squares, p));
  c.mappedVolume = test::tetMeshVolume(c.map.cubeCoords, c.map.mesh);
  for (Eigen::Index f = 0; f < c.map.boundary.surface.triangles.rows(); ++f)
  {
    const int s = c.map.patchOfTriangle[f], d = p.frustumOf[s][1] / 2;
    const double plane = squareCorners(p, s)[0][d];
    for (int k = 0; k < 3; ++k)
      c.offPlane = std::max(c.offPlane,
        std::abs(c.map.cubeCoords(c.map.boundary.tetVertex(c.map.boundary.surface.triangles(f, k)), d) - plane));
  }
  const PillowPartitionResult partition = partitionMappedMesh(c.map.mesh, c.map.cubeCoords, p.layout);
  c.blocks = static_cast<int>(partition.blocks.size());
  const PillowTopology topology =
    buildTopology(p.layout, std::vector<KnotVector>(p.layout.numClasses, KnotVector::uniformClamped(3, 6)));
  PillowFitOptions o;
  o.maxIterations = 40;
  PillowFit fit = initialSolidsOn(topology, partition, o);
  pillowFitCurves(fit, partition, o);
  pillowFitSurfaces(fit, partition, o);
  pillowFitSolids(fit, partition, o);
  pillowSmoothFair(fit, partition, o);
  pillowRaiseJacobian(fit, o);
  c.quality = assessQuality(fit.solids);
  const FitError e = layoutFittingError(fit.solids, partition);
  c.fitRms = e.rmsRel;
  c.fitMax = e.maxRel;
  c.solidVolume = c.quality.volume;
  c.meshVolume = test::tetMeshVolume(solid.vertices, solid);
  std::cout << cells.size() << " cells, " << c.blocks << " blocks: inverted " << c.map.untangle.invertedAfter
            << ", mapped volume " << c.mappedVolume << ", off plane " << c.offPlane << "; fit rms " << c.fitRms
            << " max " << c.fitMax << ", volume " << c.solidVolume << " / " << c.meshVolume << ", min SJ "
            << c.quality.minScaledJacobian << ", certified " << c.quality.certifiedPositive << "\n";
  return c;
}

// volumeShare: how far the solids' volume may lie from the mesh's, whose chords cut into a
// rounded surface.
void expectGoodChain(const PolycubeChain& c, double cells, int blocks, double volumeShare)
{
  EXPECT_EQ(c.blocks, blocks);
  EXPECT_EQ(c.map.untangle.invertedAfter, 0);
  EXPECT_EQ(c.offPlane, 0.0);
  EXPECT_NEAR(c.mappedVolume, cells, 1e-9 * cells);
  EXPECT_TRUE(c.quality.certifiedPositive);
  EXPECT_GT(c.quality.minScaledJacobian, 0.1);
  EXPECT_LT(c.fitRms, 2e-3);
  EXPECT_LT(c.fitMax, 1e-2);
  EXPECT_NEAR(c.solidVolume, c.meshVolume, volumeShare * c.meshVolume);
}
} // namespace

// The L-shape (17 blocks) bent smoothly.
TEST(PolycubeMap, CurvedLShapeFromItsLabels)
{
  const PolycubeChain c = runChain({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, 5, [](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(x[0] + 0.06 * std::sin(M_PI * x[1]), x[1] + 0.05 * std::sin(M_PI * x[2]),
      x[2] + 0.04 * std::sin(M_PI * x[0]) * x[1]);
  });
  expectGoodChain(c, 3, 17, 1e-4);
}

// A ball with a long finger: a rounded cell and a chain of two cells narrowing to a finger of a
// third of its width (3 cores, 14 frusta), the protrusion the seven-block pillow crushes.
TEST(PolycubeMap, BallWithAFingerFromItsLabels)
{
  const PolycubeChain c = runChain({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } }, 5, [](const Eigen::Vector3d& x) {
    const double t = std::clamp((x[0] - 0.8) / 0.6, 0.0, 1.0), s = t * t * (3 - 2 * t); // ball -> finger
    const double r = 1.0 - (2.0 / 3.0) * s;
    const Eigen::Vector2d q(x[1] - 0.5, x[2] - 0.5);
    const double round = 1.0 - 0.35 * (1 - s) * q.squaredNorm(); // the ball's edges rounded off
    return Eigen::Vector3d(x[0] < 1 ? x[0] : 1 + 1.2 * (x[0] - 1), 0.5 + r * round * q[0], 0.5 + r * round * q[1]);
  });
  expectGoodChain(c, 3, 17, 0.02);
}

// Labels that do not meet like the polycube's squares are refused with one line.
TEST(PolycubeMap, RefusesLabelsThatAreNotThePolycubes)
{
  const PolycubeCells cells{ { 0, 0, 0 }, { 1, 0, 0 } };
  const PillowedPolycube p = pillowPolycube(cells);
  const TetBoundary b = boundaryOfTetMesh(test::polycubeTetMesh(cells, 3));
  std::vector<int> squares = squaresOfTriangles(b, p);
  ASSERT_EQ(std::count(squares.begin(), squares.end(), -1), 0);
  EXPECT_NO_THROW(polycubeDomainBoundary(b.surface, squares, p));
  std::vector<int> short_(squares.begin(), squares.end() - 1);
  EXPECT_THROW(polycubeDomainBoundary(b.surface, short_, p), std::runtime_error);
  std::vector<int> outOfRange = squares;
  outOfRange[0] = 10;
  EXPECT_THROW(polycubeDomainBoundary(b.surface, outOfRange, p), std::runtime_error);
  // The -X square of cell 0 labelled as the +X square of cell 1: they share no edge.
  std::vector<int> swapped = squares;
  for (int& s : swapped)
    if (s == 0)
      s = 5;
  EXPECT_THROW(polycubeDomainBoundary(b.surface, swapped, p), std::runtime_error);
}
