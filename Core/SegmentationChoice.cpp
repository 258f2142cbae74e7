#include "SegmentationChoice.h"

namespace pillow
{

ChosenParameterization parameterizeChoosingSegmentation(const TetMesh& mesh, const TetBoundary& boundary,
  const SegmentationOptions& segmentation, const VolumeParameterizationOptions& volume,
  const SegmentationChoiceOptions& choice)
{
  ChosenParameterization out;
  out.segmentation = segmentBoundary(boundary.surface, segmentation);
  out.param = parameterizeVolume(mesh, boundary, out.segmentation, volume);
  out.crushedFirst = out.param.crushedShare;
  if (!(out.crushedFirst > choice.measureAbove))
    return out;

  // The first candidate is segmentBoundary's, already measured.
  const std::vector<CubeSegmentation> all = segmentationCandidates(boundary.surface, segmentation);
  int best = 0;
  double bestCrushed = out.crushedFirst;
  for (size_t c = 1; c < all.size(); ++c)
  {
    const double crushed = crushedVolumeShare(mesh, boundary, all[c], volume);
    if (crushed < bestCrushed)
    {
      best = static_cast<int>(c);
      bestCrushed = crushed;
    }
  }
  out.candidates = static_cast<int>(all.size());
  if (best == 0 || !(bestCrushed < choice.keepBelow * out.crushedFirst))
    return out;
  VolumeParameterization param = parameterizeVolume(mesh, boundary, all[best], volume);
  if (param.untangle.invertedAfter > out.param.untangle.invertedAfter)
    return out;
  out.segmentation = all[best];
  out.param = std::move(param);
  out.candidate = best;
  return out;
}

} // namespace pillow
