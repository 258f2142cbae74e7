// The fitting chain on a pillowed polycube (PillowedPolycube.h) from a labelling of the boundary
// with the six directions: the polycube of the labelling (PolycubeFromLabels.h), the map onto
// it (parameterizeDomain), its blocks sampled through the map (LayoutSampling.h), a grid per
// direction class, and the stages of PillowFitting.h on every block, curve and face. The
// seven-block pillow is the one-cube case; this is the chain where the shape's protrusions and
// long parts get cells of their own.
//
//   PolycubeChainRun r = runPolycubeChain(mesh, labels, {});   // r.fit.solids: one per block
#pragma once

#include "fitting/PillowFit.h"
#include "fitting/PillowFitOptions.h"
#include "layout/PillowTopology.h"
#include "layout/PillowedPolycube.h"
#include "parameterization/VolumeParameterization.h"
#include "partition/PillowPartitionTypes.h"
#include "segmentation/AutomaticPolycube.h"
#include "segmentation/PolycubeFromLabels.h"

#include <string>
#include <utility>
#include <vector>

namespace pillow
{

/// The chain's fitting stages, in order; the chain stops after `until`.
enum class PolycubeStage
{
  Curves,   // eq. 16 on every block edge
  Surfaces, // eq. 20 on every block face
  Solids,   // eq. 24 on every block
  Smooth    // eq. 25 and the quality pass
};

struct PolycubeChainOptions
{
  PillowFitOptions fit;                    // grid[0] and grid[3], where set, the core and layer
                                           // classes' control points; else from the mesh;
                                           // progress: of the fitting stages together
  VolumeParameterizationOptions map;
  AutomaticPolycubeOptions automatic;      // where no labels are given
  PolycubeStage until = PolycubeStage::Smooth;
};

struct PolycubeChainRun
{
  PolycubeDeformation deformation;         // where found: the deformation that found them
  LabelledPolycube polycube;
  PillowedPolycube layout;
  VolumeParameterization map;
  PillowPartitionResult partition;
  PillowTopology topology;
  PillowFit fit;                           // after the last stage run (options.until)
  std::vector<std::pair<std::string, double>> stageSeconds; // polycube, map, partition, initial,
                                                            // curves, surfaces, solids, smooth
};

/// Control points per direction class: the layer's classes (a frustum's axis across the layer)
/// as the pillow grid's L, the others as its M, for the mesh's vertices per block as dense as
/// the pillow's seven blocks would have them (defaultPillowGrid), where options' grid is 0.
std::vector<int> polycubeClassGrid(const PillowedPolycube& polycube, Eigen::Index meshVertices,
  const PillowFitOptions& options);

/// mesh: positively oriented tets; labels: per triangle of boundaryOfTetMesh(mesh).surface,
/// 0..5 (-X +X -Y +Y -Z +Z), or empty: found from the shape (AutomaticPolycube.h). Throws std::runtime_error with a one-line message where the
/// labelling gives no polycube, the map folds or no initial solids are valid.
PolycubeChainRun runPolycubeChain(const TetMesh& mesh, const std::vector<int>& labels,
  const PolycubeChainOptions& options = {});

} // namespace pillow
