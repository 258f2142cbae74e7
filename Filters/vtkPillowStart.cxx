#include "vtkPillowStart.h"

#include "fitting/RunMemory.h"
#include "partition/PartitionRecipe.h"
#include "vtkCurveFit.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkLogger.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkObjectFactory.h>
#include <vtkNew.h>
#include <vtkTrivialProducer.h>

#include <algorithm>
#include <stdexcept>

vtkStandardNewMacro(vtkPillowStart);

namespace
{
// The curves stage's errors are the recipe's to report (one line for all attempts): an observer
// keeps them from the log; vtkPillowFitFilter::GetStageError says what they were.
void keepError(vtkObject*, unsigned long, void*, void*) {}

// Its progress is the last tenth of this filter's.
void forwardProgress(vtkObject*, unsigned long, void* self, void* progress)
{
  static_cast<vtkPillowStart*>(self)->UpdateProgress(0.9 + 0.099 * *static_cast<double*>(progress));
}
} // namespace

vtkPillowStart::vtkPillowStart()
{
  this->SetNumberOfOutputPorts(4);
  this->Candidate = vtkTrivialProducer::New();
  vtkNew<vtkMultiBlockDataSet> none; // the type the curves stage asks for, before any partition
  this->Candidate->SetOutput(none);
  vtkCurveFit* curves = vtkCurveFit::New();
  this->SetCurvesStage(curves);
  curves->Delete();
}

vtkPillowStart::~vtkPillowStart()
{
  this->SetCurvesStage(nullptr);
  this->Candidate->Delete();
}

void vtkPillowStart::SetCurvesStage(vtkCurveFit* curves)
{
  if (curves == this->CurvesStage)
    return;
  if (this->CurvesStage)
  {
    for (unsigned long tag : this->CurvesObservers)
      this->CurvesStage->RemoveObserver(tag);
    this->CurvesStage->UnRegister(this);
  }
  this->CurvesStage = curves;
  if (curves)
  {
    curves->Register(this);
    vtkNew<vtkCallbackCommand> keep, progress;
    keep->SetCallback(keepError);
    progress->SetCallback(forwardProgress);
    progress->SetClientData(this);
    this->CurvesObservers[0] = curves->AddObserver(vtkCommand::ErrorEvent, keep);
    this->CurvesObservers[1] = curves->AddObserver(vtkCommand::ProgressEvent, progress);
    curves->SetInputConnection(this->Candidate->GetOutputPort());
  }
  this->Modified();
}

vtkCurveFit* vtkPillowStart::GetCurvesStage()
{
  return this->CurvesStage;
}

vtkMTimeType vtkPillowStart::GetMTime()
{
  const vtkMTimeType own = this->Superclass::GetMTime();
  return this->CurvesStage ? std::max(own, this->CurvesStage->GetMTime()) : own;
}

int vtkPillowStart::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port < 3)
    return this->Superclass::FillOutputPortInformation(port, info);
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkMultiBlockDataSet");
  return 1;
}

pillow::PartitionAcceptance vtkPillowStart::GetAcceptance(const pillow::TetBoundary& boundary)
{
  if (!this->FitCurves || !this->CurvesStage)
    return {};
  // The curves stage on the partition as output 0 gives it (its counts handed on too).
  return { "initial solids", [this, &boundary](const pillow::PartitionRun& run) {
            this->Candidate->SetOutput(this->BlocksOf(run, boundary));
            this->CurvesStage->Update();
            const std::string error = this->CurvesStage->GetStageError();
            if (!error.empty())
              throw std::runtime_error(error);
            vtkDataObject* solids = this->CurvesStage->GetOutputDataObject(0);
            if (!solids || solids->GetNumberOfElements(vtkDataObject::POINT) == 0)
              throw std::runtime_error("empty output");
          } };
}

pillow::RunSize vtkPillowStart::GetRunSize()
{
  pillow::RunSize size = this->Superclass::GetRunSize();
  if (this->FitCurves && this->CurvesStage)
  {
    const int* grid = this->CurvesStage->GetGrid();
    size.grid = { grid[0], grid[1], grid[2], grid[3] };
    size.degree = this->CurvesStage->GetDegree();
    size.blocks = 7;
  }
  return size;
}

void vtkPillowStart::DisplayNote(const pillow::PartitionNote& note)
{
  // As `pillow run` words them: a chosen segmentation rejected is a warning, the corners'
  // fallback goes to the log only (at trace level: the recipe's routine second try).
  if (note.kind == pillow::PartitionNote::FirstSegmentation)
    vtkWarningMacro(<< note.text);
  else if (note.kind == pillow::PartitionNote::CornersAsLabelled)
    vtkLogF(TRACE, "PillowStart: %s", note.text.c_str());
  else
    this->Superclass::DisplayNote(note);
}

std::string vtkPillowStart::FailureText(const std::vector<pillow::PartitionAttemptError>& errors)
{
  std::vector<std::string> messages;
  for (const pillow::PartitionAttemptError& e : errors)
    messages.push_back(e.rejected ? "curves stage failed: " + e.message : "partition failed: PillowPartition: " + e.message);
  return pillow::attemptsFailedMessage(messages);
}

void vtkPillowStart::WriteLaterStage(vtkFieldData* stageSeconds, vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* out = vtkMultiBlockDataSet::GetData(outputVector, 3);
  if (!this->FitCurves || !this->CurvesStage)
  {
    out->Initialize();
    return;
  }
  out->ShallowCopy(this->CurvesStage->GetOutputDataObject(0));
  // The partition it hands on with output 0's field data, the stages' seconds too.
  if (vtkDataObject* partition = out->GetNumberOfBlocks() > 1 ? out->GetBlock(1) : nullptr)
    for (int a = 0; a < stageSeconds->GetNumberOfArrays(); ++a)
      partition->GetFieldData()->AddArray(stageSeconds->GetAbstractArray(a));
}

void vtkPillowStart::ClearLaterStage(vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet::GetData(outputVector, 3)->Initialize();
}

void vtkPillowStart::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FitCurves: " << this->FitCurves << "\n";
  os << indent << "CurvesStage: " << this->CurvesStage << "\n";
}
