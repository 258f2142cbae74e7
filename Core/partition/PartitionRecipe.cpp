#include "partition/PartitionRecipe.h"

#include "segmentation/SegmentationFromLabels.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace pillow
{

namespace
{
std::vector<std::string> messagesOf(const std::vector<PartitionAttemptError>& errors)
{
  std::vector<std::string> out;
  for (const PartitionAttemptError& e : errors)
    out.push_back(e.message);
  return out;
}

std::string percent(double share)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.1f%%", 100 * share);
  return text;
}

// One attempt's segmentation, cube map and cut: the stages' seconds and the notes go to the
// recipe's accounts as they come.
class Attempt
{
public:
  using Stage = std::function<void(const char*, double)>;
  using Note = std::function<void(PartitionNote::Kind, const std::string&)>;

  Attempt(const TetMesh& mesh, const TetBoundary& boundary, const std::vector<int>* labels,
    const PartitionOptions& options, Stage stage, Note note)
    : mesh_(mesh), boundary_(boundary), labels_(labels), options_(options), stage_(std::move(stage)),
      note_(std::move(note))
  {
  }

  PartitionRun operator()(bool relocate, bool choose) const
  {
    SegmentationOptions segmentation;
    segmentation.method = options_.segmentationMethod;
    segmentation.relocateCorners = relocate;
    const CubeSegmentation first = labels_ ? segmentationFromLabels(boundary_.surface, *labels_)
                                           : segmentBoundary(boundary_.surface, segmentation);
    stage_("segmentation", 0.2);

    SegmentationChoiceOptions choice = options_.choice;
    if (!choose)
      choice.measureAbove = HUGE_VAL; // the first, or the labels, stand as given
    PartitionRun run;
    run.cornersRelocated = relocate;
    run.segmentationChosen = choose;
    run.chosen = parameterizeChoosingSegmentation(mesh_, boundary_, first, segmentation, options_.parameterization, choice);
    const ChosenParameterization& chosen = run.chosen;
    const VolumeParameterization& param = chosen.param;
    if (chosen.candidate > 0)
      note_(PartitionNote::Parameterization, "the first segmentation's harmonic map crushes " +
        percent(chosen.crushedFirst) + " of the volume; kept candidate " + std::to_string(chosen.candidate + 1) +
        " of " + std::to_string(chosen.candidates) + " (" + chosen.segmentation.method + "), which crushes " +
        percent(param.crushedShare));
    if (param.meanValueFallback)
      note_(PartitionNote::Parameterization, "the stretch-minimized boundary map left tets inverted; kept the mean-value map");
    if (param.persistentRetry)
      note_(PartitionNote::Parameterization,
        "untangling left tets inverted; untangled again keeping each run's fewest inverted, and refining on");
    if (param.untangle.invertedAfter > 0)
      throw std::runtime_error("volume parameterization: " + std::to_string(param.untangle.invertedAfter) +
        " tets stay inverted after untangling and " + std::to_string(param.refinedEdges) + " edge splits (" +
        std::to_string(param.untangle.frozenInverted) + " of them with no vertex free to move)");
    stage_("parameterization", 0.6);

    run.partition = partitionPillow(param.mesh, param.cubeCoords, options_.snapping);
    stage_("partition", 0.9);
    if (run.partition.snappedCut)
      note_(PartitionNote::Cut, options_.snapping == CutSnapping::Always
          ? "cut with the vertices near the cut planes snapped onto them"
          : "the cut left BlockCoords folded; cut again with the vertices near the cut planes snapped onto them");
    return run;
  }

private:
  const TetMesh& mesh_;
  const TetBoundary& boundary_;
  const std::vector<int>* labels_;
  const PartitionOptions& options_;
  Stage stage_;
  Note note_;
};
} // namespace

PartitionFailure::PartitionFailure(std::vector<PartitionAttemptError> errors)
  : std::runtime_error(attemptsFailedMessage(messagesOf(errors))), errors_(std::move(errors))
{
}

std::string attemptsFailedMessage(const std::vector<std::string>& messages)
{
  std::vector<std::string> distinct;
  for (const std::string& m : messages)
    if (std::find(distinct.begin(), distinct.end(), m) == distinct.end())
      distinct.push_back(m);
  if (distinct.empty())
    return "no partition attempt";
  if (distinct.size() == 1)
    return distinct.back();
  return distinct.back() + " as labelled (with relocated corners: " + distinct.front() + ")";
}

PartitionRun runPartition(const TetMesh& mesh, const TetBoundary& boundary, const std::vector<int>* labels,
  const PartitionOptions& options, const PartitionEvents& events, const PartitionAcceptance& acceptance)
{
  using Clock = std::chrono::steady_clock;
  auto start = Clock::now();
  std::vector<std::pair<std::string, double>> seconds;
  std::vector<PartitionNote> notes;
  auto stage = [&](const char* name, double progress) {
    const auto now = Clock::now();
    const double s = std::chrono::duration<double>(now - start).count();
    start = now;
    auto same = std::find_if(seconds.begin(), seconds.end(), [&](const auto& st) { return st.first == name; });
    if (same != seconds.end())
      same->second += s;
    else
      seconds.emplace_back(name, s);
    if (events.stage)
      events.stage(name, s, progress);
  };
  auto note = [&](PartitionNote::Kind kind, const std::string& text) {
    notes.push_back({ kind, text });
    if (events.note)
      events.note(notes.back());
  };
  const Attempt attempt(mesh, boundary, labels, options, stage, note);

  // The attempts in order: the corners (relocated first), and with each the segmentation chosen
  // by its harmonic map, then the first; the first only after a later stage rejected a chosen
  // one other than it (else it is the same partition again).
  std::vector<bool> relocations{ false };
  if (!labels && options.relocateCorners == CornerRelocation::Auto)
    relocations = { true, false };
  else if (!labels && options.relocateCorners == CornerRelocation::Always)
    relocations = { true };
  const std::vector<bool> choices = options.chooseSegmentation && !labels ? std::vector<bool>{ true, false }
                                                                          : std::vector<bool>{ false };
  std::vector<PartitionAttemptError> errors;
  bool switched = false; // the last attempt kept another segmentation than the first
  for (size_t r = 0; r < relocations.size(); ++r)
    for (size_t c = 0; c < choices.size(); ++c)
    {
      const bool relocate = relocations[r], choose = choices[c];
      if (!choose && choices.size() == 2 && !switched)
        continue;
      switched = false;
      PartitionAttemptError error{ relocate, choose, false, {} };
      try
      {
        PartitionRun run = attempt(relocate, choose);
        switched = run.chosen.candidate > 0;
        error.rejected = true;
        if (acceptance.check)
          acceptance.check(run);
        run.notes = std::move(notes);
        run.stageSeconds = std::move(seconds);
        return run;
      }
      catch (const std::exception& e)
      {
        error.message = e.what();
      }
      errors.push_back(error);
      const bool sameCorners = choose && choices.size() == 2 && switched;
      if (sameCorners)
        note(PartitionNote::FirstSegmentation, "the chosen segmentation's " + acceptance.what + " failed; trying the first one");
      else if (relocate && r + 1 < relocations.size())
        note(PartitionNote::CornersAsLabelled, "with the corners relocated, " + error.message + "; trying them as labelled");
    }
  throw PartitionFailure(std::move(errors));
}

} // namespace pillow
