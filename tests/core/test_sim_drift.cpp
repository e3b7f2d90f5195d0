// Trajectories and drift of the simulator (no rays cast: cheap even for survey122).
#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/Drift.h"
#include "core/sim/Presets.h"
#include "core/sim/ShaftModel.h"

namespace sw::sim {
namespace {

double yawDeg(const Pose& est, const Pose& truth) {
  const Eigen::Matrix3d R = est.linear() * truth.linear().transpose();
  return std::atan2(R(1, 0), R(0, 0)) * 180 / 3.141592653589793;
}

TEST(SimDrift, Survey122DriftsAsConfigured) {
  const SimConfig c = presetConfig("survey122", 1);
  const ShaftAxis axis = makeShaftAxis(c);
  const Trajectory ref = makeTrajectory(c, axis, CampaignRole::Reference);
  const Trajectory cur = makeTrajectory(c, axis, CampaignRole::Current);
  ASSERT_EQ(ref.size(), 243u);  // 1 m to 122 m every 0.5 m
  ASSERT_EQ(cur.size(), 243u);
  EXPECT_DOUBLE_EQ(cur.depth_m.back(), 122.0);

  const DriftSummary r = driftAt(ref, ref.size() - 1), k = driftAt(cur, cur.size() - 1);
  EXPECT_GT(k.lateral_m, 4.5);
  EXPECT_LT(k.lateral_m, 5.5);
  EXPECT_GT(r.lateral_m, 0.35);
  EXPECT_LT(r.lateral_m, 0.65);
  EXPECT_NEAR(k.yaw_deg, 0.03 * 121 + 0.2, 0.5);  // rate * length + initial yaw
  EXPECT_NEAR(r.yaw_deg, 0.005 * 121, 0.15);
  EXPECT_NEAR(k.along_m, 0.004 * 121, 0.08);  // the estimate runs deeper: elongated shaft

  // Positive increments only: yaw and the lateral drift along its bearing never decrease.
  const Eigen::Vector3d lateral_dir(std::sin(135 * 3.141592653589793 / 180),
                                    std::cos(135 * 3.141592653589793 / 180), 0);
  double last_yaw = -1e9, last_lateral = -1e9;
  for (std::size_t i = 0; i < cur.size(); ++i) {
    const double yaw = yawDeg(cur.T_world_sensor_est[i], cur.T_world_sensor_true[i]);
    const double lateral = (cur.T_world_sensor_est[i].translation() -
                            cur.T_world_sensor_true[i].translation() - c.current.initial_offset_m)
                               .dot(lateral_dir);
    EXPECT_GE(yaw, last_yaw - 1e-3) << i;  // roll/pitch noise leaks a hair into the yaw angle
    EXPECT_GE(lateral, last_lateral - 2e-3) << i;  // the along-axis term tilts a little
    last_yaw = yaw;
    last_lateral = lateral;
  }
  // The first estimate is the truth plus the configured initial error.
  EXPECT_NEAR((cur.T_world_sensor_est[0].translation() - cur.T_world_sensor_true[0].translation() -
               c.current.initial_offset_m)
                  .norm(),
              0, 1e-12);
}

TEST(SimDrift, TruePathStaysNearTheAxisInFreeSpace) {
  const SimConfig c = presetConfig("survey122", 1);
  const ShaftModel model = buildShaftModel(c);
  const ShaftAxis axis = makeShaftAxis(c);
  const Trajectory cur = makeTrajectory(c, axis, CampaignRole::Current);
  double max_off = 0, max_tilt = 0;
  for (std::size_t i = 0; i < cur.size(); ++i) {
    const Pose& T = cur.T_world_sensor_true[i];
    const Eigen::Vector3d p = T.translation();
    max_off = std::max(max_off, (p.head<2>() - axis.center(p.z())).norm());
    max_tilt = std::max(max_tilt, std::acos(std::min(1.0, T.linear()(2, 2))) * 180 / 3.14159265);
    EXPECT_TRUE(model.current.isFree(p)) << i;
  }
  EXPECT_LT(max_off, 0.1);
  EXPECT_GT(max_off, 0.005);  // it does sway
  EXPECT_LT(max_tilt, 1.0);
  // The axis is inclined: 0.3 deg over 122 m is about 0.64 m, plus meander.
  EXPECT_NEAR(axis.center(-122).norm(), 0.64, 0.25);
  EXPECT_EQ(axis.center(0).norm(), 0.0);
}

TEST(SimDrift, ReferenceWarpInterpolatesTheReferenceDrift) {
  const SimConfig c = presetConfig("demo", 1);
  const Trajectory ref = makeTrajectory(c, makeShaftAxis(c), CampaignRole::Reference);
  const ReferenceWarp warp(ref);
  for (std::size_t j : {0u, 10u, 48u}) {
    const Pose M = ref.T_world_sensor_est[j] * ref.T_world_sensor_true[j].inverse();
    EXPECT_TRUE(warp.at(ref.depth_m[j]).isApprox(M, 1e-12)) << j;
    // By construction M maps the true pose onto the estimated pose.
    EXPECT_TRUE((warp.at(ref.depth_m[j]) * ref.T_world_sensor_true[j])
                    .isApprox(ref.T_world_sensor_est[j], 1e-12));
  }
  const Pose M0 = warp.at(ref.depth_m[10]), M1 = warp.at(ref.depth_m[11]);
  const Pose Mh = warp.at(0.5 * (ref.depth_m[10] + ref.depth_m[11]));
  EXPECT_NEAR((Mh.translation() - 0.5 * (M0.translation() + M1.translation())).norm(), 0, 1e-12);
  EXPECT_TRUE(warp.at(-5).isApprox(warp.at(ref.depth_m[0]), 1e-12));  // held at the ends
  EXPECT_TRUE(warp.at(1000).isApprox(warp.at(ref.depth_m.back()), 1e-12));
}

TEST(SimDrift, ProfilerFramesAreDense) {
  SimConfig c = presetConfig("demo", 1);
  c.sensor = SensorKind::Profiler;
  const std::vector<double> d = frameDepths(c);
  EXPECT_EQ(d.size(), 801u);  // 1 m to 25 m every 3 cm
  EXPECT_NEAR(d[1] - d[0], 0.03, 1e-12);
}

}  // namespace
}  // namespace sw::sim
