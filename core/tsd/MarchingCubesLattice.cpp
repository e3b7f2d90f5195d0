#include "core/tsd/MarchingCubesLattice.h"

#include <cmath>

namespace sw::mc {
namespace {

constexpr std::uint16_t kOwnBits = 0x1FE;  // padded bits 1..8: local x 0..7

// Eight bits of row (y, z) of a block's mask, 0 for a missing block.
std::uint16_t rowOf(const std::vector<BlockBits>& bits, std::uint32_t slot, bool negative, int ly,
                    int lz) {
  if (slot == TsdVolume::kNoSlot) return 0;
  const BlockBits& b = bits[slot];
  const std::uint64_t m = (negative ? b.negative : b.observed)[static_cast<std::size_t>(lz)];
  return static_cast<std::uint16_t>((m >> (kBlockSide * ly)) & 0xFF);
}

float gradientAlong(const Neighbourhood& nb, int x, int y, int z, int axis, float t0) {
  const int dx = axis == 0, dy = axis == 1, dz = axis == 2;
  const Voxel& p = nb.voxel(x + dx, y + dy, z + dz);
  const Voxel& m = nb.voxel(x - dx, y - dy, z - dz);
  if (p.observed() && m.observed()) return 0.5f * (p.tsd() - m.tsd());
  if (p.observed()) return p.tsd() - t0;
  if (m.observed()) return t0 - m.tsd();
  return 0.0f;
}

// Per voxel step; only the direction is used.
Eigen::Vector3f gradientAt(const Neighbourhood& nb, int x, int y, int z, float t0) {
  return {gradientAlong(nb, x, y, z, 0, t0), gradientAlong(nb, x, y, z, 1, t0),
          gradientAlong(nb, x, y, z, 2, t0)};
}

}  // namespace

const Voxel Neighbourhood::kUnobserved{};

std::vector<BlockBits> computeBlockBits(const TsdVolume& volume) {
  std::vector<BlockBits> out(volume.blockCount());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out.size(), 256),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t s = r.begin(); s != r.end(); ++s) {
                        const VoxelBlock& block = volume.block(static_cast<std::uint32_t>(s));
                        BlockBits& b = out[s];
                        std::uint64_t any_obs = 0, any_neg = 0, any_free = 0;
                        for (std::size_t z = 0; z < kBlockSide; ++z) {
                          std::uint64_t obs = 0, neg = 0;
                          const Voxel* v = &block[z * kBlockSide * kBlockSide];
                          for (unsigned j = 0; j < 64; ++j) {
                            obs |= static_cast<std::uint64_t>(v[j].weight != 0) << j;
                            neg |= static_cast<std::uint64_t>(v[j].tsd_q < 0) << j;
                          }
                          neg &= obs;
                          b.observed[z] = obs;
                          b.negative[z] = neg;
                          any_obs |= obs;
                          any_neg |= neg;
                          any_free |= obs & ~neg;
                        }
                        b.any_negative = any_neg != 0;
                        b.any_free = any_free != 0;
                      }
                    });
  return out;
}

bool Neighbourhood::loadForward(const TsdVolume& volume, std::uint32_t slot,
                                const std::vector<BlockBits>& bits) {
  index_ = volume.blockIndex(slot);
  first_ = firstVoxel(index_);
  slots_.fill(TsdVolume::kNoSlot);
  blocks_.fill(nullptr);
  colors_.fill(nullptr);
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
      for (int dx = -1; dx <= 1; ++dx) {
        const auto i = static_cast<std::size_t>(neighbourIndex(dx, dy, dz));
        if (dx < 0 || dy < 0 || dz < 0)
          slots_[i] = volume.findSlot({index_.x + dx, index_.y + dy, index_.z + dz});
        if (slots_[i] == TsdVolume::kNoSlot) continue;
        blocks_[i] = &volume.block(slots_[i]);
        colors_[i] = volume.color(slots_[i]);
      }
}

void PaddedBits::fill(const Neighbourhood& nb, const std::vector<BlockBits>& bits) {
  for (int z = -1; z <= kBlockSide; ++z)
    for (int y = -1; y <= kBlockSide; ++y) {
      const int by = y >> kBlockShift, bz = z >> kBlockShift;
      const int ly = y & (kBlockSide - 1), lz = z & (kBlockSide - 1);
      const std::uint32_t lo = nb.slot(neighbourIndex(-1, by, bz));
      const std::uint32_t mid = nb.slot(neighbourIndex(0, by, bz));
      const std::uint32_t hi = nb.slot(neighbourIndex(1, by, bz));
      for (const bool neg : {false, true}) {
        const int row = ((rowOf(bits, lo, neg, ly, lz) >> 7) & 1) |
                        (rowOf(bits, mid, neg, ly, lz) << 1) |
                        ((rowOf(bits, hi, neg, ly, lz) & 1) << 9);
        (neg ? negative
             : observed)[static_cast<std::size_t>(z + 1)][static_cast<std::size_t>(y + 1)] =
            static_cast<std::uint16_t>(row);
      }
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

EdgeVertex edgeVertex(const Neighbourhood& nb, int x, int y, int z, int axis, float voxel_size) {
  const int dx = axis == 0, dy = axis == 1, dz = axis == 2;
  const float ta = nb.voxel(x, y, z).tsd();
  const float tb = nb.voxel(x + dx, y + dy, z + dz).tsd();
  // The signs differ, so ta - tb is not zero; t is in [0, 1).
  const float t = ta / (ta - tb);
  EdgeVertex v;
  const VoxelIndex& f = nb.first();
  v.position = Eigen::Vector3f(static_cast<float>(f.x + x) + t * static_cast<float>(dx),
                               static_cast<float>(f.y + y) + t * static_cast<float>(dy),
                               static_cast<float>(f.z + z) + t * static_cast<float>(dz)) *
               voxel_size;
  const Eigen::Vector3f ga = gradientAt(nb, x, y, z, ta);
  const Eigen::Vector3f gb = gradientAt(nb, x + dx, y + dy, z + dz, tb);
  const Eigen::Vector3f g = ga + t * (gb - ga);
  const float norm = g.norm();
  if (norm > 1e-12f && std::isfinite(norm)) {
    v.normal = g / norm;
  } else {
    // A flat gradient (possible only at a truncation plateau): the edge direction towards +tsd.
    v.normal = Eigen::Vector3f::Unit(axis) * (tb > ta ? 1.0f : -1.0f);
  }
  if (const auto* ca = nb.color(x, y, z)) {
    const auto* cb = nb.color(x + dx, y + dy, z + dz);
    for (std::size_t k = 0; k < 3; ++k)
      v.color[k] = static_cast<std::uint8_t>(
          std::lround(static_cast<float>((*ca)[k]) + t * static_cast<float>((*cb)[k] - (*ca)[k])));
  }
  return v;
}

}  // namespace sw::mc
