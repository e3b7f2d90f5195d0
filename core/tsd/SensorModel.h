#pragma once
// Sensor models (METHOD.md, "Sensor models"). Each answers two questions: where a voxel centre
// projects and what was measured there (integration), and which rays the sensor casts
// (raycasting). All four integrate through one projective, block-ordered update
// (ProjectiveIntegration.h): the blocks along every measured ray's band are allocated, and then
// every voxel of those blocks is projected into the sensor once.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "core/geometry/PointCloud.h"
#include "core/geometry/Pose.h"
#include "core/io/Tiff3D.h"
#include "core/tsd/TsdVolume.h"

namespace sw {

namespace detail {
struct CylinderProjector;

// A cube-map pixel's plane n . p = d, sensor frame (core/tsd/CubeMap.h).
struct CubePlane {
  float nx = 0, ny = 0, nz = 0;
  float d = std::numeric_limits<float>::quiet_NaN();  // NaN: nothing measured here
  float signedDistance(const Eigen::Vector3f& p) const {
    return nx * p.x() + ny * p.y() + nz * p.z() - d;
  }
};
static_assert(sizeof(CubePlane) == 16);
}  // namespace detail

// Rays in the sensor frame: unit directions, each with its own origin (the camera centres of a
// rig, the slice centres of the cylindrical model).
struct RaySet {
  std::vector<Eigen::Vector3f> origins_sensor;
  std::vector<Eigen::Vector3f> directions_sensor;
  float max_range_m = 0;  // beyond the longest measurement of the frame
  std::size_t size() const { return directions_sensor.size(); }
};

// A frame's measurements as rays through the measured points, in the sensor frame: point i is
// rays.origins_sensor[i] + range_m[i] * rays.directions_sensor[i]. Raycasting these rays from a
// pose estimate pairs every measurement with the model surface along its own line of sight
// (projective association, used by the alignment).
struct Measurements {
  RaySet rays;
  std::vector<float> range_m;
  std::size_t size() const { return range_m.size(); }
  Eigen::Vector3f point(std::size_t i) const {
    return rays.origins_sensor[i] + range_m[i] * rays.directions_sensor[i];
  }
  // Appends the measurement of `point` seen from `origin`; skips non-finite or zero ranges.
  void add(const Eigen::Vector3f& origin, const Eigen::Vector3f& point);
};

class SensorModel {
 public:
  virtual ~SensorModel() = default;
  virtual const char* name() const = 0;
  // Fuses the frame, observed from T_world_sensor, into the volume. Parallel over blocks (TBB;
  // the caller limits threads with a tbb::task_arena). The result does not depend on the number
  // of threads.
  virtual void integrate(TsdVolume& volume, const Pose& T_world_sensor) const = 0;
  // The rays this sensor casts. `stride` (>= 1) thins image-like sensors (every stride-th column
  // and row); point sensors cast one ray through every measured point.
  virtual RaySet rays(int stride = 1) const = 0;
  // Every stride-th valid measurement (>= 1), in storage order, with the ray it was measured on.
  virtual Measurements measurements(int stride = 1) const = 0;
};

// A point cloud in the sensor frame, measured from the sensor origin (a scanner or a lidar).
// Integration sorts the points into a cube map of range images around the origin: six pinhole
// faces of 90 degrees, with about 1.5 points per pixel whatever the scanner's density. Each
// pixel keeps the plane through its mean point, with a normal from its neighbours, and a voxel's
// signed distance is taken to that plane (core/tsd/CubeMap.h).
class PointsModel final : public SensorModel {
 public:
  explicit PointsModel(PointCloud points_sensor, float truncation_m = 0.06f);
  const char* name() const override { return "points"; }
  void integrate(TsdVolume& volume, const Pose& T_world_sensor) const override;
  RaySet rays(int stride = 1) const override;
  Measurements measurements(int stride = 1) const override;

  int faceResolution() const { return n_; }
  const PointCloud& points() const { return points_; }

 private:
  PointCloud points_;
  int n_ = 0;                                     // pixels along a cube face edge
  std::vector<detail::CubePlane> planes_;         // 6 n^2, CubeMap.h
  std::vector<Eigen::Vector3f> samples_;          // mean points of the measured pixels
  std::vector<std::array<std::uint8_t, 3>> rgb_;  // per pixel when the points have colour
};

// A depth image (z-depth along the optical axis, OpenCV camera frame: x right, y down, z
// forward) mounted at T_sensor_camera.
class PinholeModel final : public SensorModel {
 public:
  PinholeModel(const PinholeIntrinsics& intrinsics, std::vector<float> depth_m,
               const Pose& T_sensor_camera = Pose::Identity(), std::vector<std::uint8_t> rgb = {});
  const char* name() const override { return "pinhole"; }
  void integrate(TsdVolume& volume, const Pose& T_world_sensor) const override;
  RaySet rays(int stride = 1) const override;
  Measurements measurements(int stride = 1) const override;
  // The measured points in the sensor frame (every stride-th pixel).
  PointCloud points(int stride = 1) const;

  const PinholeIntrinsics& intrinsics() const { return k_; }
  const Pose& T_sensor_camera() const { return T_sensor_camera_; }

 private:
  std::vector<Eigen::Vector3f> allocationSamples(const TsdVolume& volume) const;

  PinholeIntrinsics k_;
  std::vector<float> depth_;
  Pose T_sensor_camera_;
  std::vector<std::uint8_t> rgb_;
};

// The 8-camera panoramic rig of a Tiff3D frame: eight pinholes pushed one after another.
class RigModel final : public SensorModel {
 public:
  explicit RigModel(const Tiff3DFrame& frame);
  const char* name() const override { return "tiff3d"; }
  void integrate(TsdVolume& volume, const Pose& T_world_rig) const override;
  RaySet rays(int stride = 1) const override;
  Measurements measurements(int stride = 1) const override;
  const std::vector<PinholeModel>& cameras() const { return cameras_; }

 private:
  std::vector<PinholeModel> cameras_;
};

// The paper's cylindrical model (eq. 1-3): the points sorted into slices along the sensor's z
// axis and beams of azimuth around it, as if a 2D profiler moved along the shaft. The paper's
// one symbol `s` is two resolutions here: a slice height in metres and a beam width in radians.
// Distances are horizontal, from the sensor axis (eq. 3 with c = (0, 0, v_z) in the sensor
// frame, which is the paper's (t_x, t_y, v_z) for an upright sensor). Azimuth bins wrap around
// the 0/2 pi seam; voxels beyond the first and last slice are not updated; an empty bin is
// filled only from true neighbours that agree.
//
// A frame that is one ring of a profiler (its points span less than half the distance to the
// next frames) stands for the wall half way to the rings either side of it: its one slice is
// centred on the ring and 1.2 times that distance high, so that the rings of a campaign tile
// the wall, overlapping a little, instead of leaving bands between them that one campaign sees
// and the other does not (or hairline gaps where the spacing changes from ring to ring).
struct CylindricalConfig {
  double slice_height_m = 0;  // 0: the voxel size, or 1.2 frame_spacing_m for a ring
  double beam_width_rad = 0;  // 0: the voxel size seen at the median horizontal range
  // How far this frame is from its neighbours along the campaign (half the distance between the
  // frames before and after it; makeSensorModel fills it in). 0: unknown.
  double frame_spacing_m = 0;
};

class CylindricalModel final : public SensorModel {
 public:
  CylindricalModel(PointCloud points_sensor, const CylindricalConfig& config, double voxel_size_m,
                   float truncation_m = 0.06f);
  const char* name() const override { return "cylindrical"; }
  void integrate(TsdVolume& volume, const Pose& T_world_sensor) const override;
  RaySet rays(int stride = 1) const override;
  Measurements measurements(int stride = 1) const override;

  double sliceHeight() const { return slice_h_; }
  double beamWidth() const { return beam_w_; }
  int slices() const { return n_z_; }
  int beams() const { return n_b_; }

 private:
  detail::CylinderProjector projector() const;

  PointCloud points_;
  // Where the bands of integrate() are allocated: the points, and where a slice is higher than
  // a voxel, copies of them at its bottom and top (and a block apart between), so that every
  // block the slice reaches exists.
  std::vector<Eigen::Vector3f> bandSamples() const;

  double slice_h_ = 0, beam_w_ = 0, z0_ = 0, voxel_ = 0;
  int n_z_ = 0, n_b_ = 0;
  std::vector<float> rho_;  // n_z * n_b horizontal ranges, 0 = empty
};

}  // namespace sw
