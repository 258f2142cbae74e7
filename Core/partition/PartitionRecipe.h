// The partition recipe of a tet mesh (paper §5.1 and what the product adds): the boundary
// segmented (or given labels), the cube map, the pillow cut — and its one retry policy. Where an
// attempt fails, or a later stage rejects its partition (PartitionAcceptance), the next is tried:
// the corners relocated first, then as labelled; with each, the segmentation chosen by its
// harmonic map, then the first one where a later stage rejected the chosen one. Every default
// of the recipe is PartitionOptions'.
//
//   PartitionRun run = runPartition(mesh, boundaryOfTetMesh(mesh), nullptr, {});
//   run.partition.blocks, run.chosen.segmentation, run.chosen.param, run.cornersRelocated
#pragma once

#include "mesh/BoundarySurface.h"
#include "mesh/TetMesh.h"
#include "parameterization/VolumeParameterization.h"
#include "partition/PillowPartition.h"
#include "partition/SegmentationChoice.h"
#include "segmentation/CubeSegmentation.h"

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pillow
{

/// Which corners the automatic segmentation keeps (SegmentationOptions::relocateCorners).
enum class CornerRelocation
{
  Never,  // the corners as labelled
  Always, // relocated
  Auto    // relocated, and as labelled where the partition fails with them or a later stage
          // rejects it
};

/// The recipe's settings, each default the product's.
struct PartitionOptions
{
  SegmentationMethod segmentationMethod = SegmentationOptions{}.method;
  /// Beyond the paper: relocated corners rescue layouts whose initial solids cannot be valid (a
  /// corner whose curves leave into one half-plane, two corners close together) and more often
  /// raise the solids' least scaled Jacobian than lower it; some layouts they spoil, so as
  /// labelled is the fallback. The segmentation's own default, SegmentationOptions::
  /// relocateCorners, stays off: on its own, relocating is not the better choice everywhere.
  CornerRelocation relocateCorners = CornerRelocation::Auto;
  /// Beyond the paper: the segmentation chosen among the candidates by its harmonic map
  /// (parameterizeChoosingSegmentation); false: the first, as segmentBoundary gives it.
  bool chooseSegmentation = true;
  SegmentationChoiceOptions choice;
  VolumeParameterizationOptions parameterization;
  CutSnapping snapping = CutSnapping::WhereFolded;
};

/// What the recipe reports as it goes, for its caller to show.
struct PartitionNote
{
  enum Kind
  {
    Parameterization,   // how the cube map was made (another segmentation kept, a fallback)
    Cut,                // how the cut was made (snapped)
    CornersAsLabelled,  // an attempt with relocated corners failed: they are tried as labelled
    FirstSegmentation   // a later stage rejected the chosen segmentation: the first is tried
  };
  Kind kind;
  std::string text; // one line, no caller's prefix
};

struct PartitionRun
{
  ChosenParameterization chosen;      // the segmentation kept, its cube map, the candidates
  PillowPartitionResult partition;
  bool cornersRelocated = false;      // the kept attempt's corners
  bool segmentationChosen = false;    // ... chose among the segmentations (chooseSegmentation)
  std::vector<PartitionNote> notes;   // of every attempt, in order
  std::vector<std::pair<std::string, double>> stageSeconds; // segmentation, parameterization,
                                                            // partition: summed over attempts
};

/// A later stage's check of a partition: `check` throws std::exception with a one-line message
/// to reject it, and the recipe goes on to its next attempt. `what` names what that stage builds
/// from the partition, for the note ("initial solids").
struct PartitionAcceptance
{
  std::string what;
  std::function<void(const PartitionRun&)> check;
};

struct PartitionEvents
{
  /// After each stage of an attempt: its name, seconds since the previous stage ended (or the
  /// recipe began), and the share of the recipe done.
  std::function<void(const std::string& stage, double seconds, double progress)> stage;
  /// Each note as it comes (also in PartitionRun::notes).
  std::function<void(const PartitionNote&)> note;
};

/// One failed attempt: its settings and its error.
struct PartitionAttemptError
{
  bool cornersRelocated = false;
  bool segmentationChosen = false;
  bool rejected = false;   // by the acceptance; else the attempt itself failed
  std::string message;
};

/// Thrown when no attempt is kept; what() is attemptsFailedMessage of the errors' messages.
class PartitionFailure : public std::runtime_error
{
public:
  explicit PartitionFailure(std::vector<PartitionAttemptError> errors);
  const std::vector<PartitionAttemptError>& errors() const { return errors_; }

private:
  std::vector<PartitionAttemptError> errors_;
};

/// The one line for attempts that all failed, from each one's message as its caller words it:
/// the distinct messages, in order of first appearance; the last alone where there is one, else
/// "<last> as labelled (with relocated corners: <first>)".
std::string attemptsFailedMessage(const std::vector<std::string>& messages);

/// mesh: positively oriented tets (prepareTetMesh); boundary = boundaryOfTetMesh(mesh); labels:
/// PatchId per boundary triangle, or nullptr for the automatic segmentation (with given labels
/// there is one attempt: corners and segmentation stand as given). Without acceptance.check the
/// first partition made is kept. Throws PartitionFailure when no attempt is kept.
PartitionRun runPartition(const TetMesh& mesh, const TetBoundary& boundary, const std::vector<int>* labels,
  const PartitionOptions& options, const PartitionEvents& events = {}, const PartitionAcceptance& acceptance = {});

} // namespace pillow
