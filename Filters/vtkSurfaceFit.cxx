#include "vtkSurfaceFit.h"

#include "fitting/PillowFitting.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkSurfaceFit);

vtkSurfaceFit::vtkSurfaceFit()
{
  const pillow::PillowFitOptions o;
  this->LambdaS = o.weights.lambdaS;
  this->MuS = o.weights.muS;
  this->ParameterCorrection = o.parameterCorrection;
  this->CorrectionReach = o.correctionReach;
}

void vtkSurfaceFit::ConfigureOptions(pillow::PillowFitOptions& options)
{
  options.parameterCorrection = this->ParameterCorrection;
  options.correctionReach = this->CorrectionReach;
  options.weights.lambdaS = this->LambdaS;
  options.weights.muS = this->MuS;
}

void vtkSurfaceFit::RunStage(pillow::PillowFit& fit, const pillow::PillowPartitionResult& partition,
  const pillow::PillowFitOptions& options)
{
  pillow::pillowFitSurfaces(fit, partition, options);
}

void vtkSurfaceFit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ParameterCorrection: " << this->ParameterCorrection << "\n";
  os << indent << "CorrectionReach: " << this->CorrectionReach << "\n";
  os << indent << "LambdaS: " << this->LambdaS << "\n";
  os << indent << "MuS: " << this->MuS << "\n";
}
