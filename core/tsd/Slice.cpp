// Extraction of one horizontal voxel layer from the sparse volume. The rendering is in
// SliceRender.cpp.
#include "core/tsd/Slice.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace sw {
namespace {

// Voxel layer index (volume frame) nearest to a world z, or nullopt when it lies beyond the range
// that block indices can address (such a layer holds no block).
std::optional<std::int64_t> nearestLayer(const TsdVolume& volume, double z_world) {
  const double q = (z_world - volume.origin().z()) / volume.config().voxel_size_m;
  const double limit = static_cast<double>(kBlockIndexLimit) * kBlockSide;
  if (!(std::abs(q) < limit)) return std::nullopt;
  return static_cast<std::int64_t>(std::llround(q));
}

}  // namespace

std::size_t SliceImage::observedCount() const {
  return static_cast<std::size_t>(
      std::count_if(weight.begin(), weight.end(), [](std::uint16_t w) { return w != 0; }));
}

double SliceImage::observedFraction() const {
  if (empty()) return 0.0;
  return static_cast<double>(observedCount()) /
         (static_cast<double>(width) * static_cast<double>(height));
}

SliceImage extractSlice(const TsdVolume& volume, double z_world) {
  if (!std::isfinite(z_world))
    throw std::invalid_argument("slice height is not finite: " + std::to_string(z_world));
  const double voxel_m = volume.config().voxel_size_m;
  SliceImage slice;
  slice.pixel_m = voxel_m;
  const std::optional<std::int64_t> layer = nearestLayer(volume, z_world);
  if (!layer) {
    slice.z_world = z_world;
    return slice;
  }
  const std::int64_t k = *layer;
  // Double arithmetic from the origin, so that z_world is exactly the lattice value the caller
  // computes the same way.
  slice.z_world = volume.origin().z() + voxel_m * static_cast<double>(k);
  const auto block_z = static_cast<std::int32_t>(k >> kBlockShift);
  const int z_in_block = static_cast<int>(k & (kBlockSide - 1));

  // One pass over the block list: the slots of this layer and their xy extent.
  std::vector<std::uint32_t> slots;
  std::int32_t bx_min = std::numeric_limits<std::int32_t>::max(), bx_max = 0;
  std::int32_t by_min = std::numeric_limits<std::int32_t>::max(), by_max = 0;
  const std::span<const BlockIndex> blocks = volume.blockIndices();
  for (std::size_t s = 0; s < blocks.size(); ++s) {
    const BlockIndex& b = blocks[s];
    if (b.z != block_z) continue;
    if (slots.empty()) {
      bx_min = bx_max = b.x;
      by_min = by_max = b.y;
    } else {
      bx_min = std::min(bx_min, b.x);
      bx_max = std::max(bx_max, b.x);
      by_min = std::min(by_min, b.y);
      by_max = std::max(by_max, b.y);
    }
    slots.push_back(static_cast<std::uint32_t>(s));
  }
  if (slots.empty()) return slice;

  // Blocks plus one voxel of margin on each side, so that the wall of an edge block is framed.
  const std::int64_t w = (static_cast<std::int64_t>(bx_max) - bx_min + 1) * kBlockSide + 2;
  const std::int64_t h = (static_cast<std::int64_t>(by_max) - by_min + 1) * kBlockSide + 2;
  if (w > kMaxSliceSidePx || h > kMaxSliceSidePx)
    throw std::runtime_error(
        "the slice at z = " + std::to_string(slice.z_world) + " m would be " + std::to_string(w) +
        " x " + std::to_string(h) + " voxels (more than " + std::to_string(kMaxSliceSidePx) +
        " per side): the volume's blocks at that height are spread absurdly far apart");
  slice.width = static_cast<int>(w);
  slice.height = static_cast<int>(h);
  const std::int64_t first_x = static_cast<std::int64_t>(bx_min) * kBlockSide - 1;
  const std::int64_t first_y = static_cast<std::int64_t>(by_min) * kBlockSide - 1;
  slice.x0 = volume.origin().x() + voxel_m * static_cast<double>(first_x);
  slice.y0 = volume.origin().y() + voxel_m * static_cast<double>(first_y);
  const auto n = static_cast<std::size_t>(w * h);
  slice.tsd.assign(n, std::numeric_limits<float>::quiet_NaN());
  slice.weight.assign(n, 0);

  const int layer_offset = kBlockSide * kBlockSide * z_in_block;
  for (const std::uint32_t s : slots) {
    const BlockIndex& b = blocks[s];
    const VoxelBlock& voxels = volume.block(s);
    const auto col0 = static_cast<int>(static_cast<std::int64_t>(b.x) * kBlockSide - first_x);
    const auto row0 = static_cast<int>(static_cast<std::int64_t>(b.y) * kBlockSide - first_y);
    for (int y = 0; y < kBlockSide; ++y) {
      for (int x = 0; x < kBlockSide; ++x) {
        const Voxel& v = voxels[static_cast<std::size_t>(layer_offset + kBlockSide * y + x)];
        if (!v.observed()) continue;
        const std::size_t i = slice.index(col0 + x, row0 + y);
        slice.tsd[i] = v.tsd();
        slice.weight[i] = v.weight;
      }
    }
  }
  return slice;
}

std::optional<LayerZRange> layerZRange(const TsdVolume& volume) {
  const std::span<const BlockIndex> blocks = volume.blockIndices();
  if (blocks.empty()) return std::nullopt;
  std::int32_t bz_min = blocks.front().z, bz_max = blocks.front().z;
  for (const BlockIndex& b : blocks) {
    bz_min = std::min(bz_min, b.z);
    bz_max = std::max(bz_max, b.z);
  }
  const double voxel_m = volume.config().voxel_size_m;
  const double z0 = volume.origin().z();
  return LayerZRange{
      z0 + voxel_m * static_cast<double>(static_cast<std::int64_t>(bz_min) * kBlockSide),
      z0 + voxel_m * static_cast<double>(static_cast<std::int64_t>(bz_max) * kBlockSide +
                                         kBlockSide - 1)};
}

}  // namespace sw
