#include "core/tsd/SliceDifference.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sw {
namespace {

// Offset of `b`'s first pixel from `a`'s in whole voxels, or throws when it is not whole.
long wholeVoxels(double from, double to, double pixel_m, const char* axis) {
  const double q = (to - from) / pixel_m;
  const double r = std::round(q);
  if (!(std::abs(q - r) < 1e-3))
    throw std::invalid_argument(std::string("slice difference: the slices' ") + axis +
                                " origins are " + std::to_string(q) +
                                " voxels apart, not on one lattice");
  return std::lround(r);
}

void checkSlice(const SliceImage& s, const char* role) {
  const std::size_t n = static_cast<std::size_t>(std::max(s.width, 0)) *
                        static_cast<std::size_t>(std::max(s.height, 0));
  if (s.width < 0 || s.height < 0 || s.tsd.size() != n || s.weight.size() != n)
    throw std::invalid_argument(std::string("slice difference: the ") + role +
                                " slice's arrays do not match its size");
}

}  // namespace

SliceDifference differenceOfSlices(const SliceImage& reference, double reference_truncation_m,
                                   const SliceImage& current, double current_truncation_m) {
  if (!(reference_truncation_m > 0) || !(current_truncation_m > 0))
    throw std::invalid_argument("slice difference: truncations must be positive");
  checkSlice(reference, "reference");
  checkSlice(current, "current");
  SliceDifference d;
  if (reference.empty() && current.empty()) {
    d.z_world = reference.z_world;
    d.pixel_m = reference.pixel_m > 0 ? reference.pixel_m : current.pixel_m;
    return d;
  }
  const SliceImage& any = reference.empty() ? current : reference;
  d.pixel_m = any.pixel_m;
  d.z_world = any.z_world;
  if (!reference.empty() && !current.empty()) {
    if (std::abs(reference.pixel_m - current.pixel_m) > 1e-9 * reference.pixel_m)
      throw std::invalid_argument("slice difference: voxel sizes differ (reference " +
                                  std::to_string(reference.pixel_m) + " m, current " +
                                  std::to_string(current.pixel_m) + " m)");
    if (std::abs(reference.z_world - current.z_world) > 0.01 * d.pixel_m)
      throw std::invalid_argument("slice difference: the slices are of different layers (z " +
                                  std::to_string(reference.z_world) + " and " +
                                  std::to_string(current.z_world) + " m)");
  }

  // The union of both crops, in whole voxels from the reference's (or the only) first pixel.
  long c0 = 0, r0 = 0, c1 = any.width, r1 = any.height;  // [c0, c1) x [r0, r1)
  long cur_dc = 0, cur_dr = 0;                           // the current's first pixel in that frame
  if (!reference.empty() && !current.empty()) {
    cur_dc = wholeVoxels(reference.x0, current.x0, d.pixel_m, "x");
    cur_dr = wholeVoxels(reference.y0, current.y0, d.pixel_m, "y");
    c0 = std::min(0L, cur_dc);
    r0 = std::min(0L, cur_dr);
    c1 = std::max(static_cast<long>(reference.width), cur_dc + current.width);
    r1 = std::max(static_cast<long>(reference.height), cur_dr + current.height);
  }
  if (c1 - c0 > kMaxSliceSidePx || r1 - r0 > kMaxSliceSidePx)
    throw std::invalid_argument("slice difference: the union of the two slices is larger than " +
                                std::to_string(kMaxSliceSidePx) + " voxels per side");
  d.width = static_cast<int>(c1 - c0);
  d.height = static_cast<int>(r1 - r0);
  d.x0 = any.x0 + d.pixel_m * static_cast<double>(c0);
  d.y0 = any.y0 + d.pixel_m * static_cast<double>(r0);
  d.difference_m.assign(static_cast<std::size_t>(d.width) * static_cast<std::size_t>(d.height),
                        std::numeric_limits<float>::quiet_NaN());
  if (reference.empty() || current.empty()) return d;

  // The overlap of the two crops, in reference pixels.
  const long oc0 = std::max(0L, cur_dc),
             oc1 = std::min<long>(reference.width, cur_dc + current.width);
  const long or0 = std::max(0L, cur_dr),
             or1 = std::min<long>(reference.height, cur_dr + current.height);
  const auto t_ref = static_cast<float>(reference_truncation_m);
  const auto t_cur = static_cast<float>(current_truncation_m);
  for (long row = or0; row < or1; ++row)
    for (long col = oc0; col < oc1; ++col) {
      const std::size_t ir = reference.index(static_cast<int>(col), static_cast<int>(row));
      const std::size_t ic =
          current.index(static_cast<int>(col - cur_dc), static_cast<int>(row - cur_dr));
      if (reference.weight[ir] == 0 || current.weight[ic] == 0) continue;
      d.difference_m[d.index(static_cast<int>(col - c0), static_cast<int>(row - r0))] =
          current.tsd[ic] * t_cur - reference.tsd[ir] * t_ref;
      ++d.compared;
    }
  return d;
}

}  // namespace sw
