/**
 * @class vtkGismoWriter
 * @brief Writes B-spline solids as G+Smo XML (Core/GismoXml.h) with their topology.
 *
 * Input: control nets (PillowDataConversion.h), one vtkStructuredGrid or the blocks of a
 * composite dataset, depth-first. The interfaces and boundary sides are recomputed from the
 * control nets' corners (pillow::computeTopology), so the file always matches the geometry.
 * The text goes to FileName + ".tmp", which is then renamed: a failed write leaves no file
 * that looks like a result. Errors: one line in the output window, nothing written.
 * Like VTK's vtkXMLWriter it is a plain vtkAlgorithm with Write() (ParaView's writer proxies
 * call Write), which keeps the module free of a VTK::IOCore dependency.
 */
#pragma once

#include "PillowFiltersModule.h"

#include <vtkAlgorithm.h>

class PILLOWFILTERS_EXPORT vtkGismoWriter : public vtkAlgorithm
{
public:
  static vtkGismoWriter* New();
  vtkTypeMacro(vtkGismoWriter, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Updates the input and writes the file; 1 on success, 0 after an error (reported).
  int Write();

  /// The G+Smo XML file to write.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  /// Relative tolerance (times the bounding-box diagonal) for matching patch corners when the
  /// interfaces are computed.
  vtkSetClampMacro(Tolerance, double, 0.0, 1.0);
  vtkGetMacro(Tolerance, double);

protected:
  vtkGismoWriter();
  ~vtkGismoWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Writes the input; false after reporting an error.
  bool WriteData(vtkDataObject* input);

  char* FileName = nullptr;
  double Tolerance = 1e-9;
  bool Succeeded = false;

private:
  vtkGismoWriter(const vtkGismoWriter&) = delete;
  void operator=(const vtkGismoWriter&) = delete;
};
