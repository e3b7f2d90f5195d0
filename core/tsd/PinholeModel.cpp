// Pinhole depth images and the 8-camera Tiff3D rig.
#include <cmath>
#include <stdexcept>

#include "core/tsd/PinholeKernel.h"
#include "core/tsd/ProjectiveIntegration.h"
#include "core/tsd/SensorModel.h"

namespace sw {
namespace {

struct PinholeProjector {
  detail::PinholeImage image;
  const std::uint8_t* rgb;  // may be null

  bool measure(const Eigen::Vector3f& p_camera, float* sd, int* pixel) const {
    return image.measure(p_camera, sd, pixel);
  }
  void updateBlock(const detail::BlockInSensor& block_camera, const detail::VoxelUpdate& update,
                   VoxelBlock& block) const {
    detail::updatePinholeBlock(image, block_camera, update, block);
  }
  const std::uint8_t* color(int pixel) const {
    return rgb == nullptr ? nullptr : rgb + 3 * static_cast<std::ptrdiff_t>(pixel);
  }
};

}  // namespace

PinholeModel::PinholeModel(const PinholeIntrinsics& intrinsics, std::vector<float> depth_m,
                           const Pose& T_sensor_camera, std::vector<std::uint8_t> rgb)
    : k_(intrinsics),
      depth_(std::move(depth_m)),
      T_sensor_camera_(T_sensor_camera),
      rgb_(std::move(rgb)) {
  const auto pixels = static_cast<std::size_t>(k_.width) * static_cast<std::size_t>(k_.height);
  if (k_.width <= 0 || k_.height <= 0 || depth_.size() != pixels || !(k_.fx > 0) || !(k_.fy > 0))
    throw std::invalid_argument("pinhole model: image size, depth size or focal length invalid");
  if (!rgb_.empty() && rgb_.size() != 3 * pixels)
    throw std::invalid_argument("pinhole model: colour image size differs from the depth image");
}

PointCloud PinholeModel::points(int stride) const {
  Tiff3DCamera camera;
  camera.intrinsics = k_;
  camera.depth_m = depth_;
  PointCloud cloud = pointsInCameraFrame(camera, stride);
  for (auto& p : cloud.points)
    p = (T_sensor_camera_ * p.cast<double>()).cast<float>();
  return cloud;
}

// The points whose bands decide which blocks a depth image touches. Neighbouring pixels' bands
// cross the same blocks, so a cell of kCell x kCell pixels is represented by its four corner
// rays and its centre ray, each at the cell's nearest and farthest depth, when the cell's
// footprint is below half a block and its depths span less than the free-space band (so the two
// bands of each ray overlap). Other cells (far, or with a depth edge) contribute every pixel.
std::vector<Eigen::Vector3f> PinholeModel::allocationSamples(const TsdVolume& volume) const {
  constexpr int kCell = 8;
  const double half_block = 0.5 * kBlockSide * volume.config().voxel_size_m;
  const double band = volume.config().free_space_m;
  std::vector<Eigen::Vector3f> samples;
  auto point = [&](double u, double v, double z) {
    return Eigen::Vector3f(static_cast<float>((u - k_.cx) / k_.fx * z),
                           static_cast<float>((v - k_.cy) / k_.fy * z), static_cast<float>(z));
  };
  for (int v0 = 0; v0 < k_.height; v0 += kCell) {
    for (int u0 = 0; u0 < k_.width; u0 += kCell) {
      const int u1 = std::min(u0 + kCell, k_.width) - 1, v1 = std::min(v0 + kCell, k_.height) - 1;
      float d_min = INFINITY, d_max = 0;
      for (int v = v0; v <= v1; ++v)
        for (int u = u0; u <= u1; ++u) {
          const float d = depth_[static_cast<std::size_t>(v) * static_cast<std::size_t>(k_.width) +
                                 static_cast<std::size_t>(u)];
          if (!(d > 0)) continue;
          d_min = std::min(d_min, d);
          d_max = std::max(d_max, d);
        }
      if (d_max == 0) continue;
      const double footprint = kCell * static_cast<double>(d_max) / std::min(k_.fx, k_.fy);
      if (footprint <= half_block && static_cast<double>(d_max - d_min) <= band) {
        for (const double z : {static_cast<double>(d_min), static_cast<double>(d_max)}) {
          samples.push_back(point(u0 - 0.5, v0 - 0.5, z));
          samples.push_back(point(u1 + 0.5, v0 - 0.5, z));
          samples.push_back(point(u0 - 0.5, v1 + 0.5, z));
          samples.push_back(point(u1 + 0.5, v1 + 0.5, z));
          samples.push_back(point(0.5 * (u0 + u1), 0.5 * (v0 + v1), z));
        }
        continue;
      }
      for (int v = v0; v <= v1; ++v)
        for (int u = u0; u <= u1; ++u) {
          const float d = depth_[static_cast<std::size_t>(v) * static_cast<std::size_t>(k_.width) +
                                 static_cast<std::size_t>(u)];
          if (d > 0) samples.push_back(point(u, v, d));
        }
    }
  }
  return samples;
}

void PinholeModel::integrate(TsdVolume& volume, const Pose& T_world_sensor) const {
  const std::vector<Eigen::Vector3f> samples_camera = allocationSamples(volume);
  const PinholeProjector projector{
      {depth_.data(), k_.width, k_.height, static_cast<float>(k_.fx), static_cast<float>(k_.fy),
       static_cast<float>(k_.cx), static_cast<float>(k_.cy)},
      rgb_.empty() ? nullptr : rgb_.data()};
  detail::integrateProjective(volume, T_world_sensor * T_sensor_camera_, projector, samples_camera,
                              false);
}

RaySet PinholeModel::rays(int stride) const {
  stride = std::max(stride, 1);
  RaySet rays;
  const Eigen::Matrix3f R = T_sensor_camera_.linear().cast<float>();
  const Eigen::Vector3f origin = T_sensor_camera_.translation().cast<float>();
  float max_depth = 0;
  for (float d : depth_)
    if (d > max_depth) max_depth = d;
  for (int v = 0; v < k_.height; v += stride) {
    for (int u = 0; u < k_.width; u += stride) {
      const Eigen::Vector3f dir_camera(static_cast<float>((u - k_.cx) / k_.fx),
                                       static_cast<float>((v - k_.cy) / k_.fy), 1.0f);
      rays.origins_sensor.push_back(origin);
      rays.directions_sensor.push_back(R * dir_camera.normalized());
    }
  }
  // The corner rays are the longest per unit of z-depth.
  const double corner = std::hypot(std::max(k_.cx, k_.width - k_.cx) / k_.fx,
                                   std::max(k_.cy, k_.height - k_.cy) / k_.fy);
  rays.max_range_m = static_cast<float>(
      static_cast<double>(max_depth) * std::sqrt(1 + corner * corner) * 1.25 + 0.5);
  return rays;
}

RigModel::RigModel(const Tiff3DFrame& frame) {
  cameras_.reserve(frame.cameras.size());
  for (const Tiff3DCamera& c : frame.cameras)
    cameras_.emplace_back(c.intrinsics, c.depth_m, c.T_rig_camera, c.rgb);
}

void RigModel::integrate(TsdVolume& volume, const Pose& T_world_rig) const {
  for (const PinholeModel& camera : cameras_)
    camera.integrate(volume, T_world_rig);
}

RaySet RigModel::rays(int stride) const {
  RaySet all;
  for (const PinholeModel& camera : cameras_) {
    RaySet r = camera.rays(stride);
    all.origins_sensor.insert(all.origins_sensor.end(), r.origins_sensor.begin(),
                              r.origins_sensor.end());
    all.directions_sensor.insert(all.directions_sensor.end(), r.directions_sensor.begin(),
                                 r.directions_sensor.end());
    all.max_range_m = std::max(all.max_range_m, r.max_range_m);
  }
  return all;
}

}  // namespace sw
