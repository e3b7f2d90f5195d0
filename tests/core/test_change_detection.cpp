// Change detection on simulated shafts with known answers: the two campaigns fused from the poses
// a perfect alignment gives, so that these figures measure the detector alone (the inspect tests
// add the alignment).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "core/sim/Presets.h"
#include "support/ChangeScenes.h"
#include "support/ChangeScorer.h"

namespace sw {
namespace {

TEST(ChangeDetection, FindsTheDemoChangesWithTheDefaults) {
  const sim::SimConfig config = sim::presetConfig("demo", 1);
  const test::ComparedScene scene = test::simulateAndCompare(config, "demo, perfect alignment");
  const test::ScoreReport score =
      test::scoreChanges(scene.changes.changes, scene.truth.changes, test::issueFilter());
  SCOPED_TRACE(test::describe(score));
  EXPECT_GE(score.precision, 0.95);
  EXPECT_GE(score.recall, 0.9);
  EXPECT_GE(score.kind_accuracy, 0.95);
  EXPECT_LE(score.median_center_error_m, 0.10);
  EXPECT_LE(score.median_displacement_error_m, 0.01);
  // The optional missing bunton (footprint 0.25 m) is found too, as a loss.
  EXPECT_EQ(score.optional_matched, 1u);
  // The detection limit is measured from the data and written with the result.
  const DetectionLimit& limit = scene.changes.limit;
  EXPECT_EQ(limit.registration_source, "measured");
  EXPECT_GT(limit.samples, 10000u);
  EXPECT_GT(limit.surface_noise_m, 0.0005);
  EXPECT_LT(limit.lod95_m, 0.02);
  EXPECT_DOUBLE_EQ(limit.threshold_m, std::max(limit.lod95_m, ChangeConfig{}.min_threshold_m));
}

TEST(ChangeDetection, NoChangeGivesNoFalseChange) {
  sim::SimConfig config = sim::presetConfig("demo", 2);
  config.preset = "demo-nochange";
  config.changes.clear();
  config.shaft_length_m = 15;
  const test::ComparedScene scene = test::simulateAndCompare(config, "demo without changes");
  // At most 1 false change per 100 m of shaft: none on these 15 m.
  EXPECT_EQ(scene.changes.changes.size(), 0u);
  EXPECT_GT(scene.changes.coverage.compared_m2, 200.0);  // 2.5 m radius x 14 m of wall and more
}

TEST(ChangeDetection, AChangeOnlyOneCampaignSawIsNotCoveredRatherThanAChange) {
  sim::SimConfig config = sim::presetConfig("demo", 3);
  config.preset = "demo-half";
  const test::ComparedScene scene = test::simulateAndCompare(
      config, "demo, current stops at 11 m", ChangeConfig{}, FuseConfig{}, /*current_frames=*/21);
  // The current campaign's last frame is at 11 m and sees about 3.5 m further: the spall at
  // 15.5 m and the missing bunton at 18 m lie beyond it.
  for (const DetectedChange& c : scene.changes.changes)
    EXPECT_LT(c.depth_m, 14.8) << "change " << c.id << " at " << c.depth_m << " m";
  bool reference_only_below = false;
  for (const UncoveredArea& u : scene.changes.uncovered)
    if (u.seen_by == "reference" && u.z_min < -16 && u.z_max > -14) reference_only_below = true;
  EXPECT_TRUE(reference_only_below);
  EXPECT_GT(scene.changes.coverage.reference_only_m2, 100.0);
  // At the fringe both saw the wall, but too few times to compare: reported as such.
  std::printf("  coverage: compared %.1f m2, reference only %.1f, current only %.1f, sparse %.1f\n",
              scene.changes.coverage.compared_m2, scene.changes.coverage.reference_only_m2,
              scene.changes.coverage.current_only_m2, scene.changes.coverage.sparse_m2);
  EXPECT_GT(scene.changes.coverage.sparse_m2, 0.5);
  // The changes the current did see are still found: the fallen block at 5.8 m and the bulge
  // at 8 m. (Near the end of its coverage, seen from one side only, the current wall still
  // shows a few false changes of 1.5 to 2 cm: docs/change-detection.md, "Known limits".)
  const test::ScoreReport score =
      test::scoreChanges(scene.changes.changes, scene.truth.changes, test::issueFilter());
  EXPECT_EQ(score.tp, 2u) << test::describe(score);
  EXPECT_EQ(score.missed_truth.size(), 2u) << test::describe(score);
}

// The alignment error measured at the ends of the shaft (docs/change-detection.md): frames there
// come out a few millimetres off sideways. Here the current's frames in the top 4 m are moved by
// 4 mm east and 3 mm south; the lateral shift is measured from the walls and taken out, and the
// shaft shows no false change for it, while mid-shaft (no error) nothing is corrected.
TEST(ChangeDetection, TakesOutALateralShiftOfTheAlignmentAtTheEnds) {
  const sim::SimConfig config = sim::presetConfig("demo", 1);
  const test::ComparedScene scene =
      test::simulateAndCompare(config, "demo, top frames 5 mm off sideways", ChangeConfig{},
                               FuseConfig{}, 0, [](std::size_t, Eigen::Isometry3d& T) {
                                 if (T.translation().z() > -4.0)
                                   T.pretranslate(Eigen::Vector3d(0.004, -0.003, 0));
                               });
  const test::ScoreReport score =
      test::scoreChanges(scene.changes.changes, scene.truth.changes, test::issueFilter());
  SCOPED_TRACE(test::describe(score));
  EXPECT_GE(score.precision, 0.95);
  EXPECT_GE(score.recall, 0.9);
  for (const DetectedChange& c : scene.changes.changes)
    EXPECT_GT(c.depth_m, 4.5) << "change " << c.id << " at " << c.depth_m << " m";
  // The shift found is the one put in (5 mm), within the fit's spread.
  EXPECT_GT(scene.changes.limit.lateral_shift_max_m, 0.0035);
  EXPECT_LT(scene.changes.limit.lateral_shift_max_m, 0.0065);
}

// Two losses of one kind 0.3 m apart, each a change on its own, are one finding by default
// (join_gap_m 0.5 m): one object cut in two by something that stays, a missing bunton with its
// guide rail left in place, is one item for the inspector. Without joining they are two.
TEST(ChangeDetection, ChangesOfOneKindWithinTheJoinGapAreOneFinding) {
  sim::SimConfig config = sim::presetConfig("demo", 4);
  config.preset = "demo-two-spalls";
  config.shaft_length_m = 12;
  sim::ChangeSpec spall;
  spall.type = sim::ChangeType::Spall;
  spall.depth_m = 8.0;
  spall.width_m = spall.height_m = 0.4;
  spall.displacement_m = 0.05;
  // 0.4 m wide at 2.5 m radius: centres 16 deg apart leave a gap of 0.3 m of wall. (Clear of
  // the east guide rail's shadow on the wall at 90 deg.)
  config.changes = {spall, spall};
  config.changes[0].bearing_deg = 106;
  config.changes[1].bearing_deg = 122;
  const test::ComparedScene joined =
      test::simulateAndCompare(config, "demo, two spalls 0.3 m apart");
  ASSERT_EQ(joined.changes.changes.size(), 1u);
  const DetectedChange& c = joined.changes.changes.front();
  EXPECT_EQ(c.kind, ChangeKind::Loss);
  EXPECT_NEAR(c.depth_m, 8.0, 0.1);
  EXPECT_GT(c.box.extent.x(), 1.0);  // both spalls and the wall between
  EXPECT_NEAR(c.bearing_deg, 114, 3);

  ChangeConfig apart;
  apart.join_gap_m = 0;
  const test::ComparedScene split = test::simulateAndCompare(config, "the same, not joined", apart);
  const test::ScoreReport score =
      test::scoreChanges(split.changes.changes, split.truth.changes, test::issueFilter());
  SCOPED_TRACE(test::describe(score));
  EXPECT_EQ(score.tp, 2u);
  EXPECT_EQ(score.fp, 0u);
}

// The demo shaft, `length_m` long, scanned as sparsely as the deep1000 preset: a frame every
// metre, 200 x 60 points a frame up to 60 degrees of elevation. No changes.
sim::SimConfig sparseDemo(std::uint64_t seed, const std::string& name, double length_m) {
  sim::SimConfig config = sim::presetConfig("demo", seed);
  config.preset = name;
  config.shaft_length_m = length_m;
  config.frame_spacing_m = 1.0;
  config.points_azimuth_count = 200;
  config.points_elevation_count = 60;
  config.points_elevation_max_deg = 60;
  config.changes.clear();
  return config;
}

// Sparse scans (a frame every metre, 200 x 60 points a frame, as the deep1000 preset has) fuse
// into noisier walls whose noise is correlated over larger patches: about one noise cluster in
// 2 m of shaft then passes the threshold and the splinter area (17 on these 30 m). The
// false-alarm limit, fitted to the tail of all the clusters' excess volumes, turns them away and
// keeps the real changes.
TEST(ChangeDetection, SparseScansGiveNoFalseChangeFromTheNoiseTail) {
  sim::SimConfig config = sparseDemo(5, "demo-sparse", 30);
  sim::ChangeSpec bulge;
  bulge.type = sim::ChangeType::Bulge;
  bulge.depth_m = 12.0;
  bulge.bearing_deg = 300;
  bulge.width_m = bulge.height_m = 0.5;
  bulge.displacement_m = 0.06;
  sim::ChangeSpec spall = bulge;
  spall.type = sim::ChangeType::Spall;
  spall.depth_m = 22.0;
  spall.bearing_deg = 200;
  spall.width_m = spall.height_m = 0.4;
  spall.displacement_m = 0.05;
  config.changes = {bulge, spall};
  const test::ComparedScene scene =
      test::simulateAndCompare(config, "demo shaft, sparse scans, two changes");
  const test::ScoreReport score =
      test::scoreChanges(scene.changes.changes, scene.truth.changes, test::issueFilter());
  SCOPED_TRACE(test::describe(score));
  EXPECT_EQ(score.tp, 2u);
  EXPECT_EQ(score.fp, 0u);
  const DetectionLimit& limit = scene.changes.limit;
  EXPECT_GT(limit.clusters, 200u);
  EXPECT_GT(limit.min_excess_volume_m3, 0.0);
  // What the splinter area alone would have reported as changes.
  EXPECT_GE(limit.below_excess, 8u) << describeExcessLimit(limit);
}

// A block fallen onto a bunton, scanned as sparsely: the reference saw the space above the
// bunton where the block now lies from two or three frames only, each time as free space. Those
// voxels count as known free (a few sightings of free space carry no bias of the directions
// they came from), and the block is found, as deep1000's at 802 m.
TEST(ChangeDetection, SparseScansFindABlockWhereTheReferenceSawFreeSpaceFewTimes) {
  sim::SimConfig config = sparseDemo(6, "demo-sparse-block", 14);
  sim::ChangeSpec block;
  block.type = sim::ChangeType::FallenBlock;
  block.level = 2;  // 10 m
  block.side = 0;
  block.segment = 0;
  config.changes = {block};
  const test::ComparedScene scene =
      test::simulateAndCompare(config, "demo shaft, sparse scans, a fallen block");
  const test::ScoreReport score =
      test::scoreChanges(scene.changes.changes, scene.truth.changes, test::issueFilter());
  SCOPED_TRACE(test::describe(score));
  EXPECT_EQ(score.tp, 1u);
  EXPECT_EQ(score.fp, 0u);
  ASSERT_EQ(scene.changes.changes.size(), 1u);
  // Measured: 158 changed voxels, 0.029 m^2, 125 mm mean displacement of the block's 200 mm;
  // without the few sightings of free space 82 voxels, 0.024 m^2 (just above the splinter
  // area) and 64 mm.
  const DetectedChange& c = scene.changes.changes.front();
  EXPECT_GT(c.voxels, 120u);
  EXPECT_GT(c.mean_displacement_m, 0.1);
}

// Volumes that saw each wall voxel once or twice: the cylindrical model fuses a campaign as the
// slices of a profiler (one world cloud imported with `import-cloud` is the same). A fixed
// minimum of 4 sightings left nothing to compare (0 m^2, no change found, on 2026-12-24); the
// minimum now follows the weight three quarters of the volumes' walls reach, and the demo's two
// large changes are found without a false one.
TEST(ChangeDetection, VolumesThatSawTheirWallsOnceOrTwiceAreCompared) {
  const sim::SimConfig config = sim::presetConfig("demo", 1);
  FuseConfig fuse;
  fuse.projection = PointsProjection::Cylindrical;
  const test::ComparedScene scene =
      test::simulateAndCompare(config, "demo, cylindrical model", ChangeConfig{}, fuse);
  const DetectionLimit& limit = scene.changes.limit;
  EXPECT_LE(limit.reference_wall_weight, 2);
  EXPECT_LE(limit.current_wall_weight, 2);
  EXPECT_EQ(limit.min_weight_used,
            std::min(limit.reference_wall_weight, limit.current_wall_weight));
  EXPECT_GT(scene.changes.coverage.compared_m2, 150.0);
  const test::ScoreReport score =
      test::scoreChanges(scene.changes.changes, scene.truth.changes, test::issueFilter());
  SCOPED_TRACE(test::describe(score));
  EXPECT_EQ(score.fp, 0u);
  EXPECT_GE(score.tp, 2u);  // the 1 m bulge of 150 mm and the spall of 80 mm
}

// Three quarters of the scanner presets' walls were seen 7 to 11 times or more, and of the
// Tiff3D demo's 4 times: the minimum stays at 4 there.
TEST(ChangeDetection, TheMinimumWeightStaysWhereTheWallsWereSeenOftenEnough) {
  sim::SimConfig config = sim::presetConfig("demo", 2);
  config.changes.clear();
  config.shaft_length_m = 8;
  const test::ComparedScene scene = test::simulateAndCompare(config, "demo, 8 m, no change");
  EXPECT_GT(scene.changes.limit.reference_wall_weight, ChangeConfig{}.min_weight);
  EXPECT_GT(scene.changes.limit.current_wall_weight, ChangeConfig{}.min_weight);
  EXPECT_EQ(scene.changes.limit.min_weight_used, ChangeConfig{}.min_weight);
}

// The 8-camera rig of the Tiff3D format, on the demo shaft around its 4 cm bulge below a bunton
// end at 14.45 m. The two campaigns' rigs are turned against each other, so the counts of
// sightings differ by region with how the cameras' views fall: at the bulge the reference saw
// the wall 4 or 5 times, the current 8 to 10. Those are sightings of one wall from frames above
// and below it, not the one-sided view of a campaign that stopped early, and the bulge is found.
// (The rule that left a voxel seen less than 0.6 times as often as in the other campaign out of
// the comparison, on by default until 2026-12-24, left the bulge out.)
TEST(ChangeDetection, TheTiff3DRigFindsABulgeEachCampaignSawADifferentNumberOfTimes) {
  sim::SimConfig config = sim::presetConfig("demo", 1);
  config.preset = "demo-tiff3d-bulge";
  config.sensor = sim::SensorKind::Tiff3D;
  config.shaft_length_m = 17;
  std::erase_if(config.changes, [](const sim::ChangeSpec& c) {
    return !(c.type == sim::ChangeType::Bulge && std::abs(c.depth_m - 14.45) < 0.1);
  });
  ASSERT_EQ(config.changes.size(), 1u);
  const test::ComparedScene scene =
      test::simulateAndCompare(config, "demo shaft, Tiff3D rig, the 4 cm bulge");
  const test::ScoreReport score =
      test::scoreChanges(scene.changes.changes, scene.truth.changes, test::issueFilter());
  SCOPED_TRACE(test::describe(score));
  EXPECT_EQ(score.tp, 1u);
  EXPECT_EQ(score.fp, 0u);
  EXPECT_LE(score.median_center_error_m, 0.05);
  EXPECT_LE(score.median_displacement_error_m, 0.01);
}

}  // namespace
}  // namespace sw
