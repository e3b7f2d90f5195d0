#pragma once
// The simulated sensors. Each casts its rays from the TRUE sensor pose into a Scene and returns
// the measurement in the sensor frame, with the measurement model applied to every ray:
// Gaussian range noise, random dropouts (more at grazing incidence), and outliers (a random
// range between min_range and 1.5 times the true range).
//
//  - points:   a panoramic scanner: azimuth_count x elevation_count rays over 360 degrees and
//              +-elevation_max, elevations evenly spaced in tan(elevation) (evenly spaced rows
//              on a cylindrical wall); the lattice is shifted randomly per frame and every ray
//              jittered, so frames do not sample identical points.
//  - profiler: a 2D laser scanner, beams in the sensor's x-y plane.
//  - tiff3d:   the 8-camera rig: pinhole depth cameras at bearings k * 45 degrees of the rig,
//              tilted down by camera_tilt_deg, z-depth in metres (0 = no measurement).

#include <vector>

#include "core/geometry/PointCloud.h"
#include "core/geometry/Pose.h"
#include "core/io/Tiff3D.h"
#include "core/sim/Random.h"
#include "core/sim/Scene.h"
#include "core/sim/SimConfig.h"

namespace sw::sim {

struct MeasurementModel {
  double range_noise_m = 0.005;
  double dropout_fraction = 0.02;
  double grazing_dropout_cos = 0.2;  // below this |cos(incidence)| dropouts rise linearly to 1
  double outlier_fraction = 0.001;
  double min_range_m = 0.3;
  double max_range_m = 12;
  static MeasurementModel fromConfig(const SimConfig& c);
};

// One ray: the measured range (metres) or nothing. Always draws the same count of random numbers.
struct RayMeasurement {
  bool valid = false;
  double range = 0;
  RayHit hit;  // the true hit (when there was one)
  bool hit_found = false;
};
RayMeasurement measureRay(const Scene& scene, const Eigen::Vector3d& origin_world,
                          const Eigen::Vector3d& dir_world, const MeasurementModel& model,
                          Rng& rng);

// Unit ray directions of one frame of the panoramic scanner, in the sensor frame.
std::vector<Eigen::Vector3d> pointsRayDirections(const SimConfig& c, Rng& rng);
std::vector<Eigen::Vector3d> profilerRayDirections(const SimConfig& c, Rng& rng);

// Casts `dirs_sensor` from T_world_sensor; returns the measured points in the sensor frame.
PointCloud scanCloud(const Scene& scene, const Pose& T_world_sensor,
                     const std::vector<Eigen::Vector3d>& dirs_sensor, const MeasurementModel& model,
                     Rng& rng);

// The rig's cameras: poses in the rig (sensor) frame and intrinsics (pixel centres at integer
// coordinates: x_cam = (u - cx) / fx).
std::vector<Pose> rigCameraPoses(const SimConfig& c);
PinholeIntrinsics rigIntrinsics(const SimConfig& c);
Tiff3DFrame scanRig(const Scene& scene, const Pose& T_world_rig, const SimConfig& c,
                    const MeasurementModel& model, Rng& rng);

}  // namespace sw::sim
