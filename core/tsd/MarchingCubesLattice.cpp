#include "core/tsd/MarchingCubesLattice.h"

#include <cstring>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace sw::mc {
namespace {

constexpr std::uint16_t kOwnBits = 0x1FE;  // padded bits 1..8: local x 0..7

// Eight 0/1 bytes (first byte lowest) packed into eight bits: the multiplier moves byte k to bit
// 56 + k, and no two partial products meet, so nothing carries.
std::uint64_t packFlags(const std::uint8_t* flags) {
  if constexpr (std::endian::native == std::endian::little) {
    std::uint64_t w;
    std::memcpy(&w, flags, sizeof w);
    return (w * 0x0102040810204080ull) >> 56;
  } else {
    std::uint64_t w = 0;
    for (int k = 0; k < 8; ++k)
      w |= std::uint64_t{flags[k]} << k;
    return w;
  }
}

BlockBits bitsOf(const VoxelBlock& block) {
  BlockBits b;
  std::uint64_t any_neg = 0, any_free = 0;
  for (std::size_t z = 0; z < kBlockSide; ++z) {
    // Voxel (x, y, z) is element x + 8 y of the slice: bit x + 8 y of the masks. The flags are
    // computed first so that the comparisons vectorise.
    const Voxel* v = &block[z * kBlockSide * kBlockSide];
    std::array<std::uint8_t, 64> obs_flags, neg_flags;
    for (std::size_t j = 0; j < 64; ++j) {
      obs_flags[j] = v[j].weight != 0;
      neg_flags[j] = v[j].tsd_q < 0 && v[j].weight != 0;
    }
    std::uint64_t obs = 0, neg = 0;
    for (std::size_t r = 0; r < kBlockSide; ++r) {
      obs |= packFlags(&obs_flags[8 * r]) << (8 * r);
      neg |= packFlags(&neg_flags[8 * r]) << (8 * r);
    }
    b.observed[z] = obs;
    b.negative[z] = neg;
    any_neg |= neg;
    any_free |= obs & ~neg;
  }
  b.any_negative = any_neg != 0;
  b.any_free = any_free != 0;
  return b;
}

}  // namespace

void adviseHugePages(const void* data, std::size_t bytes) {
#ifdef __linux__
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  // Only a hint: where it fails (no THP in this kernel) the pages are simply small.
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

std::vector<BlockBits> computeBlockBits(const TsdVolume& volume) {
  std::vector<BlockBits> out;
  resizeForOutput(out, volume.blockCount());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out.size(), 256),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t s = r.begin(); s != r.end(); ++s)
                        out[s] = bitsOf(volume.block(static_cast<std::uint32_t>(s)));
                    });
  return out;
}

bool Neighbourhood::loadForward(const TsdVolume& volume, std::uint32_t slot,
                                const std::vector<BlockBits>& bits) {
  index_ = volume.blockIndex(slot);
  first_ = firstVoxel(index_);
  slots_.fill(TsdVolume::kNoSlot);
  bool any_negative = false, any_free = false;
  for (int dz = 0; dz <= 1; ++dz)
    for (int dy = 0; dy <= 1; ++dy)
      for (int dx = 0; dx <= 1; ++dx) {
        const std::uint32_t s =
            dx + dy + dz == 0 ? slot
                              : volume.findSlot({index_.x + dx, index_.y + dy, index_.z + dz});
        slots_[static_cast<std::size_t>(neighbourIndex(dx, dy, dz))] = s;
        if (s == TsdVolume::kNoSlot) continue;
        any_negative = any_negative || bits[s].any_negative;
        any_free = any_free || bits[s].any_free;
      }
  return any_negative && any_free;
}

void Neighbourhood::loadRest(const TsdVolume& volume) {
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dx < 0 || dy < 0 || dz < 0)
          slots_[static_cast<std::size_t>(neighbourIndex(dx, dy, dz))] =
              volume.findSlot({index_.x + dx, index_.y + dy, index_.z + dz});
  setPointers(volume);
}

void Neighbourhood::load(const TsdVolume& volume, std::uint32_t slot, const Slots& slots) {
  index_ = volume.blockIndex(slot);
  first_ = firstVoxel(index_);
  slots_ = slots;
  setPointers(volume);
}

void Neighbourhood::setPointers(const TsdVolume& volume) {
  static const VoxelBlock kUnobservedBlock{};
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    const bool missing = slots_[i] == TsdVolume::kNoSlot;
    blocks_[i] = missing ? &kUnobservedBlock : &volume.block(slots_[i]);
    colors_[i] = missing ? nullptr : volume.color(slots_[i]);
  }
}

void PaddedBits::fill(const Neighbourhood& nb, const std::vector<BlockBits>& bits,
                      bool negative_only) {
  static const BlockBits kNone{};
  std::array<const BlockBits*, 27> b;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const std::uint32_t s = nb.slot(static_cast<int>(i));
    b[i] = s == TsdVolume::kNoSlot ? &kNone : &bits[s];
  }
  for (int z = -1; z <= kBlockSide; ++z)
    for (int y = -1; y <= kBlockSide; ++y) {
      const int by = y >> kBlockShift, bz = z >> kBlockShift;
      const auto lz = static_cast<std::size_t>(z & (kBlockSide - 1));
      const int shift = kBlockSide * (y & (kBlockSide - 1));
      const BlockBits& lo = *b[static_cast<std::size_t>(neighbourIndex(-1, by, bz))];
      const BlockBits& mid = *b[static_cast<std::size_t>(neighbourIndex(0, by, bz))];
      const BlockBits& hi = *b[static_cast<std::size_t>(neighbourIndex(1, by, bz))];
      // Bit 7 of the -x row, the whole row, bit 0 of the +x row.
      auto row = [&](const std::array<std::uint64_t, kBlockSide> BlockBits::*m) {
        return static_cast<std::uint16_t>((((lo.*m)[lz] >> (shift + 7)) & 1) |
                                          ((((mid.*m)[lz] >> shift) & 0xFF) << 1) |
                                          ((((hi.*m)[lz] >> shift) & 1) << 9));
      };
      const auto zi = static_cast<std::size_t>(z + 1), yi = static_cast<std::size_t>(y + 1);
      if (!negative_only) observed[zi][yi] = row(&BlockBits::observed);
      negative[zi][yi] = row(&BlockBits::negative);
    }
}

std::uint32_t EdgeBits::count() const {
  std::uint32_t n = 0;
  for (std::uint64_t m : bits)
    n += static_cast<std::uint32_t>(std::popcount(m));
  return n;
}

EdgeBits crossingEdges(const PaddedBits& p, bool need_observed_cell) {
  constexpr std::size_t kRows = kBlockSide + 1;  // cells start at -1..7
  // cells[z + 1][y + 1], bit x + 1: cell (x, y, z) has all eight corners observed.
  std::array<std::array<std::uint16_t, kRows>, kRows> cells{};
  if (need_observed_cell)
    for (std::size_t zi = 0; zi < kRows; ++zi)
      for (std::size_t yi = 0; yi < kRows; ++yi) {
        const auto& o = p.observed;
        const int a = o[zi][yi] & o[zi][yi + 1] & o[zi + 1][yi] & o[zi + 1][yi + 1];
        cells[zi][yi] = static_cast<std::uint16_t>(a & (a >> 1) & 0x1FF);
      }
  EdgeBits e;
  for (std::size_t zi = 1; zi <= kBlockSide; ++zi)
    for (std::size_t yi = 1; yi <= kBlockSide; ++yi) {
      const int o = p.observed[zi][yi], n = p.negative[zi][yi];
      // Padded bit i is the edge starting at x = i - 1.
      int along[3] = {(n ^ (n >> 1)) & o & (o >> 1),
                      (n ^ p.negative[zi][yi + 1]) & o & p.observed[zi][yi + 1],
                      (n ^ p.negative[zi + 1][yi]) & o & p.observed[zi + 1][yi]};
      if (need_observed_cell) {
        // The four cells around each edge: x-edges see cells (x, y-a, z-b), y-edges (x-a, y,
        // z-b), z-edges (x-a, y-b, z), a and b in {0, 1}.
        along[0] &= cells[zi][yi] | cells[zi][yi - 1] | cells[zi - 1][yi] | cells[zi - 1][yi - 1];
        const int my = cells[zi][yi] | cells[zi - 1][yi];
        along[1] &= my | (my << 1);
        const int mz = cells[zi][yi] | cells[zi][yi - 1];
        along[2] &= mz | (mz << 1);
      }
      const int shift = static_cast<int>(kBlockSide * (yi - 1));
      for (std::size_t axis = 0; axis < 3; ++axis)
        e.bits[axis * kBlockSide + zi - 1] |=
            static_cast<std::uint64_t>((along[axis] & kOwnBits) >> 1) << shift;
    }
  return e;
}

std::array<std::uint64_t, kBlockSide> surfaceCells(const PaddedBits& p) {
  std::array<std::uint64_t, kBlockSide> out{};
  for (std::size_t zi = 1; zi <= kBlockSide; ++zi)
    for (std::size_t yi = 1; yi <= kBlockSide; ++yi) {
      const auto& o = p.observed;
      const auto& n = p.negative;
      const int obs = o[zi][yi] & o[zi][yi + 1] & o[zi + 1][yi] & o[zi + 1][yi + 1];
      const int all_neg = n[zi][yi] & n[zi][yi + 1] & n[zi + 1][yi] & n[zi + 1][yi + 1];
      const int any_neg = n[zi][yi] | n[zi][yi + 1] | n[zi + 1][yi] | n[zi + 1][yi + 1];
      const int cells = obs & (obs >> 1) & (any_neg | (any_neg >> 1)) & ~(all_neg & (all_neg >> 1));
      out[zi - 1] |= static_cast<std::uint64_t>((cells & kOwnBits) >> 1) << (kBlockSide * (yi - 1));
    }
  return out;
}

EdgeRanks::EdgeRanks(const EdgeBits& e) {
  std::uint32_t n = 0;
  for (std::size_t k = 0; k < before.size(); ++k) {
    before[k] = n;
    n += static_cast<std::uint32_t>(std::popcount(e.bits[k]));
  }
}

}  // namespace sw::mc
