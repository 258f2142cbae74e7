#include "fitting/PillowFitOptions.h"

namespace pillow
{

PillowFitOptions progressPart(const PillowFitOptions& options, double from, double to)
{
  PillowFitOptions o = options;
  if (options.progress)
    o.progress = [p = options.progress, from, to](double f) { p(from + (to - from) * f); };
  return o;
}

} // namespace pillow
