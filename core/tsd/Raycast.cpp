#include "core/tsd/Raycast.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace sw {
namespace {

// An occupancy bitmap of the blocks in the box the rays can reach, so that skipping empty space
// costs a read from a few kilobytes that stay in cache instead of a hash probe; occupied blocks
// are then found in the hash table. Built per raycast from the volume's block list; outside the
// box, or when the box would be huge, the hash table answers alone.
class BlockGrid {
 public:
  BlockGrid(const TsdVolume& volume, const Eigen::Vector3f& lo_volume,
            const Eigen::Vector3f& hi_volume)
      : volume_(volume) {
    const BlockGridMap to_blocks(volume.voxelSize());
    Eigen::Vector3f lo = to_blocks(lo_volume);
    Eigen::Vector3f hi = to_blocks(hi_volume);
    if (!lo.allFinite() || !hi.allFinite()) return;
    // Only the part of the box where blocks exist.
    Eigen::Vector3i b_lo = Eigen::Vector3i::Constant(std::numeric_limits<int>::max());
    Eigen::Vector3i b_hi = Eigen::Vector3i::Constant(std::numeric_limits<int>::min());
    for (const BlockIndex& b : volume.blockIndices()) {
      const Eigen::Vector3i c(b.x, b.y, b.z);
      b_lo = b_lo.cwiseMin(c);
      b_hi = b_hi.cwiseMax(c);
    }
    lo = lo.cwiseMax(b_lo.cast<float>());
    hi = hi.cwiseMin(b_hi.cast<float>());
    const Eigen::Vector3f size = hi - lo;
    if ((size.array() < 0).any() || (size.array() > 4096).any() || size.prod() > 256e6f) return;
    lo_ = Eigen::Vector3i(floorToInt(lo.x()), floorToInt(lo.y()), floorToInt(lo.z()));
    n_ = Eigen::Vector3i(floorToInt(hi.x()), floorToInt(hi.y()), floorToInt(hi.z())) - lo_ +
         Eigen::Vector3i::Ones();
    bits_.assign((static_cast<std::size_t>(n_.prod()) + 63) / 64, 0);
    for (const BlockIndex& b : volume.blockIndices()) {
      const std::ptrdiff_t c = cellOf(b);
      if (c >= 0) bits_[static_cast<std::size_t>(c) >> 6] |= std::uint64_t{1} << (c & 63);
    }
    dense_ = true;
  }

  std::uint32_t slot(const BlockIndex& b) const {
    if (dense_) {
      const std::ptrdiff_t c = cellOf(b);
      if (c >= 0) {
        if ((bits_[static_cast<std::size_t>(c) >> 6] >> (c & 63) & 1) == 0)
          return TsdVolume::kNoSlot;
        return volume_.findSlot(b);
      }
      // Outside the box of existing blocks there is nothing.
      return TsdVolume::kNoSlot;
    }
    return volume_.findSlot(b);
  }

 private:
  std::ptrdiff_t cellOf(const BlockIndex& b) const {
    const int x = b.x - lo_.x(), y = b.y - lo_.y(), z = b.z - lo_.z();
    if (x < 0 || y < 0 || z < 0 || x >= n_.x() || y >= n_.y() || z >= n_.z()) return -1;
    return x + static_cast<std::ptrdiff_t>(n_.x()) * (y + static_cast<std::ptrdiff_t>(n_.y()) * z);
  }

  const TsdVolume& volume_;
  Eigen::Vector3i lo_ = Eigen::Vector3i::Zero(), n_ = Eigen::Vector3i::Zero();
  std::vector<std::uint64_t> bits_;
  bool dense_ = false;
};

struct Marcher {
  const TsdVolume& volume;
  const BlockGrid& grid;
  float voxel, inv_voxel, trunc;
  BlockGridMap to_blocks;

  // The nearest voxel at p (volume frame), or nullptr where its block does not exist.
  const Voxel* nearest(const Eigen::Vector3f& p, std::uint32_t* slot_cache,
                       BlockIndex* block_cache) const {
    const Eigen::Vector3f q = p * inv_voxel;
    const VoxelIndex v{floorToInt(q.x() + 0.5f), floorToInt(q.y() + 0.5f),
                       floorToInt(q.z() + 0.5f)};
    const BlockIndex b = blockOf(v);
    if (!(b == *block_cache)) {
      *block_cache = b;
      *slot_cache = grid.slot(b);
    }
    if (*slot_cache == TsdVolume::kNoSlot) return nullptr;
    return &volume.block(*slot_cache)[static_cast<std::size_t>(offsetInBlock(v))];
  }

  // Ray parameter at which the ray o + t d leaves the block cell containing o + t d;
  // `inv_du` is 1 / (d * to_blocks.scale), computed once per ray.
  float blockExit(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const Eigen::Vector3f& inv_du,
                  float t) const {
    const Eigen::Vector3f u = to_blocks(o + t * d);
    float exit = std::numeric_limits<float>::infinity();
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(inv_du[i])) continue;
      const auto cell = static_cast<float>(floorToInt(u[i]));
      const float bound = inv_du[i] > 0 ? cell + 1 : cell;
      exit = std::min(exit, (bound - u[i]) * inv_du[i]);
    }
    return t + exit;
  }

  // First crossing from + to - along o + t d for t in [t0, t1]; the ray parameter or NaN.
  float march(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t0, float t1) const {
    std::uint32_t slot = TsdVolume::kNoSlot;
    BlockIndex block{std::numeric_limits<std::int32_t>::min(), 0, 0};
    const Eigen::Vector3f inv_du = (d * to_blocks.scale).cwiseInverse();
    float t = t0, t_prev = 0, tsd_prev = 0;
    bool have_prev = false;
    while (t <= t1) {
      const Voxel* v = nearest(o + t * d, &slot, &block);
      if (v == nullptr) {
        t = blockExit(o, d, inv_du, t) + 1e-4f;
        have_prev = false;
        continue;
      }
      if (!v->observed()) {
        t += voxel;
        have_prev = false;
        continue;
      }
      const float tsd = v->tsd();
      if (have_prev && tsd_prev > 0 && tsd <= 0) return refine(o, d, t_prev, tsd_prev, t, tsd);
      t_prev = t;
      tsd_prev = tsd;
      have_prev = true;
      t += tsd > 0 ? std::max(voxel, tsd * trunc - voxel) : voxel;
    }
    return std::numeric_limits<float>::quiet_NaN();
  }

  // The zero of the trilinear interpolant near the crossing that the nearest-voxel samples
  // found between ta (positive) and tb (not positive). The two interpolations differ by up to a
  // voxel, so the bracket is searched again on the trilinear values, in half-voxel steps from a
  // voxel before ta to a voxel after tb, and then narrowed by regula falsi. Where trilinear is
  // undefined (an unobserved corner), the nearest-voxel crossing is interpolated linearly.
  float refine(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float ta, float fa, float tb,
               float fb) const {
    const float fallback = ta + (tb - ta) * fa / (fa - fb);
    const float step = 0.5f * voxel;
    float t0 = ta - voxel;
    std::optional<float> f0 = volume.interpolate(o + t0 * d);
    float t1 = t0, f1 = 0;
    bool bracketed = false;
    for (float t = t0 + step; t <= tb + voxel + 1e-6f; t += step) {
      const std::optional<float> f = volume.interpolate(o + t * d);
      if (f0 && f && *f0 > 0 && *f <= 0) {
        t1 = t, f1 = *f;
        bracketed = true;
        break;
      }
      t0 = t, f0 = f;
    }
    if (!bracketed) return fallback;
    float a = t0, fa0 = *f0, b = t1, fb0 = f1, t = a;
    for (int i = 0; i < 6; ++i) {
      t = a + (b - a) * fa0 / (fa0 - fb0);
      const std::optional<float> f = volume.interpolate(o + t * d);
      if (!f || std::abs(*f) < 1e-5f) break;
      if (*f > 0) {
        a = t, fa0 = *f;
      } else {
        b = t, fb0 = *f;
      }
    }
    return t;
  }
};

}  // namespace

RaycastResult raycast(const TsdVolume& volume, const Pose& T_world_sensor, const RaySet& rays,
                      const RaycastConfig& config) {
  const std::size_t n = rays.size();
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  RaycastResult result;
  result.hit.assign(n, 0);
  result.range_m.assign(n, kNaN);
  result.points_sensor.assign(n, Eigen::Vector3f::Constant(kNaN));
  result.normals_sensor.assign(n, Eigen::Vector3f::Constant(kNaN));
  result.points_world.assign(n, Eigen::Vector3d::Constant(static_cast<double>(kNaN)));
  result.normals_world.assign(n, Eigen::Vector3f::Constant(kNaN));
  if (n == 0 || volume.blockCount() == 0) return result;

  const float max_range = config.max_range_m > 0 ? config.max_range_m : rays.max_range_m;
  const Pose T_volume_sensor = volume.T_volume_world() * T_world_sensor;
  const Eigen::Matrix3f R = T_volume_sensor.linear().cast<float>();
  const Eigen::Vector3f t = T_volume_sensor.translation().cast<float>();
  const Eigen::Matrix3f R_sensor_volume = R.transpose();

  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = -lo;
  for (const Eigen::Vector3f& o : rays.origins_sensor) {
    const Eigen::Vector3f c = R * o + t;
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  lo.array() -= max_range;
  hi.array() += max_range;
  const BlockGrid grid(volume, lo, hi);
  const float voxel = volume.voxelSize();
  const Marcher marcher{
      volume, grid, voxel, 1.0f / voxel, volume.truncation(), BlockGridMap(voxel)};

  const bool windowed = !config.start_range_m.empty();
  if (windowed && (config.start_range_m.size() != n || config.end_range_m.size() != n))
    throw std::invalid_argument("raycast: per-ray windows need one start and one end per ray");
  std::vector<std::uint8_t>& hit = result.hit;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        const Eigen::Vector3f o = R * rays.origins_sensor[i] + t;
                        const Eigen::Vector3f d = R * rays.directions_sensor[i];
                        const float t_start =
                            windowed ? std::max(config.min_range_m, config.start_range_m[i])
                                     : config.min_range_m;
                        const float t_end = windowed ? std::min(max_range, config.end_range_m[i])
                                                     : max_range;
                        if (!(t_end > t_start)) continue;
                        const float t_hit = marcher.march(o, d, t_start, t_end);
                        if (!std::isfinite(t_hit)) continue;
                        const Eigen::Vector3f p = o + t_hit * d;
                        Eigen::Vector3f gradient;
                        if (!volume.interpolate(p, &gradient) || !(gradient.squaredNorm() > 0))
                          continue;
                        const Eigen::Vector3f normal = gradient.normalized();
                        hit[i] = 1;
                        result.range_m[i] = t_hit;
                        result.points_sensor[i] =
                            rays.origins_sensor[i] + t_hit * rays.directions_sensor[i];
                        result.normals_sensor[i] = R_sensor_volume * normal;
                        result.points_world[i] = volume.toWorld(p);
                        result.normals_world[i] = normal;  // the volume frame has the world's axes
                      }
                    });
  result.hits = static_cast<std::size_t>(std::count(hit.begin(), hit.end(), 1));
  return result;
}

}  // namespace sw
