#include "core/tsd/TsdVolume.h"

#include <sys/mman.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace sw {

void VolumeConfig::validate() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(voxel_size_m) || voxel_size_m < 1e-4 || voxel_size_m > 10)
    throw std::invalid_argument("voxel size must be between 0.0001 and 10 m, got " +
                                std::to_string(voxel_size_m));
  if (!positive(truncation_m) || truncation_m < voxel_size_m)
    throw std::invalid_argument("truncation must be at least one voxel (" +
                                std::to_string(voxel_size_m) + " m), got " +
                                std::to_string(truncation_m));
  if (!std::isfinite(free_space_m) || free_space_m < truncation_m)
    throw std::invalid_argument("free-space band must be at least the truncation (" +
                                std::to_string(truncation_m) + " m), got " +
                                std::to_string(free_space_m));
  if (max_weight < 1 || max_weight > 65535)
    throw std::invalid_argument("maximum weight must be between 1 and 65535, got " +
                                std::to_string(max_weight));
}

TsdVolume::TsdVolume(const VolumeConfig& config, const Eigen::Vector3d& origin_hint)
    : config_(config) {
  config_.validate();
  voxel_size_ = static_cast<float>(config_.voxel_size_m);
  inv_voxel_size_ = 1.0f / voxel_size_;
  truncation_ = static_cast<float>(config_.truncation_m);
  if (!origin_hint.allFinite()) throw std::invalid_argument("volume origin is not finite");
  origin_ = (origin_hint / config_.voxel_size_m).array().round().matrix() * config_.voxel_size_m;
  table_.assign(64, TableEntry{0, kNoSlot});
  table_shift_ = 64 - 6;
}

namespace {
constexpr std::size_t kHugePage = std::size_t{1} << 21;
}  // namespace

void TsdVolume::HugeFree::operator()(void* p) const {
  if (p != nullptr) ::munmap(p, kHugePage);
}

// A mapping of its own for every chunk rather than the heap's aligned_alloc: the heap would cut
// each 2 MB-aligned chunk out of a larger piece and later serve other allocations from the
// pieces around it, which then grow the resident set by gigabytes on a long shaft. A fresh
// mapping is already zero (all voxels unobserved: tsd 0, weight 0) and is given back whole.
template <class T>
TsdVolume::HugePtr<T> TsdVolume::allocateZeroed() {
  static_assert(std::is_trivially_copyable_v<T> && sizeof(T) <= kHugePage);
  // Twice the size, then the ends trimmed off so that what is kept starts on a 2 MB boundary.
  void* raw =
      ::mmap(nullptr, 2 * kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto at = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (at + kHugePage - 1) & ~(kHugePage - 1);
  if (aligned > at) ::munmap(raw, aligned - at);
  if (const std::uintptr_t end = at + 2 * kHugePage; end > aligned + kHugePage)
    ::munmap(reinterpret_cast<void*>(aligned + kHugePage), end - aligned - kHugePage);
  void* p = reinterpret_cast<void*>(aligned);
  ::madvise(p, kHugePage, MADV_HUGEPAGE);  // a hint; without huge pages this is plain memory
  return HugePtr<T>(static_cast<T*>(p));
}

TsdVolume::TsdVolume(TsdVolume&&) noexcept = default;
TsdVolume& TsdVolume::operator=(TsdVolume&&) noexcept = default;
TsdVolume::~TsdVolume() = default;

Pose TsdVolume::T_volume_world() const {
  Pose T = Pose::Identity();
  T.translation() = -origin_;
  return T;
}

VoxelIndex TsdVolume::nearestVoxel(const Eigen::Vector3f& p_volume) const {
  const Eigen::Vector3f q = p_volume * inv_voxel_size_;
  return {floorToInt(q.x() + 0.5f), floorToInt(q.y() + 0.5f), floorToInt(q.z() + 0.5f)};
}

std::size_t TsdVolume::probeStart(std::uint64_t key) const {
  // Fibonacci hashing: the top bits of a multiplicative hash.
  return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> table_shift_);
}

std::uint32_t TsdVolume::findSlot(const BlockIndex& b) const {
  if (!inPackableRange(b)) return kNoSlot;
  const std::uint64_t key = packBlockIndex(b);
  const std::size_t mask = table_.size() - 1;
  for (std::size_t i = probeStart(key);; i = (i + 1) & mask) {
    const TableEntry& e = table_[i];
    if (e.slot == kNoSlot) return kNoSlot;
    if (e.key == key) return e.slot;
  }
}

std::uint32_t TsdVolume::allocate(const BlockIndex& b) {
  if (!inPackableRange(b))
    throw std::out_of_range("block index beyond the volume's range (more than about " +
                            std::to_string(static_cast<double>(kBlockIndexLimit) * kBlockSide *
                                           config_.voxel_size_m / 1000.0) +
                            " km from its origin)");
  const std::uint64_t key = packBlockIndex(b);
  const std::size_t mask = table_.size() - 1;
  std::size_t i = probeStart(key);
  for (;; i = (i + 1) & mask) {
    const TableEntry& e = table_[i];
    if (e.slot == kNoSlot) break;
    if (e.key == key) return e.slot;
  }
  const auto slot = static_cast<std::uint32_t>(keys_.size());
  if ((slot >> kChunkShift) >= chunks_.size()) {
    chunks_.push_back(allocateZeroed<Chunk>());
    if (config_.color) color_chunks_.push_back(allocateZeroed<ColorChunk>());
  }
  keys_.push_back(b);
  table_[i] = TableEntry{key, slot};
  // Keep the load factor below one half so that probes stay short.
  if (2 * keys_.size() > table_.size()) growTable();
  return slot;
}

void TsdVolume::growTable() {
  rebuildTable(table_.size() * 2);
}

void TsdVolume::rebuildTable(std::size_t capacity) {
  table_.assign(capacity, TableEntry{0, kNoSlot});
  table_shift_ = 64 - std::countr_zero(table_.size());
  const std::size_t mask = table_.size() - 1;
  for (std::uint32_t slot = 0; slot < keys_.size(); ++slot) {
    const std::uint64_t key = packBlockIndex(keys_[slot]);
    std::size_t i = probeStart(key);
    while (table_[i].slot != kNoSlot)
      i = (i + 1) & mask;
    table_[i] = TableEntry{key, slot};
  }
}

std::size_t TsdVolume::removeUnobservedBlocks() {
  std::uint32_t kept = 0;
  for (std::uint32_t slot = 0; slot < keys_.size(); ++slot) {
    const VoxelBlock& b = block(slot);
    const bool observed =
        std::any_of(b.begin(), b.end(), [](const Voxel& v) { return v.observed(); });
    if (!observed) continue;
    if (kept != slot) {
      keys_[kept] = keys_[slot];
      block(kept) = b;
      if (config_.color) *color(kept) = *color(slot);
    }
    ++kept;
  }
  const std::size_t removed = keys_.size() - kept;
  if (removed == 0) return 0;
  keys_.resize(kept);
  keys_.shrink_to_fit();
  const std::size_t chunks = (kept + kChunkMask) >> kChunkShift;
  chunks_.resize(chunks);
  if (config_.color) color_chunks_.resize(chunks);
  // The freed tail of the last chunk must read as unobserved when it is allocated again.
  for (std::uint32_t slot = kept; slot < (chunks << kChunkShift); ++slot) {
    block(slot) = VoxelBlock{};
    if (config_.color) *color(slot) = ColorBlock{};
  }
  std::size_t capacity = 64;
  while (capacity < 2 * keys_.size() + 2)
    capacity *= 2;
  rebuildTable(capacity);
  return removed;
}

ColorBlock* TsdVolume::color(std::uint32_t slot) {
  if (color_chunks_.empty()) return nullptr;
  return &color_chunks_[slot >> kChunkShift]->blocks[slot & kChunkMask];
}

const ColorBlock* TsdVolume::color(std::uint32_t slot) const {
  if (color_chunks_.empty()) return nullptr;
  return &color_chunks_[slot >> kChunkShift]->blocks[slot & kChunkMask];
}

Voxel TsdVolume::voxel(const VoxelIndex& v) const {
  const std::uint32_t s = findSlot(blockOf(v));
  if (s == kNoSlot) return {};
  return block(s)[static_cast<std::size_t>(offsetInBlock(v))];
}

std::optional<float> TsdVolume::interpolate(const Eigen::Vector3f& p_volume) const {
  return interpolate(p_volume, nullptr);
}

std::optional<float> TsdVolume::interpolate(const Eigen::Vector3f& p_volume,
                                            Eigen::Vector3f* gradient) const {
  const Eigen::Vector3f q = p_volume * inv_voxel_size_;
  const VoxelIndex base{floorToInt(q.x()), floorToInt(q.y()), floorToInt(q.z())};
  const Eigen::Vector3f t =
      q - Eigen::Vector3f(static_cast<float>(base.x), static_cast<float>(base.y),
                          static_cast<float>(base.z));
  float c[8];
  // All eight corners usually sit in one block; look the block up once in that case.
  constexpr int mask = kBlockSide - 1;
  const bool one_block =
      (base.x & mask) != mask && (base.y & mask) != mask && (base.z & mask) != mask;
  const VoxelBlock* blk = nullptr;
  if (one_block) {
    blk = findBlock(blockOf(base));
    if (blk == nullptr) return std::nullopt;
  }
  for (int i = 0; i < 8; ++i) {
    const VoxelIndex v{base.x + (i & 1), base.y + ((i >> 1) & 1), base.z + ((i >> 2) & 1)};
    const Voxel vx = one_block ? (*blk)[static_cast<std::size_t>(offsetInBlock(v))] : voxel(v);
    if (!vx.observed()) return std::nullopt;
    c[i] = vx.tsd();
  }
  const float x0 = 1 - t.x(), y0 = 1 - t.y(), z0 = 1 - t.z();
  // Interpolate along x, then y, then z.
  const float c00 = c[0] * x0 + c[1] * t.x(), c10 = c[2] * x0 + c[3] * t.x();
  const float c01 = c[4] * x0 + c[5] * t.x(), c11 = c[6] * x0 + c[7] * t.x();
  const float c0 = c00 * y0 + c10 * t.y(), c1 = c01 * y0 + c11 * t.y();
  if (gradient != nullptr) {
    const float dx0 = (c[1] - c[0]) * y0 + (c[3] - c[2]) * t.y();
    const float dx1 = (c[5] - c[4]) * y0 + (c[7] - c[6]) * t.y();
    const float gx = dx0 * z0 + dx1 * t.z();
    const float gy = ((c10 - c00) * z0 + (c11 - c01) * t.z());
    const float gz = c1 - c0;
    *gradient = Eigen::Vector3f(gx, gy, gz) * inv_voxel_size_;
  }
  return c0 * z0 + c1 * t.z();
}

std::size_t TsdVolume::memoryBytes() const {
  return chunks_.size() * sizeof(Chunk) + color_chunks_.size() * sizeof(ColorChunk) +
         table_.size() * sizeof(TableEntry) + keys_.capacity() * sizeof(BlockIndex) +
         free_space_.memoryBytes();
}

std::size_t TsdVolume::observedVoxelCount() const {
  std::size_t n = 0;
  for (std::uint32_t s = 0; s < keys_.size(); ++s)
    for (const Voxel& v : block(s))
      n += v.observed() ? 1 : 0;
  return n;
}

bool TsdVolume::identical(const TsdVolume& other) const {
  const VolumeConfig& a = config_;
  const VolumeConfig& b = other.config_;
  if (a.voxel_size_m != b.voxel_size_m || a.truncation_m != b.truncation_m ||
      a.free_space_m != b.free_space_m || a.max_weight != b.max_weight || a.color != b.color ||
      origin_ != other.origin_ || blockCount() != other.blockCount() ||
      !(free_space_ == other.free_space_))
    return false;
  for (std::uint32_t s = 0; s < keys_.size(); ++s) {
    const std::uint32_t o = other.findSlot(keys_[s]);
    if (o == kNoSlot || block(s) != other.block(o)) return false;
    if (config_.color && *color(s) != *other.color(o)) return false;
  }
  return true;
}

}  // namespace sw
