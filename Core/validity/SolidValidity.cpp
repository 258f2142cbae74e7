#include "validity/SolidValidity.h"

#include "validity/CertifiedValidity.h"
#include "validity/ConeValidity.h"

namespace pillow
{

std::unique_ptr<ValidityConstraint> solidValidity(const std::vector<BSplineSolid>& solids,
  const std::vector<ControlGrid>& grids, int numPoints, const SolidValiditySettings& settings)
{
  if (settings.mode == ValidityMode::Certified)
    return std::make_unique<CertifiedValidity>(solids, grids, numPoints, settings.certifyDepth, settings.threads);
  ConeValidityOptions vo;
  vo.prop3 = settings.prop3;
  auto v = std::make_unique<ConeValidity>(numPoints, vo);
  for (const auto& g : grids)
    v->addGridConditions(g);
  return v;
}

} // namespace pillow
