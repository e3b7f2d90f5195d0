// The measurements of each sensor model as rays through the measured points.
#include <algorithm>
#include <cmath>

#include "core/tsd/SensorModel.h"

namespace sw {
namespace {

// Beyond the longest measurement, as RaySet::max_range_m promises.
void finish(Measurements& m) {
  float longest = 0;
  for (float r : m.range_m)
    longest = std::max(longest, r);
  m.rays.max_range_m = std::max(m.rays.max_range_m, longest * 1.25f + 0.5f);
}

}  // namespace

void Measurements::add(const Eigen::Vector3f& origin, const Eigen::Vector3f& point) {
  const Eigen::Vector3f d = point - origin;
  const float r = d.norm();
  if (!(r > 0) || !std::isfinite(r)) return;
  rays.origins_sensor.push_back(origin);
  rays.directions_sensor.push_back(d / r);
  range_m.push_back(r);
}

Measurements PointsModel::measurements(int stride) const {
  const auto step = static_cast<std::size_t>(std::max(stride, 1));
  Measurements m;
  for (std::size_t i = 0; i < points_.size(); i += step)
    m.add(Eigen::Vector3f::Zero(), points_.absolute(i).cast<float>());
  finish(m);
  return m;
}

Measurements PinholeModel::measurements(int stride) const {
  const int step = std::max(stride, 1);
  const Eigen::Vector3f origin = T_sensor_camera_.translation().cast<float>();
  const Eigen::Matrix3f R = T_sensor_camera_.linear().cast<float>();
  Measurements m;
  int valid = 0;
  for (int v = 0; v < k_.height; ++v) {
    for (int u = 0; u < k_.width; ++u) {
      const float z = depth_[static_cast<std::size_t>(v) * static_cast<std::size_t>(k_.width) +
                             static_cast<std::size_t>(u)];
      if (!(z > 0) || !std::isfinite(z)) continue;
      if (valid++ % step != 0) continue;
      const Eigen::Vector3f p_camera(static_cast<float>((u - k_.cx) / k_.fx) * z,
                                     static_cast<float>((v - k_.cy) / k_.fy) * z, z);
      m.add(origin, R * p_camera + origin);
    }
  }
  finish(m);
  return m;
}

Measurements RigModel::measurements(int stride) const {
  Measurements all;
  for (const PinholeModel& camera : cameras_) {
    Measurements m = camera.measurements(stride);
    all.rays.origins_sensor.insert(all.rays.origins_sensor.end(), m.rays.origins_sensor.begin(),
                                   m.rays.origins_sensor.end());
    all.rays.directions_sensor.insert(all.rays.directions_sensor.end(),
                                      m.rays.directions_sensor.begin(),
                                      m.rays.directions_sensor.end());
    all.range_m.insert(all.range_m.end(), m.range_m.begin(), m.range_m.end());
  }
  finish(all);
  return all;
}

// Each point is seen from the sensor axis at its own height, as eq. 3 measures it.
Measurements CylindricalModel::measurements(int stride) const {
  const auto step = static_cast<std::size_t>(std::max(stride, 1));
  Measurements m;
  for (std::size_t i = 0; i < points_.size(); i += step) {
    const Eigen::Vector3f& p = points_.points[i];
    m.add(Eigen::Vector3f(0, 0, p.z()), p);
  }
  finish(m);
  return m;
}

}  // namespace sw
