// The test scorer of change detection (tests/support/ChangeScorer.h) on hand-made cases whose
// answers are known, and its filter on the simulator's presets.
#include <gtest/gtest.h>

#include "core/change/ChangesFile.h"
#include "core/sim/Presets.h"
#include "core/sim/ShaftModel.h"
#include "support/ChangeScorer.h"
#include "support/TestSupport.h"

namespace sw::test {
namespace {

// A truth change whose box in the reference world is axis-aligned at `center`.
sim::TruthChange truthAt(const std::string& kind, const Eigen::Vector3d& center,
                         const Eigen::Vector3d& extent = {0.1, 1.0, 1.0},
                         double max_displacement_m = 0.1) {
  sim::TruthChange t;
  t.kind = kind;
  t.type = kind == "gain" ? "bulge" : "spall";
  t.ref_box.center = center;
  t.ref_box.extent = extent;
  // The true world is elsewhere: the scorer must use ref_box.
  t.box.center = center + Eigen::Vector3d(5, 5, 0);
  t.box.extent = extent;
  t.max_displacement_m = max_displacement_m;
  return t;
}

DetectedChange detectionAt(int id, ChangeKind kind, const Eigen::Vector3d& center,
                           double max_displacement_m = 0.1,
                           const Eigen::Vector3d& extent = Eigen::Vector3d::Zero()) {
  DetectedChange d;
  d.id = id;
  d.kind = kind;
  d.box.center = center;
  d.box.extent = extent;
  d.max_displacement_m = max_displacement_m;
  d.score = 0.5;
  return d;
}

constexpr ChangeKind kGain = ChangeKind::Gain, kLoss = ChangeKind::Loss;

TEST(ChangeScorer, PerfectSetScoresOneWithItsErrors) {
  const std::vector<sim::TruthChange> truth = {truthAt("gain", {0, 0, -10}),
                                               truthAt("loss", {0, 0, -20}, {0.1, 1, 1}, 0.05),
                                               truthAt("gain", {0, 0, -30}, {0.1, 1, 1}, 0.2)};
  const std::vector<DetectedChange> det = {detectionAt(1, kGain, {0.01, 0, -10}, 0.1),
                                           detectionAt(2, kLoss, {0, 0.02, -20}, 0.053),
                                           detectionAt(3, kGain, {0, 0, -30.05}, 0.19)};
  const ScoreReport r = scoreChanges(det, truth, issueFilter());
  EXPECT_EQ(r.tp, 3u);
  EXPECT_EQ(r.fp, 0u);
  EXPECT_EQ(r.fn, 0u);
  EXPECT_EQ(r.precision, 1);
  EXPECT_EQ(r.recall, 1);
  EXPECT_EQ(r.f1, 1);
  EXPECT_EQ(r.kind_correct, 3u);
  EXPECT_EQ(r.kind_accuracy, 1);
  EXPECT_NEAR(r.median_center_error_m, 0.02, 1e-12);
  EXPECT_NEAR(r.max_center_error_m, 0.05, 1e-12);
  EXPECT_NEAR(r.median_displacement_error_m, 0.003, 1e-12);
  EXPECT_NEAR(r.max_displacement_error_m, 0.01, 1e-12);
  ASSERT_EQ(r.matches.size(), 3u);
  for (const MatchedPair& m : r.matches)
    EXPECT_EQ(m.detection, m.truth);
  EXPECT_TRUE(r.unmatched_detections.empty());
  EXPECT_TRUE(r.missed_truth.empty());
}

TEST(ChangeScorer, MissedChangeIsAFalseNegative) {
  const ScoreReport r =
      scoreChanges({detectionAt(1, kGain, {0, 0, -10})},
                   {truthAt("gain", {0, 0, -10}), truthAt("loss", {0, 0, -20})}, issueFilter());
  EXPECT_EQ(r.tp, 1u);
  EXPECT_EQ(r.fp, 0u);
  EXPECT_EQ(r.fn, 1u);
  EXPECT_EQ(r.precision, 1);
  EXPECT_EQ(r.recall, 0.5);
  EXPECT_NEAR(r.f1, 2.0 / 3, 1e-12);
  EXPECT_EQ(r.missed_truth, std::vector<std::size_t>{1});
}

TEST(ChangeScorer, FalseChangeIsAFalsePositive) {
  const ScoreReport r =
      scoreChanges({detectionAt(1, kGain, {0, 0, -10}), detectionAt(2, kLoss, {0, 0, -12})},
                   {truthAt("gain", {0, 0, -10})}, issueFilter());
  EXPECT_EQ(r.tp, 1u);
  EXPECT_EQ(r.fp, 1u);
  EXPECT_EQ(r.fn, 0u);
  EXPECT_EQ(r.precision, 0.5);
  EXPECT_EQ(r.recall, 1);
  EXPECT_EQ(r.unmatched_detections, std::vector<std::size_t>{1});
}

TEST(ChangeScorer, TwoDetectionsInOneTruthBoxAreOneMatchAndOneFalsePositive) {
  // Both centres lie in the box; the nearer one (index 1) takes it.
  const ScoreReport r =
      scoreChanges({detectionAt(1, kGain, {0, 0.3, -10}), detectionAt(2, kGain, {0, -0.1, -10})},
                   {truthAt("gain", {0, 0, -10})}, issueFilter());
  EXPECT_EQ(r.tp, 1u);
  EXPECT_EQ(r.fp, 1u);
  ASSERT_EQ(r.matches.size(), 1u);
  EXPECT_EQ(r.matches[0].detection, 1u);
  EXPECT_NEAR(r.matches[0].center_error_m, 0.1, 1e-12);
  EXPECT_EQ(r.unmatched_detections, std::vector<std::size_t>{0});
}

TEST(ChangeScorer, OneDetectionBetweenTwoTruthChangesTakesTheNearer) {
  // The detection lies in both inflated boxes: it matches the nearer truth, the other is missed.
  const ScoreReport r =
      scoreChanges({detectionAt(1, kLoss, {0, 0, -10.6})},
                   {truthAt("loss", {0, 0, -10}), truthAt("loss", {0, 0, -11})}, issueFilter());
  ASSERT_EQ(r.matches.size(), 1u);
  EXPECT_EQ(r.matches[0].truth, 1u);
  EXPECT_EQ(r.missed_truth, std::vector<std::size_t>{0});
}

TEST(ChangeScorer, WrongKindStillMatchesButCountsAgainstKindAccuracy) {
  const ScoreReport r =
      scoreChanges({detectionAt(1, kLoss, {0, 0, -10}), detectionAt(2, kLoss, {0, 0, -20})},
                   {truthAt("gain", {0, 0, -10}), truthAt("loss", {0, 0, -20})}, issueFilter());
  EXPECT_EQ(r.tp, 2u);
  EXPECT_EQ(r.kind_correct, 1u);
  EXPECT_EQ(r.kind_accuracy, 0.5);
  EXPECT_FALSE(r.matches[0].kind_correct);
  EXPECT_TRUE(r.matches[1].kind_correct);
}

TEST(ChangeScorer, CentreInTheTruthBoxInflatedByAQuarterMetreMatches) {
  // Half extent 0.5 + 0.25: the boundary at 0.75 is inside, anything beyond is not.
  const std::vector<sim::TruthChange> truth = {truthAt("gain", {0, 0, 0}, {1, 1, 1})};
  EXPECT_EQ(scoreChanges({detectionAt(1, kGain, {0.75, 0, 0})}, truth).tp, 1u);
  EXPECT_EQ(scoreChanges({detectionAt(1, kGain, {0, -0.75, 0.75})}, truth).tp, 1u);
  const ScoreReport out = scoreChanges({detectionAt(1, kGain, {0.7500001, 0, 0})}, truth);
  EXPECT_EQ(out.tp, 0u);
  EXPECT_EQ(out.fp, 1u);
  EXPECT_EQ(out.fn, 1u);
  // The margin is a parameter.
  EXPECT_EQ(scoreChanges({detectionAt(1, kGain, {0.7500001, 0, 0})}, truth, {}, 0.3).tp, 1u);
}

TEST(ChangeScorer, TruthCentreInTheDetectionBoxInflatedMatchesToo) {
  // A tiny truth box: only the detection's own box (extent 1, inflated to 0.75) can reach it.
  const std::vector<sim::TruthChange> truth = {truthAt("loss", {0, 0, 0}, {0, 0, 0})};
  const Eigen::Vector3d extent(1, 1, 1);
  EXPECT_EQ(scoreChanges({detectionAt(1, kLoss, {0, 0, 0.75}, 0.1, extent)}, truth).tp, 1u);
  EXPECT_EQ(scoreChanges({detectionAt(1, kLoss, {0, 0, 0.7500001}, 0.1, extent)}, truth).tp, 0u);
}

TEST(ChangeScorer, BoxesAreOrientedByTheirAxisRows) {
  // A 2 m long box whose first axis (row 0) points along y.
  sim::TruthChange t = truthAt("gain", {0, 0, 0}, {2, 0.2, 0.2});
  t.ref_box.axes << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  EXPECT_EQ(scoreChanges({detectionAt(1, kGain, {0, 1.25, 0})}, {t}).tp, 1u);
  EXPECT_EQ(scoreChanges({detectionAt(1, kGain, {0.5, 0, 0})}, {t}).tp, 0u);
}

TEST(ChangeScorer, OptionalTruthChangesCountNeitherWay) {
  // Truth 0 is too small for the filter (footprint 0.2 m), truth 1 too shallow (2 cm).
  const std::vector<sim::TruthChange> truth = {truthAt("gain", {0, 0, -10}, {0.05, 0.2, 1.0}, 0.05),
                                               truthAt("loss", {0, 0, -20}, {0.05, 1.0, 1.0}, 0.02),
                                               truthAt("loss", {0, 0, -30})};
  const ScoreReport found =
      scoreChanges({detectionAt(1, kGain, {0, 0, -10}), detectionAt(2, kLoss, {0, 0, -30})}, truth,
                   issueFilter());
  EXPECT_EQ(found.required, (std::vector<bool>{false, false, true}));
  EXPECT_EQ(found.tp, 1u);
  EXPECT_EQ(found.fp, 0u);
  EXPECT_EQ(found.fn, 0u);
  EXPECT_EQ(found.optional_matched, 1u);
  EXPECT_EQ(found.precision, 1);
  EXPECT_EQ(found.unmatched_optional, std::vector<std::size_t>{1});

  const ScoreReport none = scoreChanges({}, truth, issueFilter());
  EXPECT_EQ(none.fn, 1u);
  EXPECT_EQ(none.missed_truth, std::vector<std::size_t>{2});
  EXPECT_EQ(none.unmatched_optional, (std::vector<std::size_t>{0, 1}));

  // Without a filter every change is required.
  EXPECT_EQ(scoreChanges({}, truth).fn, 3u);
}

TEST(ChangeScorer, RequiredChangeIsPreferredOverANearerOptionalOne) {
  const std::vector<sim::TruthChange> truth = {
      truthAt("gain", {0, 0, -10}, {0.05, 0.2, 0.2}, 0.05),     // optional, 0.1 m away
      truthAt("gain", {0, 0, -10.5}, {0.05, 0.5, 0.5}, 0.05)};  // required, 0.4 m away
  const ScoreReport r = scoreChanges({detectionAt(1, kGain, {0, 0, -10.1})}, truth, issueFilter());
  EXPECT_EQ(r.tp, 1u);
  EXPECT_EQ(r.optional_matched, 0u);
  EXPECT_EQ(r.matches.at(0).truth, 1u);
  EXPECT_NEAR(r.median_center_error_m, 0.4, 1e-12);
}

TEST(ChangeScorer, EmptySidesHaveDefinedFigures) {
  const ScoreReport nothing = scoreChanges({}, {});
  EXPECT_EQ(nothing.precision, 1);
  EXPECT_EQ(nothing.recall, 1);
  EXPECT_EQ(nothing.f1, 1);
  EXPECT_EQ(nothing.kind_accuracy, 1);
  EXPECT_EQ(nothing.median_center_error_m, 0);

  const ScoreReport blind = scoreChanges({}, {truthAt("gain", {0, 0, -10})});
  EXPECT_EQ(blind.precision, 1);
  EXPECT_EQ(blind.recall, 0);
  EXPECT_EQ(blind.f1, 0);

  const ScoreReport noisy = scoreChanges({detectionAt(1, kGain, {0, 0, -10})}, {});
  EXPECT_EQ(noisy.precision, 0);
  EXPECT_EQ(noisy.recall, 1);
  EXPECT_EQ(noisy.f1, 0);
}

TEST(ChangeScorer, FootprintIsTheSecondLargestExtentAndDepthTheDisplacement) {
  sim::TruthChange t = truthAt("loss", {0, 0, 0}, {0.04, 1.0, 0.3}, 0.03);
  EXPECT_EQ(truthFootprint(t), 0.3);
  EXPECT_TRUE(isRequired(t, issueFilter()));
  t.ref_box.extent = {0.3, 0.0299, 1.0};  // any order of axes
  EXPECT_EQ(truthFootprint(t), 0.3);
  t.ref_box.extent = {0.04, 0.2977, 0.3};  // survey122's nominal 0.3 m spall at 97 m
  EXPECT_TRUE(isRequired(t, issueFilter()));
  t.ref_box.extent = {0.04, 0.294, 0.3};
  EXPECT_FALSE(isRequired(t, issueFilter()));
  t.ref_box.extent = {0.04, 1.0, 1.0};
  t.max_displacement_m = 0.0299;
  EXPECT_FALSE(isRequired(t, issueFilter()));
}

// What the filter makes of the presets' changes: every wall change and fallen block is
// required, a missing bunton segment is optional (its footprint is the bunton's 0.25 m height).
TEST(ChangeScorer, IssueFilterOnThePresets) {
  for (const std::string& preset : sim::presetNames()) {
    for (const std::uint64_t seed : {1, 2, 3, 4}) {
      SCOPED_TRACE(preset + " seed " + std::to_string(seed));
      const sim::ShaftModel model = sim::buildShaftModel(sim::presetConfig(preset, seed));
      for (const sim::ChangeTruth& c : model.changes) {
        SCOPED_TRACE(c.description);
        sim::TruthChange t;
        t.ref_box = c.box;  // the extent is the same in both worlds
        t.max_displacement_m = c.max_displacement_m;
        const bool bunton = c.type == sim::ChangeType::MissingBunton;
        EXPECT_EQ(isRequired(t, issueFilter()), !bunton) << truthFootprint(t);
        if (bunton) {
          EXPECT_NEAR(truthFootprint(t), 0.25, 1e-3);
        }
      }
    }
  }
}

TEST(ChangeScorer, DescribePrintsFiguresMatchesAndFalsePositives) {
  const ScoreReport r =
      scoreChanges({detectionAt(7, kLoss, {0, 0, -10}), detectionAt(8, kGain, {1.5, 2, -40})},
                   {truthAt("gain", {0, 0, -10}), truthAt("loss", {0, 0, -20})}, issueFilter());
  const std::string s = describe(r);
  EXPECT_TRUE(contains(s, "precision 0.500  recall 0.500  F1 0.500  (TP 1, FP 1, FN 1;")) << s;
  EXPECT_TRUE(contains(s, "kind correct 0 of 1 (0.000)")) << s;
  EXPECT_TRUE(contains(s, "    0  gain bulge           (   0.000,    0.000,  -10.000)")) << s;
  EXPECT_TRUE(contains(s, "yes    7  WRONG")) << s;
  EXPECT_TRUE(contains(s, "MISSED")) << s;
  EXPECT_TRUE(contains(s, "false positives:")) << s;
  EXPECT_TRUE(contains(s, "    8  gain (   1.500,    2.000,  -40.000)")) << s;
}

TEST(ChangeScorer, ScoresFilesAgainstTheReferenceFrameOfTruth) {
  TempDir dir;
  ChangeSet set;
  set.limit.registration_source = "measured";
  set.changes = {detectionAt(1, kLoss, {2.0, 0.1, -33.0}, 0.09)};
  saveChanges(dir / "changes.json", changesToJson(set, {}, {"ref", "cur", "test", {}}));
  // The true box is 3 m away; its ref_frame, where the reference campaign put it, is not.
  writeFile(dir / "truth.json", R"({"format": "shaftwatch-truth", "version": 1,
    "reference_T_world_sensor_true": [], "current_T_world_sensor_true": [],
    "changes": [{"kind": "loss", "type": "spall", "center": [5.0, 0.0, -33.0],
                 "extent": [0.1, 0.8, 0.6], "axes": [[1,0,0],[0,1,0],[0,0,1]],
                 "max_displacement_m": 0.1,
                 "ref_frame": {"center": [2.0, 0.0, -33.0], "axes": [[1,0,0],[0,1,0],[0,0,1]]}}]})");
  const ScoreReport r = scoreFiles(dir / "changes.json", dir / "truth.json");
  EXPECT_EQ(r.tp, 1u);
  EXPECT_EQ(r.fp, 0u);
  EXPECT_NEAR(r.median_center_error_m, 0.1, 1e-12);
  EXPECT_NEAR(r.median_displacement_error_m, 0.01, 1e-12);
}

}  // namespace
}  // namespace sw::test
