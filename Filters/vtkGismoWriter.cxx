#include "vtkGismoWriter.h"

#include "io/GismoXml.h"
#include "PillowDataConversion.h"
#include "PillowUpstream.h"

#include <vtkDataObject.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>

#include <stdexcept>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkGismoWriter);

vtkGismoWriter::vtkGismoWriter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(0);
}

vtkGismoWriter::~vtkGismoWriter()
{
  this->SetFileName(nullptr);
}

int vtkGismoWriter::FillInputPortInformation(int, vtkInformation* info)
{
  // Any data object: fromDataObject names what is missing, clearer than a pipeline type error.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

int vtkGismoWriter::Write()
{
  this->Succeeded = false;
  this->Modified(); // write again even when neither the input nor the file name changed
  this->Update();
  return this->Succeeded ? 1 : 0;
}

vtkTypeBool vtkGismoWriter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    // The stage above failed and said why: nothing written, no second error.
    this->Succeeded = !pillow::vtk::passEmptyInput(this, inputVector, outputVector) &&
      this->WriteData(vtkDataObject::GetData(inputVector[0], 0));
    return 1;
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

bool vtkGismoWriter::WriteData(vtkDataObject* input)
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("no FileName set");
    return false;
  }
  std::vector<pillow::BSplineSolid> patches;
  std::string error;
  if (!input || !pillow::vtk::fromDataObject(input, patches, error))
  {
    vtkErrorMacro(<< this->FileName << ": " << (input ? error : std::string("no input")));
    return false;
  }
  this->UpdateProgress(0.2);
  try
  {
    pillow::writeGismoXml(pillow::computeTopology(std::move(patches), this->Tolerance), this->FileName);
  }
  catch (const std::exception& e)
  {
    // writeGismoXml names the file itself; formatting errors do not.
    const std::string what = e.what();
    vtkErrorMacro(<< (what.rfind(this->FileName, 0) == 0 ? what : this->FileName + (": " + what)));
    return false;
  }
  this->UpdateProgress(1.0);
  return true;
}

void vtkGismoWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
}
