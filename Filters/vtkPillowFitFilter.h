/**
 * @class vtkPillowFitFilter
 * @brief Common plumbing of the fitting stages (CurveFit, SurfaceFit, TBSFit, SmoothFair).
 *
 * Input: the PillowPartition output (first stage) or the output of the previous stage.
 * Output: a multiblock {"Solids": the 7 control nets, "Partition": the 7 sub-volumes passed
 * on}, with field data on "Solids": Stage, Grid, Degree, Weights and StageSeconds (JSON),
 * FittingErrorRMS / FittingErrorMax (relative to the bbox diagonal), G1KinkMean / G1KinkMax
 * (degrees), BoundaryDistanceMeshToSolid / BoundaryDistanceSolidToMesh (max) /
 * BoundaryDistanceSolidToMeshRMS (the two sides of the outer boundary's distance to the input's,
 * relative to its bbox diagonal; pillow::pillowBoundaryDistance) and BoundaryDistanceSeconds
 * (their cost, summed over the stages), HeldFaces and SurfaceFitSettings (the faces the
 * surfaces stage's validity held and its λs, μs, correction rounds and reach, for TBSFit's
 * SurfaceRefit); "Partition" gets point data BoundaryDistance (outer-face vertices, NaN
 * elsewhere) and FitError (every vertex), both in input units. Errors: vtkErrorMacro and an
 * empty output.
 */
#pragma once

#include "PillowFiltersModule.h"

#include <vtkMultiBlockDataSetAlgorithm.h>

#include <string>

namespace pillow
{
struct PillowFit;
struct PillowFitOptions;
struct PillowPartitionResult;
}

class PILLOWFILTERS_EXPORT vtkPillowFitFilter : public vtkMultiBlockDataSetAlgorithm
{
public:
  vtkTypeMacro(vtkPillowFitFilter, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Validity constraint: 0 = the paper's Propositions 1-3, 1 = certified det J > 0 (default).
  vtkSetClampMacro(Validity, int, 0, 1);
  vtkGetMacro(Validity, int);

  /// GFD iterations per fitting problem.
  vtkSetClampMacro(MaxIterations, int, 1, 100000);
  vtkGetMacro(MaxIterations, int);

  /// Points whose GFD weight τ_i is searched when the whole move is refused: 0 = every point
  /// (the paper's Algorithm 1), 1 = only the points of the violated conditions (default).
  vtkSetClampMacro(WeightSearch, int, 0, 1);
  vtkGetMacro(WeightSearch, int);

  /// The last run's error line ("" after a success), as vtkErrorMacro reported it.
  const char* GetStageError() { return this->StageError.c_str(); }

protected:
  vtkPillowFitFilter(); // the common properties from pillow::PillowFitOptions{}
  ~vtkPillowFitFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Stage name for the log, StageSeconds and errors ("curves", ...).
  virtual const char* GetStageName() = 0;
  /// The stage's weights and options on top of the common ones.
  virtual void ConfigureOptions(pillow::PillowFitOptions& options) = 0;
  /// True for the first stage, which takes the partition and builds the initial solids.
  virtual bool StartsFromPartition() { return false; }
  /// Runs the stage; throws std::exception with a one-line message on failure.
  virtual void RunStage(pillow::PillowFit& fit, const pillow::PillowPartitionResult& partition,
    const pillow::PillowFitOptions& options) = 0;

  int Validity;
  int MaxIterations;
  int WeightSearch;
  std::string StageError;

private:
  vtkPillowFitFilter(const vtkPillowFitFilter&) = delete;
  void operator=(const vtkPillowFitFilter&) = delete;
};
