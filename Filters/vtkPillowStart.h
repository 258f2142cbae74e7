/**
 * @class vtkPillowStart
 * @brief PillowPartition and CurveFit in one: the fitting chain's start, with the partition
 * recipe retrying where the curves stage cannot start on a partition (as `pillow run` does).
 *
 * The curves stage (a vtkCurveFit, CurvesStage: its properties are this filter's in ParaView)
 * runs on each partition the recipe makes; where it fails (no valid initial solids), the
 * recipe's next attempt is tried (pillow::runPartition with a pillow::PartitionAcceptance):
 * the first segmentation where another was chosen, then the corners as labelled.
 * Outputs 0-2: as vtkPillowPartition's, for the partition kept. Output 3: the curves stage's
 * output on it (Solids and Partition, as vtkCurveFit's), empty with FitCurves off.
 * Errors name the part that failed ("partition failed: PillowPartition: ..." or
 * "curves stage failed: curves stage: ..."), one line for all attempts; a partition the curves
 * stage rejected after another segmentation was chosen is a warning (the first is tried next).
 */
#pragma once

#include "vtkPillowPartition.h"

class vtkCurveFit;
class vtkTrivialProducer;

class PILLOWFILTERS_EXPORT vtkPillowStart : public vtkPillowPartition
{
public:
  static vtkPillowStart* New();
  vtkTypeMacro(vtkPillowStart, vtkPillowPartition);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The curves stage run on each partition (ParaView gives it its CurveFit subproxy).
  void SetCurvesStage(vtkCurveFit* curves);
  vtkCurveFit* GetCurvesStage();

  /// Off: the partition only, output 3 empty (no curves stage, so no retry on it).
  vtkSetMacro(FitCurves, bool);
  vtkGetMacro(FitCurves, bool);
  vtkBooleanMacro(FitCurves, bool);

  /// Also the curves stage's settings.
  vtkMTimeType GetMTime() override;

protected:
  vtkPillowStart();
  ~vtkPillowStart() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;

  pillow::PartitionAcceptance GetAcceptance(const pillow::TetBoundary& boundary) override;
  pillow::RunSize GetRunSize() override; // the curves stage's grid and degree, seven solids
  void DisplayNote(const pillow::PartitionNote& note) override;
  std::string FailureText(const std::vector<pillow::PartitionAttemptError>& errors) override;
  void WriteLaterStage(vtkFieldData* stageSeconds, vtkInformationVector* outputVector) override;
  void ClearLaterStage(vtkInformationVector* outputVector) override;

  bool FitCurves = true;

private:
  vtkPillowStart(const vtkPillowStart&) = delete;
  void operator=(const vtkPillowStart&) = delete;

  vtkCurveFit* CurvesStage = nullptr;
  unsigned long CurvesObservers[2] = { 0, 0 }; // its errors kept, its progress forwarded
  vtkTrivialProducer* Candidate = nullptr;     // the partition the curves stage runs on
};
