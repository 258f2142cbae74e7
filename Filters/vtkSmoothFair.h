/**
 * @class vtkSmoothFair
 * @brief Improves smoothness across the 7 solids and their fairness (paper eq. 25):
 * (1-λf) E_smooth + λf E_fair subject to the validity constraint and fixed boundaries; then
 * (beyond the paper, JacobianTarget > 0) raises the scaled Jacobian below the target by moving
 * every control point off the outer boundary, and the outer ones but the cube corners with
 * JacobianMovesBoundary, held to the surface by SurfaceHold (pillow::pillowRaiseJacobian).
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

  /// Scaled Jacobian the quality pass after eq. 25 raises the samples towards; 0: no pass.
  vtkSetClampMacro(JacobianTarget, double, 0.0, 1.0);
  vtkGetMacro(JacobianTarget, double);

  /// The quality pass moves the outer control points too (not the 8 outer cube corners).
  vtkSetMacro(JacobianMovesBoundary, bool);
  vtkGetMacro(JacobianMovesBoundary, bool);

  /// Weight of the outer surface's normal displacement in that pass (the outer points then move
  /// freely, held to the surface); 0: they slide in their tangent planes.
  vtkSetClampMacro(SurfaceHold, double, 0.0, 1000.0);
  vtkGetMacro(SurfaceHold, double);

protected:
  vtkSmoothFair(); // every property from pillow::PillowFitOptions{}
  ~vtkSmoothFair() override = default;

  const char* GetStageName() override { return "smooth"; }
  void ConfigureOptions(pillow::PillowFitOptions& options) override;

  void RunStage(pillow::PillowFit& fit, const pillow::PillowPartitionResult& partition,
    const pillow::PillowFitOptions& options) override;

  double LambdaF;
  double JacobianTarget;
  bool JacobianMovesBoundary;
  double SurfaceHold;

private:
  vtkSmoothFair(const vtkSmoothFair&) = delete;
  void operator=(const vtkSmoothFair&) = delete;
};
