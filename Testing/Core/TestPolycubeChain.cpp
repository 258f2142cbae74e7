// The polycube of a labelling of the boundary with the six directions (PolycubeFromLabels.h),
// the map onto it (parameterizeDomain) and the whole chain on it, on shapes whose labelling is
// known: a curved L-shape, a ball with a long finger, a palm with a finger, each a tet mesh of a
// polycube bent into the shape, its labels the directions of the polycube's faces. The polycube
// found has the shape's proportions; the map is fold-free with every boundary vertex on its
// chart's plane, so the mapped mesh fills the polycube; the blocks sampled through it fit to
// certified solids close to the mesh.
#include "analysis/FitMetrics.h"
#include "analysis/Quality.h"
#include "fitting/PillowGrid.h"
#include "fitting/PolycubeChain.h"
#include "layout/PillowedPolycube.h"
#include "mesh/BoundarySurface.h"
#include "parameterization/VolumeParameterization.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <set>

using namespace pillow;

namespace
{
using Map = std::function<Eigen::Vector3d(const Eigen::Vector3d&)>;

// Per boundary triangle of a tet mesh of the polycube itself, the direction its outward normal
// points to: the polycube labelling the shape placed from it keeps.
std::vector<int> directionLabels(const TetBoundary& b) { return nearestDirectionLabels(b.surface); }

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

// The shape: the polycube's tet mesh (n cells per unit) placed by `place`; its labels the
// directions of the polycube's faces, from which a polycube is found: `expected`, its cells in
// the proportions of the placed shape. fromShape: the labels found from the shape alone
// (AutomaticPolycube.h), its polycube `expected` up to the cube's symmetries.
PolycubeChain runChain(const PolycubeCells& cells, int n, const Map& place, const PolycubeCells& expected,
  bool fromShape = false)
{
  const TetMesh reference = test::polycubeTetMesh(cells, n);
  const std::vector<int> labels = fromShape ? std::vector<int>{} : directionLabels(boundaryOfTetMesh(reference));
  const TetMesh solid = test::placedMesh(reference, place);
  PolycubeChainOptions o;
  o.fit.maxIterations = 40;
  o.fit.grid = { 6, 0, 0, 6 };
  const PolycubeChainRun run = runPolycubeChain(solid, labels, o);
  using CellSet = std::set<std::array<int, 3>>;
  if (fromShape)
    EXPECT_EQ(test::canonicalCells(run.polycube.cells), test::canonicalCells(expected));
  else
    EXPECT_EQ(CellSet(run.polycube.cells.begin(), run.polycube.cells.end()), CellSet(expected.begin(), expected.end()));
  PolycubeChain c;
  c.map = run.map;
  c.mappedVolume = test::tetMeshVolume(c.map.cubeCoords, c.map.mesh);
  for (Eigen::Index f = 0; f < c.map.boundary.surface.triangles.rows(); ++f)
  {
    const int chart = c.map.patchOfTriangle[f], d = run.polycube.boundary.squareLabel[chart] / 2;
    for (int k = 0; k < 3; ++k)
      c.offPlane = std::max(c.offPlane, std::abs(c.map.cubeCoords(c.map.boundary.tetVertex(
        c.map.boundary.surface.triangles(f, k)), d) - run.polycube.boundary.squarePlane[chart]));
  }
  c.blocks = static_cast<int>(run.partition.blocks.size());
  c.quality = assessQuality(run.fit.solids);
  const FitError e = layoutFittingError(run.fit.solids, run.partition);
  c.fitRms = e.rmsRel;
  c.fitMax = e.maxRel;
  c.solidVolume = c.quality.volume;
  c.meshVolume = test::tetMeshVolume(solid.vertices, solid);
  std::cout << run.polycube.cells.size() << " cells, " << c.blocks << " blocks: inverted " << c.map.untangle.invertedAfter
            << ", mapped volume " << c.mappedVolume << ", off plane " << c.offPlane << "; fit rms " << c.fitRms
            << " max " << c.fitMax << ", volume " << c.solidVolume << " / " << c.meshVolume << ", min SJ "
            << c.quality.minScaledJacobian << ", certified " << c.quality.certifiedPositive << "\n";
  return c;
}

// volumeShare: how far the solids' volume may lie from the mesh's, whose chords cut into a
// rounded surface; fitMax: the largest distance of a sample from the solids, of the diagonal.
void expectGoodChain(const PolycubeChain& c, double cells, int blocks, double volumeShare, double fitMax = 1e-2)
{
  EXPECT_EQ(c.blocks, blocks);
  EXPECT_EQ(c.map.untangle.invertedAfter, 0);
  EXPECT_EQ(c.offPlane, 0.0);
  EXPECT_NEAR(c.mappedVolume, cells, 1e-9 * cells);
  EXPECT_TRUE(c.quality.certifiedPositive);
  EXPECT_GT(c.quality.minScaledJacobian, 0.1);
  EXPECT_LT(c.fitRms, 2e-3);
  EXPECT_LT(c.fitMax, fitMax);
  EXPECT_NEAR(c.solidVolume, c.meshVolume, volumeShare * c.meshVolume);
}
} // namespace

// The L-shape (17 blocks) bent smoothly.
TEST(PolycubeChain, CurvedLShapeFromItsLabels)
{
  const PolycubeCells l{ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  const PolycubeChain c = runChain(l, 5, [](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(x[0] + 0.06 * std::sin(M_PI * x[1]), x[1] + 0.05 * std::sin(M_PI * x[2]),
      x[2] + 0.04 * std::sin(M_PI * x[0]) * x[1]);
  }, l);
  expectGoodChain(c, 3, 17, 1e-4);
}

// A ball with a long finger: a rounded cell and a chain of two narrowing to a finger of a third
// of its width and 2.4 times its length; its polycube, in the shape's proportions, 4 cells long
// (4 cores, 18 frusta).
TEST(PolycubeChain, BallWithAFingerFromItsLabels)
{
  const PolycubeChain c = runChain({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } }, 5, [](const Eigen::Vector3d& x) {
    const double t = std::clamp((x[0] - 0.8) / 0.6, 0.0, 1.0), s = t * t * (3 - 2 * t); // ball -> finger
    const double r = 1.0 - (2.0 / 3.0) * s;
    const Eigen::Vector2d q(x[1] - 0.5, x[2] - 0.5);
    const double round = 1.0 - 0.35 * (1 - s) * q.squaredNorm(); // the ball's edges rounded off
    return Eigen::Vector3d(x[0] < 1 ? x[0] : 1 + 1.2 * (x[0] - 1), 0.5 + r * round * q[0], 0.5 + r * round * q[1]);
  }, { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 } });
  expectGoodChain(c, 4, 22, 0.02);
}

// The ball with its finger turned by 35 degrees at the root: from the shape alone, the finger
// turned back onto the ball's axis by the deformation, the same 4 cells in a row, the chain as
// good as from the labels but for the largest distance (1.7 % of the diagonal, at the root).
TEST(PolycubeChain, BallWithATurnedFingerFromItsShape)
{
  const PolycubeChain c = runChain({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } }, 5, [](const Eigen::Vector3d& x) {
    const double t = std::clamp((x[0] - 0.8) / 0.6, 0.0, 1.0), s = t * t * (3 - 2 * t); // ball -> finger
    const double r = 1.0 - (2.0 / 3.0) * s;
    const Eigen::Vector2d q(x[1] - 0.5, x[2] - 0.5);
    const double round = 1.0 - 0.35 * (1 - s) * q.squaredNorm();
    const Eigen::Vector3d straight(x[0] < 1 ? x[0] : 1 + 1.2 * (x[0] - 1), 0.5 + r * round * q[0], 0.5 + r * round * q[1]);
    const double turn = std::clamp(straight[0] - 1.0, 0.0, 0.5) / 0.5 * 35 * M_PI / 180; // about z at the root
    const Eigen::Vector2d d(straight[0] - 1.0, straight[1] - 0.5);
    return Eigen::Vector3d(1.0 + std::cos(turn) * d[0] - std::sin(turn) * d[1],
      0.5 + std::sin(turn) * d[0] + std::cos(turn) * d[1], straight[2]);
  }, { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 } }, true);
  expectGoodChain(c, 4, 22, 0.02, 0.02); // the turned root bends the blocks along the finger
}

// A palm with a finger: 9 cells and a chain of two on the middle one, the palm's top chart a
// ring around the finger's root; placed 1.5 times longer, the finger gets 3 cells (12 cores,
// 42 frusta).
TEST(PolycubeChain, PalmWithAFingerFromItsLabels)
{
  PolycubeCells cells;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      cells.push_back({ i, j, 0 });
  cells.push_back({ 1, 1, 1 });
  cells.push_back({ 1, 1, 2 });
  const PolycubeChain c = runChain(cells, 3, [](const Eigen::Vector3d& x) {
    const double t = std::clamp((x[2] - 1.0) / 0.5, 0.0, 1.0), s = t * t * (3 - 2 * t); // palm -> finger
    const Eigen::Vector2d q(x[0] - 1.5, x[1] - 1.5);
    const double r = 1.0 - 0.3 * s;
    return Eigen::Vector3d(1.5 + r * q[0], 1.5 + r * q[1], x[2] < 1 ? x[2] : 1 + 1.5 * (x[2] - 1));
  }, [&] {
    PolycubeCells found = cells;
    found.push_back({ 1, 1, 3 });
    return found;
  }());
  expectGoodChain(c, 12, 54, 0.02);
}

// The grid per direction class: the layer's class as the pillow grid's L, the others its M; from
// the mesh's density where not given.
TEST(PolycubeChain, ClassGridFollowsTheLayer)
{
  const PillowedPolycube box = pillowPolycube({ { 0, 0, 0 }, { 1, 0, 0 } });
  PillowFitOptions o;
  o.grid = { 7, 0, 0, 4 };
  const std::vector<int> grid = polycubeClassGrid(box, 1000, o);
  ASSERT_EQ(grid.size(), 5u);
  EXPECT_EQ(std::count(grid.begin(), grid.end(), 4), 1);
  EXPECT_EQ(std::count(grid.begin(), grid.end(), 7), 4);
  for (int b = box.cores; b < box.layout.numBlocks(); ++b)
    EXPECT_EQ(grid[box.layout.axisClass[b][2]], 4);
  const std::array<int, 4> density = defaultPillowGrid(100000 * 7 / 12, 3);
  const std::vector<int> fromMesh = polycubeClassGrid(box, 100000, PillowFitOptions{});
  EXPECT_EQ(std::count(fromMesh.begin(), fromMesh.end(), density[0]), 4);
  EXPECT_EQ(std::count(fromMesh.begin(), fromMesh.end(), density[3]), 1);
}

// The chain stops after the stage asked for, its solids certified there.
TEST(PolycubeChain, StopsAfterTheStageAskedFor)
{
  const PolycubeCells l{ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  const TetMesh mesh = test::polycubeTetMesh(l, 3);
  const std::vector<int> labels = directionLabels(boundaryOfTetMesh(mesh));
  PolycubeChainOptions o;
  o.fit.maxIterations = 20;
  o.fit.grid = { 5, 0, 0, 4 };
  o.until = PolycubeStage::Curves;
  const PolycubeChainRun curves = runPolycubeChain(mesh, labels, o);
  ASSERT_FALSE(curves.stageSeconds.empty());
  EXPECT_EQ(curves.stageSeconds.back().first, "curves");
  EXPECT_TRUE(assessQuality(curves.fit.solids).certifiedPositive);
  o.until = PolycubeStage::Solids;
  EXPECT_EQ(runPolycubeChain(mesh, labels, o).stageSeconds.back().first, "solids");
}

// Labellings that give no polycube are refused with one line: opposite directions side by side,
// labels missing or out of range.
TEST(PolycubeChain, RefusesLabellingsThatGiveNoPolycube)
{
  const TetBoundary b = boundaryOfTetMesh(test::polycubeTetMesh({ { 0, 0, 0 }, { 1, 0, 0 } }, 3));
  const std::vector<int> labels = directionLabels(b);
  EXPECT_EQ(polycubeFromLabels(b.surface, labels).cells.size(), 2u);
  EXPECT_THROW(polycubeFromLabels(b.surface, std::vector<int>(labels.begin(), labels.end() - 1)), std::runtime_error);
  std::vector<int> outOfRange = labels;
  outOfRange[0] = 6;
  EXPECT_THROW(polycubeFromLabels(b.surface, outOfRange), std::runtime_error);
  std::vector<int> opposite = labels; // the -Y side labelled +Y: it meets -Z and +Z charts... and
  for (int& l : opposite)             // the +Y chart's opposite, across the box
    if (l == 2)
      l = 3;
  EXPECT_THROW(polycubeFromLabels(b.surface, opposite), std::runtime_error);
  std::vector<int> flipped = labels; // +Z and -Z swapped: the charts bound no cells
  for (int& l : flipped)
    l = l == 4 ? 5 : (l == 5 ? 4 : l);
  EXPECT_THROW(polycubeFromLabels(b.surface, flipped), std::runtime_error);
}
