#include "partition/SegmentationChoice.h"

#include <stdexcept>

namespace pillow
{

ChosenParameterization parameterizeChoosingSegmentation(const TetMesh& mesh, const TetBoundary& boundary,
  const CubeSegmentation& first, const SegmentationOptions& segmentation,
  const VolumeParameterizationOptions& volume, const SegmentationChoiceOptions& choice)
{
  ChosenParameterization out;
  out.segmentation = first;
  out.param = parameterizeVolume(mesh, boundary, first, volume);
  out.crushedFirst = out.param.crushedShare;
  if (!(out.crushedFirst > choice.measureAbove))
    return out;

  // Candidate 0 is segmentBoundary's, the first, already measured. A candidate whose map
  // cannot be built (a solve that fails) is skipped: the first stands in any case.
  const std::vector<CubeSegmentation> all = segmentationCandidates(boundary.surface, segmentation);
  int best = 0;
  double bestCrushed = out.crushedFirst;
  for (size_t c = 1; c < all.size(); ++c)
    try
    {
      const double crushed = crushedVolumeShare(mesh, boundary, all[c], volume);
      if (crushed < bestCrushed)
      {
        best = static_cast<int>(c);
        bestCrushed = crushed;
      }
    }
    catch (const std::runtime_error&)
    {
    }
  out.candidates = static_cast<int>(all.size());
  if (best == 0 || !(bestCrushed < choice.keepBelow * out.crushedFirst))
    return out;
  try
  {
    VolumeParameterization param = parameterizeVolume(mesh, boundary, all[best], volume);
    if (param.untangle.invertedAfter > out.param.untangle.invertedAfter)
      return out;
    out.segmentation = all[best];
    out.param = std::move(param);
    out.candidate = best;
  }
  catch (const std::runtime_error&)
  {
  }
  return out;
}

} // namespace pillow
