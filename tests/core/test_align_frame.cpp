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

// A frame displaced by up to 0.5 m and 5 degrees returns to its true pose.
TEST(FrameAlignment, RecoversHalfAMetreAndFiveDegrees) {
  const SimulatedFrames f = test::simulateFrames(test::shortShaftConfig(8, 0.003));
  const TsdVolume model = fuseTrue(f);
  sim::Rng rng(11);
  double worst_t = 0, worst_r = 0;
  for (std::size_t i = 4; i + 4 < f.clouds.size(); i += 1) {
    const Eigen::Vector3d axis_dir = randomUnit(rng);
    const Eigen::Vector3d shift = 0.5 * randomUnit(rng);
    Pose start = f.T_world_sensor_true[i];
    start.prerotate(Eigen::AngleAxisd(5 * kDeg, axis_dir));
    start.translation() = f.T_world_sensor_true[i].translation() + shift;
    PosePrior prior;
    prior.T_world_sensor = start;
    prior.information = isotropicInformation(10 * kDeg, 1.0);
    FrameAlignConfig config;
    config.hold_tilt = false;
    const FrameAlignment a =
        alignFrame(model, PointsModel(f.clouds[i]).measurements(), prior, config);
    const double et = translationError(a.T_world_sensor, f.T_world_sensor_true[i]);
    const double er = rotationErrorDeg(a.T_world_sensor, f.T_world_sensor_true[i]);
    const Eigen::Vector3d dt =
        a.T_world_sensor.translation() - f.T_world_sensor_true[i].translation();
    const Eigen::AngleAxisd dr((a.T_world_sensor * f.T_world_sensor_true[i].inverse()).linear());
    std::printf("  dt %.3f %.3f %.3f  rot axis %.2f %.2f %.2f angle %.2f\n", dt.x(), dt.y(), dt.z(),
                dr.axis().x(), dr.axis().y(), dr.axis().z(), dr.angle() / kDeg);
    std::printf("search %.3f\n", a.search_shift_m);
    std::printf("frame %zu: %.1f mm %.3f deg it %d conv %d rms %.2f mm inl %.2f weak %d sig %.2g\n",
                i, et * 1e3, er, a.iterations, a.converged, a.rms_m * 1e3, a.inlier_ratio,
                a.constraint.weak_directions, a.constraint.weakest_sigma_m);
    worst_t = std::max(worst_t, et);
    worst_r = std::max(worst_r, er);
  }
  EXPECT_LT(worst_t, 0.005);
  EXPECT_LT(worst_r, 0.05);
}

}  // namespace
}  // namespace sw
