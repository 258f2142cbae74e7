// The run's memory estimate (fitting/RunMemory.h) against peak resident memory measured on
// runs of several sizes (Testing/MEASUREMENTS.md, memory estimate), and its one-line verdict.
#include "fitting/PillowGrid.h"
#include "fitting/RunMemory.h"

#include <gtest/gtest.h>

using namespace pillow;

namespace
{

RunSize sized(double tets, double vertices, std::array<int, 4> grid, int blocks = 7)
{
  RunSize s;
  s.tets = tets;
  s.vertices = vertices;
  s.grid = grid;
  s.blocks = blocks;
  return s;
}

} // namespace

TEST(RunMemory, ControlPointsOfTheLayouts)
{
  // The core M·N·K and six layer blocks of L across each face.
  EXPECT_EQ(runControlPoints(sized(0, 0, { 14, 14, 14, 8 })), 14 * 14 * 14 + 2 * 8 * 3 * 14 * 14);
  EXPECT_EQ(runControlPoints(sized(0, 0, { 4, 5, 6, 2 })), 4 * 5 * 6 + 2 * 2 * (5 * 6 + 4 * 6 + 4 * 5));
  const std::array<int, 3> single = singleSolidSizes({ 6, 6, 6, 4 });
  EXPECT_EQ(runControlPoints(sized(0, 0, { 6, 6, 6, 4 }, 1)), double(single[0]) * single[1] * single[2]);
  EXPECT_EQ(runControlPoints(sized(0, 0, { 6, 6, 6, 4 }, 0)), 0); // the partition only
  // No grid: the default one of the mesh's size.
  const std::array<int, 4> g = defaultPillowGrid(20000, 3);
  EXPECT_EQ(runControlPoints(sized(0, 20000, { 0, 0, 0, 0 })), runControlPoints(sized(0, 0, g)));
}

TEST(RunMemory, EstimateBoundsTheMeasuredPeaks)
{
  // Peak resident memory (MiB) of `pillow run` on this kind of machine: the sample ellipsoid
  // (TetGen's 11,007 tets) at two grids, the shared models igea and hand at their default grids, Kuhn-split
  // cubes of 48,000 (to the solids stage, at two grids), 384,000 and 2,058,000 tets. The estimate may exceed a peak by two fifths (it
  // grows faster with the grid than the peaks do), never fall short of it by more than 5 %.
  struct Measured { double tets, vertices; std::array<int, 4> grid; double peakMiB; };
  const Measured runs[] = { { 11007, 1776, { 6, 6, 6, 4 }, 542.8 }, { 11007, 1776, { 14, 14, 14, 8 }, 799.7 },
    { 66338, 14684, { 14, 14, 14, 8 }, 847.5 }, { 29998, 7234, { 11, 11, 11, 6 }, 672.9 }, { 48000, 9261, { 14, 14, 14, 8 }, 876.2 }, { 48000, 9261, { 20, 20, 20, 8 }, 958.9 },
    { 384000, 68921, { 6, 6, 6, 4 }, 675.1 },
    { 2058000, 357911, { 6, 6, 6, 4 }, 1617.9 } };
  for (const Measured& m : runs)
  {
    const double estimate = runMemoryBytes(sized(m.tets, m.vertices, m.grid)) / (1024.0 * 1024.0);
    EXPECT_GT(estimate, 0.95 * m.peakMiB) << m.tets << " tets";
    EXPECT_LT(estimate, 1.4 * m.peakMiB) << m.tets << " tets";
  }
}

TEST(RunMemory, TooLargeARunIsOneLine)
{
  const RunSize huge = sized(384, 125, { 200, 200, 200, 8 });
  EXPECT_EQ(runMemoryShortfall(huge, 22e9),
    "too large for this machine: the run needs about 272.8 GB of memory (384 tets, 125 vertices, grid "
    "200,200,200,8 of degree 3: 9920000 control points), 22.0 GB are available");
  EXPECT_EQ(runMemoryShortfall(sized(11007, 1776, { 14, 14, 14, 8 }), 22e9), "");
  // Two million tets fit into 4 GB; the partition alone names no grid.
  EXPECT_EQ(runMemoryShortfall(sized(2e6, 3.5e5, { 0, 0, 0, 0 }), 4e9), "");
  EXPECT_EQ(runMemoryShortfall(sized(2e7, 3.5e6, { 0, 0, 0, 0 }, 0), 4e9),
    "too large for this machine: the run needs about 12.6 GB of memory (20000000 tets, 3500000 vertices), "
    "4.0 GB are available");
}
