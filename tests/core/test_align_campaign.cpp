// Whole campaigns aligned against the reference (issue 4, "Done when"): simulated shafts with
// known true poses in the reference's world. The long presets are in tests/slow/.
#include <gtest/gtest.h>

#include <cmath>

#include "core/campaign/CampaignCheck.h"
#include "core/campaign/ImportCloud.h"
#include "core/sim/Presets.h"
#include "core/tsd/Fusion.h"
#include "support/AlignScenes.h"

namespace sw {
namespace {

using test::AlignedScene;

void expectOnTarget(const AlignedScene& a) {
  EXPECT_LT(a.after.rms_m, 0.02);
  EXPECT_LT(a.after.rms_deg, 0.1);
  EXPECT_LT(a.after.max_m, 0.05);
  EXPECT_EQ(a.result.summary.converged, a.result.summary.frames);
}

TEST(CampaignAlignment, DemoPointFramesMatchTheirTargets) {
  const AlignedScene a = test::simulateAndAlign(sim::presetConfig("demo", 1), "demo points");
  EXPECT_GT(a.before.max_m, 0.7);
  expectOnTarget(a);
}

TEST(CampaignAlignment, DemoTiff3DFramesMatchTheirTargets) {
  // 12 m of the demo shaft: rendering the rig's eight cameras is what takes the time here; the
  // slow suite runs whole presets with Tiff3D frames.
  sim::SimConfig config = sim::presetConfig("demo", 1);
  config.sensor = sim::SensorKind::Tiff3D;
  config.shaft_length_m = 12;
  const AlignedScene a = test::simulateAndAlign(config, "demo tiff3d, 12 m");
  EXPECT_GT(a.before.max_m, 0.3);
  expectOnTarget(a);
}

// The paper's case: about 5 m of lateral drift over 122 m (DESIGN.md's survey122 preset).
TEST(CampaignAlignment, Survey122PointFramesMatchTheirTargets) {
  const AlignedScene a = test::simulateAndAlign(sim::presetConfig("survey122", 1), "survey122");
  EXPECT_GT(a.before.max_m, 4.5);
  expectOnTarget(a);
}

// The reference may be one world-frame cloud of the whole shaft (a map from another system),
// cut into slices by import-cloud: here the reference campaign's frames merged at their own
// poses.
TEST(CampaignAlignment, ReferenceImportedFromOneWorldCloud) {
  sim::SimConfig config = sim::presetConfig("demo", 5);
  config.shaft_length_m = 12;
  config.changes.clear();
  auto imported = [](const std::filesystem::path& simulation) {
    const Campaign reference = loadCampaign(simulation / "reference");
    PointCloudBuilder world(inspectionOrigin(reference));
    for (std::size_t i = 0; i < reference.frames.size(); ++i) {
      const PointCloud frame = readFramePoints(reference, i);
      for (std::size_t k = 0; k < frame.size(); ++k)
        world.add(reference.frames[i].T_world_sensor * frame.absolute(k));
    }
    const ImportCloudResult slices =
        sliceCloud(std::move(world).finish(), ImportCloudConfig{}, NullProgress::instance());
    writeImportedCampaign(slices, "merged reference", ImportCloudConfig{}, simulation / "imported",
                          NullProgress::instance());
    return fuseCampaign(loadCampaign(simulation / "imported"), FuseConfig{}).volume;
  };
  const AlignedScene a =
      test::simulateAndAlign(config, "demo against an imported cloud", {}, imported);
  expectOnTarget(a);
}

// A current campaign that runs past the end of the reference: frames near the edge of the
// reference's coverage are not pulled along the axis onto the wall it did observe, and frames
// beyond it keep the correction carried forward.
TEST(CampaignAlignment, FramesBeyondTheReferencesEndAreNotPulledToIt) {
  sim::SimConfig config = sim::presetConfig("demo", 6);
  config.shaft_length_m = 16;
  config.changes.clear();
  auto upper_half = [](const std::filesystem::path& simulation) {
    Campaign reference = loadCampaign(simulation / "reference");
    reference.frames.resize(reference.frames.size() / 2);  // 1 m to about 8.5 m deep
    return fuseCampaign(reference, FuseConfig{}).volume;
  };
  const AlignedScene a =
      test::simulateAndAlign(config, "demo past the reference's end", {}, upper_half);
  double worst_axial = 0;
  for (const FrameCorrection& f : a.result.frames) {
    const double depth = -f.T_world_sensor_estimated.translation().z();
    if (depth > 11) continue;  // the reference's reach ends near 8.5 + 3.6 m
    const Eigen::Vector3d e =
        f.T_world_sensor_corrected.translation() - a.target[f.index].translation();
    worst_axial = std::max(worst_axial, std::abs(e.z()));
    EXPECT_LT(e.norm(), 0.03) << "frame " << f.index << " at " << depth << " m";
  }
  std::printf(
      "largest axial error within the reference's reach: %.1f mm; %zu frames without "
      "overlap\n",
      worst_axial * 1e3, a.result.summary.without_overlap);
  EXPECT_LT(worst_axial, 0.02);
  EXPECT_GT(a.result.summary.without_overlap, 0u);
}

// The corrected poses follow T_corrected = T_fix * T_estimated (DESIGN.md), and the aligned
// campaign carries them with the navigation's pose kept beside.
TEST(CampaignAlignment, CorrectionIsAppliedOnTheLeftInTheWorldFrame) {
  sim::SimConfig config = sim::presetConfig("demo", 2);
  config.shaft_length_m = 6;
  config.changes.clear();  // they lie deeper
  const AlignedScene a = test::simulateAndAlign(config, "demo 6 m");
  ASSERT_FALSE(a.result.frames.empty());
  for (const FrameCorrection& f : a.result.frames) {
    const Pose again = f.T_fix * f.T_world_sensor_estimated;
    EXPECT_LT((again.matrix() - f.T_world_sensor_corrected.matrix()).norm(), 1e-9);
    const Frame& out = a.result.aligned.frames[f.index];
    EXPECT_LT((out.T_world_sensor.matrix() - f.T_world_sensor_corrected.matrix()).norm(), 1e-12);
    ASSERT_TRUE(out.extra.contains("T_world_sensor_estimated"));
    EXPECT_EQ(out.extra["T_world_sensor_estimated"].size(), 16u);
  }
  // The opposite composition (the group's T_i * T_icp, in the sensor frame) would put the sensor
  // elsewhere: the drift here is a world-frame offset of decimetres.
  const FrameCorrection& last = a.result.frames.back();
  const Pose wrong = last.T_world_sensor_estimated * last.T_fix;
  EXPECT_GT((wrong.translation() - a.target.back().translation()).norm(), 0.05);
  EXPECT_LT((last.T_world_sensor_corrected.translation() - a.target.back().translation()).norm(),
            0.02);
}

// A smooth cylinder without installations does not fix the position along the axis or the
// heading: the frames are flagged, and the correction there stays where the prior holds it
// instead of wandering on noise, while the lateral drift is still removed.
TEST(CampaignAlignment, FeaturelessCylinderDoesNotSlideAlongTheAxis) {
  sim::SimConfig config = sim::presetConfig("demo", 3);
  config.shaft_length_m = 15;
  config.changes.clear();
  config.buntons = false;
  config.guide_rails = false;
  config.pipe_column = false;
  config.roughness_amplitude_m = 0;
  config.undulation_amplitude_m = 0;
  config.inclination_deg = 0;
  config.meander_amplitude_m = 0;
  const AlignedScene a = test::simulateAndAlign(config, "featureless cylinder");
  const AlignmentSummary& s = a.result.summary;
  EXPECT_GE(s.degenerate, s.frames * 9 / 10);
  double max_axial = 0, max_lateral = 0, max_axial_step = 0;
  double previous_axial = 0;
  for (const FrameCorrection& f : a.result.frames) {
    const Eigen::Vector3d c =
        f.T_world_sensor_corrected.translation() - f.T_world_sensor_estimated.translation();
    max_axial = std::max(max_axial, std::abs(c.z()));
    max_axial_step = std::max(max_axial_step, std::abs(c.z() - previous_axial));
    previous_axial = c.z();
    const Eigen::Vector3d e =
        f.T_world_sensor_corrected.translation() - a.target[f.index].translation();
    max_lateral = std::max(max_lateral, e.head<2>().norm());
    EXPECT_TRUE(f.alignment.axis_shift_held) << "frame " << f.index;
    EXPECT_TRUE(f.alignment.axis_turn_held) << "frame " << f.index;
  }
  std::printf(
      "featureless: axial correction max %.2f mm, largest step %.2f mm; lateral error "
      "max %.1f mm\n",
      max_axial * 1e3, max_axial_step * 1e3, max_lateral * 1e3);
  // The prior would allow 2 cm + 5 cm/m per frame; the noise does not move the axis by 1 mm.
  EXPECT_LT(max_axial, 0.002);
  EXPECT_LT(max_axial_step, 0.001);
  EXPECT_LT(max_lateral, 0.02);
}

// A profiler's rings, 3 cm apart: one ring alone says nothing about where along the shaft it is,
// and little about its heading in a round shaft. Aligned together with the rings within 0.25 m
// either side (the default pool), they are held to about a centimetre along the axis and a
// tenth of a degree of heading (measured 2026-12-24: 6.8 mm, 0.096 degrees); each ring alone
// was twice as far off on both counts (13.5 mm, 0.18 degrees; 0.6 degrees while the solve kept
// the tilt fixed). Both campaigns are fused as profiles (the automatic projection picks the
// cylindrical one for rings).
TEST(CampaignAlignment, ProfilerRingsAreAlignedWithTheirNeighbours) {
  sim::SimConfig config = sim::presetConfig("demo", 1);
  config.sensor = sim::SensorKind::Profiler;
  config.shaft_length_m = 12;
  const AlignedScene pooled = test::simulateAndAlign(config, "profiler, pooled");
  const AlignmentSummary& s = pooled.result.summary;
  EXPECT_EQ(pooled.result.projection, PointsProjection::Cylindrical);
  EXPECT_EQ(s.pooled, s.frames);
  for (const FrameCorrection& f : pooled.result.frames) {
    EXPECT_LT(f.extent_m, 0.05) << "frame " << f.index;
    EXPECT_GE(f.pooled_frames, 9u) << "frame " << f.index;  // 0.25 m ahead or behind at the ends
  }
  EXPECT_GT(pooled.before.max_m, 0.3);
  EXPECT_LT(pooled.after.max_m, 0.02);
  EXPECT_LT(pooled.after.max_deg, 0.2);

  AlignConfig alone;
  alone.pool_m = 0;
  const AlignedScene single = test::simulateAndAlign(config, "profiler, each ring alone", alone);
  EXPECT_EQ(single.result.summary.pooled, 0u);
  EXPECT_GT(single.after.max_deg, 1.5 * pooled.after.max_deg);
  EXPECT_GT(single.after.max_m, 1.5 * pooled.after.max_m);
}

// Where the shaft leans, the reference's shear must not turn the heading. The reference drifts
// (4 mm a metre sideways), so its walls lean by 0.23 degrees; a frame solved with its tilt fixed
// took that up with its heading wherever the axis was not plumb: 0.57 degrees off where this
// meander tilts the sensors by 9 degrees (measured 2026-12-24 on 25 m; 0.50 degrees on these
// 14 m, against 0.07 now). The tilt is now solved for and then set back to the navigation's
// (FrameAlignConfig::hold_tilt).
TEST(CampaignAlignment, TheHeadingHoldsWhereTheShaftLeans) {
  sim::SimConfig config = sim::presetConfig("demo", 1);
  config.meander_amplitude_m = 0.5;
  config.meander_wavelength_m = 10;
  config.shaft_length_m = 14;
  const AlignedScene a = test::simulateAndAlign(config, "demo meandering by 0.5 m in 10 m");
  EXPECT_GT(a.before.max_deg, 0.5);
  EXPECT_LT(a.after.max_deg, 0.15);
  EXPECT_LT(a.after.max_m, 0.02);
  // The poses keep the navigation's tilt: each sensor axis keeps its angle to the vertical.
  for (const FrameCorrection& f : a.result.frames)
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_NEAR(f.T_world_sensor_corrected.linear()(2, axis),
                  f.T_world_sensor_estimated.linear()(2, axis), 1e-9)
          << "frame " << f.index << ", axis " << axis;
}

// Gains and losses in the current campaign are outliers to the registration: the aligned poses
// agree with those of the same campaign without changes.
TEST(CampaignAlignment, RealChangesDoNotPullThePoses) {
  const sim::SimConfig with = sim::presetConfig("demo", 4);
  sim::SimConfig without = with;
  without.changes.clear();
  const AlignedScene a = test::simulateAndAlign(with, "demo with changes");
  const AlignedScene b = test::simulateAndAlign(without, "demo without changes");
  ASSERT_EQ(a.result.frames.size(), b.result.frames.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.result.frames.size(); ++i)
    worst = std::max(worst, (a.result.frames[i].T_world_sensor_corrected.translation() -
                             b.result.frames[i].T_world_sensor_corrected.translation())
                                .norm());
  std::printf("changes moved the aligned poses by at most %.2f mm\n", worst * 1e3);
  EXPECT_LT(worst, 0.01);
}

}  // namespace
}  // namespace sw
