/**
 * @class vtkPillowPartition
 * @brief The pillow partition of a tet mesh (paper §5.1): cube parameterization of the mesh
 * and its cut into the 7 sub-volumes of the pillowed cube.
 *
 * Input 0: a vtkUnstructuredGrid of tetrahedra (one genus-0 solid). Input 1 (optional): a
 * vtkPolyData with cell data PatchId (0..5: -X +X -Y +Y -Z +Z) on the mesh's boundary
 * triangles (matched by point coordinates); without it the boundary is segmented
 * automatically (Core/CubeSegmentation.h).
 * Output 0: vtkMultiBlockDataSet of 7 vtkUnstructuredGrid blocks "Core", "-X", "+X", "-Y",
 * "+Y", "-Z", "+Z" with point data BlockCoords and CubeCoords (writable as .vtm).
 * Output 1: the parameterized tet mesh (the input plus the midpoints of split edges, see
 * SplitConstrainedEdges) with point data CubeCoords.
 * Output 2: the input's boundary surface with cell data PatchId, to inspect or edit the
 * segmentation and feed it back into input 1.
 * Counts (split edges, inverted tets, folded block tets) and per-stage seconds are field
 * data of output 0 and go to the log. Bad input: one error line, empty outputs.
 *
 * The recipe, its retry and every default are Core's (partition/PartitionRecipe.h,
 * pillow::runPartition, pillow::PartitionOptions); this filter reads, calls it and writes.
 */
#pragma once

#include "PillowFiltersModule.h"

#include <vtkMultiBlockDataSetAlgorithm.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkFieldData;

namespace pillow
{
struct PartitionAcceptance;
struct PartitionAttemptError;
struct PartitionNote;
struct PartitionOptions;
struct PartitionRun;
struct RunSize;
struct TetBoundary;
}

class PILLOWFILTERS_EXPORT vtkPillowPartition : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkPillowPartition* New();
  vtkTypeMacro(vtkPillowPartition, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Automatic segmentation: 0 automatic, 1 normal labels only, 2 cut graph only
  /// (pillow::SegmentationMethod). Ignored when input 1 gives the labels.
  vtkSetClampMacro(SegmentationMethod, int, 0, 2);
  vtkGetMacro(SegmentationMethod, int);

  /// Automatic segmentation: slide corners with a patch angle over 150° or next to another
  /// corner along a curve (pillow::PartitionOptions::relocateCorners): 0 never (the
  /// corners as labelled), 1 always, 2 auto (the default, as `pillow run`: relocated, and as
  /// labelled where the partition fails so). Field data CornersRelocated says which was kept.
  vtkSetClampMacro(RelocateCorners, int, 0, 2);
  vtkGetMacro(RelocateCorners, int);

  /// Automatic segmentation: where the first segmentation's harmonic map crushes over 5% of
  /// the volume, measure every candidate and keep the least crushed
  /// (pillow::parameterizeChoosingSegmentation; default on; off: the first, as before). Field
  /// data SegmentationChosen says whether the partition kept chose so.
  vtkSetMacro(ChooseSegmentation, bool);
  vtkGetMacro(ChooseSegmentation, bool);
  vtkBooleanMacro(ChooseSegmentation, bool);

  /// Split the edges no valid cube map can have (VolumeParameterizationOptions).
  vtkSetMacro(SplitConstrainedEdges, bool);
  vtkGetMacro(SplitConstrainedEdges, bool);
  vtkBooleanMacro(SplitConstrainedEdges, bool);

  /// Untangling may slide boundary vertices within their cube face / along their cube edge
  /// (default on; off: the boundary map of ref. [20] stays fixed).
  vtkSetMacro(SlideBoundary, bool);
  vtkGetMacro(SlideBoundary, bool);
  vtkBooleanMacro(SlideBoundary, bool);

  /// Where local untangling leaves more than a handful of tets inverted, untangle all free
  /// vertices at once (pillow::foldoverFreeMap; default on; off: local untangling and
  /// refinement only).
  vtkSetMacro(GlobalUntangle, bool);
  vtkGetMacro(GlobalUntangle, bool);
  vtkBooleanMacro(GlobalUntangle, bool);

  /// Rounds of splitting the inner edges of tets left inverted, then untangling again.
  vtkSetClampMacro(RefineRounds, int, 0, 50);
  vtkGetMacro(RefineRounds, int);

  /// Rounds of stretch-minimizing reweighting of each patch's mean-value map onto its cube
  /// face (pillow::stretchMinimizingMap; default 10; where it leaves tets inverted the mean-value
  /// map is kept; 0: the mean-value map of ref. [20]).
  vtkSetClampMacro(StretchRounds, int, 0, 100);
  vtkGetMacro(StretchRounds, int);

  /// L-BFGS iterations lowering the untangled map's distortion against the physical tets
  /// (pillow::VolumeParameterizationOptions::distortionIterations; default 300; 0: the
  /// harmonic map of ref. [20] as untangled).
  vtkSetClampMacro(DistortionIterations, int, 0, 100000);
  vtkGetMacro(DistortionIterations, int);

  /// ... only where the harmonic map crushes at least this share of the volume (field data
  /// CrushedShareKept: the boundary map kept, where CrushedShare is the first tried;
  /// pillow::VolumeParameterizationOptions::distortionAbove; default 0.005; 0: every map).
  vtkSetClampMacro(DistortionAbove, double, 0.0, 1.0);
  vtkGetMacro(DistortionAbove, double);

  /// Where untangling and refinement leave tets inverted, all of it again keeping each
  /// untangling's fewest-inverted state and refining on through a round that leaves a few
  /// more (pillow::VolumeParameterizationOptions::persistentRetry; default on).
  vtkSetMacro(PersistentUntangle, bool);
  vtkGetMacro(PersistentUntangle, bool);
  vtkBooleanMacro(PersistentUntangle, bool);

  /// Vertices near a cut plane moved onto it before the cut (pillow::CutSnapping): 0 never
  /// (the paper's cut), 1 where the cut as mapped leaves BlockCoords folded (default), 2 always.
  vtkSetClampMacro(SnapToCutPlanes, int, 0, 2);
  vtkGetMacro(SnapToCutPlanes, int);

  /// Gauss–Seidel sweeps the untangler may spend on the tets the harmonic map inverts.
  vtkSetClampMacro(MaxUntangleSweeps, int, 0, 10000);
  vtkGetMacro(MaxUntangleSweeps, int);

protected:
  vtkPillowPartition(); // every property from pillow::PartitionOptions{}
  ~vtkPillowPartition() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The recipe's options as the properties set them.
  pillow::PartitionOptions GetPartitionOptions() const;
  /// Output 0 for a run: the 7 blocks and the field data of its counts (the stages' seconds
  /// are added by RequestData).
  vtkSmartPointer<vtkMultiBlockDataSet> BlocksOf(
    const pillow::PartitionRun& run, const pillow::TetBoundary& boundary) const;

  /// Hooks of a filter that runs a later stage on each partition (vtkPillowStart): the check
  /// the recipe retries on (none here), how a note is shown, the one error line of failed
  /// attempts (an input error comes as one attempt's), and that stage's outputs.
  virtual pillow::PartitionAcceptance GetAcceptance(const pillow::TetBoundary& boundary);
  // The run this filter starts, for the memory check before its work: the partition only.
  virtual pillow::RunSize GetRunSize();
  virtual void DisplayNote(const pillow::PartitionNote& note);
  virtual std::string FailureText(const std::vector<pillow::PartitionAttemptError>& errors);
  virtual void WriteLaterStage(vtkFieldData* /*stageSeconds*/, vtkInformationVector* /*outputVector*/) {}
  virtual void ClearLaterStage(vtkInformationVector* /*outputVector*/) {}

  int SegmentationMethod;
  int RelocateCorners;
  bool ChooseSegmentation;
  bool SplitConstrainedEdges;
  bool SlideBoundary;
  bool GlobalUntangle;
  int StretchRounds;
  int DistortionIterations;
  double DistortionAbove;
  int RefineRounds;
  int MaxUntangleSweeps;
  bool PersistentUntangle;
  int SnapToCutPlanes;

private:
  vtkPillowPartition(const vtkPillowPartition&) = delete;
  void operator=(const vtkPillowPartition&) = delete;
};
