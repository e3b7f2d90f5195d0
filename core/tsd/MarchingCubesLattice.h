#pragma once
// Internal to Mesh.cpp and SurfacePoints.cpp (not a public API): one block of the sparse voxel
// lattice and its 26 neighbours, seen as bit masks, and the vertex on a lattice edge.
//
// Lattice edge (x, y, z, axis) joins voxel (x, y, z) to its neighbour along +axis. It belongs to
// the block holding its start voxel, which numbers its crossing edges in the order (axis, z, y, x).
// A cell (x, y, z) is the cube between voxels (x, y, z) and (x + 1, y + 1, z + 1); it belongs to
// the block holding (x, y, z). Coordinates here are local to a block, so a block's cells reach one
// voxel into the +x, +y and +z neighbours, and the cells around its edges one voxel into the -x,
// -y and -z neighbours.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <Eigen/Core>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "core/tsd/TsdVolume.h"
#include "core/util/Progress.h"

namespace sw::mc {

// Bit x + 8 y of slice z is set when voxel (x, y, z) of the block was observed, or was observed
// with tsd < 0 (behind the surface).
struct BlockBits {
  std::array<std::uint64_t, kBlockSide> observed{};
  std::array<std::uint64_t, kBlockSide> negative{};
  bool any_negative = false;  // some observed voxel has tsd < 0
  bool any_free = false;      // some observed voxel has tsd >= 0
};
std::vector<BlockBits> computeBlockBits(const TsdVolume& volume);

// Neighbour (dx, dy, dz), each in -1..1, is entry (dx + 1) + 3 (dy + 1) + 9 (dz + 1).
constexpr int neighbourIndex(int dx, int dy, int dz) {
  return (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1);
}

class Neighbourhood {
 public:
  using Slots = std::array<std::uint32_t, 27>;

  // Looks up the block itself and its +x, +y, +z, ... neighbours (all edges the block owns and
  // all its cells lie in those eight). False when their observed voxels are all of one sign:
  // then the block has no crossing edge and no surface cell, and the other lookups are skipped.
  // Sets slots only: voxel() and color() need loadRest() after it.
  bool loadForward(const TsdVolume& volume, std::uint32_t slot, const std::vector<BlockBits>& bits);
  // The remaining 19 neighbours, and block and colour pointers for voxel().
  void loadRest(const TsdVolume& volume);
  // The same from slots found before (slots()), without hash lookups.
  void load(const TsdVolume& volume, std::uint32_t slot, const Slots& slots);

  const Slots& slots() const { return slots_; }
  std::uint32_t slot(int index) const { return slots_[static_cast<std::size_t>(index)]; }
  const VoxelIndex& first() const { return first_; }

  // Local coordinates in -8..15; an unobserved voxel where a block is missing.
  const Voxel& voxel(int x, int y, int z) const {
    return (*blocks_[static_cast<std::size_t>(blockOfLocal(x, y, z))])[static_cast<std::size_t>(
        local(x, y, z))];
  }
  // nullptr when the volume keeps no colour (or the block is missing).
  const std::array<std::uint8_t, 3>* color(int x, int y, int z) const {
    const ColorBlock* c = colors_[static_cast<std::size_t>(blockOfLocal(x, y, z))];
    return c == nullptr ? nullptr : &(*c)[static_cast<std::size_t>(local(x, y, z))];
  }

 private:
  static int blockOfLocal(int x, int y, int z) {
    return neighbourIndex(x >> kBlockShift, y >> kBlockShift, z >> kBlockShift);
  }
  static int local(int x, int y, int z) {
    constexpr int m = kBlockSide - 1;
    return (x & m) + kBlockSide * ((y & m) + kBlockSide * (z & m));
  }
  void setPointers(const TsdVolume& volume);

  BlockIndex index_;
  VoxelIndex first_;
  Slots slots_{};
  // Missing blocks point to an all-unobserved block, so that voxel() needs no branch.
  std::array<const VoxelBlock*, 27> blocks_{};
  std::array<const ColorBlock*, 27> colors_{};
};

// The block's voxels padded by one on every side: bit x + 1 of row [z + 1][y + 1] stands for
// voxel (x, y, z), x, y, z in -1..8.
struct PaddedBits {
  using Rows = std::array<std::array<std::uint16_t, kBlockSide + 2>, kBlockSide + 2>;
  Rows observed{};
  Rows negative{};
  // With `negative_only`, `observed` is left untouched (enough for cellCase()).
  void fill(const Neighbourhood& nb, const std::vector<BlockBits>& bits,
            bool negative_only = false);
};

// Crossing edges owned by a block: entry axis * 8 + z, bit x + 8 y.
struct EdgeBits {
  std::array<std::uint64_t, 3 * kBlockSide> bits{};
  std::uint32_t count() const;
};
// Edges whose two voxels were observed and differ in sign. With `need_observed_cell`, only those
// next to at least one cell whose eight corners were all observed (the edges a mesh uses).
EdgeBits crossingEdges(const PaddedBits& p, bool need_observed_cell);

// Cells of the block with all eight corners observed and corners of both signs: entry z, bit
// x + 8 y.
std::array<std::uint64_t, kBlockSide> surfaceCells(const PaddedBits& p);

// Bit c set when corner c of cell (x, y, z) is behind the surface (MarchingCubes.h).
inline int cellCase(const PaddedBits& p, int x, int y, int z) {
  const auto& n = p.negative;
  const auto zi = static_cast<std::size_t>(z + 1), yi = static_cast<std::size_t>(y + 1);
  const int s = x + 1;
  return ((n[zi][yi] >> s) & 3) | ((n[zi][yi + 1] >> s) & 3) << 2 |
         ((n[zi + 1][yi] >> s) & 3) << 4 | ((n[zi + 1][yi + 1] >> s) & 3) << 6;
}

// Position of a crossing edge's vertex in its block's vertex order.
struct EdgeRanks {
  std::array<std::uint32_t, 3 * kBlockSide> before{};  // vertices in earlier entries
  explicit EdgeRanks(const EdgeBits& e);
  EdgeRanks() = default;
};

struct EdgeVertex {
  Eigen::Vector3f position;  // volume frame, metres
  Eigen::Vector3f normal;    // unit, towards free space (+tsd)
  std::array<std::uint8_t, 3> color{};
};

// Central difference of tsd along `Axis` at a voxel whose tsd is t0: one-sided next to an
// unobserved voxel, 0 between two. Per voxel step.
template <int Axis>
float tsdSlope(const Neighbourhood& nb, int x, int y, int z, float t0) {
  constexpr int dx = Axis == 0, dy = Axis == 1, dz = Axis == 2;
  const Voxel& p = nb.voxel(x + dx, y + dy, z + dz);
  const Voxel& m = nb.voxel(x - dx, y - dy, z - dz);
  const float fp = p.observed() ? p.tsd() - t0 : 0.0f;
  const float fm = m.observed() ? t0 - m.tsd() : 0.0f;
  return p.observed() && m.observed() ? 0.5f * (fp + fm) : fp + fm;
}

// The zero crossing on edge (x, y, z) along `Axis`, by linear interpolation of tsd. The normal is
// the tsd gradient there: along the edge the slope of the interpolant itself, across it the
// central differences at both voxels, interpolated like the position. Both voxels must be
// observed and differ in sign.
template <int Axis>
EdgeVertex edgeVertex(const Neighbourhood& nb, int x, int y, int z, float voxel_size) {
  constexpr int dx = Axis == 0, dy = Axis == 1, dz = Axis == 2;
  constexpr int u = (Axis + 1) % 3, w = (Axis + 2) % 3;
  const float ta = nb.voxel(x, y, z).tsd();
  const float tb = nb.voxel(x + dx, y + dy, z + dz).tsd();
  // The signs differ, so ta - tb is not zero; t is in [0, 1] (0 or 1 where a voxel is exactly 0).
  const float t = ta / (ta - tb);
  EdgeVertex v;
  const VoxelIndex& f = nb.first();
  v.position = Eigen::Vector3f(static_cast<float>(f.x + x) + t * static_cast<float>(dx),
                               static_cast<float>(f.y + y) + t * static_cast<float>(dy),
                               static_cast<float>(f.z + z) + t * static_cast<float>(dz)) *
               voxel_size;
  Eigen::Vector3f g;
  g[Axis] = tb - ta;
  const float ua = tsdSlope<u>(nb, x, y, z, ta), ub = tsdSlope<u>(nb, x + dx, y + dy, z + dz, tb);
  const float wa = tsdSlope<w>(nb, x, y, z, ta), wb = tsdSlope<w>(nb, x + dx, y + dy, z + dz, tb);
  g[u] = ua + t * (ub - ua);
  g[w] = wa + t * (wb - wa);
  // |g| >= |tb - ta| > 0, since the along-edge slope is never flat at a crossing.
  v.normal = g / g.norm();
  if (const auto* ca = nb.color(x, y, z)) {
    const auto* cb = nb.color(x + dx, y + dy, z + dz);
    for (std::size_t k = 0; k < 3; ++k)
      v.color[k] = static_cast<std::uint8_t>(static_cast<float>((*ca)[k]) +
                                             t * static_cast<float>((*cb)[k] - (*ca)[k]) + 0.5f);
  }
  return v;
}

// Calls f(axis, x, y, z, vertex) for each edge in the block's vertex order.
template <typename F>
void forEachEdgeVertex(const Neighbourhood& nb, const EdgeBits& e, float voxel_size, F&& f) {
  auto along = [&]<int Axis>(std::integral_constant<int, Axis>) {
    for (int z = 0; z < kBlockSide; ++z)
      for (std::uint64_t m = e.bits[static_cast<std::size_t>(Axis * kBlockSide + z)]; m != 0;
           m &= m - 1) {
        const int i = std::countr_zero(m);
        f(Axis, i & 7, i >> 3, z, edgeVertex<Axis>(nb, i & 7, i >> 3, z, voxel_size));
      }
  };
  along(std::integral_constant<int, 0>{});
  along(std::integral_constant<int, 1>{});
  along(std::integral_constant<int, 2>{});
}

// Large arrays that are written once: asks the kernel for transparent huge pages before the first
// touch (Linux; elsewhere a no-op). Page faults on first touch can otherwise dominate: on the
// shared VM a 4 KB fault costs 10-25 us, and zeroing a 42 MB triangle array (the size of a 30 m
// shaft's mesh) took 250 ms with 4 KB pages and 25-30 ms with huge pages.
void adviseHugePages(const void* data, std::size_t bytes);

template <typename T>
void resizeForOutput(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  adviseHugePages(v.data(), n * sizeof(T));
  v.resize(n);
}

// Runs f(slot) over all blocks with TBB, in chunks: checks for a cancel before each chunk and
// counts finished blocks. Writes must go to places fixed by the slot, so the result does not
// depend on the number of threads.
template <typename F>
void forEachBlock(std::size_t block_count, const Progress& progress, ProgressCounter& counter,
                  F&& f) {
  constexpr std::size_t kChunk = 64;
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, block_count, kChunk),
      [&](const tbb::blocked_range<std::size_t>& r) {
        progress.checkCancel();
        for (std::size_t s = r.begin(); s != r.end(); ++s)
          f(static_cast<std::uint32_t>(s));
        counter.add(r.size());
      },
      tbb::simple_partitioner());
}

}  // namespace sw::mc
