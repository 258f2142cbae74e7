#include "vtkSmoothFair.h"

#include "fitting/PillowFitting.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkSmoothFair);

vtkSmoothFair::vtkSmoothFair()
{
  const pillow::PillowFitOptions o;
  this->LambdaF = o.weights.lambdaF;
  this->JacobianTarget = o.jacobianTarget;
  this->JacobianMovesBoundary = o.jacobianMovesBoundary;
  this->SurfaceHold = o.jacobianSurfaceHold;
}

void vtkSmoothFair::ConfigureOptions(pillow::PillowFitOptions& options)
{
  options.weights.lambdaF = this->LambdaF;
  options.jacobianTarget = this->JacobianTarget;
  options.jacobianMovesBoundary = this->JacobianMovesBoundary;
  options.jacobianSurfaceHold = this->SurfaceHold;
}

void vtkSmoothFair::RunStage(pillow::PillowFit& fit, const pillow::PillowPartitionResult& partition,
  const pillow::PillowFitOptions& options)
{
  pillow::pillowSmoothFair(fit, partition, options);
  pillow::pillowRaiseJacobian(fit, options);
}

void vtkSmoothFair::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LambdaF: " << this->LambdaF << "\n";
  os << indent << "JacobianTarget: " << this->JacobianTarget << "\n";
  os << indent << "JacobianMovesBoundary: " << this->JacobianMovesBoundary << "\n";
  os << indent << "SurfaceHold: " << this->SurfaceHold << "\n";
}
