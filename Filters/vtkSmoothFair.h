/**
 * @class vtkSmoothFair
 * @brief Improves smoothness across the 7 solids and their fairness (paper eq. 25):
 * (1-λf) E_smooth + λf E_fair subject to the validity constraint and fixed boundaries.
 */
#pragma once

#include "vtkPillowFitFilter.h"

class PILLOWFILTERS_EXPORT vtkSmoothFair : public vtkPillowFitFilter
{
public:
  static vtkSmoothFair* New();
  vtkTypeMacro(vtkSmoothFair, vtkPillowFitFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetClampMacro(LambdaF, double, 0.0, 1.0);
  vtkGetMacro(LambdaF, double);

protected:
  vtkSmoothFair() = default;
  ~vtkSmoothFair() override = default;

  const char* GetStageName() override { return "smooth"; }
  void ConfigureOptions(pillow::PillowFitOptions& options) override;

  void RunStage(pillow::PillowFit& fit, const pillow::PillowPartitionResult& partition,
    const pillow::PillowFitOptions& options) override;

  double LambdaF = 0.1;

private:
  vtkSmoothFair(const vtkSmoothFair&) = delete;
  void operator=(const vtkSmoothFair&) = delete;
};
