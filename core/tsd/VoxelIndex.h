#pragma once
// Index types of the sparse volume. A voxel index counts voxels from the volume origin; a block
// index counts blocks of kBlockSide^3 voxels. They are different types so that the compiler
// catches a mix-up (STYLE.md: voxblox aliases both to one type, we don't).

#include <Eigen/Core>
#include <cstdint>
#include <functional>

namespace sw {

inline constexpr int kBlockShift = 3;
inline constexpr int kBlockSide = 1 << kBlockShift;  // voxels along one edge of a block
inline constexpr int kBlockVoxels = kBlockSide * kBlockSide * kBlockSide;

struct VoxelIndex {
  std::int32_t x = 0, y = 0, z = 0;
  friend bool operator==(const VoxelIndex&, const VoxelIndex&) = default;
};

struct BlockIndex {
  std::int32_t x = 0, y = 0, z = 0;
  friend bool operator==(const BlockIndex&, const BlockIndex&) = default;
};

// floor() as an int without a libm call (the x86-64 baseline has no SSE4.1 round instruction,
// and std::floor is a function call in the hot loops). Valid for |x| < 2^31.
inline std::int32_t floorToInt(float x) {
  const auto i = static_cast<std::int32_t>(x);
  return i - (static_cast<float>(i) > x ? 1 : 0);
}

// Arithmetic shifts floor towards minus infinity, so negative indices fall into the right block.
inline BlockIndex blockOf(const VoxelIndex& v) {
  return {v.x >> kBlockShift, v.y >> kBlockShift, v.z >> kBlockShift};
}

// Position of a voxel inside its block, 0 .. kBlockVoxels-1, x fastest.
inline int offsetInBlock(const VoxelIndex& v) {
  constexpr int mask = kBlockSide - 1;
  return (v.x & mask) + kBlockSide * ((v.y & mask) + kBlockSide * (v.z & mask));
}

inline VoxelIndex firstVoxel(const BlockIndex& b) {
  return {b.x * kBlockSide, b.y * kBlockSide, b.z * kBlockSide};
}

inline VoxelIndex voxelInBlock(const BlockIndex& b, int offset) {
  const VoxelIndex f = firstVoxel(b);
  return {f.x + offset % kBlockSide, f.y + (offset / kBlockSide) % kBlockSide,
          f.z + offset / (kBlockSide * kBlockSide)};
}

// Continuous block-grid coordinates of a volume-frame point: floor(u) is the block of the voxel
// whose centre is nearest to the point (voxel centres sit at integer multiples of the voxel size,
// so a block spans [8b - 0.5, 8b + 7.5] voxels). One definition for allocation and raycasting.
struct BlockGridMap {
  float scale;  // blocks per metre
  float shift;  // half a voxel, in blocks
  explicit BlockGridMap(float voxel_size)
      : scale(1.0f / (voxel_size * kBlockSide)), shift(0.5f / kBlockSide) {}
  Eigen::Vector3f operator()(const Eigen::Vector3f& p_volume) const {
    return p_volume * scale + Eigen::Vector3f::Constant(shift);
  }
};

// Block indices are limited to +-2^20 per axis (about 160 km at 2 cm voxels) so that a block
// index packs into 64 bits for hashing.
inline constexpr std::int32_t kBlockIndexLimit = 1 << 20;

inline bool inPackableRange(const BlockIndex& b) {
  auto ok = [](std::int32_t c) { return c >= -kBlockIndexLimit && c < kBlockIndexLimit; };
  return ok(b.x) && ok(b.y) && ok(b.z);
}

inline std::uint64_t packBlockIndex(const BlockIndex& b) {
  auto u = [](std::int32_t c) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(c + kBlockIndexLimit));
  };
  return u(b.x) | (u(b.y) << 21) | (u(b.z) << 42);
}

inline BlockIndex unpackBlockIndex(std::uint64_t key) {
  auto s = [](std::uint64_t bits) {
    return static_cast<std::int32_t>(bits & ((1u << 21) - 1)) - kBlockIndexLimit;
  };
  return {s(key), s(key >> 21), s(key >> 42)};
}

}  // namespace sw
