#include "vtkGismoReader.h"

#include "io/GismoXml.h"
#include "PillowDataConversion.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkObjectFactory.h>

#include <fstream>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkGismoReader);

vtkGismoReader::vtkGismoReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkGismoReader::~vtkGismoReader()
{
  this->SetFileName(nullptr);
}

int vtkGismoReader::CanReadFile(const char* fileName)
{
  if (!fileName)
    return 0;
  std::ifstream in(fileName, std::ios::binary);
  std::string head(65536, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  return head.find("<xml") != std::string::npos &&
      head.find("TensorBSpline3") != std::string::npos
    ? 1
    : 0;
}

int vtkGismoReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  output->Initialize();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("GismoReader: no FileName set");
    return 1;
  }
  this->UpdateProgress(0.0);
  pillow::MultiPatch mp;
  try
  {
    mp = pillow::readGismoXml(this->FileName);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("GismoReader: " << e.what());
    return 1;
  }
  this->UpdateProgress(0.8);
  output->ShallowCopy(pillow::vtk::toMultiBlock(mp.patches));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkGismoReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
