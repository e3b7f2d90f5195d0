#pragma once
// The template part of FreeSpace.h.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace sw {

template <class CornerStates>
void markFreeCells(FreeSpaceMap& map, float voxel_size, const Eigen::Vector3f& box_min,
                   const Eigen::Vector3f& box_max, CornerStates&& corner_states) {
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
  const auto row_len = static_cast<std::size_t>(nc.x());
  auto rowIndex = [&](int y, int z) {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(nc.y()) +
            static_cast<std::size_t>(y)) *
           row_len;
  };
  std::vector<std::uint8_t> state(rowIndex(0, nc.z()));
  const Eigen::Vector3f c0 =
      (lo.cast<float>() * static_cast<float>(kFreeCellVoxels) - Eigen::Vector3f::Constant(0.5f)) *
      voxel_size;
  const Eigen::Vector3f step(cell_m, 0, 0);
  // Each corner's state, then (in place, row by row) the smaller of it and its +x neighbour's.
  tbb::parallel_for(tbb::blocked_range<int>(0, nc.z()), [&](const tbb::blocked_range<int>& r) {
    for (int z = r.begin(); z != r.end(); ++z)
      for (int y = 0; y < nc.y(); ++y) {
        std::uint8_t* row = &state[rowIndex(y, z)];
        const Eigen::Vector3f first =
            c0 + Eigen::Vector3f(0, static_cast<float>(y), static_cast<float>(z)) * cell_m;
        corner_states(first, step, nc.x(), row);
        for (std::size_t x = 0; x + 1 < row_len; ++x)
          row[x] = std::min(row[x], row[x + 1]);
      }
  });

  // A cell's state is the smallest of its eight corners': 0 unseen, 1 seen, 2 seen through.
  auto saturatingIncrement = [](std::uint8_t& v) {
    if (v != 255) ++v;
  };
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(n.x()));
  for (int z = 0; z < n.z(); ++z)
    for (int y = 0; y < n.y(); ++y) {
      const std::uint8_t* a = &state[rowIndex(y, z)];
      const std::uint8_t* b = &state[rowIndex(y + 1, z)];
      const std::uint8_t* c = &state[rowIndex(y, z + 1)];
      const std::uint8_t* d = &state[rowIndex(y + 1, z + 1)];
      bool any = false;
      for (std::size_t x = 0; x < cells.size(); ++x) {
        cells[x] = std::min(std::min(a[x], b[x]), std::min(c[x], d[x]));
        any |= cells[x] != 0;
      }
      if (!any) continue;
      FreeBrick* brick = nullptr;
      BlockIndex brick_index;
      for (int x = 0; x < n.x(); ++x) {
        const std::uint8_t s = cells[static_cast<std::size_t>(x)];
        if (s == 0) continue;
        const FreeCellIndex ci{lo.x() + x, lo.y() + y, lo.z() + z};
        const BlockIndex bi = FreeSpaceMap::brickOf(ci);
        if (brick == nullptr || !(bi == brick_index)) {
          brick = &map.brick(bi);
          brick_index = bi;
        }
        FreeCell& cell = (*brick)[static_cast<std::size_t>(FreeSpaceMap::offsetInBrick(ci))];
        saturatingIncrement(cell.seen);
        if (s == 2) saturatingIncrement(cell.through);
      }
    }
}

}  // namespace sw
