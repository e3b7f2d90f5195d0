// The zero crossings of a volume as oriented points: the vertices marching cubes would place on
// every crossing edge between two observed voxels, without the need for a complete cell.
// Same two passes as Mesh.cpp: count per block, then write at the block's offset.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/tsd/MarchingCubesLattice.h"
#include "core/tsd/Mesh.h"

namespace sw {
namespace {

// The crossings of the blocks slot_of(0), ..., slot_of(count - 1), block by block in that order.
// `counter` counts 2 * count blocks.
template <typename SlotOf>
SurfacePoints crossingsOf(const TsdVolume& volume, const std::vector<mc::BlockBits>& bits,
                          std::size_t count, SlotOf slot_of, const Progress& progress,
                          ProgressCounter& counter) {
  SurfacePoints out;
  out.origin = volume.origin();
  std::vector<mc::EdgeBits> edges;
  mc::resizeForOutput(edges, count);
  mc::forEachBlock(count, progress, counter, [&](std::uint32_t i) {
    const std::uint32_t slot = slot_of(i);
    mc::Neighbourhood nb;
    if (!nb.loadForward(volume, slot, bits)) return;
    mc::PaddedBits padded;
    padded.fill(nb, bits);  // the -x/-y/-z rows stay empty; crossings need only +neighbours
    edges[i] = mc::crossingEdges(padded, false);
  });

  std::vector<std::size_t> first(count + 1);
  for (std::size_t i = 0; i < count; ++i)
    first[i + 1] = first[i] + edges[i].count();
  mc::resizeForOutput(out.points, first.back());
  mc::resizeForOutput(out.normals, first.back());

  const float voxel_size = volume.voxelSize();
  mc::forEachBlock(count, progress, counter, [&](std::uint32_t i) {
    if (first[i + 1] == first[i]) return;
    mc::Neighbourhood nb;
    nb.loadForward(volume, slot_of(i), bits);
    nb.loadRest(volume);  // the gradient looks one voxel behind the block too
    std::size_t k = first[i];
    mc::forEachEdgeVertex(nb, edges[i], voxel_size,
                          [&](int, int, int, int, const mc::EdgeVertex& v) {
                            out.points[k] = v.position;
                            out.normals[k] = v.normal;
                            ++k;
                          });
  });
  return out;
}

}  // namespace

SurfacePoints extractSurfacePoints(const TsdVolume& volume, Progress& progress) {
  const std::size_t n = volume.blockCount();
  if (n == 0) {
    SurfacePoints out;
    out.origin = volume.origin();
    return out;
  }
  ProgressCounter counter(progress, "extracting surface points", 3 * n);
  const std::vector<mc::BlockBits> bits = mc::computeBlockBits(volume);
  counter.add(n);
  return crossingsOf(
      volume, bits, n, [](std::uint32_t slot) { return slot; }, progress, counter);
}

struct SurfacePointStretches::Index {
  std::vector<mc::BlockBits> bits;   // per slot
  std::vector<std::uint32_t> slots;  // ordered by block layer (z), then slot
  std::vector<std::size_t> first;    // slots of layer layer_lo + k start at first[k]
  int layer_lo = 0;                  // lowest block layer (block index z)
};

SurfacePointStretches::SurfacePointStretches(const TsdVolume& volume)
    : volume_(volume), index_(std::make_unique<Index>()) {
  const std::span<const BlockIndex> keys = volume.blockIndices();
  if (keys.empty()) return;
  Index& ix = *index_;
  int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
  for (const BlockIndex& b : keys) {
    lo = std::min(lo, b.z);
    hi = std::max(hi, b.z);
  }
  ix.layer_lo = lo;
  // A counting sort by layer keeps the slots of a layer in increasing order.
  ix.first.assign(static_cast<std::size_t>(hi - lo) + 2, 0);
  for (const BlockIndex& b : keys)
    ++ix.first[static_cast<std::size_t>(b.z - lo) + 1];
  for (std::size_t k = 1; k < ix.first.size(); ++k)
    ix.first[k] += ix.first[k - 1];
  ix.slots.resize(keys.size());
  std::vector<std::size_t> next(ix.first.begin(), ix.first.end() - 1);
  for (std::uint32_t slot = 0; slot < keys.size(); ++slot)
    ix.slots[next[static_cast<std::size_t>(keys[slot].z - lo)]++] = slot;
  ix.bits = mc::computeBlockBits(volume);
}

SurfacePointStretches::~SurfacePointStretches() = default;

// Half a voxel beyond the blocks' faces: the points' z is a float relative to the origin, which
// rounds a point on a face to either side of it.
double SurfacePointStretches::zMin() const {
  if (index_->slots.empty()) return std::numeric_limits<double>::infinity();
  const auto voxel = static_cast<double>(volume_.voxelSize());
  return volume_.origin().z() + (static_cast<double>(index_->layer_lo) * kBlockSide - 0.5) * voxel;
}

double SurfacePointStretches::zMax() const {
  if (index_->slots.empty()) return -std::numeric_limits<double>::infinity();
  const auto voxel = static_cast<double>(volume_.voxelSize());
  const auto layers = static_cast<double>(index_->first.size() - 1);
  return zMin() + (layers * kBlockSide + 1.0) * voxel;
}

double SurfacePointStretches::layerM() const {
  return kBlockSide * static_cast<double>(volume_.voxelSize());
}

std::size_t SurfacePointStretches::layerAt(double z_world) const {
  const auto layers = static_cast<double>(index_->first.size() - 1);
  const double l = std::floor((z_world - volume_.origin().z()) / layerM()) -
                   static_cast<double>(index_->layer_lo);
  return static_cast<std::size_t>(std::clamp(l, 0.0, layers - 1));
}

double SurfacePointStretches::heightAbove(double z_world, std::size_t blocks) const {
  const Index& ix = *index_;
  if (ix.slots.empty() || !std::isfinite(z_world)) return layerM();
  // The layers from z's up to `end` (exclusive) hold first[end] - first[l] blocks.
  const std::size_t l = layerAt(z_world);
  const std::size_t want = ix.first[l] + std::max<std::size_t>(blocks, 1);
  const auto end = static_cast<std::size_t>(
      std::lower_bound(ix.first.begin() + static_cast<std::ptrdiff_t>(l) + 1, ix.first.end() - 1,
                       want) -
      ix.first.begin());
  const double top =
      volume_.origin().z() + static_cast<double>(ix.layer_lo + static_cast<int>(end)) * layerM();
  return std::max(layerM(), top - z_world);
}

double SurfacePointStretches::heightBelow(double z_world, std::size_t blocks) const {
  const Index& ix = *index_;
  if (ix.slots.empty() || !std::isfinite(z_world)) return layerM();
  // The layers from `begin` up to z's (inclusive) hold first[l + 1] - first[begin] blocks.
  const std::size_t l = layerAt(z_world);
  const std::size_t have = ix.first[l + 1];
  const std::size_t want = have > blocks ? have - std::max<std::size_t>(blocks, 1) : 0;
  // The last layer start at or below `want`.
  const auto begin = static_cast<std::size_t>(
      std::upper_bound(ix.first.begin(), ix.first.begin() + static_cast<std::ptrdiff_t>(l) + 1,
                       want) -
      ix.first.begin() - 1);
  const double bottom =
      volume_.origin().z() + static_cast<double>(ix.layer_lo + static_cast<int>(begin)) * layerM();
  return std::max(layerM(), z_world - bottom);
}

std::size_t SurfacePointStretches::stepsAbove(double z_world, std::size_t blocks, double step_m,
                                              std::size_t at_most) const {
  const double fit = std::floor(heightAbove(z_world, blocks) / step_m);
  return static_cast<std::size_t>(std::clamp(fit, 1.0, static_cast<double>(at_most)));
}

SurfacePoints SurfacePointStretches::extract(double z_lo_world, double z_hi_world,
                                             const Progress& progress) const {
  if (std::isnan(z_lo_world) || std::isnan(z_hi_world))
    throw std::invalid_argument("surface points: the z range is not a number");
  const Index& ix = *index_;
  SurfacePoints out;
  out.origin = volume_.origin();
  if (ix.slots.empty() || z_hi_world < z_lo_world) return out;
  // A block of layer L holds crossings with z from 8 L to 8 L + 8 voxels (its +z edges reach
  // into the next layer); one layer more on each side keeps rounding out of the question.
  const auto layers = static_cast<long long>(ix.first.size() - 1);
  // Unlike layerAt, not clamped to the layers held: a range beyond them must come out empty.
  auto layerOf = [&](double z_world) {
    const double l = std::floor((z_world - volume_.origin().z()) / layerM()) - ix.layer_lo;
    return static_cast<long long>(std::clamp(l, -2.0, static_cast<double>(layers) + 1));
  };
  const long long l_lo = std::max(0LL, layerOf(z_lo_world) - 1);
  const long long l_hi = std::min(layers - 1, layerOf(z_hi_world) + 1);
  if (l_lo > l_hi) return out;
  std::vector<std::uint32_t> slots(
      ix.slots.begin() + static_cast<std::ptrdiff_t>(ix.first[static_cast<std::size_t>(l_lo)]),
      ix.slots.begin() + static_cast<std::ptrdiff_t>(ix.first[static_cast<std::size_t>(l_hi) + 1]));
  std::sort(slots.begin(), slots.end());  // slot order, as extractSurfacePoints gives them

  QuietProgress quiet(progress);
  ProgressCounter counter(quiet, "", 2 * slots.size());
  SurfacePoints all = crossingsOf(
      volume_, ix.bits, slots.size(), [&](std::uint32_t i) { return slots[i]; }, progress, counter);
  // Keep the points inside the range, in order.
  std::size_t kept = 0;
  for (std::size_t i = 0; i < all.points.size(); ++i) {
    const double z = out.origin.z() + static_cast<double>(all.points[i].z());
    if (!(z >= z_lo_world && z <= z_hi_world)) continue;
    all.points[kept] = all.points[i];
    all.normals[kept] = all.normals[i];
    ++kept;
  }
  all.points.resize(kept);
  all.normals.resize(kept);
  return all;
}

}  // namespace sw
