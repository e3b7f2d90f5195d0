#include "core/tsd/Raycast.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sw {
namespace {

// Stands in for infinity in the traversal: the next boundary of an axis the ray runs parallel to.
constexpr float kFar = 1e30f;

// True when a block holds an observed voxel that is not positive, the only kind of voxel at which
// a ray's crossing can end; a ray passes the other blocks without reading them.
bool mayEndCrossing(const VoxelBlock& block) {
  int any = 0;  // an int, not a bool, so that the loop vectorises
  for (const Voxel& v : block)
    any |= (v.weight != 0) & (v.tsd_q <= 0);
  return any != 0;
}

// The box of the volume's blocks, inclusive; lo > hi when there are none.
void blockBox(const TsdVolume& volume, Eigen::Vector3i* lo, Eigen::Vector3i* hi) {
  *lo = Eigen::Vector3i::Constant(std::numeric_limits<int>::max());
  *hi = Eigen::Vector3i::Constant(std::numeric_limits<int>::min());
  for (const BlockIndex& b : volume.blockIndices()) {
    const Eigen::Vector3i c(b.x, b.y, b.z);
    *lo = lo->cwiseMin(c);
    *hi = hi->cwiseMax(c);
  }
}

// The block cells that can hold a block: the box of existing blocks within the rays' reach.
// Inside it, a table with the slot of every cell's block (up to 4 M cells, 16 MB) or else an
// occupancy bitmap (up to 256 M cells) answers without a hash probe, so that crossing empty space
// costs one read from memory that stays in cache. When the box is larger still, the hash table
// answers alone. With a RaycastIndex, the box is filled from the blocks of its layers alone.
//
// With the slot table, the grid also remembers per cell whether its block can end a crossing
// (mayEndCrossing), found out by the first ray that enters it; an index knows the blocks that
// cannot from earlier calls. Blocks of free space in front of a wall and those that outliers left
// inside a shaft are then passed at the cost of that read.
class BlockGrid {
 public:
  BlockGrid(const TsdVolume& volume, const RaycastIndex* index, const Eigen::Vector3f& lo_volume,
            const Eigen::Vector3f& hi_volume)
      : volume_(volume), index_(index) {
    const BlockGridMap to_blocks(volume.voxelSize());
    const Eigen::Vector3f lo = to_blocks(lo_volume);
    const Eigen::Vector3f hi = to_blocks(hi_volume);
    if (!lo.allFinite() || !hi.allFinite() || volume.blockCount() == 0) return;
    Eigen::Vector3i b_lo, b_hi;
    if (index != nullptr) {
      b_lo = index->blockLo();
      b_hi = index->blockHi();
    } else {
      blockBox(volume, &b_lo, &b_hi);
    }
    auto clampToInt = [](float x) {
      return floorToInt(std::clamp(x, -static_cast<float>(kBlockIndexLimit),
                                   static_cast<float>(kBlockIndexLimit)));
    };
    lo_ =
        b_lo.cwiseMax(Eigen::Vector3i(clampToInt(lo.x()), clampToInt(lo.y()), clampToInt(lo.z())));
    const Eigen::Vector3i last =
        b_hi.cwiseMin(Eigen::Vector3i(clampToInt(hi.x()), clampToInt(hi.y()), clampToInt(hi.z())));
    if ((last.array() < lo_.array()).any()) return;
    n_ = last - lo_ + Eigen::Vector3i::Ones();
    const double cells = n_.cast<double>().prod();
    if (n_.maxCoeff() > 4096 || cells > 256e6) return;
    const std::span<const BlockIndex> keys = volume.blockIndices();
    auto inside = [&](std::uint32_t slot, auto&& f) {
      const Eigen::Vector3i c = Eigen::Vector3i(keys[slot].x, keys[slot].y, keys[slot].z) - lo_;
      if ((c.array() >= 0).all() && (c.array() < n_.array()).all()) f(cellIndex(c), slot);
    };
    auto forEachInside = [&](auto&& f) {
      if (index != nullptr) {
        for (const std::uint32_t slot : index->slotsInLayers(lo_.z(), last.z()))
          inside(slot, f);
      } else {
        for (std::uint32_t slot = 0; slot < keys.size(); ++slot)
          inside(slot, f);
      }
    };
    if (cells <= 4e6 && volume.blockCount() <= kSlotMask) {
      // The calling thread's table memory, kept from call to call: a fresh table of up to 16 MB
      // a call costs its page faults, and the alignment casts thousands of times. castRays
      // isolates its loop, so that no other cast starts on this thread while the memory is
      // lent; one that did would get its own.
      const auto size = static_cast<std::size_t>(n_.prod());
      thread_local TableMemory memory;
      std::vector<std::uint32_t>* table = &own_;
      if (!memory.lent) {
        memory.lent = true;
        lent_ = &memory;
        table = &memory.cells;
      }
      if (table->size() < size) table->resize(size);
      slots_ = table->data();
      std::fill_n(slots_, size, kEmpty);
      forEachInside([&](std::size_t i, std::uint32_t slot) {
        slots_[i] = slot | (index != nullptr && index->passable(slot) ? kPass : kUnknown);
      });
    } else {
      bits_.assign((static_cast<std::size_t>(n_.prod()) + 63) / 64, 0);
      forEachInside(
          [&](std::size_t i, std::uint32_t) { bits_[i >> 6] |= std::uint64_t{1} << (i & 63); });
    }
  }

  ~BlockGrid() {
    if (lent_ != nullptr) lent_->lent = false;
  }
  BlockGrid(const BlockGrid&) = delete;
  BlockGrid& operator=(const BlockGrid&) = delete;

  // Cells [lo, lo + n) per axis; no block exists outside. n is zero when there are none.
  const Eigen::Vector3i& lo() const { return lo_; }
  const Eigen::Vector3i& n() const { return n_; }
  std::size_t cellIndex(const Eigen::Vector3i& c) const {
    return static_cast<std::size_t>(c.x()) +
           static_cast<std::size_t>(n_.x()) *
               (static_cast<std::size_t>(c.y()) +
                static_cast<std::size_t>(n_.y()) * static_cast<std::size_t>(c.z()));
  }

  // False when the cell at `index` (cellIndex) has no block; true when it may have one.
  bool mayHold(std::size_t index) const {
    if (slots_ != nullptr)
      return std::atomic_ref<std::uint32_t>(slots_[index]).load(std::memory_order_relaxed) !=
             kEmpty;
    return bits_.empty() || (bits_[index >> 6] >> (index & 63) & 1) != 0;
  }

  // The slot of the block at cell `index` (relative block index `c`) if a crossing can end in
  // it, else kNoSlot; `passed` tells whether there is a block that was passed.
  std::uint32_t crossingSlot(std::size_t index, const Eigen::Vector3i& c, bool* passed) const {
    *passed = false;
    if (slots_ == nullptr) return volume_.findSlot(absolute(c));
    std::atomic_ref<std::uint32_t> entry(slots_[index]);
    const std::uint32_t e = entry.load(std::memory_order_relaxed);
    if (e == kEmpty) return TsdVolume::kNoSlot;
    const std::uint32_t slot = e & kSlotMask;
    std::uint32_t state = e & kStateMask;
    if (state == kUnknown) {
      // Rays that race here compute the same answer.
      state = mayEndCrossing(volume_.block(slot)) ? kMarch : kPass;
      entry.store(slot | state, std::memory_order_relaxed);
      if (index_ != nullptr && state == kPass) index_->rememberPassable(slot);
    }
    if (state == kPass) {
      *passed = true;
      return TsdVolume::kNoSlot;
    }
    return slot;
  }

  // The slot of any block (outside the box, from the hash table: the trilinear corners of a
  // point near the end of a ray may lie beyond the rays' reach).
  std::uint32_t slot(const BlockIndex& b) const {
    const Eigen::Vector3i c = Eigen::Vector3i(b.x, b.y, b.z) - lo_;
    const bool inside = (c.array() >= 0).all() && (c.array() < n_.array()).all();
    if (!inside) return volume_.findSlot(b);
    const std::size_t i = cellIndex(c);
    if (slots_ != nullptr) {
      const std::uint32_t e =
          std::atomic_ref<std::uint32_t>(slots_[i]).load(std::memory_order_relaxed);
      return e == kEmpty ? TsdVolume::kNoSlot : (e & kSlotMask);
    }
    return mayHold(i) ? volume_.findSlot(b) : TsdVolume::kNoSlot;
  }

  BlockIndex absolute(const Eigen::Vector3i& c) const {
    return {c.x() + lo_.x(), c.y() + lo_.y(), c.z() + lo_.z()};
  }

 private:
  // A slot table entry: the slot in the low 30 bits, what is known of the block in the top two.
  static constexpr std::uint32_t kEmpty = 0xffffffffu, kSlotMask = (1u << 30) - 1,
                                 kStateMask = ~kSlotMask, kUnknown = 0, kPass = 1u << 30,
                                 kMarch = 2u << 30;

  struct TableMemory {
    std::vector<std::uint32_t> cells;
    bool lent = false;
  };

  const TsdVolume& volume_;
  const RaycastIndex* index_;
  Eigen::Vector3i lo_ = Eigen::Vector3i::Zero(), n_ = Eigen::Vector3i::Zero();
  TableMemory* lent_ = nullptr;     // the thread's memory, while slots_ points into it
  std::vector<std::uint32_t> own_;  // else this
  std::uint32_t* slots_ = nullptr;  // per cell, written through std::atomic_ref
  std::vector<std::uint64_t> bits_;
};

// Trilinear tsd along one ray. The eight voxels around the last two points asked for are kept,
// so that the refinement's samples within one voxel cell and the gradient at the hit cost
// arithmetic only, and the blocks they came from are kept too, so that a new cell rarely needs
// a hash probe.
class Sampler {
 public:
  Sampler(const TsdVolume& volume, const BlockGrid& grid)
      : volume_(volume), grid_(grid), inv_voxel_(1.0f / volume.voxelSize()) {}

  // Trilinear tsd at a volume-frame point; NaN unless all eight voxels around it were observed
  // (a float rather than an optional, which GCC returns through memory). `gradient` (per metre,
  // volume frame) is that of the interpolant.
  float at(const Eigen::Vector3f& p, Eigen::Vector3f* gradient = nullptr) {
    const Eigen::Vector3f q = p * inv_voxel_;
    const VoxelIndex base{floorToInt(q.x()), floorToInt(q.y()), floorToInt(q.z())};
    const Cell* cell = &cells_[0];
    if (!(cell->loaded && cell->base == base)) {
      cell = &cells_[1];
      if (!(cell->loaded && cell->base == base)) cell = &load(base);
    }
    if (!cell->observed) return std::numeric_limits<float>::quiet_NaN();
    const float tx = q.x() - static_cast<float>(base.x);
    const float ty = q.y() - static_cast<float>(base.y);
    const float tz = q.z() - static_cast<float>(base.z);
    const float* c = cell->c.data();
    const float x0 = 1 - tx, y0 = 1 - ty, z0 = 1 - tz;
    const float c00 = c[0] * x0 + c[1] * tx, c10 = c[2] * x0 + c[3] * tx;
    const float c01 = c[4] * x0 + c[5] * tx, c11 = c[6] * x0 + c[7] * tx;
    const float c0 = c00 * y0 + c10 * ty, c1 = c01 * y0 + c11 * ty;
    if (gradient != nullptr) {
      const float dx0 = (c[1] - c[0]) * y0 + (c[3] - c[2]) * ty;
      const float dx1 = (c[5] - c[4]) * y0 + (c[7] - c[6]) * ty;
      *gradient =
          Eigen::Vector3f(dx0 * z0 + dx1 * tz, (c10 - c00) * z0 + (c11 - c01) * tz, c1 - c0) *
          inv_voxel_;
    }
    return c0 * z0 + c1 * tz;
  }

 private:
  struct Cell {
    VoxelIndex base;
    bool loaded = false, observed = false;
    std::array<float, 8> c{};  // x fastest, then y, then z
  };
  struct CachedBlock {
    BlockIndex index{std::numeric_limits<std::int32_t>::min(), 0, 0};
    const VoxelBlock* block = nullptr;
  };

  const VoxelBlock* findBlock(const BlockIndex& b) {
    for (const CachedBlock& e : blocks_)
      if (e.index == b) return e.block;
    const std::uint32_t s = grid_.slot(b);
    const VoxelBlock* block = s == TsdVolume::kNoSlot ? nullptr : &volume_.block(s);
    blocks_[next_block_++ & 3] = CachedBlock{b, block};
    return block;
  }

  const Cell& load(const VoxelIndex& base) {
    Cell& cell = cells_[next_cell_++ & 1];
    cell.base = base;
    cell.loaded = true;
    cell.observed = false;
    constexpr int mask = kBlockSide - 1;
    if ((base.x & mask) != mask && (base.y & mask) != mask && (base.z & mask) != mask) {
      // All eight in one block, the usual case.
      const VoxelBlock* block = findBlock(blockOf(base));
      if (block == nullptr) return cell;
      const int o = offsetInBlock(base);
      constexpr int kY = kBlockSide, kZ = kBlockSide * kBlockSide;
      constexpr std::array<int, 8> kOffsets{0, 1, kY, kY + 1, kZ, kZ + 1, kZ + kY, kZ + kY + 1};
      for (std::size_t i = 0; i < 8; ++i) {
        const Voxel v = (*block)[static_cast<std::size_t>(o + kOffsets[i])];
        if (!v.observed()) return cell;
        cell.c[i] = v.tsd();
      }
      cell.observed = true;
      return cell;
    }
    for (int i = 0; i < 8; ++i) {
      const VoxelIndex v{base.x + (i & 1), base.y + ((i >> 1) & 1), base.z + ((i >> 2) & 1)};
      const VoxelBlock* block = findBlock(blockOf(v));
      if (block == nullptr) return cell;
      const Voxel vx = (*block)[static_cast<std::size_t>(offsetInBlock(v))];
      if (!vx.observed()) return cell;
      cell.c[static_cast<std::size_t>(i)] = vx.tsd();
    }
    cell.observed = true;
    return cell;
  }

  const TsdVolume& volume_;
  const BlockGrid& grid_;
  float inv_voxel_;
  std::array<CachedBlock, 4> blocks_{};
  unsigned next_block_ = 0;
  std::array<Cell, 2> cells_{};
  unsigned next_cell_ = 0;
};

// The first crossing from + to - along a ray. Block cells are walked with a 3D DDA (Amanatides
// and Woo 1987) over the bitmap; inside an existing block, the nearest voxel is read at samples
// one voxel apart, at t0 + k voxel, so that where a sample falls does not depend on what the
// one before read and the loads of successive samples overlap. A crossing is an observed
// positive sample followed by an observed non-positive one; an unobserved voxel or a cell
// without a block in between breaks the pair.
struct Marcher {
  const TsdVolume& volume;
  const BlockGrid& grid;
  float voxel, inv_voxel, trunc;
  BlockGridMap to_blocks;

  struct Samples {
    float t0 = 0;
    Eigen::Vector3f q0, qd;  // the ray in voxels, plus half a voxel: floor() is the nearest voxel
    bool have_prev = false;
    float t_prev = 0, tsd_prev = 0;
    bool stale = false;  // blocks were passed since the last sample read
  };
  struct Crossing {
    float ta, fa, tb, fb;  // the last positive sample and the first non-positive one
  };

  // The last sample before t_in, read from wherever it lies, after blocks that the ray passed
  // without reading them: it may be the positive half of a crossing.
  void previousSample(float t_in, Samples& s) const {
    s.stale = false;
    s.have_prev = false;
    const float t = s.t0 + (std::ceil((t_in - s.t0) * inv_voxel) - 1) * voxel;
    if (t < s.t0) return;
    const Eigen::Vector3f q = s.q0 + t * s.qd;
    const VoxelIndex v{floorToInt(q.x()), floorToInt(q.y()), floorToInt(q.z())};
    const std::uint32_t slot = grid.slot(blockOf(v));
    if (slot == TsdVolume::kNoSlot) return;
    const Voxel voxel_prev = volume.block(slot)[static_cast<std::size_t>(offsetInBlock(v))];
    if (!voxel_prev.observed()) return;
    s.have_prev = true;
    s.t_prev = t;
    s.tsd_prev = voxel_prev.tsd();
  }

  // The samples with t_in <= t < t_out and t <= t_end, in one block.
  bool marchBlock(const VoxelBlock& block, const VoxelIndex& first, float t_in, float t_out,
                  float t_end, Samples& s, Crossing* crossing) const {
    const Eigen::Vector3f q0 =
        s.q0 - Eigen::Vector3f(static_cast<float>(first.x), static_cast<float>(first.y),
                               static_cast<float>(first.z));
    // A truncation of more than three voxels leaves room for longer steps in free space: a
    // sample at tsd is at least tsd * trunc - voxel from the surface.
    const float long_step_tsd = 3 * voxel / trunc;
    constexpr float top = kBlockSide - 1;
    for (float k = std::ceil((t_in - s.t0) * inv_voxel);; k += 1) {
      const float t = s.t0 + k * voxel;
      if (!(t < t_out && t <= t_end)) return false;
      const Eigen::Vector3f q = q0 + t * s.qd;
      // Clamped into the block: a sample on the boundary may round to the neighbour's voxel.
      const int x = static_cast<int>(std::clamp(q.x(), 0.0f, top));
      const int y = static_cast<int>(std::clamp(q.y(), 0.0f, top));
      const int z = static_cast<int>(std::clamp(q.z(), 0.0f, top));
      const Voxel v = block[static_cast<std::size_t>(x + kBlockSide * (y + kBlockSide * z))];
      if (!v.observed()) {
        s.have_prev = false;
        continue;
      }
      const float tsd = v.tsd();
      if (tsd <= 0 && s.have_prev && s.tsd_prev > 0) {
        *crossing = Crossing{s.t_prev, s.tsd_prev, t, tsd};
        return true;
      }
      s.have_prev = true;
      s.t_prev = t;
      s.tsd_prev = tsd;
      if (tsd > long_step_tsd) k += std::floor((tsd * trunc - voxel) * inv_voxel) - 1;
    }
  }

  // A cell of the walk that may hold a block: true with the crossing when one ends in it. Kept
  // out of line, so that the walk through empty cells keeps its state in registers.
  [[gnu::noinline]] bool visitCell(std::size_t index, const Eigen::Vector3i& cell, float t_in,
                                   float t_out, float t_end, Samples& s, Crossing* c) const {
    bool passed;
    const std::uint32_t slot = grid.crossingSlot(index, cell, &passed);
    if (slot == TsdVolume::kNoSlot) {
      if (passed) {
        s.stale = true;
      } else {
        s.have_prev = s.stale = false;
      }
      return false;
    }
    if (s.stale) previousSample(t_in, s);
    return marchBlock(volume.block(slot), firstVoxel(grid.absolute(cell)), t_in, t_out, t_end, s,
                      c);
  }

  // t in [t0, t1] along o + t d (d a unit vector, volume frame); the ray parameter and the
  // gradient there, or NaN.
  float march(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t0, float t1,
              Sampler& sampler, Eigen::Vector3f* gradient) const {
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    const Eigen::Vector3i& n = grid.n();
    if (n.minCoeff() <= 0) return kNaN;
    // The ray in block cells relative to the box, g(t) = g0 + t gd, clipped to the box.
    const Eigen::Vector3f g0 = to_blocks(o) - grid.lo().cast<float>();
    const Eigen::Vector3f gd = d * to_blocks.scale;
    float ta = t0, tb = t1;
    for (int i = 0; i < 3; ++i) {
      if (gd[i] == 0) {
        if (g0[i] < 0 || g0[i] >= static_cast<float>(n[i])) return kNaN;
        continue;
      }
      const float inv = 1.0f / gd[i];
      float s0 = -g0[i] * inv, s1 = (static_cast<float>(n[i]) - g0[i]) * inv;
      if (s0 > s1) std::swap(s0, s1);
      ta = std::max(ta, s0);
      tb = std::min(tb, s1);
    }
    if (!(ta <= tb)) return kNaN;

    // DDA state in scalars, so that it stays in registers and the step is branch-free.
    const Eigen::Vector3f gs = g0 + ta * gd;
    int cx = std::clamp(floorToInt(gs.x()), 0, n.x() - 1);
    int cy = std::clamp(floorToInt(gs.y()), 0, n.y() - 1);
    int cz = std::clamp(floorToInt(gs.z()), 0, n.z() - 1);
    auto axis = [&](int i, int c, int* step, float* t_max, float* t_delta) {
      if (gd[i] == 0) {
        *step = 0, *t_max = *t_delta = kFar;
        return;
      }
      *step = gd[i] > 0 ? 1 : -1;
      *t_delta = std::abs(1.0f / gd[i]);
      *t_max = (static_cast<float>(c + (*step > 0 ? 1 : 0)) - g0[i]) / gd[i];
    };
    int sx, sy, sz;
    float tmx, tmy, tmz, tdx, tdy, tdz;
    axis(0, cx, &sx, &tmx, &tdx);
    axis(1, cy, &sy, &tmy, &tdy);
    axis(2, cz, &sz, &tmz, &tdz);
    const auto nx = static_cast<unsigned>(n.x()), ny = static_cast<unsigned>(n.y()),
               nz = static_cast<unsigned>(n.z());
    const std::ptrdiff_t jx = sx, jy = sy * static_cast<std::ptrdiff_t>(n.x()),
                         jz = sz * static_cast<std::ptrdiff_t>(n.x()) * n.y();
    auto index = static_cast<std::ptrdiff_t>(grid.cellIndex(Eigen::Vector3i(cx, cy, cz)));

    Samples s{t0, o * inv_voxel + Eigen::Vector3f::Constant(0.5f), d * inv_voxel};
    float t_in = ta;
    for (;;) {
      const float t_next = std::min(tmx, std::min(tmy, tmz));
      if (grid.mayHold(static_cast<std::size_t>(index))) {
        Crossing c;
        if (visitCell(static_cast<std::size_t>(index), Eigen::Vector3i(cx, cy, cz), t_in, t_next,
                      tb, s, &c))
          return refine(o, d, c, sampler, gradient);
      } else {
        s.have_prev = s.stale = false;
      }
      if (t_next >= tb) return kNaN;
      const bool mx = (tmx <= tmy) & (tmx <= tmz);
      const bool my = !mx & (tmy <= tmz);
      const bool mz = !(mx | my);
      cx += mx ? sx : 0;
      cy += my ? sy : 0;
      cz += mz ? sz : 0;
      tmx += mx ? tdx : 0.0f;
      tmy += my ? tdy : 0.0f;
      tmz += mz ? tdz : 0.0f;
      index += (mx ? jx : 0) + (my ? jy : 0) + (mz ? jz : 0);
      if ((static_cast<unsigned>(cx) >= nx) | (static_cast<unsigned>(cy) >= ny) |
          (static_cast<unsigned>(cz) >= nz))
        return kNaN;
      t_in = t_next;
    }
  }

  // The zero of the trilinear interpolant near the crossing of the nearest-voxel samples, and
  // the interpolant's gradient there (the normal); NaN when the interpolant is undefined there.
  // Newton steps on the gradient along the ray, from the samples' linear crossing, usually
  // converge in two (within one cell the interpolant is a cubic in t). Where they do not (a
  // kink between cells, a flat or undefined stretch), the two interpolations may differ by up to
  // a voxel, so a bracket is searched on the trilinear values in half-voxel steps from a voxel
  // before ta to a voxel after tb and narrowed by the secant and Newton. Where trilinear is
  // undefined in the bracket (an unobserved corner), the nearest-voxel crossing is interpolated
  // linearly.
  float refine(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const Crossing& c,
               Sampler& sampler, Eigen::Vector3f* gradient) const {
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    constexpr float kTolerance = 1e-5f;  // tsd units: 0.6 micrometres at a 6 cm truncation
    {
      float t = c.ta + (c.tb - c.ta) * c.fa / (c.fa - c.fb);
      float f = sampler.at(o + t * d, gradient);
      for (int i = 0; i < 4 && std::abs(f) > kTolerance; ++i) {
        const float slope = gradient->dot(d);
        if (!(slope < 0)) break;
        t -= f / slope;
        if (!(t >= c.ta - voxel && t <= c.tb + voxel)) break;
        f = sampler.at(o + t * d, gradient);
      }
      if (std::abs(f) <= kTolerance && t >= c.ta - voxel && t <= c.tb + voxel) return t;
    }
    // Comparisons with NaN (undefined trilinear) are false.
    float a = c.ta, b = c.tb;
    float fa = sampler.at(o + a * d), fb = kNaN;
    if (fa > 0) fb = sampler.at(o + b * d);
    if (!(fa > 0 && fb <= 0)) {
      const float step = 0.5f * voxel;
      a = c.ta - voxel;
      fa = sampler.at(o + a * d);
      bool bracketed = false;
      for (float t = a + step; t <= c.tb + voxel + 1e-6f; t += step) {
        fb = sampler.at(o + t * d);
        if (fa > 0 && fb <= 0) {
          b = t;
          bracketed = true;
          break;
        }
        a = t, fa = fb;
      }
      if (!bracketed) {
        const float t = c.ta + (c.tb - c.ta) * c.fa / (c.fa - c.fb);
        return std::isnan(sampler.at(o + t * d, gradient)) ? kNaN : t;
      }
    }
    float t = a + (b - a) * fa / (fa - fb);
    float f = sampler.at(o + t * d, gradient);
    for (int i = 0; i < 2 && std::abs(f) > kTolerance; ++i) {
      const float slope = gradient->dot(d);
      if (!(slope < 0)) break;
      const float t_next = std::clamp(t - f / slope, a, b);
      Eigen::Vector3f g;
      const float f_next = sampler.at(o + t_next * d, &g);
      if (!(std::abs(f_next) < std::abs(f))) break;
      t = t_next, f = f_next, *gradient = g;
    }
    return std::isnan(f) ? kNaN : t;
  }
};

// The rays in an order that keeps neighbouring directions together: tiles of about 3 degrees on
// a cube around the sensor, each tile's rays in their own order. Rays of one tile meet the same
// few blocks, which then stay in cache; a scanner's rows, in storage order, sweep the whole
// shaft between one ray and its neighbour in the next row.
std::vector<std::uint32_t> coherentOrder(const RaySet& rays) {
  constexpr int kTiles = 32;  // per face edge
  const std::size_t n = rays.size();
  std::vector<std::uint32_t> key(n), start(6 * kTiles * kTiles + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& d = rays.directions_sensor[i];
    const Eigen::Vector3f a = d.cwiseAbs();
    int face, u, v;
    auto tile = [](float x, float m) {
      return std::clamp(static_cast<int>((x / m + 1.0f) * (0.5f * kTiles)), 0, kTiles - 1);
    };
    if (a.x() >= a.y() && a.x() >= a.z()) {
      face = d.x() > 0 ? 0 : 1, u = tile(d.y(), a.x()), v = tile(d.z(), a.x());
    } else if (a.y() >= a.z()) {
      face = d.y() > 0 ? 2 : 3, u = tile(d.x(), a.y()), v = tile(d.z(), a.y());
    } else {
      face = d.z() > 0 ? 4 : 5, u = tile(d.x(), a.z()), v = tile(d.y(), a.z());
    }
    if (!(a.maxCoeff() > 0)) face = 0, u = v = 0;
    key[i] = static_cast<std::uint32_t>((face * kTiles + v) * kTiles + u);
    ++start[key[i] + 1];
  }
  for (std::size_t k = 1; k < start.size(); ++k)
    start[k] += start[k - 1];
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i)
    order[start[key[i]]++] = static_cast<std::uint32_t>(i);
  return order;
}

void castRays(const TsdVolume& volume, const RaycastIndex* index, const Pose& T_world_sensor,
              const RaySet& rays, const RaycastConfig& config, RaycastResult& result) {
  const std::size_t n = rays.size();
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  const bool windowed = !config.start_range_m.empty();
  if (windowed && (config.start_range_m.size() != n || config.end_range_m.size() != n))
    throw std::invalid_argument("raycast: per-ray windows need one start and one end per ray");
  result.hit.assign(n, 0);
  result.range_m.assign(n, kNaN);
  // Eigen vectors are left uninitialised here and written once below, hit or not: the page
  // faults of first touch are most of what these 65 bytes a ray cost on fresh memory.
  result.points_sensor.resize(n);
  result.normals_sensor.resize(n);
  result.points_world.resize(n);
  result.normals_world.resize(n);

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
  const BlockGrid grid(volume, index, lo, hi);
  const float voxel = volume.voxelSize();
  const Marcher marcher{
      volume, grid, voxel, 1.0f / voxel, volume.truncation(), BlockGridMap(voxel)};

  const std::vector<std::uint32_t> order = coherentOrder(rays);
  // Isolated, so that a thread waiting here for the others' rays does not start another cast,
  // which would want the thread's slot table memory (BlockGrid).
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, n, 256),
        [&](const tbb::blocked_range<std::size_t>& range) {
          Sampler sampler(volume, grid);
          for (std::size_t j = range.begin(); j != range.end(); ++j) {
            const std::size_t i = order[j];
            const Eigen::Vector3f o = R * rays.origins_sensor[i] + t;
            const Eigen::Vector3f d = R * rays.directions_sensor[i];
            const float t_start = windowed ? std::max(config.min_range_m, config.start_range_m[i])
                                           : config.min_range_m;
            const float t_end = windowed ? std::min(max_range, config.end_range_m[i]) : max_range;
            float t_hit = kNaN;
            Eigen::Vector3f gradient;
            if (t_end > t_start && volume.blockCount() != 0) {
              t_hit = marcher.march(o, d, t_start, t_end, sampler, &gradient);
              if (std::isfinite(t_hit) && !(gradient.squaredNorm() > 0)) t_hit = kNaN;
            }
            if (!std::isfinite(t_hit)) {
              result.points_sensor[i] = result.normals_sensor[i] = result.normals_world[i] =
                  Eigen::Vector3f::Constant(kNaN);
              result.points_world[i] = Eigen::Vector3d::Constant(static_cast<double>(kNaN));
              continue;
            }
            const Eigen::Vector3f p = o + t_hit * d;
            const Eigen::Vector3f normal = gradient.normalized();
            result.hit[i] = 1;
            result.range_m[i] = t_hit;
            result.points_sensor[i] = rays.origins_sensor[i] + t_hit * rays.directions_sensor[i];
            result.normals_sensor[i] = R_sensor_volume * normal;
            result.points_world[i] = volume.toWorld(p);
            result.normals_world[i] = normal;  // the volume frame has the world's axes
          }
        });
  });
  result.hits = static_cast<std::size_t>(std::count(result.hit.begin(), result.hit.end(), 1));
}

}  // namespace

RaycastResult raycast(const TsdVolume& volume, const Pose& T_world_sensor, const RaySet& rays,
                      const RaycastConfig& config) {
  RaycastResult result;
  raycast(volume, T_world_sensor, rays, config, result);
  return result;
}

void raycast(const TsdVolume& volume, const Pose& T_world_sensor, const RaySet& rays,
             const RaycastConfig& config, RaycastResult& result) {
  castRays(volume, nullptr, T_world_sensor, rays, config, result);
}

void raycast(const RaycastIndex& index, const Pose& T_world_sensor, const RaySet& rays,
             const RaycastConfig& config, RaycastResult& result) {
  if (index.volume().blockCount() != index.blockCount())
    throw std::logic_error("raycast: the volume has changed since its RaycastIndex was built");
  castRays(index.volume(), &index, T_world_sensor, rays, config, result);
}

RaycastIndex::RaycastIndex(const TsdVolume& volume)
    : volume_(volume),
      block_count_(volume.blockCount()),
      passable_(std::make_unique<std::atomic<std::uint8_t>[]>(volume.blockCount())) {
  blockBox(volume, &block_lo_, &block_hi_);
  const std::span<const BlockIndex> keys = volume.blockIndices();
  if (keys.empty()) return;
  // A counting sort by layer keeps the slots of a layer in slot order.
  layer_start_.assign(static_cast<std::size_t>(block_hi_.z() - block_lo_.z()) + 2, 0);
  for (const BlockIndex& b : keys)
    ++layer_start_[static_cast<std::size_t>(b.z - block_lo_.z()) + 1];
  for (std::size_t k = 1; k < layer_start_.size(); ++k)
    layer_start_[k] += layer_start_[k - 1];
  std::vector<std::uint32_t> next(layer_start_.begin(), layer_start_.end() - 1);
  slots_by_layer_.resize(keys.size());
  for (std::uint32_t slot = 0; slot < keys.size(); ++slot)
    slots_by_layer_[next[static_cast<std::size_t>(keys[slot].z - block_lo_.z())]++] = slot;
}

std::span<const std::uint32_t> RaycastIndex::slotsInLayers(std::int32_t z_lo,
                                                           std::int32_t z_hi) const {
  if (slots_by_layer_.empty()) return {};
  const std::int64_t last = static_cast<std::int64_t>(layer_start_.size()) - 2;
  const std::int64_t a = std::clamp<std::int64_t>(std::int64_t{z_lo} - block_lo_.z(), 0, last + 1);
  const std::int64_t b = std::clamp<std::int64_t>(std::int64_t{z_hi} - block_lo_.z(), -1, last);
  if (b < a) return {};
  const std::uint32_t begin = layer_start_[static_cast<std::size_t>(a)];
  const std::uint32_t end = layer_start_[static_cast<std::size_t>(b) + 1];
  return std::span<const std::uint32_t>(slots_by_layer_).subspan(begin, end - begin);
}

}  // namespace sw
