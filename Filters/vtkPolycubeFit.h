/**
 * @class vtkPolycubeFit
 * @brief The whole fitting chain on a pillowed polycube from a polycube labelling of the
 * boundary: the polycube of the labelling, the map of the tet mesh onto it, its blocks, and the
 * curves, faces, solids and smoothing stages on every block (pillow::runPolycubeChain). The
 * seven-block pillow (PillowStart and the stage filters) is its one-cube case.
 *
 * Input 0: a vtkUnstructuredGrid of tetrahedra (one genus-0 solid). Input 1: a vtkPolyData of
 * the mesh's boundary triangles (matched by point coordinates) with cell data PatchId, each
 * triangle's direction 0..5 (-X +X -Y +Y -Z +Z); its charts become the polycube's faces.
 * Output: a vtkMultiBlockDataSet {"Solids": one control net per block, "Partition": the blocks
 * sampled through the map, point data BlockCoords and CubeCoords (the polycube point)}, with
 * the fitting stages' field data on Solids and Layout (JSON: kind, cells, blocks, interfaces).
 * Bad input: one error line naming the cause, empty output.
 */
#pragma once

#include "PillowFiltersModule.h"

#include <vtkMultiBlockDataSetAlgorithm.h>

class PILLOWFILTERS_EXPORT vtkPolycubeFit : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkPolycubeFit* New();
  vtkTypeMacro(vtkPolycubeFit, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Control points per direction class: Grid[0] for the cells' classes, Grid[3] across the
  /// pillow layer (Grid[1], Grid[2] unused); 0: from the mesh's density per block.
  vtkSetVector4Macro(Grid, int);
  vtkGetVector4Macro(Grid, int);

  vtkSetClampMacro(Degree, int, 1, 5);
  vtkGetMacro(Degree, int);

  /// GFD iterations per problem.
  vtkSetClampMacro(MaxIterations, int, 1, 10000);
  vtkGetMacro(MaxIterations, int);

  /// The last stage run (pillow::PolycubeStage): 0 curves, 1 surfaces, 2 solids, 3 smoothing and
  /// the quality pass; one filter per stage shows the chain stage by stage.
  vtkSetClampMacro(Until, int, 0, 3);
  vtkGetMacro(Until, int);

protected:
  vtkPolycubeFit(); // defaults: pillow::PillowFitOptions{}
  ~vtkPolycubeFit() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Grid[4];
  int Degree;
  int MaxIterations;
  int Until;

private:
  vtkPolycubeFit(const vtkPolycubeFit&) = delete;
  void operator=(const vtkPolycubeFit&) = delete;
};
