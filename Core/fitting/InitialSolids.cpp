#include "fitting/InitialSolids.h"

#include "mesh/TetLocator.h"


namespace pillow
{

std::vector<BSplineSolid> initialSolids(const PillowTopology& topo,
  const PillowPartitionResult& partition)
{
  std::vector<BSplineSolid> solids(topo.numBlocks());
  Eigen::MatrixX3d global(topo.numGlobal, 3);
  std::vector<bool> done(topo.numGlobal, false);
  for (int b = 0; b < topo.numBlocks(); ++b)
  {
    const PillowSubVolume& sub = partition.blocks[b];
    const TetLocator locator(sub.blockCoords, sub.mesh.tets);
    solids[b].basis = blockKnots(topo, b);
    const auto n = topo.sizes[b];
    const std::array<std::vector<double>, 3> g = { solids[b].basis[0].greville(),
      solids[b].basis[1].greville(), solids[b].basis[2].greville() };
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
        {
          const int id = topo.globalId[b][i + n[0] * (j + n[1] * k)];
          if (done[id])
            continue;
          global.row(id) =
            locator.interpolate(sub.mesh.vertices, Eigen::Vector3d(g[0][i], g[1][j], g[2][k]));
          done[id] = true;
        }
  }
  scatterGlobal(topo, global, solids);
  return solids;
}

void scatterGlobal(const PillowTopology& topo, const Eigen::MatrixX3d& global,
  std::vector<BSplineSolid>& solids)
{
  for (int b = 0; b < topo.numBlocks(); ++b)
  {
    const auto& ids = topo.globalId[b];
    solids[b].coefs.resize(static_cast<Eigen::Index>(ids.size()), 3);
    for (size_t l = 0; l < ids.size(); ++l)
      solids[b].coefs.row(l) = global.row(ids[l]);
  }
}

Eigen::MatrixX3d gatherGlobal(const PillowTopology& topo, const std::vector<BSplineSolid>& solids)
{
  Eigen::MatrixX3d global(topo.numGlobal, 3);
  for (int b = topo.numBlocks() - 1; b >= 0; --b) // the first block wins: it is written last
  {
    const auto& ids = topo.globalId[b];
    for (size_t l = 0; l < ids.size(); ++l)
      global.row(ids[l]) = solids[b].coefs.row(l);
  }
  return global;
}

} // namespace pillow
