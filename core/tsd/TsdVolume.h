#pragma once
// The sparse truncated signed distance volume (METHOD.md, "TSD volume").
//
// Only blocks of kBlockSide^3 voxels near observed surfaces get memory. A block index maps to a
// slot through an open-addressing hash table; slots live in chunks that never move, so a block
// reference stays valid while other blocks are added.
//
// Frames: the volume frame has the world axes, translated so that voxel (0, 0, 0) is centred on
// `origin()` (world, metres, double). Voxel (i, j, k) is centred at origin + voxel_size * (i, j,
// k). Work inside the volume is done in float in the volume frame, which keeps sub-millimetre
// precision within kilometres of the origin. The origin is a multiple of the voxel size, so all
// volumes with the same voxel size share one lattice of voxel centres in the world.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/geometry/Pose.h"
#include "core/tsd/FreeSpace.h"
#include "core/tsd/VoxelIndex.h"

namespace sw {

// 4 bytes of geometry. tsd = clamp(sd / truncation, -1, 1), positive in front of the surface
// (free space), quantised to int16 steps of 1/32767. weight counts observations, capped at
// VolumeConfig::max_weight; 0 means "never observed", which is not the same as free space.
struct Voxel {
  static constexpr float kScale = 32767.0f;
  std::int16_t tsd_q = 0;
  std::uint16_t weight = 0;

  float tsd() const { return static_cast<float>(tsd_q) * (1.0f / kScale); }
  bool observed() const { return weight != 0; }
  friend bool operator==(const Voxel&, const Voxel&) = default;
};
static_assert(sizeof(Voxel) == 4);

using VoxelBlock = std::array<Voxel, kBlockVoxels>;
using ColorBlock = std::array<std::array<std::uint8_t, 3>, kBlockVoxels>;

// The default free-space band for a voxel size and truncation: a truncation plus seven voxels,
// which covers the diagonal of a free-space cell (kFreeCellVoxels * sqrt(3) = 6.9 voxels), so
// that the fused band and the cells seen through meet (FreeSpace.h). 0.2 m at 2 cm voxels.
inline double defaultFreeSpaceBand(double voxel_size_m, double truncation_m) {
  return truncation_m + 7 * voxel_size_m;
}

struct VolumeConfig {
  double voxel_size_m = 0.02;
  double truncation_m = 0.06;  // 3 voxels
  // Voxels are updated from `truncation_m` behind the surface to `free_space_m` in front of it,
  // and blocks are allocated along that band. Free space is carved towards +1 there, so material
  // that disappears between two campaigns is seen. Never less than truncation_m. The default
  // (defaultFreeSpaceBand) meets the coarse free-space cells, so change detection knows every
  // voxel between a wall and the open shaft.
  double free_space_m = 0.2;
  int max_weight = 32;  // cap of the running average (1 .. 65535)
  bool color = false;   // keep a running average of the colour, 3 more bytes per voxel

  // Throws std::invalid_argument naming the bad parameter.
  void validate() const;
};

class TsdVolume {
 public:
  // `origin_hint` (world) is moved to the nearest multiple of the voxel size.
  explicit TsdVolume(const VolumeConfig& config,
                     const Eigen::Vector3d& origin_hint = Eigen::Vector3d::Zero());
  TsdVolume(TsdVolume&&) noexcept;
  TsdVolume& operator=(TsdVolume&&) noexcept;
  ~TsdVolume();

  const VolumeConfig& config() const { return config_; }
  float voxelSize() const { return voxel_size_; }
  float truncation() const { return truncation_; }
  const Eigen::Vector3d& origin() const { return origin_; }
  // T_volume_world: world -> volume frame (a pure translation).
  Pose T_volume_world() const;

  Eigen::Vector3f toVolume(const Eigen::Vector3d& p_world) const {
    return (p_world - origin_).cast<float>();
  }
  Eigen::Vector3d toWorld(const Eigen::Vector3f& p_volume) const {
    return origin_ + p_volume.cast<double>();
  }
  // Centre of a voxel, volume frame.
  Eigen::Vector3f centre(const VoxelIndex& v) const {
    return Eigen::Vector3f(static_cast<float>(v.x), static_cast<float>(v.y),
                           static_cast<float>(v.z)) *
           voxel_size_;
  }
  // The voxel whose centre is nearest to a volume-frame point.
  VoxelIndex nearestVoxel(const Eigen::Vector3f& p_volume) const;

  // ---- blocks -------------------------------------------------------------------------------
  std::size_t blockCount() const { return keys_.size(); }
  // Block indices in slot order (the order blocks were allocated).
  std::span<const BlockIndex> blockIndices() const { return keys_; }
  BlockIndex blockIndex(std::size_t slot) const { return keys_[slot]; }

  static constexpr std::uint32_t kNoSlot = 0xffffffffu;
  std::uint32_t findSlot(const BlockIndex& b) const;
  // The slot of `b`, allocating a fresh unobserved block when there is none. Not thread-safe.
  // Throws std::out_of_range for an index beyond kBlockIndexLimit.
  std::uint32_t allocate(const BlockIndex& b);

  VoxelBlock& block(std::uint32_t slot) {
    return chunks_[slot >> kChunkShift]->blocks[slot & kChunkMask];
  }
  const VoxelBlock& block(std::uint32_t slot) const {
    return chunks_[slot >> kChunkShift]->blocks[slot & kChunkMask];
  }
  // nullptr unless the volume keeps colour.
  ColorBlock* color(std::uint32_t slot);
  const ColorBlock* color(std::uint32_t slot) const;

  const VoxelBlock* findBlock(const BlockIndex& b) const {
    const std::uint32_t s = findSlot(b);
    return s == kNoSlot ? nullptr : &block(s);
  }

  // ---- voxels -------------------------------------------------------------------------------
  // The voxel, or an unobserved one when its block does not exist.
  Voxel voxel(const VoxelIndex& v) const;

  // Trilinear tsd at a volume-frame point; nullopt unless all eight surrounding voxels were
  // observed.
  std::optional<float> interpolate(const Eigen::Vector3f& p_volume) const;
  // The same, with the gradient of the trilinear interpolant (per metre, volume frame).
  std::optional<float> interpolate(const Eigen::Vector3f& p_volume,
                                   Eigen::Vector3f* gradient) const;

  // Free space seen through beyond the fused band (FreeSpace.h), in this volume's lattice.
  FreeSpaceMap& freeSpace() { return free_space_; }
  const FreeSpaceMap& freeSpace() const { return free_space_; }

  // Drops the blocks without a single observed voxel (allocated along a band that no
  // measurement then confirmed) and compacts the rest in place, keeping their order. Slots
  // change. Returns the number of blocks removed.
  std::size_t removeUnobservedBlocks();

  // Bytes held by voxel blocks, colour and the hash table.
  std::size_t memoryBytes() const;
  // Number of observed voxels.
  std::size_t observedVoxelCount() const;

  // Same configuration, origin, block set (in any order), voxel values and free space.
  bool identical(const TsdVolume& other) const;

 private:
  static constexpr int kChunkShift = 10;
  static constexpr std::uint32_t kChunkMask = (1u << kChunkShift) - 1;
  struct Chunk {
    std::array<VoxelBlock, 1u << kChunkShift> blocks{};
  };
  struct ColorChunk {
    std::array<ColorBlock, 1u << kChunkShift> blocks{};
  };
  struct TableEntry {
    std::uint64_t key;
    std::uint32_t slot;
  };

  void growTable();
  void rebuildTable(std::size_t capacity);
  std::size_t probeStart(std::uint64_t key) const;

  VolumeConfig config_;
  float voxel_size_ = 0;
  float inv_voxel_size_ = 0;
  float truncation_ = 0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  std::vector<BlockIndex> keys_;
  // Chunks are 2 MB of voxels, each a 2 MB-aligned mapping of its own offered to the kernel as
  // huge pages: zeroing a fresh chunk then costs one page fault instead of 512, which dominated
  // loading a volume file on this machine (0.75 s of 1 s for 92k blocks), and the heap never
  // fills the gaps that aligning a chunk inside it leaves (TsdVolume.cpp).
  struct HugeFree {
    void operator()(void* p) const;
  };
  template <class T>
  using HugePtr = std::unique_ptr<T, HugeFree>;
  template <class T>
  static HugePtr<T> allocateZeroed();

  std::vector<HugePtr<Chunk>> chunks_;
  std::vector<HugePtr<ColorChunk>> color_chunks_;
  FreeSpaceMap free_space_;
  std::vector<TableEntry> table_;  // power-of-two size; slot kNoSlot marks an empty entry
  int table_shift_ = 64;
};

}  // namespace sw
