#include "core/sim/Drift.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/sim/Random.h"
#include "core/sim/ShaftModel.h"

namespace sw::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

Eigen::Matrix3d rotZ(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix();
}

// The rotation that tilts +z onto the axis tangent (the smallest such rotation).
Eigen::Matrix3d tiltTo(const Eigen::Vector3d& up) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), up).toRotationMatrix();
}

}  // namespace

std::vector<double> frameDepths(const SimConfig& c) {
  const double spacing =
      c.sensor == SensorKind::Profiler ? c.profiler_spacing_m : c.frame_spacing_m;
  std::vector<double> d;
  for (std::size_t i = 0;; ++i) {
    const double depth = c.start_depth_m + static_cast<double>(i) * spacing;
    if (depth > c.shaft_length_m + 1e-9) break;
    d.push_back(depth);
  }
  return d;
}

Trajectory makeTrajectory(const SimConfig& c, const ShaftAxis& axis, CampaignRole role) {
  const auto campaign = static_cast<std::uint64_t>(role);
  const CampaignParams& p = role == CampaignRole::Reference ? c.reference : c.current;
  const std::uint64_t seed = hashSeed(measurementSeed(c), campaign, 0x7A7E);
  const CurveNoise sway_x(hashSeed(seed, 1), c.sway_amplitude_m, c.sway_wavelength_m);
  const CurveNoise sway_y(hashSeed(seed, 2), c.sway_amplitude_m, c.sway_wavelength_m);
  const CurveNoise roll(hashSeed(seed, 3), c.wobble_deg * kDeg, c.wobble_wavelength_m);
  const CurveNoise pitch(hashSeed(seed, 4), c.wobble_deg * kDeg, c.wobble_wavelength_m);
  const CurveNoise yaw(hashSeed(seed, 5), c.wobble_deg * kDeg, c.wobble_wavelength_m);
  Rng rng(hashSeed(seed, 6));

  Trajectory t;
  t.depth_m = frameDepths(c);
  const Eigen::Vector3d lateral_dir(std::sin(p.lateral_drift_bearing_deg * kDeg),
                                    std::cos(p.lateral_drift_bearing_deg * kDeg), 0);
  double lateral = 0, along = 0, yaw_drift = 0;
  for (std::size_t i = 0; i < t.depth_m.size(); ++i) {
    const double d = t.depth_m[i], z = -d;
    Pose T = Pose::Identity();
    const Eigen::Vector2d xy = axis.center(z) + Eigen::Vector2d(sway_x.value(d), sway_y.value(d));
    T.translation() = Eigen::Vector3d(xy.x(), xy.y(), z);
    // Heading is clockwise from north, so it is a negative rotation about +z.
    T.linear() = tiltTo(axis.tangentUp(z)) * rotZ(-p.heading_deg * kDeg + yaw.value(d)) *
                 Eigen::AngleAxisd(pitch.value(d), Eigen::Vector3d::UnitY()).matrix() *
                 Eigen::AngleAxisd(roll.value(d), Eigen::Vector3d::UnitX()).matrix();
    t.T_world_sensor_true.push_back(T);
    t.time_s.push_back((d - t.depth_m.front()) / c.speed_m_s);

    // The same five numbers are drawn for every frame, so the stream never shifts.
    const double step = i == 0 ? 0.0 : std::abs(d - t.depth_m[i - 1]);
    const double u_lat = rng.uniform(), u_along = rng.uniform(), u_yaw = rng.uniform();
    const double n_roll = rng.normal(p.roll_pitch_noise_deg * kDeg);
    const double n_pitch = rng.normal(p.roll_pitch_noise_deg * kDeg);
    lateral += 2 * p.lateral_drift_per_m * step * u_lat;
    along += 2 * p.along_drift_per_m * step * u_along;
    yaw_drift += 2 * p.yaw_drift_deg_per_m * kDeg * step * u_yaw;

    Pose E = Pose::Identity();
    E.translation() =
        T.translation() + p.initial_offset_m + lateral * lateral_dir - along * axis.tangentUp(z);
    E.linear() = rotZ(p.initial_yaw_deg * kDeg + yaw_drift) *
                 Eigen::AngleAxisd(n_roll, Eigen::Vector3d::UnitX()).matrix() *
                 Eigen::AngleAxisd(n_pitch, Eigen::Vector3d::UnitY()).matrix() * T.linear();
    t.T_world_sensor_est.push_back(E);
  }
  return t;
}

DriftSummary driftAt(const Trajectory& t, std::size_t i) {
  const Pose& T = t.T_world_sensor_true.at(i);
  const Pose& E = t.T_world_sensor_est.at(i);
  const Eigen::Vector3d d = E.translation() - T.translation();
  const Eigen::Matrix3d R = E.linear() * T.linear().transpose();
  DriftSummary s;
  s.lateral_m = d.head<2>().norm();
  s.along_m = -d.z();
  s.yaw_deg = std::atan2(R(1, 0), R(0, 0)) / kDeg;
  return s;
}

ReferenceWarp::ReferenceWarp(const Trajectory& reference) : depth_(reference.depth_m) {
  for (std::size_t i = 0; i < reference.size(); ++i)
    M_.push_back(reference.T_world_sensor_est[i] * reference.T_world_sensor_true[i].inverse());
}

Pose ReferenceWarp::at(double depth) const {
  if (M_.empty()) return Pose::Identity();
  if (depth <= depth_.front()) return M_.front();
  if (depth >= depth_.back()) return M_.back();
  const auto it = std::upper_bound(depth_.begin(), depth_.end(), depth);
  const auto j = static_cast<std::size_t>(it - depth_.begin());  // depth_[j-1] <= depth < [j]
  const double w = (depth - depth_[j - 1]) / (depth_[j] - depth_[j - 1]);
  const Eigen::Quaterniond q0(M_[j - 1].linear()), q1(M_[j].linear());
  Pose M = Pose::Identity();
  M.linear() = q0.slerp(w, q1).toRotationMatrix();
  M.translation() = (1 - w) * M_[j - 1].translation() + w * M_[j].translation();
  return M;
}

}  // namespace sw::sim
