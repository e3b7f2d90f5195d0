#pragma once
// One voxel layer as the slice viewer draws it: the reference and current red/blue slices and
// their difference, each as a picture with the values under it. Built on a worker thread
// (SliceLoader), shown and read on the GUI thread; immutable once built.

#include <QImage>
#include <QRectF>
#include <QString>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

// Only declared: core's volume headers bring TBB, whose tbb::detail::d1::event::emit() collides
// with Qt's `emit` macro in code that includes Qt first.
namespace sw {
class TsdVolume;
}  // namespace sw

namespace sw::ui {

// Range of the difference colours (metres): the end of the diverging scale, clipped beyond.
inline constexpr double kSliceDifferenceRange_m = 0.05;

// One picture on the world's xy plane. Data pixel (col, row) is the voxel centred at world
// (x0 + col * pixel_m, y0 + row * pixel_m), rows towards north; the image is drawn north up, so
// image row 0 is data row height - 1.
struct SliceLayer {
  QImage image;  // Format_RGB32, width x height; null when the volume has no block here
  int width = 0, height = 0;
  double x0 = 0, y0 = 0, pixel_m = 0;  // world metres
  // Row-major like SliceImage; NaN where unobserved. Signed distance (tsd * truncation) for the
  // two slices, current - reference for the difference (metres).
  std::vector<float> values_m;

  bool empty() const { return width == 0 || height == 0; }
  // The world rectangle the pixels cover (x right, y up: top() is the south edge).
  QRectF worldRect() const;
  // The value of the voxel holding world (x, y); NaN outside the picture or where unobserved.
  float valueAt(double x_world, double y_world) const;
  std::size_t bytes() const;
};

struct SliceFrame {
  std::int64_t layer = 0;  // world lattice index: z_world = layer * voxel size
  double z_world = 0;
  SliceLayer reference, current, difference;
  bool has_reference = false, has_current = false;  // the volume exists (may be empty here)
  bool has_difference = false;                      // both volumes exist on one lattice
  double reference_truncation_m = 0, current_truncation_m = 0;
  QString error;  // a readable message when extraction failed (the pictures are then empty)

  std::size_t bytes() const;
};

// Extracts and colours the layer nearest to world z = layer * voxel_m from either volume (each
// may be null). Never throws: a failure is reported in `error`. Thread-safe for const volumes.
std::shared_ptr<const SliceFrame> buildSliceFrame(const TsdVolume* reference,
                                                  const TsdVolume* current, std::int64_t layer,
                                                  double voxel_m);

}  // namespace sw::ui
