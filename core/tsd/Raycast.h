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
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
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

// What raycasting one volume again and again needs to know of it, kept between the calls (the
// alignment casts every frame of a campaign into one reference volume):
//  - its blocks by block layer along z, the shaft's axis, so that a call sets up the block cells
//    within its rays' reach from the blocks of those layers alone, not from every block of a
//    shaft hundreds of metres deep;
//  - the blocks in which no ray's crossing can end (free space only), found out by the first ray
//    that enters each and passed unread by every call after. A block in which one can end is
//    read whole by the first ray of each call that enters it, which brings it into cache for
//    the rays after (measured: remembering those too made casts slower, docs/performance.md).
// A cast through the index gives the same result, to the bit, as one through the volume. The
// index refers to the volume: build it once the volume is complete and do not change the volume
// while the index is in use. Several threads may cast through one index at once.
class RaycastIndex {
 public:
  explicit RaycastIndex(const TsdVolume& volume);

  const TsdVolume& volume() const { return volume_; }
  // The volume's block count when the index was built; a cast through an index whose volume has
  // since gained blocks throws std::logic_error.
  std::size_t blockCount() const { return block_count_; }

  // ---- for the raycaster --------------------------------------------------------------------
  // The box of all blocks (inclusive); empty (lo > hi) for a volume without blocks.
  const Eigen::Vector3i& blockLo() const { return block_lo_; }
  const Eigen::Vector3i& blockHi() const { return block_hi_; }
  // The slots of the blocks with z_lo <= z <= z_hi.
  std::span<const std::uint32_t> slotsInLayers(std::int32_t z_lo, std::int32_t z_hi) const;
  // Whether the block at `slot` is known to hold no crossing's end.
  bool passable(std::uint32_t slot) const {
    return passable_[slot].load(std::memory_order_relaxed) != 0;
  }
  void rememberPassable(std::uint32_t slot) const {
    passable_[slot].store(1, std::memory_order_relaxed);
  }

 private:
  const TsdVolume& volume_;
  std::size_t block_count_;
  Eigen::Vector3i block_lo_, block_hi_;
  std::vector<std::uint32_t> slots_by_layer_;  // sorted by block z
  std::vector<std::uint32_t> layer_start_;     // layer z = block_lo_.z() + k: [k], [k + 1])
  std::unique_ptr<std::atomic<std::uint8_t>[]> passable_;  // per slot, 0 or 1
};

RaycastResult raycast(const TsdVolume& volume, const Pose& T_world_sensor, const RaySet& rays,
                      const RaycastConfig& config = {});
// The same into `result`, reusing its memory. A caller that casts again and again (an alignment
// iteration, a benchmark) keeps one result: 65 bytes a ray of fresh memory a call are otherwise
// a large part of the cost, in page faults.
void raycast(const TsdVolume& volume, const Pose& T_world_sensor, const RaySet& rays,
             const RaycastConfig& config, RaycastResult& result);
// The same through an index of the volume, for a caller that casts into one volume many times.
void raycast(const RaycastIndex& index, const Pose& T_world_sensor, const RaySet& rays,
             const RaycastConfig& config, RaycastResult& result);

}  // namespace sw
