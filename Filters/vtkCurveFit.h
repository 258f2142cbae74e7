/**
 * @class vtkCurveFit
 * @brief Fits the 32 block edges (paper eq. 16): E = (1-λc) E_fit + λc E_val subject to Prop. 1,
 * compatibility with the curves already fitted (Prop. 2) and fixed end points; builds the
 * initial solids (§5.2) from the partition first.
 */
#pragma once

#include "vtkPillowFitFilter.h"

class PILLOWFILTERS_EXPORT vtkCurveFit : public vtkPillowFitFilter
{
public:
  static vtkCurveFit* New();
  vtkTypeMacro(vtkCurveFit, vtkPillowFitFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Control points M,N,K,L (core M×N×K, pillow layers L); zeros: chosen from the mesh size.
  vtkSetVector4Macro(Grid, int);
  vtkGetVector4Macro(Grid, int);

  /// Polynomial degree of the solids in every direction.
  vtkSetClampMacro(Degree, int, 1, 5);
  vtkGetMacro(Degree, int);

  /// Beyond the paper: the cube axes' knots placed by the outer surface's area, with this share
  /// of the uniform density (pillow::densityAxisKnots); 1 = the paper's uniform knots.
  vtkSetClampMacro(KnotUniformShare, double, 0.01, 1.0);
  vtkGetMacro(KnotUniformShare, double);

  vtkSetClampMacro(LambdaC, double, 0.0, 1.0);
  vtkGetMacro(LambdaC, double);

  /// Rounds of parameter correction (beyond the paper): the curve data's parameters moved to
  /// their foot points on the fitted curve, then fitted again; 0 = the partition's parameters.
  vtkSetClampMacro(ParameterCorrection, int, 0, 10);
  vtkGetMacro(ParameterCorrection, int);

  /// Farthest foot point that moves a parameter, as a share of the data's extent (1: all).
  vtkSetClampMacro(CorrectionReach, double, 1e-4, 1.0);
  vtkGetMacro(CorrectionReach, double);

protected:
  vtkCurveFit(); // every property from pillow::PillowFitOptions{}
  ~vtkCurveFit() override = default;

  const char* GetStageName() override { return "curves"; }
  void ConfigureOptions(pillow::PillowFitOptions& options) override;
  bool StartsFromPartition() override { return true; }
  void RunStage(pillow::PillowFit& fit, const pillow::PillowPartitionResult& partition,
    const pillow::PillowFitOptions& options) override;

  int Grid[4];
  int Degree;
  double KnotUniformShare;
  double LambdaC;
  int ParameterCorrection;
  double CorrectionReach;

private:
  vtkCurveFit(const vtkCurveFit&) = delete;
  void operator=(const vtkCurveFit&) = delete;
};
