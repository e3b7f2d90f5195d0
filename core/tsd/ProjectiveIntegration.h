#pragma once
// The one integration loop behind every sensor model (internal to core/tsd).
//
// 1. Allocation: each measured sample spans a band along its ray, from free_space_m in front of
//    the measurement to truncation_m behind it. The blocks the band crosses are collected (a 3D
//    DDA over the block grid), sorted and allocated, so the allocation order and with it the
//    volume do not depend on the number of threads.
// 2. Update, block by block in parallel: every voxel centre of those blocks is projected into the
//    sensor once. Where a measurement exists and the voxel lies at most one truncation behind
//    it, the voxel takes part in a running average of tsd = min(sd / truncation, 1), with weight
//    +1 up to max_weight. So free space in front of the surface is carved towards +1 while
//    unobserved voxels keep weight 0. Updating block by block keeps the writes local in memory.
//
// A Projector provides
//   bool measure(const Eigen::Vector3f& p_sensor, float* sd_m, int* pixel) const;
//     the signed distance (metres, positive in front of the measured surface) of a point in the
//     sensor frame along the sensor's own metric, and the pixel that measured it;
//   const std::uint8_t* color(int pixel) const;  // RGB of that pixel, nullptr without colour.
// and may provide
//   void classifyRow(const Eigen::Vector3f& first, const Eigen::Vector3f& step, int count,
//                    float margin, std::uint8_t* states) const;
//     for the points first + k step (pointAlong, sensor frame), 0 where measure() fails, 2 where
//     sd > margin, else 1: the free-space corners of markSeenThrough, a row at a time;
//   void updateBlock(const BlockInSensor& block_sensor, const VoxelUpdate& update,
//                    VoxelBlock& block) const;
//     the whole update of one block without colour, the same as the loop below would do with
//     measure() at the centres BlockInSensor gives: a projector that can share work along a
//     block row (the face of a cube map, SIMD) does it there.

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry/Pose.h"
#include "core/tsd/TsdVolume.h"

namespace sw::detail {

// The running average's parameters.
struct VoxelUpdate {
  float inv_truncation = 0;
  float min_sd_m = 0;  // minus the truncation: voxels further behind the surface are left alone
  int max_weight = 0;
};

// start + k step, evaluated so, in every implementation of a row.
inline Eigen::Vector3f pointAlong(const Eigen::Vector3f& start, const Eigen::Vector3f& step,
                                  int k) {
  const auto f = static_cast<float>(k);
  return {start.x() + f * step.x(), start.y() + f * step.y(), start.z() + f * step.z()};
}

// A block's voxel centres in the sensor frame: voxel (x, y, z) of the block is at
// p0 + z step_z + y step_y + x step_x, evaluated in that order (rowStart, then the row).
struct BlockInSensor {
  Eigen::Vector3f p0, step_x, step_y, step_z;
  Eigen::Vector3f rowStart(int y, int z) const {
    const auto fy = static_cast<float>(y), fz = static_cast<float>(z);
    return {p0.x() + fz * step_z.x() + fy * step_y.x(), p0.y() + fz * step_z.y() + fy * step_y.y(),
            p0.z() + fz * step_z.z() + fy * step_y.z()};
  }
};

template <class Projector>
concept ClassifiesRows = requires(const Projector& p, const Eigen::Vector3f& v, std::uint8_t* s) {
  p.classifyRow(v, v, 1, 0.0f, s);
};

template <class Projector>
concept UpdatesBlocks = requires(const Projector& p, const BlockInSensor& b, const VoxelUpdate& u,
                                 VoxelBlock& block) {
  p.updateBlock(b, u, block);
};

// Calls `emit(key)` for every block that the segment a..b (volume frame, metres) passes through.
// A point belongs to the block of its nearest voxel centre.
template <class Emit>
void forEachBlockOnSegment(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float voxel_size,
                           Emit&& emit) {
  const BlockGridMap grid(voxel_size);
  const Eigen::Vector3f ua = grid(a), ub = grid(b);
  Eigen::Vector3i cell(floorToInt(ua.x()), floorToInt(ua.y()), floorToInt(ua.z()));
  const Eigen::Vector3i last(floorToInt(ub.x()), floorToInt(ub.y()), floorToInt(ub.z()));
  const Eigen::Vector3f d = ub - ua;
  Eigen::Vector3i step;
  Eigen::Vector3f t_max, t_delta;
  for (int i = 0; i < 3; ++i) {
    step[i] = d[i] > 0 ? 1 : (d[i] < 0 ? -1 : 0);
    if (step[i] == 0) {
      t_max[i] = t_delta[i] = INFINITY;
    } else {
      const float next = static_cast<float>(cell[i] + (step[i] > 0 ? 1 : 0));
      t_max[i] = (next - ua[i]) / d[i];
      t_delta[i] = static_cast<float>(step[i]) / d[i];
    }
  }
  const int n = (last - cell).cwiseAbs().sum();
  emit(BlockIndex{cell.x(), cell.y(), cell.z()});
  for (int k = 0; k < n; ++k) {
    int axis = 0;
    if (t_max[1] < t_max[axis]) axis = 1;
    if (t_max[2] < t_max[axis]) axis = 2;
    cell[axis] += step[axis];
    t_max[axis] += t_delta[axis];
    emit(BlockIndex{cell.x(), cell.y(), cell.z()});
  }
}

// A set of packed block keys (open addressing): the bands of neighbouring samples cross mostly
// the same blocks, so collecting them in a set keeps the sort below to the distinct ones.
class BlockKeySet {
 public:
  BlockKeySet() : slots_(kInitial, kEmpty) {}
  void insert(std::uint64_t key) {
    for (std::size_t i = hash(key);; i = (i + 1) & (slots_.size() - 1)) {
      if (slots_[i] == key) return;
      if (slots_[i] == kEmpty) {
        slots_[i] = key;
        if (2 * ++size_ > slots_.size()) grow();
        return;
      }
    }
  }
  template <class F>
  void forEach(F&& f) const {
    for (std::uint64_t k : slots_)
      if (k != kEmpty) f(k);
  }

 private:
  static constexpr std::uint64_t kEmpty = ~0ull;  // no packed index has every bit set
  static constexpr std::size_t kInitial = 4096;
  std::size_t hash(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ull) >> shift_);
  }
  void grow() {
    std::vector<std::uint64_t> old(slots_.size() * 2, kEmpty);
    old.swap(slots_);
    --shift_;
    size_ = 0;
    for (std::uint64_t k : old)
      if (k != kEmpty) insert(k);
  }
  std::vector<std::uint64_t> slots_;
  std::size_t size_ = 0;
  int shift_ = 64 - 12;  // log2(kInitial) bits of hash
};

// The blocks that the bands of the samples cross, allocated in sorted order; their slots.
inline std::vector<std::uint32_t> allocateBands(TsdVolume& volume, const Pose& T_volume_sensor,
                                                std::span<const Eigen::Vector3f> samples_sensor,
                                                bool horizontal_rays) {
  const Eigen::Matrix3f R = T_volume_sensor.linear().cast<float>();
  const Eigen::Vector3f t = T_volume_sensor.translation().cast<float>();
  const float front = static_cast<float>(volume.config().free_space_m);
  const float behind = volume.truncation();
  const float voxel = volume.voxelSize();

  tbb::enumerable_thread_specific<BlockKeySet> local_keys;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, samples_sensor.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      BlockKeySet& keys = local_keys.local();
                      std::uint64_t last = ~0ull;
                      auto emit = [&](const BlockIndex& b) {
                        if (!inPackableRange(b)) return;
                        const std::uint64_t key = packBlockIndex(b);
                        if (key == last) return;
                        last = key;
                        keys.insert(key);
                      };
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        const Eigen::Vector3f& p = samples_sensor[i];
                        const Eigen::Vector3f o = horizontal_rays ? Eigen::Vector3f(0, 0, p.z())
                                                                  : Eigen::Vector3f::Zero();
                        const Eigen::Vector3f ray = p - o;
                        const float range_m = ray.norm();
                        if (!(range_m > 0) || !std::isfinite(range_m)) continue;
                        const Eigen::Vector3f dir = ray / range_m;
                        const Eigen::Vector3f a = p - std::min(front, range_m) * dir;
                        const Eigen::Vector3f b = p + behind * dir;
                        forEachBlockOnSegment(R * a + t, R * b + t, voxel, emit);
                      }
                    });
  std::vector<std::uint64_t> keys;
  for (const BlockKeySet& k : local_keys)
    k.forEach([&](std::uint64_t key) { keys.push_back(key); });
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<std::uint32_t> slots;
  slots.reserve(keys.size());
  for (std::uint64_t key : keys)
    slots.push_back(volume.allocate(unpackBlockIndex(key)));
  return slots;
}

// The running average in quantised units, rounded to nearest without a libm call.
inline void updateVoxel(Voxel& v, float tsd, int max_weight) {
  const int w = v.weight;
  const float avg_q = (static_cast<float>(v.tsd_q) * static_cast<float>(w) + tsd * Voxel::kScale) /
                      static_cast<float>(w + 1);
  const float clamped = std::clamp(avg_q, -Voxel::kScale, Voxel::kScale);
  v.tsd_q = static_cast<std::int16_t>(clamped + (clamped >= 0 ? 0.5f : -0.5f));
  v.weight = static_cast<std::uint16_t>(std::min(w + 1, max_weight));
}

inline void updateColor(std::array<std::uint8_t, 3>& c, const std::uint8_t* rgb, int w) {
  for (int k = 0; k < 3; ++k)
    c[k] = static_cast<std::uint8_t>((c[k] * w + rgb[k] + (w + 1) / 2) / (w + 1));
}

// The box (volume frame) holding the sensor origin and the bulk of the samples: the 0.5 % at
// each end of every axis are left out, so that a few stray far points (outliers, reflections)
// cannot blow up the region scanned for free space.
inline void robustSampleBox(std::span<const Eigen::Vector3f> samples_sensor,
                            const Pose& T_volume_sensor, Eigen::Vector3f* box_min,
                            Eigen::Vector3f* box_max) {
  const Eigen::Matrix3f R = T_volume_sensor.linear().cast<float>();
  const Eigen::Vector3f t = T_volume_sensor.translation().cast<float>();
  *box_min = *box_max = t;
  if (samples_sensor.empty()) return;
  const std::size_t stride = std::max<std::size_t>(1, samples_sensor.size() / 20000);
  std::array<std::vector<float>, 3> axis;
  for (std::size_t i = 0; i < samples_sensor.size(); i += stride) {
    const Eigen::Vector3f p = R * samples_sensor[i] + t;
    if (!p.allFinite()) continue;
    for (int k = 0; k < 3; ++k)
      axis[static_cast<std::size_t>(k)].push_back(p[k]);
  }
  for (int k = 0; k < 3; ++k) {
    std::vector<float>& v = axis[static_cast<std::size_t>(k)];
    if (v.empty()) return;
    const std::size_t cut = v.size() / 200;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(cut), v.end());
    const float lo = v[cut];
    std::nth_element(v.begin(), v.end() - 1 - static_cast<std::ptrdiff_t>(cut), v.end());
    const float hi = v[v.size() - 1 - cut];
    (*box_min)[k] = std::min((*box_min)[k], lo);
    (*box_max)[k] = std::max((*box_max)[k], hi);
  }
}

// Marks the free-space cells (FreeSpace.h) this frame saw through.
template <class Projector>
void markSeenThrough(TsdVolume& volume, const Pose& T_sensor_volume, const Projector& projector,
                     std::span<const Eigen::Vector3f> samples_sensor, const Pose& T_volume_sensor) {
  Eigen::Vector3f box_min, box_max;
  robustSampleBox(samples_sensor, T_volume_sensor, &box_min, &box_max);
  const Eigen::Matrix3f R = T_sensor_volume.linear().cast<float>();
  const Eigen::Vector3f t = T_sensor_volume.translation().cast<float>();
  const float margin = volume.truncation();
  markFreeCells(volume.freeSpace(), volume.voxelSize(), box_min, box_max,
                [&](const Eigen::Vector3f& first_volume, const Eigen::Vector3f& step_volume,
                    int count, std::uint8_t* states) {
                  const Eigen::Vector3f first = R * first_volume + t, step = R * step_volume;
                  if constexpr (ClassifiesRows<Projector>) {
                    projector.classifyRow(first, step, count, margin, states);
                  } else {
                    for (int k = 0; k < count; ++k) {
                      float sd;
                      int pixel;
                      states[k] = !projector.measure(pointAlong(first, step, k), &sd, &pixel)
                                      ? 0
                                      : (sd > margin ? 2 : 1);
                    }
                  }
                });
}

template <class Projector>
void integrateProjective(TsdVolume& volume, const Pose& T_world_sensor, const Projector& projector,
                         std::span<const Eigen::Vector3f> samples_sensor, bool horizontal_rays) {
  const Pose T_volume_sensor = volume.T_volume_world() * T_world_sensor;
  const std::vector<std::uint32_t> slots =
      allocateBands(volume, T_volume_sensor, samples_sensor, horizontal_rays);

  const Pose T_sensor_volume = T_volume_sensor.inverse();
  const float voxel = volume.voxelSize();
  const Eigen::Matrix3f R = T_sensor_volume.linear().cast<float>();
  const Eigen::Vector3f t = T_sensor_volume.translation().cast<float>();
  const Eigen::Vector3f step_x = R.col(0) * voxel, step_y = R.col(1) * voxel,
                        step_z = R.col(2) * voxel;
  const VoxelUpdate update{1.0f / volume.truncation(), -volume.truncation(),
                           volume.config().max_weight};
  const bool with_color = volume.config().color;

  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, slots.size(), 4),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          const std::uint32_t slot = slots[i];
          VoxelBlock& block = volume.block(slot);
          ColorBlock* colors = with_color ? volume.color(slot) : nullptr;
          const VoxelIndex first = firstVoxel(volume.blockIndex(slot));
          const BlockInSensor block_sensor{R * volume.centre(first) + t, step_x, step_y, step_z};
          if constexpr (UpdatesBlocks<Projector>) {
            if (colors == nullptr) {
              projector.updateBlock(block_sensor, update, block);
              continue;
            }
          }
          int offset = 0;
          for (int z = 0; z < kBlockSide; ++z)
            for (int y = 0; y < kBlockSide; ++y) {
              const Eigen::Vector3f row = block_sensor.rowStart(y, z);
              for (int x = 0; x < kBlockSide; ++x, ++offset) {
                float sd;
                int pixel;
                if (!projector.measure(pointAlong(row, step_x, x), &sd, &pixel) ||
                    !(sd >= update.min_sd_m))
                  continue;
                Voxel& v = block[static_cast<std::size_t>(offset)];
                if (colors != nullptr) {
                  if (const std::uint8_t* rgb = projector.color(pixel))
                    updateColor((*colors)[static_cast<std::size_t>(offset)], rgb,
                                std::min<int>(v.weight, update.max_weight - 1));
                }
                updateVoxel(v, std::min(sd * update.inv_truncation, 1.0f), update.max_weight);
              }
            }
        }
      });
  markSeenThrough(volume, T_sensor_volume, projector, samples_sensor, T_volume_sensor);
}

}  // namespace sw::detail
