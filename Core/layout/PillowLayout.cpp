#include "layout/PillowLayout.h"

#include <algorithm>

namespace pillow
{

std::array<int, 2> frustumFaceAxes(int block)
{
  const int d = frustumAxis(block);
  return frustumSide(block) == 0 ? std::array<int, 2>{ (d + 1) % 3, (d + 2) % 3 }
                                 : std::array<int, 2>{ (d + 2) % 3, (d + 1) % 3 };
}

Eigen::Vector3d blockToCube(int block, const Eigen::Vector3d& s)
{
  if (block == 0)
    return (Eigen::Vector3d::Constant(1.0) + s) / 3.0;
  const int d = frustumAxis(block);
  const auto ax = frustumFaceAxes(block);
  const double outer = frustumSide(block) == 0 ? 0.0 : 1.0;
  const double inner = frustumSide(block) == 0 ? 1.0 / 3.0 : 2.0 / 3.0;
  const double c = s[2];
  Eigen::Vector3d x;
  x[d] = (1.0 - c) * outer + c * inner;
  x[ax[0]] = (1.0 - c) * s[0] + c * (1.0 + s[0]) / 3.0;
  x[ax[1]] = (1.0 - c) * s[1] + c * (1.0 + s[1]) / 3.0;
  return x;
}

Eigen::Vector3d cubeToBlock(int block, const Eigen::Vector3d& x)
{
  if (block == 0)
    return 3.0 * x - Eigen::Vector3d::Constant(1.0);
  const int d = frustumAxis(block);
  const auto ax = frustumFaceAxes(block);
  const double c = frustumSide(block) == 0 ? 3.0 * x[d] : 3.0 * (1.0 - x[d]);
  // x_a = s(1 - 2c/3) + c/3  =>  s = (x_a - c/3) / (1 - 2c/3); c < 3/2 inside the cube.
  const double shrink = 1.0 - 2.0 * c / 3.0;
  return Eigen::Vector3d((x[ax[0]] - c / 3.0) / shrink, (x[ax[1]] - c / 3.0) / shrink, c);
}

int blockOfCubePoint(const Eigen::Vector3d& x)
{
  const double eps = 1e-12;
  int best = 0;
  double bestExcess = 1e300;
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    const Eigen::Vector3d s = cubeToBlock(b, x);
    if (!s.allFinite()) // the frustum's apex plane: far outside it
      continue;
    const double excess =
      std::max(0.0, std::max((-s).maxCoeff(), (s - Eigen::Vector3d::Ones()).maxCoeff()));
    if (excess <= eps)
      return b;
    if (excess < bestExcess)
    {
      bestExcess = excess;
      best = b;
    }
  }
  return best; // outside the cube: the nearest block
}

std::array<int, 3> blockGridSizes(int block, const std::array<int, 4>& grid)
{
  if (block == 0)
    return { grid[0], grid[1], grid[2] };
  const auto ax = frustumFaceAxes(block);
  return { grid[ax[0]], grid[ax[1]], grid[3] };
}

BlockLayout pillowLayout()
{
  BlockLayout layout;
  layout.numClasses = 4;
  for (int b = 0; b < kPillowBlocks; ++b)
  {
    std::array<std::array<bool, 2>, 3> outer{};
    if (b == 0)
      layout.axisClass.push_back({ 0, 1, 2 });
    else
    {
      const auto ax = frustumFaceAxes(b);
      layout.axisClass.push_back({ ax[0], ax[1], 3 });
      outer[2][0] = true;
    }
    layout.outerSide.push_back(outer);
  }
  layout.toDomain = blockToCube;
  return layout;
}

std::vector<BSplineSolid> pillowedUnitCube() { return layoutSolids(pillowLayout()); }

} // namespace pillow
