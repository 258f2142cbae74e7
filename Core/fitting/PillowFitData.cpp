#include "fitting/PillowFitData.h"

#include <cmath>
#include <functional>
#include <vector>

namespace pillow
{

namespace
{
// The partition snaps block coordinates on block faces to exactly 0 or 1.
constexpr double kOnFace = 1e-12;

bool onSide(double x, int side) { return std::abs(x - side) <= kOnFace; }
bool inside(double x) { return x > kOnFace && x < 1.0 - kOnFace; }

FitData select(const PillowSubVolume& sub, const std::vector<int>& free,
  const std::function<bool(const Eigen::RowVector3d&)>& keep)
{
  std::vector<Eigen::Index> rows;
  for (Eigen::Index v = 0; v < sub.blockCoords.rows(); ++v)
    if (keep(sub.blockCoords.row(v)))
      rows.push_back(v);
  FitData d;
  d.points.resize(static_cast<Eigen::Index>(rows.size()), 3);
  d.params.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(free.size()));
  for (size_t r = 0; r < rows.size(); ++r)
  {
    d.points.row(r) = sub.mesh.vertices.row(rows[r]);
    for (size_t f = 0; f < free.size(); ++f)
      d.params(r, f) = sub.blockCoords(rows[r], free[f]);
  }
  return d;
}
} // namespace

FitData curveData(const PillowEntity& curve, const PillowPartitionResult& partition)
{
  return select(partition.blocks[curve.block], curve.free, [&](const Eigen::RowVector3d& s) {
    for (int d = 0; d < 3; ++d)
      if (curve.fixedAt[d] >= 0 && !onSide(s[d], curve.fixedAt[d]))
        return false;
    return true;
  });
}

FitData faceData(const PillowEntity& face, const PillowPartitionResult& partition)
{
  return select(partition.blocks[face.block], face.free, [&](const Eigen::RowVector3d& s) {
    for (int d = 0; d < 3; ++d)
      if (face.fixedAt[d] >= 0 ? !onSide(s[d], face.fixedAt[d]) : !inside(s[d]))
        return false;
    return true;
  });
}

FitData solidData(int block, const PillowPartitionResult& partition)
{
  return select(partition.blocks[block], { 0, 1, 2 }, [](const Eigen::RowVector3d& s) {
    return inside(s[0]) && inside(s[1]) && inside(s[2]);
  });
}

} // namespace pillow
