#include "vtkCurveFit.h"

#include "fitting/PillowFitting.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkCurveFit);

vtkCurveFit::vtkCurveFit()
{
  const pillow::PillowFitOptions o;
  for (int d = 0; d < 4; ++d)
    this->Grid[d] = o.grid[d];
  this->Degree = o.degree;
  this->KnotUniformShare = o.knotUniformShare;
  this->LambdaC = o.weights.lambdaC;
  this->ParameterCorrection = o.parameterCorrection;
  this->CorrectionReach = o.correctionReach;
}

void vtkCurveFit::ConfigureOptions(pillow::PillowFitOptions& options)
{
  options.parameterCorrection = this->ParameterCorrection;
  options.correctionReach = this->CorrectionReach;
  options.weights.lambdaC = this->LambdaC;
  options.degree = this->Degree;
  options.knotUniformShare = this->KnotUniformShare;
  for (int d = 0; d < 4; ++d)
    options.grid[d] = this->Grid[d];
}

void vtkCurveFit::RunStage(pillow::PillowFit& fit, const pillow::PillowPartitionResult& partition,
  const pillow::PillowFitOptions& options)
{
  pillow::pillowFitCurves(fit, partition, options);
}

void vtkCurveFit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ParameterCorrection: " << this->ParameterCorrection << "\n";
  os << indent << "CorrectionReach: " << this->CorrectionReach << "\n";
  os << indent << "LambdaC: " << this->LambdaC << "\n";
  os << indent << "Grid: " << this->Grid[0] << "," << this->Grid[1] << "," << this->Grid[2] << ","
     << this->Grid[3] << "\n";
  os << indent << "Degree: " << this->Degree << "\n";
  os << indent << "KnotUniformShare: " << this->KnotUniformShare << "\n";
}
