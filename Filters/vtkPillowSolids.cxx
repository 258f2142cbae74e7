#include "vtkPillowSolids.h"

#include "PillowUpstream.h"
#include "vtkPillowStart.h"
#include "vtkSmoothFair.h"
#include "vtkSurfaceFit.h"
#include "vtkTBSFit.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataSet.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkTrivialProducer.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <utility>

vtkStandardNewMacro(vtkPillowSolids);

namespace
{
template <typename T>
void replace(vtkObject* owner, T*& slot, T* stage)
{
  if (stage == slot)
    return;
  if (slot)
    slot->UnRegister(owner);
  slot = stage;
  if (slot)
    slot->Register(owner);
  owner->Modified();
}

template <typename T>
void makeDefault(vtkPillowSolids* owner, void (vtkPillowSolids::*set)(T*))
{
  T* stage = T::New();
  (owner->*set)(stage);
  stage->Delete();
}

// Each stage's progress as its share of this filter's: the partition and curves take most.
struct ProgressShare
{
  vtkPillowSolids* owner;
  double from, width;
};

void forwardProgress(vtkObject*, unsigned long, void* share, void* progress)
{
  const auto* s = static_cast<ProgressShare*>(share);
  s->owner->UpdateProgress(s->from + s->width * *static_cast<double*>(progress));
}
} // namespace

vtkPillowSolids::vtkPillowSolids()
{
  this->SetNumberOfInputPorts(2);
  this->MeshIn = vtkTrivialProducer::New();
  this->PatchesIn = vtkTrivialProducer::New();
  vtkNew<vtkUnstructuredGrid> none; // the type the first stage asks for, before any mesh
  this->MeshIn->SetOutput(none);
  pillow::vtk::markEmptyOutputs(this);
  makeDefault(this, &vtkPillowSolids::SetStartStage);
  makeDefault(this, &vtkPillowSolids::SetSurfacesStage);
  makeDefault(this, &vtkPillowSolids::SetSolidsStage);
  makeDefault(this, &vtkPillowSolids::SetSmoothStage);
}

vtkPillowSolids::~vtkPillowSolids()
{
  this->SetStartStage(nullptr);
  this->SetSurfacesStage(nullptr);
  this->SetSolidsStage(nullptr);
  this->SetSmoothStage(nullptr);
  this->MeshIn->Delete();
  this->PatchesIn->Delete();
}

// ParaView sets the stages (its subproxies' objects); each one is wired in as it comes.
void vtkPillowSolids::SetStartStage(vtkPillowStart* stage) { this->SetStage(this->Start, stage); }
void vtkPillowSolids::SetSurfacesStage(vtkSurfaceFit* stage) { this->SetStage(this->Surfaces, stage); }
void vtkPillowSolids::SetSolidsStage(vtkTBSFit* stage) { this->SetStage(this->Solids, stage); }
void vtkPillowSolids::SetSmoothStage(vtkSmoothFair* stage) { this->SetStage(this->Smooth, stage); }

template <typename T>
void vtkPillowSolids::SetStage(T*& slot, T* stage)
{
  replace(this, slot, stage);
  this->Connect();
}

void vtkPillowSolids::Connect()
{
  // Connected as soon as they are set: ParaView asks its subproxies for their information
  // before this filter runs, and a stage with no input reports an error.
  if (this->Start)
  {
    this->Start->SetInputConnection(0, this->MeshIn->GetOutputPort());
    this->Start->FitCurvesOn();
  }
  if (this->Surfaces && this->Start)
    this->Surfaces->SetInputConnection(this->Start->GetOutputPort(3));
  if (this->Solids && this->Surfaces)
    this->Solids->SetInputConnection(this->Surfaces->GetOutputPort());
  if (this->Smooth && this->Solids)
    this->Smooth->SetInputConnection(this->Solids->GetOutputPort());
}

vtkMTimeType vtkPillowSolids::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (vtkAlgorithm* stage : std::array<vtkAlgorithm*, 4>{ this->Start, this->Surfaces, this->Solids, this->Smooth })
    if (stage)
      t = std::max(t, stage->GetMTime());
  return t;
}

int vtkPillowSolids::FillInputPortInformation(int port, vtkInformation* info)
{
  // As PillowPartition's inputs: the tet mesh, and the optional patches.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkDataSet" : "vtkPolyData");
  if (port == 1)
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkPillowSolids::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (pillow::vtk::passEmptyInput(this, inputVector, outputVector))
    return 1; // the stage above failed and said why
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  output->Initialize();
  if (!this->Start || !this->Surfaces || !this->Solids || !this->Smooth)
  {
    vtkErrorMacro("a stage of the chain is missing");
    return 1;
  }
  // The same producers every run, so a stage runs again only where its input or its settings
  // changed.
  this->MeshIn->SetOutput(vtkDataSet::GetData(inputVector[0], 0));
  vtkPolyData* labels = inputVector[1]->GetNumberOfInformationObjects() ? vtkPolyData::GetData(inputVector[1], 0) : nullptr;
  if (labels)
    this->PatchesIn->SetOutput(labels);
  this->Start->SetInputConnection(1, labels ? this->PatchesIn->GetOutputPort() : nullptr);

  std::array<std::pair<vtkAlgorithm*, ProgressShare>, 4> shares = { {
    { this->Start, { this, 0.0, 0.4 } }, { this->Surfaces, { this, 0.4, 0.15 } },
    { this->Solids, { this, 0.55, 0.15 } }, { this->Smooth, { this, 0.7, 0.3 } } } };
  std::array<unsigned long, 4> tags{};
  for (size_t s = 0; s < shares.size(); ++s)
  {
    vtkNew<vtkCallbackCommand> forward;
    forward->SetCallback(forwardProgress);
    forward->SetClientData(&shares[s].second);
    tags[s] = shares[s].first->AddObserver(vtkCommand::ProgressEvent, forward);
  }
  this->Smooth->Update();
  for (size_t s = 0; s < shares.size(); ++s)
    shares[s].first->RemoveObserver(tags[s]);
  // Each stage reported its own failure, and the ones after it passed it on silently.
  output->ShallowCopy(this->Smooth->GetOutputDataObject(0));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPillowSolids::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StartStage: " << this->Start << "\n";
  os << indent << "SurfacesStage: " << this->Surfaces << "\n";
  os << indent << "SolidsStage: " << this->Solids << "\n";
  os << indent << "SmoothStage: " << this->Smooth << "\n";
}
