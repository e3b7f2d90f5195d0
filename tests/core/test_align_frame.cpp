// Registration of single frames against a fused model (issue 4): the increment algebra, the
// capture range, and the behaviour in directions the shaft does not constrain.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/align/FrameAlignment.h"
#include "core/align/PointToPlane.h"
#include "core/sim/Random.h"
#include "core/tsd/SensorModel.h"
#include "core/tsd/TsdVolume.h"
#include "support/ShaftScenes.h"

namespace sw {
namespace {

using test::SimulatedFrames;

constexpr double kDeg = std::numbers::pi / 180;

Eigen::Vector3d randomUnit(sim::Rng& rng) {
  const Eigen::Vector3d v(rng.normal(), rng.normal(), rng.normal());
  return v.normalized();
}

TsdVolume fuseTrue(const SimulatedFrames& f) {
  VolumeConfig v;
  TsdVolume volume(v, f.T_world_sensor_true.front().translation());
  for (std::size_t i = 0; i < f.clouds.size(); ++i)
    PointsModel(f.clouds[i]).integrate(volume, f.T_world_sensor_true[i]);
  volume.removeUnobservedBlocks();
  return volume;
}

double translationError(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm();
}
double rotationErrorDeg(const Pose& a, const Pose& b) {
  return rotationAngle(a.inverse() * b) / kDeg;
}

TEST(PointToPlane, IncrementBetweenInvertsApplyIncrement) {
  const Pose a = poseFromXyzRpy({100.0, -2000.0, 35.0}, 0.1, -0.2, 1.3);
  const Pose b = poseFromXyzRpy({100.4, -1999.7, 34.8}, 0.13, -0.16, 1.21);
  const Eigen::Vector3d pivot(101, -1998, 30);
  const Vector6d d = incrementBetween(a, b, pivot);
  const Pose c = applyIncrement(d, pivot, a);
  EXPECT_LT(translationError(b, c), 1e-9);
  EXPECT_LT(rotationErrorDeg(b, c), 1e-7);
}

// A frame displaced by 0.5 m and 5 degrees, in random directions (so with tilt, which the
// campaign alignment holds but a frame on its own need not), returns to its true pose.
TEST(FrameAlignment, RecoversHalfAMetreAndFiveDegrees) {
  const SimulatedFrames f = test::simulateFrames(test::shortShaftConfig(8, 0.003));
  const TsdVolume model = fuseTrue(f);
  sim::Rng rng(11);
  FrameAlignConfig config;
  config.hold_tilt = false;
  double worst_t = 0, worst_r = 0;
  std::size_t frames = 0;
  for (std::size_t i = 4; i + 4 < f.clouds.size(); ++i) {
    Pose start = f.T_world_sensor_true[i];
    start.prerotate(Eigen::AngleAxisd(5 * kDeg, randomUnit(rng)));
    start.translation() = f.T_world_sensor_true[i].translation() + 0.5 * randomUnit(rng);
    PosePrior prior;
    prior.T_world_sensor = start;
    prior.information = isotropicInformation(10 * kDeg, 1.0);
    const FrameAlignment a =
        alignFrame(model, PointsModel(f.clouds[i]).measurements(), prior, config);
    const double et = translationError(a.T_world_sensor, f.T_world_sensor_true[i]);
    const double er = rotationErrorDeg(a.T_world_sensor, f.T_world_sensor_true[i]);
    std::printf(
        "frame %zu: %.1f mm %.3f deg; %d iterations, rms %.2f mm, inliers %.2f, search "
        "moved %.2f m\n",
        i, et * 1e3, er, a.iterations, a.rms_m * 1e3, a.inlier_ratio, a.search_moved_m);
    EXPECT_TRUE(a.converged) << "frame " << i;
    EXPECT_FALSE(a.degenerate()) << "frame " << i;
    worst_t = std::max(worst_t, et);
    worst_r = std::max(worst_r, er);
    ++frames;
  }
  EXPECT_GE(frames, 8u);
  EXPECT_LT(worst_t, 0.005);
  EXPECT_LT(worst_r, 0.05);
}

// Without the search, point-to-plane alone stops at the nearest feature: the search is what
// recovers the axis and the heading (this is the comparison that justifies it).
TEST(FrameAlignment, WithoutTheSearchLargeOffsetsAlongTheAxisAreNotRecovered) {
  const SimulatedFrames f = test::simulateFrames(test::shortShaftConfig(8, 0.003));
  const TsdVolume model = fuseTrue(f);
  FrameAlignConfig config;
  config.search_extent_m = 0;
  std::size_t failed = 0, frames = 0;
  for (std::size_t i = 4; i + 4 < f.clouds.size(); ++i) {
    Pose start = f.T_world_sensor_true[i];
    start.prerotate(Eigen::AngleAxisd(4 * kDeg, Eigen::Vector3d::UnitZ()));
    start.translation() += Eigen::Vector3d(0, 0, 0.35);
    PosePrior prior;
    prior.T_world_sensor = start;
    prior.information = isotropicInformation(10 * kDeg, 1.0);
    const FrameAlignment a =
        alignFrame(model, PointsModel(f.clouds[i]).measurements(), prior, config);
    failed += translationError(a.T_world_sensor, f.T_world_sensor_true[i]) > 0.02 ? 1 : 0;
    ++frames;
  }
  std::printf("without the search %zu of %zu frames stay > 2 cm off\n", failed, frames);
  EXPECT_GE(failed, frames / 2);
}

// A frame that sees nothing of the model (beyond the reference's end) keeps the prior's pose
// and says it did not converge.
TEST(FrameAlignment, WithoutOverlapThePriorIsKeptAndFlagged) {
  const SimulatedFrames f = test::simulateFrames(test::shortShaftConfig(3, 0.003));
  const TsdVolume empty(VolumeConfig{}, f.T_world_sensor_true.front().translation());
  PosePrior prior;
  prior.T_world_sensor = f.T_world_sensor_true[2];
  prior.information = isotropicInformation(kDeg, 0.05);
  const FrameAlignment a = alignFrame(empty, PointsModel(f.clouds[2]).measurements(), prior);
  EXPECT_FALSE(a.converged);
  EXPECT_EQ(a.matches, 0u);
  EXPECT_LT((a.T_world_sensor.matrix() - prior.T_world_sensor.matrix()).norm(), 1e-12);
}

TEST(FrameAlignment, BadConfigurationIsRefused) {
  FrameAlignConfig c;
  c.stages.clear();
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = {};
  c.stages[2].kernel_width_m = 0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = {};
  c.search_after_stage = c.stages.size();
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = {};
  c.max_incidence_deg = 95;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  EXPECT_NO_THROW(FrameAlignConfig{}.validate());
}

}  // namespace
}  // namespace sw
