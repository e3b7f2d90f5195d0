#include "support/ShaftScenes.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sim/Presets.h"
#include "core/sim/Random.h"
#include "core/sim/Sensors.h"

namespace sw::test {

sim::SimConfig shortShaftConfig(double length_m, double range_noise_m, sim::SensorKind sensor) {
  sim::SimConfig c = sim::presetConfig("demo", 7);
  c.sensor = sensor;
  c.start_depth_m = 1.0;
  c.shaft_length_m = 1.0 + length_m;
  c.changes.clear();
  c.range_noise_m = range_noise_m;
  c.dropout_fraction = 0;
  c.outlier_fraction = 0;
  return c;
}

SimulatedFrames simulateFrames(const sim::SimConfig& config, bool current_scene) {
  SimulatedFrames out;
  out.config = config;
  out.model = sim::buildShaftModel(config);
  const sim::ShaftAxis axis = sim::makeShaftAxis(config);
  const sim::Trajectory trajectory = sim::makeTrajectory(
      config, axis, current_scene ? sim::CampaignRole::Current : sim::CampaignRole::Reference);
  out.T_world_sensor_true = trajectory.T_world_sensor_true;
  const sim::Scene& scene = current_scene ? out.model.current : out.model.reference;
  const sim::MeasurementModel measurement = sim::MeasurementModel::fromConfig(config);
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    sim::Rng rng(sim::hashSeed(config.seed, current_scene ? 2 : 1, i));
    const Pose& T = trajectory.T_world_sensor_true[i];
    if (config.sensor == sim::SensorKind::Tiff3D) {
      out.rigs.push_back(sim::scanRig(scene, T, config, measurement, rng));
    } else {
      const auto dirs = config.sensor == sim::SensorKind::Profiler
                            ? sim::profilerRayDirections(config, rng)
                            : sim::pointsRayDirections(config, rng);
      out.clouds.push_back(sim::scanCloud(scene, T, dirs, measurement, rng));
    }
  }
  return out;
}

double signedErrorToTruth(const sim::Scene& scene, const Eigen::Vector3d& p,
                          const Eigen::Vector3d& n) {
  constexpr double kBack = 0.1;
  const Eigen::Vector3d start = p + kBack * n;
  if (!scene.isFree(start)) return std::numeric_limits<double>::quiet_NaN();
  const auto hit = scene.castRay(start, -n, 3 * kBack);
  if (!hit) return std::numeric_limits<double>::quiet_NaN();
  return hit->t - kBack;
}

ErrorStats errorStats(std::vector<double> errors) {
  std::erase_if(errors, [](double e) { return !std::isfinite(e); });
  ErrorStats s;
  s.count = errors.size();
  if (errors.empty()) return s;
  std::vector<double> abs_errors;
  for (double e : errors) {
    s.mean_signed += e;
    abs_errors.push_back(std::abs(e));
  }
  s.mean_signed /= static_cast<double>(errors.size());
  std::sort(abs_errors.begin(), abs_errors.end());
  for (double a : abs_errors)
    s.mean_abs += a;
  s.mean_abs /= static_cast<double>(abs_errors.size());
  s.median_abs = abs_errors[abs_errors.size() / 2];
  s.p95_abs = abs_errors[std::min(abs_errors.size() - 1, abs_errors.size() * 95 / 100)];
  s.max_abs = abs_errors.back();
  return s;
}

}  // namespace sw::test
