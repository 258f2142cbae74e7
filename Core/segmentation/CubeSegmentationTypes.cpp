#include "segmentation/CubeSegmentationTypes.h"

namespace pillow
{

std::array<std::array<int, 2>, 12> cubeEdgeCorners()
{
  return { { { 0, 1 }, { 2, 3 }, { 4, 5 }, { 6, 7 }, { 0, 2 }, { 1, 3 }, { 4, 6 }, { 5, 7 },
    { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } } };
}

std::string patchName(int p)
{
  static const char* names[6] = { "-X", "+X", "-Y", "+Y", "-Z", "+Z" };
  return p >= 0 && p < 6 ? names[p] : "?";
}

} // namespace pillow
