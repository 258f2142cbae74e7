// Choosing the automatic segmentation by its harmonic map (SegmentationChoice.h): below the
// measuring threshold the first, as segmentBoundary + parameterizeVolume give it; measured, the
// least crushed candidate, with its crushedVolumeShare; never one that crushes too much more.
#include "partition/SegmentationChoice.h"
#include "TestBoxMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace pillow;

namespace
{
struct Shape
{
  TetMesh mesh;
  TetBoundary boundary = boundaryOfTetMesh(mesh);
};

// On these meshes at most 0.0003 of the volume is crushed at the default 1e-3; at 0.7 of its
// share the ellipsoid's first segmentation counts 0.16 of the volume, its fourth candidate 0.08.
VolumeParameterizationOptions crushedBelow(double share)
{
  VolumeParameterizationOptions o;
  o.crushedBelow = share;
  return o;
}
} // namespace

TEST(SegmentationChoice, BelowTheThresholdTheFirstIsKeptAsParameterized)
{
  const Shape w{ test::warpedCubeTetMesh(6) };
  const ChosenParameterization c = parameterizeChoosingSegmentation(w.mesh, w.boundary, segmentBoundary(w.boundary.surface), {}, {});
  EXPECT_EQ(c.candidate, 0);
  EXPECT_EQ(c.candidates, 1);
  EXPECT_LT(c.crushedFirst, 0.05);
  const CubeSegmentation first = segmentBoundary(w.boundary.surface);
  EXPECT_EQ(c.segmentation.patchOfTriangle, first.patchOfTriangle);
  const VolumeParameterization p = parameterizeVolume(w.mesh, w.boundary, first);
  EXPECT_EQ(c.param.cubeCoords, p.cubeCoords);
  EXPECT_EQ(c.crushedFirst, p.crushedShare);
}

TEST(SegmentationChoice, MeasuredTheLeastCrushedCandidateIsKept)
{
  const Shape e{ test::ellipsoidTetMesh(6) };
  const std::vector<CubeSegmentation> all = segmentationCandidates(e.boundary.surface);
  ASSERT_GE(all.size(), 2u);
  std::vector<double> shares;
  for (const CubeSegmentation& s : all)
    shares.push_back(crushedVolumeShare(e.mesh, e.boundary, s, crushedBelow(0.7)));
  const int least = static_cast<int>(std::min_element(shares.begin(), shares.end()) - shares.begin());
  ASSERT_GT(least, 0);
  ASSERT_LT(shares[least], 2.0 / 3.0 * shares[0]);

  const ChosenParameterization c = parameterizeChoosingSegmentation(e.mesh, e.boundary, all[0], {}, crushedBelow(0.7));
  EXPECT_EQ(c.candidates, static_cast<int>(all.size()));
  EXPECT_EQ(c.candidate, least);
  EXPECT_EQ(c.crushedFirst, shares[0]);
  EXPECT_EQ(c.param.crushedShare, shares[least]);
  EXPECT_EQ(c.segmentation.patchOfTriangle, all[least].patchOfTriangle);
  EXPECT_EQ(c.param.untangle.invertedAfter, 0);

  // Kept only under keepBelow of the first's share; above measureAbove only.
  SegmentationChoiceOptions strict;
  strict.keepBelow = 0.9 * shares[least] / shares[0];
  const ChosenParameterization none = parameterizeChoosingSegmentation(e.mesh, e.boundary, all[0], {}, crushedBelow(0.7), strict);
  EXPECT_EQ(none.candidate, 0);
  EXPECT_EQ(none.candidates, static_cast<int>(all.size()));
  EXPECT_EQ(none.segmentation.patchOfTriangle, all[0].patchOfTriangle);
  SegmentationChoiceOptions off;
  off.measureAbove = HUGE_VAL;
  const ChosenParameterization first = parameterizeChoosingSegmentation(e.mesh, e.boundary, all[0], {}, crushedBelow(0.7), off);
  EXPECT_EQ(first.candidate, 0);
  EXPECT_EQ(first.candidates, 1);
}
