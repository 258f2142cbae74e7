// Beyond the paper: choosing the automatic segmentation by what the harmonic volume map makes
// of it. segmentBoundary keeps the first construction that gives six cube-like patches; on a
// shape with a bulb at one end that can be a patch holding the bulb and its neck, whose
// harmonic map decays to a sheet inside the bulb, so the solids miss it. Where the first
// segmentation's map crushes a large share of the volume, every candidate
// (segmentationCandidates) is measured (crushedVolumeShare, one harmonic solve each) and the
// least crushed is parameterized instead.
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
  /// this share of the volume: a segmentation that leaves a whole part of the shape a sheet,
  /// not the few crushed tets of a sharp feature, which every segmentation has (and a harmonic
  /// solve per candidate is not free). HUGE_VAL: the first, as segmentBoundary (no choice).
  double measureAbove = 0.05;
  /// ... and the least crushed is kept only where it crushes less than this share of the
  /// first's (a few percent less is noise, not a part the first segmentation lost), and its
  /// parameterization leaves no more tets inverted.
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
