// vtkScaledJacobian: the quality of B-spline solids (paper §3.1 Definition 1(3) validity,
// §6 Tables 1–2 statistics) as a VTK filter.
//  input  : B-spline solids, a vtkMultiBlockDataSet of control nets or one control net
//           (see PillowDataConversion.h).
//  output 0: the solids as exact Bézier hexahedra sharing their nodes (mergeSharedNodes) with
//           cell data HigherOrderDegrees, PatchId, MinScaledJacobian and Certified (per
//           element), point data ScaledJacobian at every Bézier node (the least of the cells
//           meeting there) and the statistics as field data.
//  output 1: a one-row vtkTable of the statistics (pillow::assessQuality, Core/Quality.h).
//  output 2: the knot lines (element edges) of the solids as vtkPolyData polylines, exact at
//           KnotLinePoints points per element edge (Core/KnotLines.h, toKnotLines).
//  output 3: the outer boundary of output 0 tessellated SurfaceSubdivision times per face, with
//           its point data ScaledJacobian: what ParaView shows by default, the curved solids
//           (output 0's display is flat until its Nonlinear Subdivision Level is raised).
#ifndef vtkScaledJacobian_h
#define vtkScaledJacobian_h

#include "PillowFiltersModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

class PILLOWFILTERS_EXPORT vtkScaledJacobian : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkScaledJacobian* New();
  vtkTypeMacro(vtkScaledJacobian, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// De Casteljau subdivision depth per Bézier element when proving det J > 0 (0..12; an
  /// out-of-range value is reported by RequestData, not clamped).
  vtkSetMacro(MaxSubdivision, int);
  vtkGetMacro(MaxSubdivision, int);

  /// Gauss–Legendre points per direction per element for volume and average SJ (1..10).
  vtkSetMacro(GaussPoints, int);
  vtkGetMacro(GaussPoints, int);

  /// Subdivisions of each outer Bézier face in output 3 (0..6; 0: flat quads).
  vtkSetMacro(SurfaceSubdivision, int);
  vtkGetMacro(SurfaceSubdivision, int);

  /// Points per element edge of the knot lines, output 2 (2..64).
  vtkSetMacro(KnotLinePoints, int);
  vtkGetMacro(KnotLinePoints, int);

protected:
  vtkScaledJacobian();
  ~vtkScaledJacobian() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int MaxSubdivision;     // pillow::QualityOptions{}
  int GaussPoints;        // pillow::QualityOptions{}
  int KnotLinePoints = 16; // this filter's own: output 2 only
  int SurfaceSubdivision = 3; // this filter's own: output 3 only (as run's picture draws them)

private:
  vtkScaledJacobian(const vtkScaledJacobian&) = delete;
  void operator=(const vtkScaledJacobian&) = delete;
};

#endif
