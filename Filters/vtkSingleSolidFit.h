/**
 * @class vtkSingleSolidFit
 * @brief The comparison method of the paper (its ref. [20]): one trivariate B-spline solid over
 * the whole cube parameterization, fitted to every tet vertex by unconstrained least squares
 * (sparse normal equations), with no pillow partition and no validity constraint.
 *
 * Input: a tet mesh with point data CubeCoords (PillowPartition's second output). Output: a
 * multiblock {"Solids": the one control net} with the field data of the fitting stages.
 */
#pragma once

#include "PillowFiltersModule.h"

#include <vtkMultiBlockDataSetAlgorithm.h>

class PILLOWFILTERS_EXPORT vtkSingleSolidFit : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkSingleSolidFit* New();
  vtkTypeMacro(vtkSingleSolidFit, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The pillow grid M,N,K,L the result is compared with: the solid gets M+2(L-1) × N+2(L-1) ×
  /// K+2(L-1) control points. Zeros: chosen from the mesh size as for the pillow method.
  vtkSetVector4Macro(Grid, int);
  vtkGetVector4Macro(Grid, int);

  vtkSetClampMacro(Degree, int, 1, 5);
  vtkGetMacro(Degree, int);

protected:
  vtkSingleSolidFit(); // grid and degree of pillow::PillowFitOptions{}: compared alike
  ~vtkSingleSolidFit() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Grid[4];
  int Degree;

private:
  vtkSingleSolidFit(const vtkSingleSolidFit&) = delete;
  void operator=(const vtkSingleSolidFit&) = delete;
};
