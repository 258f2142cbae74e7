/**
 * @class vtkPillowSolids
 * @brief The whole pillow chain in one filter: a tet mesh in, the smoothed B-spline solids out
 * ("B-spline Solids from Tet Mesh" in ParaView), as `pillow run` fits them.
 *
 * Its stages are the chain's filters themselves, connected inside it: vtkPillowStart (the
 * partition recipe with its retries, Core's runPartition, and the curves), vtkSurfaceFit,
 * vtkTBSFit, vtkSmoothFair. Each keeps its own defaults (Core's options structs), so this filter
 * decides nothing of its own: ParaView sets the stages' properties through its subproxies, and
 * the key ones (grid, degree, ...) are exposed on it. Input 0: the tet mesh; input 1 (optional):
 * the patches, as PillowPartition's. Output: SmoothFair's (Solids and Partition). A stage that
 * fails reports its own error once; the output is then empty.
 */
#pragma once

#include "PillowFiltersModule.h"

#include <vtkMultiBlockDataSetAlgorithm.h>

class vtkPillowStart;
class vtkSmoothFair;
class vtkSurfaceFit;
class vtkTBSFit;
class vtkTrivialProducer;

class PILLOWFILTERS_EXPORT vtkPillowSolids : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkPillowSolids* New();
  vtkTypeMacro(vtkPillowSolids, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The stages (ParaView gives them its subproxies); each made with its defaults otherwise.
  void SetStartStage(vtkPillowStart* stage);
  void SetSurfacesStage(vtkSurfaceFit* stage);
  void SetSolidsStage(vtkTBSFit* stage);
  void SetSmoothStage(vtkSmoothFair* stage);
  vtkPillowStart* GetStartStage() { return this->Start; }

  /// Also the stages' settings.
  vtkMTimeType GetMTime() override;

protected:
  vtkPillowSolids();
  ~vtkPillowSolids() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkPillowSolids(const vtkPillowSolids&) = delete;
  void operator=(const vtkPillowSolids&) = delete;
  template <typename T>
  void SetStage(T*& slot, T* stage);
  void Connect(); // the stages set so far, in the chain's order

  vtkPillowStart* Start = nullptr;
  vtkSurfaceFit* Surfaces = nullptr;
  vtkTBSFit* Solids = nullptr;
  vtkSmoothFair* Smooth = nullptr;
  vtkTrivialProducer* MeshIn = nullptr;    // this filter's inputs, as the first stage's
  vtkTrivialProducer* PatchesIn = nullptr;
};
