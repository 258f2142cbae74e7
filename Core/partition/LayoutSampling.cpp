#include "partition/LayoutSampling.h"

#include "mesh/CubeLattice.h"
#include "mesh/TetLocator.h"
#include "parameterization/VolumeParameterization.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pillow
{

PillowPartitionResult sampleLayoutBlocks(const BlockLayout& layout, int n,
  const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& physicalAt)
{
  PillowPartitionResult p;
  p.blocks.resize(static_cast<size_t>(layout.numBlocks()));
  const TetMesh lattice = cubeLatticeTetMesh(n);
  for (int b = 0; b < layout.numBlocks(); ++b)
  {
    PillowSubVolume& sv = p.blocks[b];
    sv.blockCoords = lattice.vertices;
    sv.mesh.tets = lattice.tets;
    sv.cubeCoords.resize(lattice.vertices.rows(), 3);
    sv.mesh.vertices.resize(lattice.vertices.rows(), 3);
    for (Eigen::Index v = 0; v < lattice.vertices.rows(); ++v)
    {
      const Eigen::Vector3d c = layout.toDomain(b, lattice.vertices.row(v).transpose());
      sv.cubeCoords.row(v) = c.transpose();
      sv.mesh.vertices.row(v) = physicalAt(c).transpose();
    }
  }
  return p;
}

int layoutSamplesPerEdge(const TetMesh& mesh, const BlockLayout& layout)
{
  const double perBlock = static_cast<double>(mesh.vertices.rows()) / std::max(1, layout.numBlocks());
  return std::clamp(static_cast<int>(std::lround(std::cbrt(perBlock))) - 1, 12, 32);
}

PillowPartitionResult partitionMappedMesh(const TetMesh& mesh, const Eigen::MatrixX3d& domain,
  const BlockLayout& layout, int n)
{
  const Eigen::Index nv = mesh.vertices.rows();
  if (domain.rows() != nv)
    throw std::runtime_error("layout partition: " + std::to_string(domain.rows()) + " domain points for " +
      std::to_string(nv) + " vertices");
  const int inverted = countInvertedTets(domain, mesh.tets);
  if (inverted)
    throw std::runtime_error("layout partition: " + std::to_string(inverted) +
      " tets are inverted or flat in the domain map");
  const TetLocator locator(domain, mesh.tets);
  // A point the mapped mesh does not hold gets the nearest tet's clamped barycentrics, whose
  // domain point then differs from it: the map does not cover the domain there.
  const double tolerance = 1e-9 * (domain.colwise().maxCoeff() - domain.colwise().minCoeff()).norm();
  Eigen::MatrixXd values(nv, 6);
  values << mesh.vertices, domain;
  return sampleLayoutBlocks(layout, n > 0 ? n : layoutSamplesPerEdge(mesh, layout), [&](const Eigen::Vector3d& x) {
    const Eigen::RowVectorXd at = locator.interpolate(values, x);
    if ((at.tail<3>().transpose() - x).norm() > tolerance)
      throw std::runtime_error("layout partition: the domain map does not cover the domain point (" +
        std::to_string(x[0]) + ", " + std::to_string(x[1]) + ", " + std::to_string(x[2]) + ")");
    return Eigen::Vector3d(at.head<3>().transpose());
  });
}

} // namespace pillow
