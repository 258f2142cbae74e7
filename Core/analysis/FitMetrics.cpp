#include "analysis/FitMetrics.h"

#include "layout/PillowLayout.h"

#include <algorithm>
#include <cmath>

namespace pillow
{

namespace
{
double diagonalOf(const Eigen::MatrixX3d& v)
{
  return (v.colwise().maxCoeff() - v.colwise().minCoeff()).norm();
}

template <typename Eval>
FitError errorOver(const Eigen::MatrixX3d& vertices, Eval&& eval, Eigen::VectorXd* distances = nullptr)
{
  Eigen::VectorXd d(vertices.rows());
  for (Eigen::Index i = 0; i < vertices.rows(); ++i)
    d[i] = (eval(i) - vertices.row(i).transpose()).norm();
  if (distances)
    *distances = d;
  return relativeFitError(d, vertices);
}

// The rows of field(block) of every block of the partition, stacked in block order.
template <typename Field>
Eigen::MatrixX3d stacked(const PillowPartitionResult& partition, Field&& field)
{
  Eigen::Index n = 0;
  for (const PillowSubVolume& b : partition.blocks)
    n += field(b).rows();
  Eigen::MatrixX3d out(n, 3);
  n = 0;
  for (const PillowSubVolume& b : partition.blocks)
  {
    out.middleRows(n, field(b).rows()) = field(b);
    n += field(b).rows();
  }
  return out;
}

const Eigen::MatrixX3d& verticesOf(const PillowSubVolume& b)
{
  return b.mesh.vertices;
}

// Parameter of a patch at face coordinates (s, t) of side `side`.
Eigen::Vector3d sideParameter(int side, double s, double t)
{
  const int dir = (side - 1) / 2;
  const int a = dir == 0 ? 1 : 0, b = dir == 2 ? 1 : 2;
  Eigen::Vector3d u;
  u[dir] = (side - 1) % 2 ? 1.0 : 0.0;
  u[a] = s;
  u[b] = t;
  return u;
}

Eigen::Vector3d outwardTransverse(const BSplineSolid& h, int side, const Eigen::Vector3d& u)
{
  const int dir = (side - 1) / 2;
  const Eigen::Vector3d d = evaluateSolid(h, u, 1).jacobian.col(dir);
  return (side - 1) % 2 ? d : Eigen::Vector3d(-d);
}
} // namespace

FitError relativeFitError(const Eigen::VectorXd& distances, const Eigen::MatrixX3d& vertices)
{
  if (distances.size() == 0)
    return {};
  const double diag = diagonalOf(vertices);
  return { std::sqrt(distances.squaredNorm() / static_cast<double>(distances.size())) / diag,
    distances.maxCoeff() / diag };
}

FitError pillowFittingError(const std::vector<BSplineSolid>& solids,
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3d& cubeCoords, Eigen::VectorXd* distances)
{
  return errorOver(vertices, [&](Eigen::Index i) {
    const Eigen::Vector3d c = cubeCoords.row(i).transpose();
    const int b = blockOfCubePoint(c);
    const Eigen::Vector3d s = cubeToBlock(b, c).cwiseMax(0.0).cwiseMin(1.0);
    return evaluateSolid(solids[b], s, 0).x;
  }, distances);
}

FitError pillowFittingError(const std::vector<BSplineSolid>& solids,
  const PillowPartitionResult& partition, std::vector<Eigen::VectorXd>* vertexError)
{
  const Eigen::MatrixX3d vertices = stacked(partition, verticesOf);
  const Eigen::MatrixX3d cube = stacked(partition, [](const PillowSubVolume& b) -> const Eigen::MatrixX3d& {
    return b.cubeCoords;
  });
  Eigen::VectorXd all;
  const FitError e = pillowFittingError(solids, vertices, cube, vertexError ? &all : nullptr);
  if (vertexError)
  {
    vertexError->clear();
    Eigen::Index n = 0;
    for (const auto& b : partition.blocks)
    {
      vertexError->push_back(all.segment(n, b.mesh.vertices.rows()));
      n += b.mesh.vertices.rows();
    }
  }
  return e;
}

FitError layoutFittingError(const std::vector<BSplineSolid>& solids, const PillowPartitionResult& partition)
{
  const Eigen::MatrixX3d vertices = stacked(partition, verticesOf);
  const Eigen::MatrixX3d local = stacked(partition, [](const PillowSubVolume& b) -> const Eigen::MatrixX3d& {
    return b.blockCoords;
  });
  std::vector<int> block;
  for (size_t b = 0; b < partition.blocks.size(); ++b)
    block.insert(block.end(), partition.blocks[b].mesh.vertices.rows(), static_cast<int>(b));
  return errorOver(vertices, [&](Eigen::Index i) {
    return evaluateSolid(solids[block[i]], local.row(i).transpose().cwiseMax(0.0).cwiseMin(1.0), 0).x;
  });
}

FitError singleFittingError(const BSplineSolid& solid, const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3d& cubeCoords)
{
  return errorOver(vertices, [&](Eigen::Index i) {
    return evaluateSolid(solid, cubeCoords.row(i).transpose().cwiseMax(0.0).cwiseMin(1.0), 0).x;
  });
}

KinkStats g1Kinks(const MultiPatch& mp, int samples)
{
  KinkStats k;
  double sum = 0;
  for (const PatchInterface& f : mp.interfaces)
  {
    const BSplineSolid& A = mp.patches[f.first.patch];
    const BSplineSolid& B = mp.patches[f.second.patch];
    // Face corners of B, to express A's face coordinates in B's: the map is affine in the
    // corners for conforming faces (shared grids).
    Eigen::Vector3d cornerB[2][2];
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        cornerB[i][j] = evaluateSolid(B, sideParameter(f.second.side, i, j), 0).x;
    auto nearestCornerB = [&](const Eigen::Vector3d& x) {
      Eigen::Vector2d best(0, 0);
      double bestD = 1e300;
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
          if ((cornerB[i][j] - x).norm() < bestD)
          {
            bestD = (cornerB[i][j] - x).norm();
            best = Eigen::Vector2d(i, j);
          }
      return best;
    };
    const Eigen::Vector2d o = nearestCornerB(evaluateSolid(A, sideParameter(f.first.side, 0, 0), 0).x);
    const Eigen::Vector2d es = nearestCornerB(evaluateSolid(A, sideParameter(f.first.side, 1, 0), 0).x) - o;
    const Eigen::Vector2d et = nearestCornerB(evaluateSolid(A, sideParameter(f.first.side, 0, 1), 0).x) - o;
    for (int j = 0; j < samples; ++j)
      for (int i = 0; i < samples; ++i)
      {
        const double s = (i + 0.5) / samples, t = (j + 0.5) / samples;
        const Eigen::Vector2d st = o + s * es + t * et;
        const Eigen::Vector3d ta = outwardTransverse(A, f.first.side, sideParameter(f.first.side, s, t));
        const Eigen::Vector3d tb = outwardTransverse(B, f.second.side, sideParameter(f.second.side, st[0], st[1]));
        const double c = std::clamp(-ta.dot(tb) / (ta.norm() * tb.norm()), -1.0, 1.0);
        const double deg = std::acos(c) * 180.0 / M_PI;
        sum += deg;
        k.maxDeg = std::max(k.maxDeg, deg);
        ++k.samples;
      }
  }
  k.meanDeg = k.samples ? sum / k.samples : 0.0;
  return k;
}

} // namespace pillow
