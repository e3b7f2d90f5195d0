#pragma once
// Raycasting a TsdVolume from a sensor pose (KinectFusion-style ray marching; the paper's
// Modelspace view used for alignment).
//
// Each ray walks the block grid, skips blocks that do not exist or hold no observed voxel of
// tsd <= 0, samples the nearest voxel one voxel apart through the others, and stops at the first
// crossing from positive (free) to negative tsd. The crossing is located on the trilinear
// interpolant and the normal is its gradient, pointing into free space, i.e. towards the
// sensor.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry/Pose.h"
#include "core/tsd/SensorModel.h"
#include "core/tsd/TsdVolume.h"

namespace sw {

struct RaycastConfig {
  float min_range_m = 0.05f;  // start this far along each ray
  float max_range_m = 0;      // 0: the ray set's own max_range_m
  // Optional per-ray window [start, end] (one entry per ray, or empty), within the limits above.
  // The alignment knows where each ray's surface should be (its measured range) and marches
  // only a window around it, which skips most of the empty shaft.
  std::span<const float> start_range_m, end_range_m;
};

// One entry per ray of the RaySet; where hit[i] is 0 the other entries are NaN.
struct RaycastResult {
  std::vector<std::uint8_t> hit;
  std::vector<float> range_m;  // distance along the ray from its origin
  std::vector<Eigen::Vector3f> points_sensor, normals_sensor;
  std::vector<Eigen::Vector3d> points_world;
  std::vector<Eigen::Vector3f> normals_world;
  std::size_t hits = 0;
};

RaycastResult raycast(const TsdVolume& volume, const Pose& T_world_sensor, const RaySet& rays,
                      const RaycastConfig& config = {});
// The same into `result`, reusing its memory. A caller that casts again and again (an alignment
// iteration, a benchmark) keeps one result: 65 bytes a ray of fresh memory a call are otherwise
// a large part of the cost, in page faults.
void raycast(const TsdVolume& volume, const Pose& T_world_sensor, const RaySet& rays,
             const RaycastConfig& config, RaycastResult& result);

}  // namespace sw
