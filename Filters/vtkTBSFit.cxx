#include "vtkTBSFit.h"

#include "fitting/PillowFitting.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkTBSFit);

vtkTBSFit::vtkTBSFit()
{
  const pillow::PillowFitOptions o;
  this->LambdaH = o.weights.lambdaH;
  this->MuH = o.weights.muH;
  this->SurfaceRefit = o.surfaceRefit;
}

void vtkTBSFit::ConfigureOptions(pillow::PillowFitOptions& options)
{
  options.weights.lambdaH = this->LambdaH;
  options.weights.muH = this->MuH;
  options.surfaceRefit = this->SurfaceRefit;
}

void vtkTBSFit::RunStage(pillow::PillowFit& fit, const pillow::PillowPartitionResult& partition,
  const pillow::PillowFitOptions& options)
{
  pillow::pillowFitSolids(fit, partition, options);
}

void vtkTBSFit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LambdaH: " << this->LambdaH << "\n";
  os << indent << "MuH: " << this->MuH << "\n";
  os << indent << "SurfaceRefit: " << this->SurfaceRefit << "\n";
}
