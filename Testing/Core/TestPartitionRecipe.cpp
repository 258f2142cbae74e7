// The partition recipe and its one retry policy (PartitionRecipe.h): the attempts in order
// (corners relocated, then as labelled; the chosen segmentation, then the first after a later
// stage rejected a chosen one other than it), their notes, and the one line when all fail.
#include "partition/PartitionRecipe.h"
#include "TestBoxMeshes.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace pillow;

namespace
{
struct Shape
{
  TetMesh mesh;
  TetBoundary boundary = boundaryOfTetMesh(mesh);
};

struct Tried
{
  bool relocated, chosen;
  int candidate;
};

// Runs the recipe with an acceptance that rejects every partition, recording each attempt.
std::vector<Tried> rejectAll(const Shape& s, const PartitionOptions& options, std::vector<PartitionNote>& notes,
  std::vector<PartitionAttemptError>& errors)
{
  std::vector<Tried> tried;
  PartitionEvents events;
  events.note = [&](const PartitionNote& n) { notes.push_back(n); };
  const PartitionAcceptance rejecting{ "initial solids", [&](const PartitionRun& run) {
                                        tried.push_back({ run.cornersRelocated, run.segmentationChosen, run.chosen.candidate });
                                        throw std::runtime_error("rejected " + std::to_string(tried.size()));
                                      } };
  try
  {
    runPartition(s.mesh, s.boundary, nullptr, options, events, rejecting);
    ADD_FAILURE() << "every partition was rejected";
  }
  catch (const PartitionFailure& f)
  {
    errors = f.errors();
  }
  return tried;
}

int count(const std::vector<PartitionNote>& notes, PartitionNote::Kind kind)
{
  int n = 0;
  for (const PartitionNote& note : notes)
    n += note.kind == kind;
  return n;
}
} // namespace

TEST(PartitionRecipe, AllFailedIsTheLastDistinctAndTheFirst)
{
  EXPECT_EQ(attemptsFailedMessage({ "a" }), "a");
  EXPECT_EQ(attemptsFailedMessage({ "a", "a" }), "a");
  EXPECT_EQ(attemptsFailedMessage({ "a", "b" }), "b as labelled (with relocated corners: a)");
  // The distinct ones in order of first appearance: the last of them, not the last message.
  EXPECT_EQ(attemptsFailedMessage({ "a", "b", "a" }), "b as labelled (with relocated corners: a)");
  EXPECT_EQ(attemptsFailedMessage({ "a", "b", "c" }), "c as labelled (with relocated corners: a)");
}

TEST(PartitionRecipe, TheFirstPartitionIsKeptWithoutAcceptance)
{
  const Shape w{ test::warpedCubeTetMesh(6) };
  std::vector<std::string> stages;
  PartitionEvents events;
  events.stage = [&](const std::string& name, double seconds, double progress) {
    stages.push_back(name);
    EXPECT_GE(seconds, 0);
    EXPECT_GT(progress, 0);
    EXPECT_LT(progress, 1);
  };
  const PartitionRun run = runPartition(w.mesh, w.boundary, nullptr, {}, events);
  EXPECT_TRUE(run.cornersRelocated); // the default: Auto, relocated first
  EXPECT_TRUE(run.segmentationChosen);
  EXPECT_EQ(run.chosen.param.untangle.invertedAfter, 0);
  EXPECT_EQ(stages, (std::vector<std::string>{ "segmentation", "parameterization", "partition" }));
  ASSERT_EQ(run.stageSeconds.size(), 3u);
  EXPECT_EQ(run.stageSeconds[0].first, "segmentation");
  for (const PillowSubVolume& b : run.partition.blocks)
    EXPECT_GT(b.mesh.tets.rows(), 0);
}

TEST(PartitionRecipe, RejectedTheCornersAsLabelledFollow)
{
  // The warped cube's first segmentation is below the measuring threshold: no other is chosen,
  // so the first segmentation is never tried again; relocated, then as labelled.
  const Shape w{ test::warpedCubeTetMesh(6) };
  std::vector<PartitionNote> notes;
  std::vector<PartitionAttemptError> errors;
  const std::vector<Tried> tried = rejectAll(w, {}, notes, errors);
  ASSERT_EQ(tried.size(), 2u);
  EXPECT_TRUE(tried[0].relocated && tried[0].chosen && tried[0].candidate == 0);
  EXPECT_TRUE(!tried[1].relocated && tried[1].chosen);
  EXPECT_EQ(count(notes, PartitionNote::CornersAsLabelled), 1);
  EXPECT_EQ(count(notes, PartitionNote::FirstSegmentation), 0);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_TRUE(errors[0].rejected && errors[0].cornersRelocated);
  EXPECT_EQ(errors[1].message, "rejected 2");

  PartitionOptions never;
  never.relocateCorners = CornerRelocation::Never;
  never.chooseSegmentation = false;
  notes.clear();
  const std::vector<Tried> once = rejectAll(w, never, notes, errors);
  ASSERT_EQ(once.size(), 1u);
  EXPECT_TRUE(!once[0].relocated && !once[0].chosen);
  EXPECT_TRUE(notes.empty());
}

TEST(PartitionRecipe, ARejectedChosenSegmentationIsFollowedByTheFirst)
{
  // At 0.7 of its share the ellipsoid's first segmentation crushes twice what another does: that
  // one is chosen. Rejected, the first follows with the same corners, before the corners change.
  const Shape e{ test::ellipsoidTetMesh(6) };
  PartitionOptions options;
  options.parameterization.crushedBelow = 0.7;
  std::vector<PartitionNote> notes;
  std::vector<PartitionAttemptError> errors;
  const std::vector<Tried> tried = rejectAll(e, options, notes, errors);
  ASSERT_GE(tried.size(), 2u);
  ASSERT_GT(tried[0].candidate, 0);
  int switched = 0;
  for (size_t i = 0; i + 1 < tried.size(); ++i)
  {
    const Tried &now = tried[i], &next = tried[i + 1];
    if (now.chosen && now.candidate > 0)
    {
      ++switched;
      EXPECT_EQ(next.relocated, now.relocated);
      EXPECT_FALSE(next.chosen);
    }
    else
    {
      EXPECT_TRUE(now.relocated && !next.relocated && next.chosen);
    }
  }
  EXPECT_TRUE(tried.back().relocated == false);
  EXPECT_EQ(count(notes, PartitionNote::FirstSegmentation), switched + (tried.back().candidate > 0));
  EXPECT_EQ(notes.back().text.empty(), false);
  EXPECT_EQ(errors.size(), tried.size());
}

TEST(PartitionRecipe, GivenLabelsAreOneAttemptAsGiven)
{
  const Shape w{ test::warpedCubeTetMesh(6) };
  const std::vector<int> labels = segmentBoundary(w.boundary.surface).patchOfTriangle;
  const PartitionRun run = runPartition(w.mesh, w.boundary, &labels, {});
  EXPECT_FALSE(run.cornersRelocated);
  EXPECT_FALSE(run.segmentationChosen);
  EXPECT_EQ(run.chosen.segmentation.patchOfTriangle, labels);

  std::vector<int> bad = labels;
  bad.assign(bad.size(), 0);
  try
  {
    runPartition(w.mesh, w.boundary, &bad, {});
    ADD_FAILURE() << "one patch is no cube segmentation";
  }
  catch (const PartitionFailure& f)
  {
    ASSERT_EQ(f.errors().size(), 1u);
    EXPECT_FALSE(f.errors()[0].rejected);
    EXPECT_EQ(std::string(f.what()), f.errors()[0].message);
  }
}
