// The check of the volumes' changes against the campaigns' own points (PointCheck.h), on
// simulated shafts whose changes are known.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/campaign/Campaign.h"
#include "core/change/PointCheck.h"
#include "core/sim/Presets.h"
#include "core/sim/Simulator.h"
#include "support/ChangeScenes.h"
#include "support/ChangeScorer.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

DetectedChange changeAt(const sim::TruthChange& t) {
  DetectedChange c;
  c.kind = t.kind == "gain" ? ChangeKind::Gain : ChangeKind::Loss;
  c.box.center = t.ref_box.center;
  c.box.extent = t.ref_box.extent;
  c.box.axes = t.ref_box.axes;
  c.depth_m = -t.ref_box.center.z();
  return c;
}

// The same box turned about the shaft's axis at its depth (`radius_m` inside the wall from the
// box, along its displacement axis) and 10 cm thick: a patch of unchanged wall, or of an
// unchanged installation, at the same depth.
DetectedChange turned(DetectedChange c, double deg, double radius_m) {
  const Eigen::Vector3d normal = c.box.axes.row(0).transpose();
  const Eigen::Vector3d a = c.box.center + radius_m * normal, b = c.box.center - radius_m * normal;
  const Eigen::Vector3d axis = a.head<2>().norm() < b.head<2>().norm() ? a : b;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(deg * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  c.box.center = axis + R * (c.box.center - axis);
  c.box.axes = c.box.axes * R.transpose();
  c.box.extent.x() = std::max(c.box.extent.x(), 0.1);
  return c;
}

TEST(PointCheck, ARealChangeStandsOutOfThePointsAndUnchangedWallDoesNot) {
  const sim::SimConfig config = sim::presetConfig("demo", 1);
  test::TempDir dir;
  sim::simulate(config, dir.path());
  const sim::Truth truth = sim::loadTruth(dir / "truth.json");
  const Campaign reference = loadCampaign(dir / "reference");
  Campaign current = loadCampaign(dir / "current");
  for (std::size_t i = 0; i < current.frames.size(); ++i)
    current.frames[i].T_world_sensor = truth.current_T_world_sensor_in_ref.at(i);

  std::vector<DetectedChange> changes;
  std::vector<double> displacement;
  std::vector<bool> on_wall;
  for (const sim::TruthChange& t : truth.changes) {
    if (t.type == "missing_bunton") continue;  // a box across the shaft, not on a wall
    changes.push_back(changeAt(t));
    displacement.push_back(t.max_displacement_m);
    on_wall.push_back(t.type == "bulge" || t.type == "spall");  // not the block on a bunton
  }
  const std::size_t real = changes.size();
  ASSERT_GE(real, 4u);
  for (std::size_t i = 0; i < real; ++i)
    if (on_wall[i])
      for (double deg : {90.0, 180.0, 270.0})
        changes.push_back(turned(changes[i], deg, config.radius_m));
  ASSERT_GE(changes.size(), real + 9);

  const std::vector<PointEvidence> evidence =
      measurePointEvidence(reference, current, changes, 0.02);
  ASSERT_EQ(evidence.size(), changes.size());
  for (std::size_t i = 0; i < changes.size(); ++i) {
    const PointEvidence& e = evidence[i];
    std::printf("  %s %s at depth %.2f: %zu current and %zu reference points, %.1f mm\n",
                i < real ? "change" : "unchanged", toString(changes[i].kind), changes[i].depth_m,
                e.current_points, e.reference_points, e.standout_m * 1e3);
    SCOPED_TRACE(i);
    if (i < real) {
      // Every change of the demo (4 to 20 cm) stands out by 2 cm or more: three times the demo's
      // detection limit (7 mm).
      ASSERT_TRUE(e.checked);
      EXPECT_GE(e.standout_m, 0.02) << "true displacement " << displacement[i];
    } else {
      // The two campaigns' points agree on unchanged wall: within the smallest threshold.
      ASSERT_TRUE(e.checked);
      EXPECT_LT(e.standout_m, ChangeConfig{}.min_threshold_m);
    }
  }
}

TEST(PointCheck, NothingToCheckIsKeptUnchecked) {
  // A box where neither campaign measured anything (far outside the shaft).
  const sim::SimConfig config = sim::presetConfig("demo", 1);
  test::TempDir dir;
  sim::simulate(config, dir.path());
  ChangeSet set;
  set.limit.threshold_m = 0.007;
  DetectedChange c;
  c.id = 1;
  c.box.center = {50, 50, -10};
  c.box.extent = {0.5, 0.5, 0.1};
  set.changes.push_back(c);
  checkChangesAgainstPoints(set, loadCampaign(dir / "reference"), loadCampaign(dir / "current"),
                            0.02);
  ASSERT_EQ(set.changes.size(), 1u);
  EXPECT_FALSE(set.changes[0].point_standout_m.has_value());
  EXPECT_TRUE(set.dismissed.empty());
  EXPECT_TRUE(set.limit.points_checked);
  EXPECT_NE(describePointCheck(set).find("every change stands out"), std::string::npos);
}

// The false changes at the buntons' ends of a wider shaft (docs/change-detection.md, "Checked
// against the points"): a cube-map pixel that sees a bunton's edge carries its plane past it,
// differently in each campaign, but the points themselves agree.
TEST(ChangeDetection, TheCampaignsPointsDismissTheFalseChangesOfAWideShaftsBuntonEnds) {
  sim::SimConfig config = sim::presetConfig("demo", 1);
  config.preset = "demo-radius3.5";
  config.radius_m = 3.5;
  const test::ComparedScene scene = test::simulateAndCompare(config, "demo, radius 3.5 m");
  const test::ScoreReport score =
      test::scoreChanges(scene.changes.changes, scene.truth.changes, test::issueFilter());
  SCOPED_TRACE(test::describe(score));
  EXPECT_EQ(score.recall, 1.0);
  EXPECT_LE(score.fp, 1u);
  // None of the dismissed ones was real.
  const test::ScoreReport dismissed =
      test::scoreChanges(scene.changes.dismissed, scene.truth.changes, test::issueFilter());
  EXPECT_GE(scene.changes.dismissed.size(), 4u);
  EXPECT_EQ(dismissed.tp, 0u) << test::describe(dismissed);
  EXPECT_TRUE(scene.changes.limit.points_checked);
}

}  // namespace
}  // namespace sw
