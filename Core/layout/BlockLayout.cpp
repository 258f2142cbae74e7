#include "layout/BlockLayout.h"

namespace pillow
{

std::vector<BSplineSolid> layoutSolids(const BlockLayout& layout)
{
  std::vector<BSplineSolid> out;
  const KnotVector lin = KnotVector::uniformClamped(1, 2);
  for (int b = 0; b < layout.numBlocks(); ++b)
  {
    BSplineSolid h;
    h.basis = { lin, lin, lin };
    h.coefs.resize(8, 3);
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
          h.coefs.row(h.index(i, j, k)) = layout.toDomain(b, Eigen::Vector3d(i, j, k)).transpose();
    out.push_back(std::move(h));
  }
  return out;
}

} // namespace pillow
