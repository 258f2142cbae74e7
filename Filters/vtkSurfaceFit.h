/**
 * @class vtkSurfaceFit
 * @brief Fits the 24 block faces (paper eq. 20): (1-λs-μs) E_fit + λs (E_u + E_v) + μs E_uv subject to
 * Prop. 2, compatibility at the corners (Prop. 3 on the corner sub-grids) and fixed boundary.
 */
#pragma once

#include "vtkPillowFitFilter.h"

class PILLOWFILTERS_EXPORT vtkSurfaceFit : public vtkPillowFitFilter
{
public:
  static vtkSurfaceFit* New();
  vtkTypeMacro(vtkSurfaceFit, vtkPillowFitFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetClampMacro(LambdaS, double, 0.0, 1.0);
  vtkGetMacro(LambdaS, double);
  vtkSetClampMacro(MuS, double, 0.0, 1.0);
  vtkGetMacro(MuS, double);

  /// Rounds of parameter correction (beyond the paper): the face data's parameters moved to
  /// their foot points on the fitted surface, then fitted again; 0 = the partition's parameters.
  vtkSetClampMacro(ParameterCorrection, int, 0, 10);
  vtkGetMacro(ParameterCorrection, int);

  /// Farthest foot point that moves a parameter, as a share of the data's extent (1: all).
  vtkSetClampMacro(CorrectionReach, double, 1e-4, 1.0);
  vtkGetMacro(CorrectionReach, double);

protected:
  vtkSurfaceFit(); // every property from pillow::PillowFitOptions{}
  ~vtkSurfaceFit() override = default;

  const char* GetStageName() override { return "surfaces"; }
  void ConfigureOptions(pillow::PillowFitOptions& options) override;

  void RunStage(pillow::PillowFit& fit, const pillow::PillowPartitionResult& partition,
    const pillow::PillowFitOptions& options) override;

  double LambdaS;
  double MuS;
  int ParameterCorrection;
  double CorrectionReach;

private:
  vtkSurfaceFit(const vtkSurfaceFit&) = delete;
  void operator=(const vtkSurfaceFit&) = delete;
};
