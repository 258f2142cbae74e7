#include "segmentation/CubeSegmentation.h"

#include "segmentation/ChainStraightening.h"

#include "mesh/SurfaceRepair.h"
#include "mesh/SurfaceTopology.h"
#include "segmentation/CubeCutLabelling.h"
#include "segmentation/PolycubeLabelling.h"
#include "segmentation/PrincipalFrame.h"
#include "segmentation/SegmentationFromLabels.h"

#include <functional>
#include <stdexcept>

namespace pillow
{

namespace
{

[[noreturn]] void fail(const std::string& message) { throw std::runtime_error(message); }

// The constructions segmentBoundary tries, in its order; each that passes segmentationFromLabels is handed
// to keep (improved first), which returns true to stop. Returns "" if keep stopped it, else
// segmentBoundary's failure message.
std::string forEachSegmentation(const TriMesh& surface, const SegmentationOptions& options,
  const std::function<bool(CubeSegmentation)>& keep)
{
  const long nv = surface.vertices.rows(), nt = surface.triangles.rows();
  if (nt < 6)
    fail("the surface has " + std::to_string(nt) + " triangles, too few for six patches");
  const SurfaceTopology topo = surfaceTopology(surface);
  if (nv - 3 * nt / 2 + nt != 2)
    fail("the surface is not a sphere (V - E + F = " + std::to_string(nv - 3 * nt / 2 + nt) + ", expected 2)");
  if (!(enclosedVolume(surface) > 0))
    fail("the surface is oriented inward (its enclosed volume is not positive)");
  const PrincipalFrame frame = principalFrame(surface);
  auto improved = [&](CubeSegmentation seg) {
    if (options.straighten)
      seg = straightenChains(surface, topo, seg);
    return options.relocateCorners ? relocateCorners(surface, topo, seg) : seg;
  };

  std::string lastError;
  if (options.method != SegmentationMethod::CutGraph)
  {
    for (const PolycubeLabelOptions& attempt : polycubeAttempts())
    {
      try
      {
        CubeSegmentation seg = segmentationFromLabels(surface, topo, polycubeLabels(surface, topo, frame, attempt));
        seg.method = "normals";
        if (keep(improved(seg)))
          return {};
      }
      catch (const std::runtime_error& e)
      {
        lastError = e.what();
      }
    }
    if (options.method == SegmentationMethod::NormalLabels)
      return "the normal labelling cannot be cleaned into six cube-like patches: " + lastError;
  }
  for (int axis = 0; axis < 3; ++axis)
    for (double capScale : { 1.0, 0.6, 0.35 })
    {
      try
      {
        CubeSegmentation seg = segmentationFromLabels(surface, topo, cubeCutLabels(surface, topo, frame, axis, capScale));
        seg.method = "cut-graph";
        if (keep(improved(seg)))
          return {};
      }
      catch (const std::runtime_error& e)
      {
        lastError = e.what();
      }
    }
  return "cannot segment the boundary into six cube-like patches: " + lastError;
}
} // namespace

CubeSegmentation segmentBoundary(const TriMesh& surface, const SegmentationOptions& options)
{
  CubeSegmentation first;
  const std::string error = forEachSegmentation(surface, options, [&](CubeSegmentation seg) {
    first = std::move(seg);
    return true;
  });
  if (!error.empty())
    fail(error);
  return first;
}

std::vector<CubeSegmentation> segmentationCandidates(const TriMesh& surface, const SegmentationOptions& options)
{
  std::vector<CubeSegmentation> all;
  const std::string error = forEachSegmentation(surface, options, [&](CubeSegmentation seg) {
    for (const CubeSegmentation& other : all)
      if (other.patchOfTriangle == seg.patchOfTriangle)
        return false;
    all.push_back(std::move(seg));
    return false;
  });
  if (all.empty())
    fail(error);
  return all;
}

} // namespace pillow
