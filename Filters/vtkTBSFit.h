/**
 * @class vtkTBSFit
 * @brief Fits the 7 trivariate B-spline solids (paper eq. 24): (1-λh-μh) E_fit + λh (E_u+E_v+E_w)
 * + μh (E_uv+E_vw+E_uw) subject to the validity constraint and fixed boundary.
 */
#pragma once

#include "vtkPillowFitFilter.h"

class PILLOWFILTERS_EXPORT vtkTBSFit : public vtkPillowFitFilter
{
public:
  static vtkTBSFit* New();
  vtkTypeMacro(vtkTBSFit, vtkPillowFitFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetClampMacro(LambdaH, double, 0.0, 1.0);
  vtkGetMacro(LambdaH, double);
  vtkSetClampMacro(MuH, double, 0.0, 1.0);
  vtkGetMacro(MuH, double);

  /// Beyond the paper: after the 7 solids, fit the faces the surfaces stage's validity held
  /// (HeldFaces) again against the fitted interior, then the solids holding them (default off:
  /// the paper's one pass).
  vtkSetMacro(SurfaceRefit, bool);
  vtkGetMacro(SurfaceRefit, bool);
  vtkBooleanMacro(SurfaceRefit, bool);

protected:
  vtkTBSFit(); // every property from pillow::PillowFitOptions{}
  ~vtkTBSFit() override = default;

  const char* GetStageName() override { return "solids"; }
  void ConfigureOptions(pillow::PillowFitOptions& options) override;

  void RunStage(pillow::PillowFit& fit, const pillow::PillowPartitionResult& partition,
    const pillow::PillowFitOptions& options) override;

  double LambdaH;
  double MuH;
  bool SurfaceRefit;

private:
  vtkTBSFit(const vtkTBSFit&) = delete;
  void operator=(const vtkTBSFit&) = delete;
};
