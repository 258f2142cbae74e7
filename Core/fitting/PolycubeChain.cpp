#include "fitting/PolycubeChain.h"

#include "fitting/PillowFitting.h"
#include "mesh/BoundarySurface.h"
#include "partition/LayoutSampling.h"

#include <chrono>
#include <set>
#include <stdexcept>

namespace pillow
{

std::vector<int> polycubeClassGrid(const PillowedPolycube& polycube, Eigen::Index meshVertices,
  const PillowFitOptions& options)
{
  const int blocks = polycube.layout.numBlocks();
  const std::array<int, 4> density = defaultPillowGrid(meshVertices * kPillowBlocks / blocks, options.degree);
  const int core = options.grid[0] > 0 ? options.grid[0] : density[0];
  const int layer = options.grid[3] > 0 ? options.grid[3] : density[3];
  std::set<int> layerClasses;
  for (int b = polycube.cores; b < blocks; ++b)
    layerClasses.insert(polycube.layout.axisClass[b][2]);
  std::vector<int> grid(polycube.layout.numClasses, core);
  for (int c : layerClasses)
    grid[c] = layer;
  return grid;
}

PolycubeChainRun runPolycubeChain(const TetMesh& mesh, const std::vector<int>& labels,
  const PolycubeChainOptions& options)
{
  PolycubeChainRun run;
  auto clock = std::chrono::steady_clock::now();
  const auto lap = [&](const char* stage) {
    const auto now = std::chrono::steady_clock::now();
    run.stageSeconds.emplace_back(stage, std::chrono::duration<double>(now - clock).count());
    clock = now;
  };
  const TetBoundary boundary = boundaryOfTetMesh(mesh);
  if (labels.empty())
  {
    AutomaticPolycube found = automaticPolycube(mesh, boundary, options.automatic);
    run.deformation = std::move(found.deformation);
    run.polycube = std::move(found.polycube);
  }
  else
    run.polycube = polycubeFromLabels(boundary.surface, labels);
  run.layout = pillowPolycube(run.polycube.cells);
  lap("polycube");
  run.map = parameterizeDomain(mesh, boundary, run.polycube.boundary, options.map, run.deformation.vertices);
  if (run.map.untangle.invertedAfter > 0)
    throw std::runtime_error("polycube map: " + std::to_string(run.map.untangle.invertedAfter) +
      " tets stay inverted in the map onto the polycube");
  lap("map");
  run.partition = partitionMappedMesh(run.map.mesh, run.map.cubeCoords, run.layout.layout);
  lap("partition");
  std::vector<KnotVector> knots;
  for (int n : polycubeClassGrid(run.layout, mesh.vertices.rows(), options.fit))
    knots.push_back(KnotVector::uniformClamped(options.fit.degree, n));
  run.topology = buildTopology(run.layout.layout, knots);
  run.fit = initialSolidsOn(run.topology, run.partition, options.fit);
  lap("initial");
  // options.fit.progress: of the whole chain, each fitting stage a part as long as the stages run.
  const double stages = 1.0 + static_cast<int>(options.until);
  const auto part = [&](PolycubeStage s) {
    const int k = static_cast<int>(s);
    return progressPart(options.fit, k / stages, (k + 1) / stages);
  };
  pillowFitCurves(run.fit, run.partition, part(PolycubeStage::Curves));
  lap("curves");
  if (options.until == PolycubeStage::Curves)
    return run;
  pillowFitSurfaces(run.fit, run.partition, part(PolycubeStage::Surfaces));
  lap("surfaces");
  if (options.until == PolycubeStage::Surfaces)
    return run;
  pillowFitSolids(run.fit, run.partition, part(PolycubeStage::Solids));
  lap("solids");
  if (options.until == PolycubeStage::Solids)
    return run;
  const PillowFitOptions smooth = part(PolycubeStage::Smooth);
  pillowSmoothFair(run.fit, run.partition, progressPart(smooth, 0, 0.8));
  pillowRaiseJacobian(run.fit, progressPart(smooth, 0.8, 1));
  lap("smooth");
  return run;
}

} // namespace pillow
