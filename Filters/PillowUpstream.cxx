#include "PillowUpstream.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkTable.h>

namespace pillow
{
namespace vtk
{
namespace
{
constexpr const char* kMark = "PillowEmpty";

bool empty(vtkDataObject* d)
{
  if (auto* ds = vtkDataSet::SafeDownCast(d))
    return ds->GetNumberOfPoints() == 0 && ds->GetNumberOfCells() == 0;
  if (auto* cd = vtkCompositeDataSet::SafeDownCast(d))
    return cd->GetNumberOfPoints() == 0 && cd->GetNumberOfCells() == 0;
  if (auto* t = vtkTable::SafeDownCast(d))
    return t->GetNumberOfRows() == 0;
  return false;
}

void markOutputs(vtkObject* caller, unsigned long, void*, void*)
{
  auto* filter = vtkAlgorithm::SafeDownCast(caller);
  for (int port = 0; filter && port < filter->GetNumberOfOutputPorts(); ++port)
  {
    vtkDataObject* out = filter->GetOutputDataObject(port);
    if (out && empty(out) && !out->GetFieldData()->GetAbstractArray(kMark))
    {
      vtkNew<vtkIntArray> mark;
      mark->SetName(kMark);
      mark->InsertNextValue(1);
      out->GetFieldData()->AddArray(mark);
    }
  }
}
} // namespace

void markEmptyOutputs(vtkAlgorithm* filter)
{
  vtkNew<vtkCallbackCommand> mark;
  mark->SetCallback(markOutputs);
  filter->AddObserver(vtkCommand::EndEvent, mark);
}

bool passEmptyInput(vtkAlgorithm* filter, vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  bool failed = false;
  for (int port = 0; port < filter->GetNumberOfInputPorts() && !failed; ++port)
    for (int c = 0; c < inputVector[port]->GetNumberOfInformationObjects() && !failed; ++c)
    {
      vtkDataObject* in = vtkDataObject::GetData(inputVector[port], c);
      failed = in && empty(in) && in->GetFieldData() && in->GetFieldData()->GetAbstractArray(kMark);
    }
  if (!failed)
    return false;
  for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
    if (vtkDataObject* out = vtkDataObject::GetData(outputVector, port))
      out->Initialize();
  return true;
}

} // namespace vtk
} // namespace pillow
