// Beyond the paper: choosing the automatic segmentation by what the harmonic volume map makes
// of it. segmentBoundary keeps the first construction that gives six cube-like patches; on a
// shape with a bulb at one end that can be a patch holding the bulb and its neck (penguin: the
// head with the back), whose harmonic map decays to a sheet inside the bulb, so the solids miss
// it (volume error 16%). Where the first segmentation's map crushes a large share of the
// volume, every candidate (segmentationCandidates) is measured (crushedVolumeShare, one
// harmonic solve each) and the least crushed is parameterized instead.
//
//   ChosenParameterization c = parameterizeChoosingSegmentation(mesh, boundary,
//     segmentBoundary(boundary.surface), {}, {});   // c.segmentation, c.param
#pragma once

#include "parameterization/VolumeParameterization.h"
#include "segmentation/CubeSegmentation.h"

namespace pillow
{

struct SegmentationChoiceOptions
{
  /// The other candidates are measured only where the first's harmonic map crushes more than
  /// this share of the volume (venus, moai, mannequin, igea: under 0.001; spot 0.013, blub 0.032,
  /// hand 0.12, penguin 0.17). HUGE_VAL: the first, as segmentBoundary (no choice).
  double measureAbove = 0.05;
  /// ... and the least crushed is kept only where it crushes less than this share of the
  /// first's (hand's best candidate 0.115 against 0.119 is noise, the penguin's 0.079 against
  /// 0.174 is the head), and its parameterization leaves no more tets inverted.
  double keepBelow = 2.0 / 3.0;
};

struct ChosenParameterization
{
  CubeSegmentation segmentation;
  VolumeParameterization param;
  int candidate = 0;         // index of the kept one in segmentationCandidates (0: the first)
  int candidates = 1;        // candidates measured (1: only the first)
  double crushedFirst = 0;   // the first's crushedShare
};

/// mesh, boundary as parameterizeVolume; first = segmentBoundary(boundary.surface, segmentation)
/// (or given labels, with choice.measureAbove = HUGE_VAL). Throws as parameterizeVolume does on
/// the first; a candidate that throws is skipped.
ChosenParameterization parameterizeChoosingSegmentation(const TetMesh& mesh, const TetBoundary& boundary,
  const CubeSegmentation& first, const SegmentationOptions& segmentation,
  const VolumeParameterizationOptions& volume, const SegmentationChoiceOptions& choice = {});

} // namespace pillow
