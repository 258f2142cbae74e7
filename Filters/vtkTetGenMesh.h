/**
 * @class vtkTetGenMesh
 * @brief Tetrahedralizes a closed triangle surface with TetGen after repairing and
 * validating it; validates and normalizes an input that already is a tet mesh.
 *
 * Input: vtkPolyData (polygons) or vtkUnstructuredGrid (tetrahedra). Output: a
 * vtkUnstructuredGrid of positively oriented tets. A surface is repaired (Repair on: merged
 * duplicated vertices, dropped degenerate/duplicated triangles, consistent outward
 * orientation, a surface full of needle triangles relaxed tangentially on itself,
 * self-intersections smoothed away locally; Core/SurfaceRepair.h) and must be
 * closed, manifold, one component and genus 0; TetGen then meshes it keeping the surface
 * as the boundary (no Steiner points on it). A tet mesh is checked (Core/MeshValidation.h),
 * flipped when all its tets are negative, and stripped of unused points (point data kept).
 * What was repaired goes to the output window as text and to the output's field data
 * "InputNotes"; a bad input gives one error line and an empty output.
 *
 * Optional input 1 (Patches): the input surface's triangles (same points) with cell data
 * PatchId. Output 1 (Boundary), for a surface input: the surface meshed, which is the mesh's
 * boundary, with the Patches' PatchId carried through the repairs, so that it matches the
 * mesh for PillowPartition's Patches input where repairs or relaxation moved vertices.
 */
#pragma once

#include "PillowFiltersModule.h"

#include <vtkUnstructuredGridAlgorithm.h>

class PILLOWFILTERS_EXPORT vtkTetGenMesh : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkTetGenMesh* New();
  vtkTypeMacro(vtkTetGenMesh, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// TetGen's bound on circumradius / shortest edge (switch -q); 0 disables refinement.
  /// Values in (0, 1) are refused when meshing: TetGen need not terminate below 1.
  vtkSetClampMacro(MaxRadiusEdgeRatio, double, 0.0, 10.0);
  vtkGetMacro(MaxRadiusEdgeRatio, double);

  /// TetGen's lower bound on dihedral angles in degrees (-q ratio/angle); 0: TetGen's default.
  /// At most 18: larger bounds can keep TetGen refining forever.
  vtkSetClampMacro(MinDihedralAngle, double, 0.0, 18.0);
  vtkGetMacro(MinDihedralAngle, double);

  /// Upper bound on tet volume (-a); 0 picks one from the surface (PillowTetGen.h).
  vtkSetClampMacro(MaxVolume, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaxVolume, double);

  /// With Repair: edges shorter than this share of the mean edge length are collapsed before
  /// meshing (near-degenerate needles mesh into tets too thin for any cube map); 0 (the
  /// default) keeps them.
  vtkSetClampMacro(ShortEdgeShare, double, 0.0, 0.5);
  vtkGetMacro(ShortEdgeShare, double);

  /// With Repair: tangential relaxation of the surface on itself before meshing
  /// (pillow::relaxTangentially): 0 never, 1 where over 1% of the triangles are needles
  /// (shape below 0.05, as marching cubes leaves them; default), 2 always.
  vtkSetClampMacro(SurfaceRelaxation, int, 0, 2);
  vtkGetMacro(SurfaceRelaxation, int);

  /// Repair the surface before meshing (on) or only validate it (off).
  vtkSetMacro(Repair, bool);
  vtkGetMacro(Repair, bool);
  vtkBooleanMacro(Repair, bool);

protected:
  vtkTetGenMesh();
  ~vtkTetGenMesh() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MaxRadiusEdgeRatio; // pillow::TetGenOptions{} (PillowTetGen.h)
  double MinDihedralAngle;
  double MaxVolume;
  double ShortEdgeShare;     // pillow::SurfaceRepairOptions{}
  int SurfaceRelaxation;
  bool Repair;

private:
  vtkTetGenMesh(const vtkTetGenMesh&) = delete;
  void operator=(const vtkTetGenMesh&) = delete;
};
