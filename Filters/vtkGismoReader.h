/**
 * @class vtkGismoReader
 * @brief Reads multi-patch B-spline solids from G+Smo XML (Core/GismoXml.h).
 *
 * Output: a vtkMultiBlockDataSet with one control net per patch (vtkStructuredGrid with field
 * data Degrees, KnotsU/V/W, PatchId; see PillowDataConversion.h), blocks in the order of the
 * file's <MultiPatch> <patches>. A bad file gives one error line naming the file and the
 * problem (with its line number) and an empty output.
 */
#pragma once

#include "PillowFiltersModule.h"

#include <vtkMultiBlockDataSetAlgorithm.h>

class PILLOWFILTERS_EXPORT vtkGismoReader : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkGismoReader* New();
  vtkTypeMacro(vtkGismoReader, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The G+Smo XML file to read.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  /// 1 when the file starts like G+Smo XML holding a TensorBSpline3: its root element is
  /// <xml> and a <Geometry type="TensorBSpline3"> is in its first 64 kB (a cheap test for
  /// ParaView's choice among the readers of ".xml"); the full check happens on reading.
  static int CanReadFile(const char* fileName);

protected:
  vtkGismoReader();
  ~vtkGismoReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkGismoReader(const vtkGismoReader&) = delete;
  void operator=(const vtkGismoReader&) = delete;
};
