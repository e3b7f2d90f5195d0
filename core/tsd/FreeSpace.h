#pragma once
// Free space seen through, at a coarse resolution (docs/tsd-engine.md, "Free space").
//
// The fused band of a TsdVolume ends free_space_m in front of the walls. Beyond it a voxel of
// weight 0 may be space the sensor looked through or space it never saw, and change detection
// must tell the two apart: a bunton that is gone leaves its reference surface in the middle of
// the shaft, a metre from any current wall. So every frame also marks the coarse cells it saw
// through: cubes of kFreeCellVoxels voxels whose eight corners all lie at least one truncation in
// front of the measured surface along the sensor's own rays. A cell counts as seen free when
// most of the frames that saw its corners saw through it.
//
// Cells are stored in bricks of 8 x 8 x 8 cells (64 cm at 2 cm voxels), so the whole inside of a
// shaft costs about 50 KB per metre.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/tsd/VoxelIndex.h"

namespace sw {

inline constexpr int kFreeCellShift = 2;
inline constexpr int kFreeCellVoxels = 1 << kFreeCellShift;  // voxels along a cell edge
inline constexpr int kFreeBrickShift = 3;
inline constexpr int kFreeBrickSide = 1 << kFreeBrickShift;  // cells along a brick edge
inline constexpr int kFreeBrickCells = kFreeBrickSide * kFreeBrickSide * kFreeBrickSide;

struct FreeCellIndex {
  std::int32_t x = 0, y = 0, z = 0;
  friend bool operator==(const FreeCellIndex&, const FreeCellIndex&) = default;
};

inline FreeCellIndex freeCellOf(const VoxelIndex& v) {
  return {v.x >> kFreeCellShift, v.y >> kFreeCellShift, v.z >> kFreeCellShift};
}

// What the frames saw of one cell: in how many its corners were all measured (`seen`), and in
// how many of those they all lay in front of the surface (`through`). Both saturate at 255.
struct FreeCell {
  std::uint8_t through = 0;
  std::uint8_t seen = 0;
  bool seenFree() const { return through != 0 && 2 * through >= seen; }
  friend bool operator==(const FreeCell&, const FreeCell&) = default;
};

using FreeBrick = std::array<FreeCell, kFreeBrickCells>;

class FreeSpaceMap {
 public:
  bool empty() const { return bricks_.empty(); }
  std::size_t brickCount() const { return bricks_.size(); }
  std::size_t memoryBytes() const;

  FreeCell cell(const FreeCellIndex& c) const;
  bool seenFree(const VoxelIndex& v) const { return cell(freeCellOf(v)).seenFree(); }

  // The brick holding cells [8 b, 8 b + 7] per axis, allocated when missing. Not thread-safe.
  FreeBrick& brick(const BlockIndex& brick_index);
  const FreeBrick* findBrick(const BlockIndex& brick_index) const;
  // Brick indices in ascending (z, y, x) order, for files that must not depend on hash order.
  std::vector<BlockIndex> sortedBrickIndices() const;

  static int offsetInBrick(const FreeCellIndex& c) {
    constexpr int mask = kFreeBrickSide - 1;
    return (c.x & mask) + kFreeBrickSide * ((c.y & mask) + kFreeBrickSide * (c.z & mask));
  }
  static BlockIndex brickOf(const FreeCellIndex& c) {
    return {c.x >> kFreeBrickShift, c.y >> kFreeBrickShift, c.z >> kFreeBrickShift};
  }

  friend bool operator==(const FreeSpaceMap& a, const FreeSpaceMap& b);

 private:
  std::unordered_map<std::uint64_t, std::unique_ptr<FreeBrick>> bricks_;
};

// Marks the cells one frame saw through. `corner_states(first, step, count, states)` fills
// states[k] for the cell corner first + k step (volume frame; a row of corners along x): 0 when
// the sensor measured nothing there, 1 when the corner lies less than a truncation in front of
// the measurement (or behind it), 2 when it lies further in front. Only cells inside [box_min,
// box_max] (volume frame) are visited. Parallel over corner layers; the map is updated serially,
// so the result does not depend on the thread count.
template <class CornerStates>
void markFreeCells(FreeSpaceMap& map, float voxel_size, const Eigen::Vector3f& box_min,
                   const Eigen::Vector3f& box_max, CornerStates&& corner_states);

}  // namespace sw

#include "core/tsd/FreeSpaceImpl.h"
