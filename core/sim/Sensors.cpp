#include "core/sim/Sensors.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sw::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

// Lamp-lit grey level of a camera pixel: Lambertian with a range fall-off, per material.
std::array<std::uint8_t, 3> shade(const RayHit& hit, const Eigen::Vector3d& dir) {
  static constexpr double kBase[3][3] = {
      {150, 138, 122},  // rock
      {110, 125, 140},  // steel
      {170, 150, 110},  // rubble
  };
  const double cos_inc = std::abs(dir.dot(hit.normal));
  const double falloff = std::min(1.0, 6.25 / std::max(hit.t * hit.t, 1e-6));
  const double k = std::clamp((0.15 + 0.85 * cos_inc) * (0.35 + 0.65 * falloff), 0.0, 1.0);
  const auto& b = kBase[static_cast<int>(hit.material)];
  return {static_cast<std::uint8_t>(b[0] * k), static_cast<std::uint8_t>(b[1] * k),
          static_cast<std::uint8_t>(b[2] * k)};
}

}  // namespace

MeasurementModel MeasurementModel::fromConfig(const SimConfig& c) {
  MeasurementModel m;
  m.range_noise_m = c.range_noise_m;
  m.dropout_fraction = c.dropout_fraction;
  m.grazing_dropout_cos = c.grazing_dropout_cos;
  m.outlier_fraction = c.outlier_fraction;
  m.min_range_m = c.min_range_m;
  m.max_range_m = c.max_range_m;
  return m;
}

RayMeasurement measureRay(const Scene& scene, const Eigen::Vector3d& origin,
                          const Eigen::Vector3d& dir, const MeasurementModel& model, Rng& rng) {
  const double u_drop = rng.uniform(), u_outlier = rng.uniform(), u_range = rng.uniform();
  const double noise = rng.normal();
  RayMeasurement m;
  const auto hit = scene.castRay(origin, dir, model.max_range_m);
  if (!hit) return m;
  m.hit = *hit;
  m.hit_found = true;
  if (hit->t < model.min_range_m) return m;
  const double cos_inc = std::abs(dir.dot(hit->normal));
  double p_drop = model.dropout_fraction;
  if (model.grazing_dropout_cos > 0 && cos_inc < model.grazing_dropout_cos)
    p_drop += (1 - p_drop) * (model.grazing_dropout_cos - cos_inc) / model.grazing_dropout_cos;
  if (u_drop < p_drop) return m;
  double range = 0;
  if (u_outlier < model.outlier_fraction) {
    range = model.min_range_m + u_range * (1.5 * hit->t - model.min_range_m);
  } else {
    range = hit->t + model.range_noise_m * noise;
  }
  if (range < model.min_range_m || range > model.max_range_m) return m;
  m.valid = true;
  m.range = range;
  return m;
}

std::vector<Eigen::Vector3d> pointsRayDirections(const SimConfig& c, Rng& rng) {
  const int na = c.points_azimuth_count, ne = c.points_elevation_count;
  const double tmax = std::tan(c.points_elevation_max_deg * kDeg), j = c.ray_jitter;
  const double off_a = rng.uniform(), off_e = rng.uniform(-0.5, 0.5);
  std::vector<Eigen::Vector3d> dirs;
  dirs.reserve(static_cast<std::size_t>(na) * static_cast<std::size_t>(ne));
  for (int e = 0; e < ne; ++e) {
    for (int a = 0; a < na; ++a) {
      const double ja = rng.uniform(-j, j), je = rng.uniform(-j, j);
      const double az = 2 * kPi * (a + off_a + ja) / na;
      const double s = std::clamp(-1.0 + 2.0 * (e + 0.5 + off_e + je) / ne, -1.0, 1.0);
      const double el = std::atan(s * tmax);
      dirs.emplace_back(std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el));
    }
  }
  return dirs;
}

std::vector<Eigen::Vector3d> profilerRayDirections(const SimConfig& c, Rng& rng) {
  const int nb = c.profiler_beams;
  // The encoder phase of each revolution is arbitrary.
  const double off = rng.uniform();
  std::vector<Eigen::Vector3d> dirs;
  dirs.reserve(static_cast<std::size_t>(nb));
  for (int b = 0; b < nb; ++b) {
    const double az = 2 * kPi * (b + off) / nb;
    dirs.emplace_back(std::sin(az), std::cos(az), 0.0);
  }
  return dirs;
}

PointCloud scanCloud(const Scene& scene, const Pose& T_world_sensor,
                     const std::vector<Eigen::Vector3d>& dirs_sensor, const MeasurementModel& model,
                     Rng& rng) {
  PointCloud cloud;
  cloud.points.reserve(dirs_sensor.size());
  const Eigen::Vector3d origin = T_world_sensor.translation();
  const Eigen::Matrix3d R = T_world_sensor.linear();
  for (const Eigen::Vector3d& d : dirs_sensor) {
    const RayMeasurement m = measureRay(scene, origin, R * d, model, rng);
    if (m.valid) cloud.points.push_back((m.range * d).cast<float>());
  }
  return cloud;
}

std::vector<Pose> rigCameraPoses(const SimConfig& c) {
  std::vector<Pose> poses;
  const double tilt = c.camera_tilt_deg * kDeg;
  for (int k = 0; k < 8; ++k) {
    const double b = k * 45.0 * kDeg;
    const Eigen::Vector3d f(std::cos(tilt) * std::sin(b), std::cos(tilt) * std::cos(b),
                            -std::sin(tilt));
    // Image y points down: minus the part of "up" orthogonal to the optical axis.
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d y = -(up - up.dot(f) * f).normalized();
    const Eigen::Vector3d x = y.cross(f);
    Pose T = Pose::Identity();
    T.linear().col(0) = x;
    T.linear().col(1) = y;
    T.linear().col(2) = f;
    T.translation() = c.rig_radius_m * Eigen::Vector3d(std::sin(b), std::cos(b), 0);
    poses.push_back(T);
  }
  return poses;
}

PinholeIntrinsics rigIntrinsics(const SimConfig& c) {
  PinholeIntrinsics in;
  in.width = c.camera_width;
  in.height = c.camera_height;
  in.fx = in.fy = 0.5 * c.camera_width / std::tan(0.5 * c.camera_hfov_deg * kDeg);
  in.cx = 0.5 * (c.camera_width - 1);
  in.cy = 0.5 * (c.camera_height - 1);
  return in;
}

Tiff3DFrame scanRig(const Scene& scene, const Pose& T_world_rig, const SimConfig& c,
                    const MeasurementModel& model, Rng& rng) {
  Tiff3DFrame frame;
  const PinholeIntrinsics in = rigIntrinsics(c);
  const std::vector<Pose> cams = rigCameraPoses(c);
  const auto pixels = static_cast<std::size_t>(in.width) * static_cast<std::size_t>(in.height);
  for (int k = 0; k < static_cast<int>(cams.size()); ++k) {
    Tiff3DCamera cam;
    cam.index = k;
    cam.intrinsics = in;
    cam.T_rig_camera = cams[static_cast<std::size_t>(k)];
    cam.depth_m.assign(pixels, 0.0f);
    cam.rgb.assign(pixels * 3, 0);
    const Pose T_world_cam = T_world_rig * cam.T_rig_camera;
    const Eigen::Vector3d origin = T_world_cam.translation();
    const Eigen::Matrix3d R = T_world_cam.linear();
    for (int v = 0; v < in.height; ++v) {
      for (int u = 0; u < in.width; ++u) {
        const Eigen::Vector3d d_cam((u - in.cx) / in.fx, (v - in.cy) / in.fy, 1.0);
        const double n = d_cam.norm();
        const Eigen::Vector3d dir = R * (d_cam / n);
        const RayMeasurement m = measureRay(scene, origin, dir, model, rng);
        const auto px = static_cast<std::size_t>(v) * static_cast<std::size_t>(in.width) +
                        static_cast<std::size_t>(u);
        // z-depth along the optical axis, not the Euclidean range.
        if (m.valid) cam.depth_m[px] = static_cast<float>(m.range / n);
        if (m.hit_found) {
          const auto rgb = shade(m.hit, dir);
          std::copy(rgb.begin(), rgb.end(), cam.rgb.begin() + static_cast<std::ptrdiff_t>(3 * px));
        }
      }
    }
    frame.cameras.push_back(std::move(cam));
  }
  return frame;
}

}  // namespace sw::sim
