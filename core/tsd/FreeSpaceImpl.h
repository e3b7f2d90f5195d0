#pragma once
// The template part of FreeSpace.h.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace sw {

template <class CornerState>
void markFreeCells(FreeSpaceMap& map, float voxel_size, const Eigen::Vector3f& box_min,
                   const Eigen::Vector3f& box_max, CornerState&& corner_state) {
  // Cell c spans voxel centres 4c .. 4c+3, that is [4c - 0.5, 4c + 3.5] voxels; its corners sit
  // on the lattice (4k - 0.5) voxels.
  const float cell_m = voxel_size * kFreeCellVoxels;
  auto cellOf = [&](float p_m) {
    return floorToInt((p_m / voxel_size + 0.5f) / static_cast<float>(kFreeCellVoxels));
  };
  const Eigen::Vector3i lo(cellOf(box_min.x()), cellOf(box_min.y()), cellOf(box_min.z()));
  const Eigen::Vector3i hi(cellOf(box_max.x()), cellOf(box_max.y()), cellOf(box_max.z()));
  if ((hi.array() < lo.array()).any()) return;
  const Eigen::Vector3i n = hi - lo + Eigen::Vector3i::Ones();  // cells per axis
  const Eigen::Vector3i nc = n + Eigen::Vector3i::Ones();       // corners per axis
  const std::size_t corners = static_cast<std::size_t>(nc.x()) * static_cast<std::size_t>(nc.y()) *
                              static_cast<std::size_t>(nc.z());
  std::vector<std::uint8_t> state(corners);
  auto cornerIndex = [&](int x, int y, int z) {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(nc.y()) +
            static_cast<std::size_t>(y)) *
               static_cast<std::size_t>(nc.x()) +
           static_cast<std::size_t>(x);
  };
  const Eigen::Vector3f c0 =
      (lo.cast<float>() * static_cast<float>(kFreeCellVoxels) - Eigen::Vector3f::Constant(0.5f)) *
      voxel_size;
  tbb::parallel_for(tbb::blocked_range<int>(0, nc.z()), [&](const tbb::blocked_range<int>& r) {
    for (int z = r.begin(); z != r.end(); ++z)
      for (int y = 0; y < nc.y(); ++y)
        for (int x = 0; x < nc.x(); ++x) {
          const Eigen::Vector3f p =
              c0 +
              Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)) *
                  cell_m;
          state[cornerIndex(x, y, z)] = corner_state(p);
        }
  });

  auto saturatingIncrement = [](std::uint8_t& v) {
    if (v != 255) ++v;
  };
  for (int z = 0; z < n.z(); ++z)
    for (int y = 0; y < n.y(); ++y)
      for (int x = 0; x < n.x(); ++x) {
        int seen = 1, through = 1;
        for (int k = 0; k < 8 && seen != 0; ++k) {
          const std::uint8_t s = state[cornerIndex(x + (k & 1), y + ((k >> 1) & 1), z + (k >> 2))];
          seen &= s != 0;
          through &= s == 2;
        }
        if (seen == 0) continue;
        const FreeCellIndex c{lo.x() + x, lo.y() + y, lo.z() + z};
        FreeCell& cell = map.brick(
            FreeSpaceMap::brickOf(c))[static_cast<std::size_t>(FreeSpaceMap::offsetInBrick(c))];
        saturatingIncrement(cell.seen);
        if (through != 0) saturatingIncrement(cell.through);
      }
}

}  // namespace sw
