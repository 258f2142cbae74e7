#include "vtkGismoReader.h"

#include "io/GismoXml.h"
#include "PillowDataConversion.h"
#include "PillowUpstream.h"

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
  pillow::vtk::markEmptyOutputs(this);
  this->SetNumberOfInputPorts(0);
}

vtkGismoReader::~vtkGismoReader()
{
  this->SetFileName(nullptr);
}

namespace
{
// The first element's tag in `head`, past the XML declaration, comments, a doctype and
// processing instructions ("" if there is none).
std::string rootTag(const std::string& head)
{
  size_t at = 0;
  while ((at = head.find('<', at)) != std::string::npos && at + 1 < head.size())
  {
    const char next = head[at + 1];
    if (next != '?' && next != '!')
      return head.substr(at, head.find_first_of(" \t\r\n/>", at + 1) - at);
    const size_t end = head.compare(at, 4, "<!--") == 0 ? head.find("-->", at) : head.find('>', at);
    if (end == std::string::npos)
      return "";
    at = end + 1;
  }
  return "";
}

// Whether some <Geometry ...> tag in `head` has type="TensorBSpline3" (either quote).
bool hasTensorBSpline3(const std::string& head)
{
  for (size_t at = head.find("<Geometry"); at != std::string::npos; at = head.find("<Geometry", at + 1))
  {
    const std::string tag = head.substr(at, head.find('>', at) - at);
    if (tag.find("type=\"TensorBSpline3\"") != std::string::npos ||
      tag.find("type='TensorBSpline3'") != std::string::npos)
      return true;
  }
  return false;
}
}

int vtkGismoReader::CanReadFile(const char* fileName)
{
  if (!fileName)
    return 0;
  std::ifstream in(fileName, std::ios::binary);
  std::string head(65536, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  return rootTag(head) == "<xml" && hasTensorBSpline3(head) ? 1 : 0;
}

int vtkGismoReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  output->Initialize();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("no FileName set");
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
    vtkErrorMacro(<< e.what());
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
