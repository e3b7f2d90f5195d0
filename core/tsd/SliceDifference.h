#pragma once
// The difference of two horizontal slices of volumes on one voxel lattice (same voxel size, so
// the same voxel centres in the world: TsdVolume.h), as the slice viewer shows it beside the two
// red/blue slices. Per voxel: the current campaign's signed distance minus the reference's
// (tsd * truncation of each, metres), where both observed the voxel; NaN elsewhere. The sign is
// the one change detection thresholds (ChangeDetection.h): negative where the current has
// material in front of the reference wall (a gain), positive where material went (a loss).
// Inside the truncation bands only: the tsd saturates beyond them, so differences saturate at
// the sum of both truncations.

#include <cstddef>
#include <vector>

#include "core/tsd/Slice.h"

namespace sw {

// Pixel (col, row) is the voxel centred at world (x0 + col * pixel_m, y0 + row * pixel_m), rows
// towards +y (north), as in SliceImage. Covers the union of both slices' crops.
struct SliceDifference {
  int width = 0, height = 0;
  double x0 = 0, y0 = 0;  // world metres, centre of pixel (0, 0)
  double z_world = 0;     // the layer of both slices
  double pixel_m = 0;
  std::vector<float> difference_m;  // width * height, row-major; NaN unless both observed
  std::size_t compared = 0;         // pixels that both observed

  bool empty() const { return width == 0 || height == 0; }
  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(col);
  }
};

// Either slice may be empty (no block at that height): the result then covers the other one's
// crop, all NaN. Both empty: an empty result. Throws std::invalid_argument when the slices are
// not of one lattice layer (pixel sizes differ, their heights differ by more than a hundredth of
// a voxel, or their crops are offset by a fraction of a voxel) or a truncation is not positive.
SliceDifference differenceOfSlices(const SliceImage& reference, double reference_truncation_m,
                                   const SliceImage& current, double current_truncation_m);

}  // namespace sw
