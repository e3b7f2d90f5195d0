// TBB (through core's volume headers) before any Qt header: tbb::detail::d1::event::emit()
// collides with Qt's `emit` macro.
#include "core/change/DevelopedView.h"
#include "core/tsd/Slice.h"
#include "core/tsd/SliceDifference.h"
// Qt after core.
#include <QCoreApplication>
#include <cmath>
#include <exception>
#include <limits>

#include "ui/slice/SliceFrame.h"

namespace sw::ui {
namespace {

QRgb rgb(const std::array<std::uint8_t, 3>& c) {
  return qRgb(c[0], c[1], c[2]);
}

// The geometry and values of a layer; `colour` maps a value (NaN: unobserved) to a pixel.
template <class Colour>
SliceLayer makeLayer(int width, int height, double x0, double y0, double pixel_m,
                     std::vector<float> values_m, Colour colour) {
  SliceLayer l;
  l.width = width;
  l.height = height;
  l.x0 = x0;
  l.y0 = y0;
  l.pixel_m = pixel_m;
  l.values_m = std::move(values_m);
  if (l.empty()) return l;
  l.image = QImage(width, height, QImage::Format_RGB32);
  for (int row = 0; row < height; ++row) {
    auto* line = reinterpret_cast<QRgb*>(l.image.scanLine(height - 1 - row));
    const float* v = l.values_m.data() + static_cast<std::size_t>(row) * width;
    for (int col = 0; col < width; ++col)
      line[col] = colour(v[col]);
  }
  return l;
}

SliceLayer tsdLayer(const SliceImage& s, double truncation_m) {
  std::vector<float> sd(s.tsd.size(), std::numeric_limits<float>::quiet_NaN());
  const auto t = static_cast<float>(truncation_m);
  for (std::size_t i = 0; i < sd.size(); ++i)
    if (s.weight[i] != 0) sd[i] = s.tsd[i] * t;
  const float inv_t = 1.0f / t;
  // The paper's red/blue colours of the tsd, the same function as every slice picture.
  return makeLayer(s.width, s.height, s.x0, s.y0, s.pixel_m, std::move(sd),
                   [inv_t](float v) { return rgb(sliceColorRgb(v * inv_t)); });
}

SliceLayer differenceLayer(const SliceDifference& d) {
  // The developed view's diverging scale with red for material gained: a gain is a negative
  // difference (current - reference), so the scale is read with the sign turned, and red stays
  // "material" as in the red/blue slices beside it.
  return makeLayer(d.width, d.height, d.x0, d.y0, d.pixel_m, d.difference_m,
                   [](float v) { return rgb(displacementColorRgb(-v, kSliceDifferenceRange_m)); });
}

}  // namespace

QRectF SliceLayer::worldRect() const {
  return {x0 - 0.5 * pixel_m, y0 - 0.5 * pixel_m, width * pixel_m, height * pixel_m};
}

float SliceLayer::valueAt(double x_world, double y_world) const {
  if (empty()) return std::numeric_limits<float>::quiet_NaN();
  const double c = std::floor((x_world - x0) / pixel_m + 0.5);
  const double r = std::floor((y_world - y0) / pixel_m + 0.5);
  if (!(c >= 0 && c < width && r >= 0 && r < height))
    return std::numeric_limits<float>::quiet_NaN();
  return values_m[static_cast<std::size_t>(r) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(c)];
}

std::size_t SliceLayer::bytes() const {
  return static_cast<std::size_t>(image.sizeInBytes()) + values_m.size() * sizeof(float);
}

std::size_t SliceFrame::bytes() const {
  return sizeof(SliceFrame) + reference.bytes() + current.bytes() + difference.bytes();
}

std::shared_ptr<const SliceFrame> buildSliceFrame(const TsdVolume* reference,
                                                  const TsdVolume* current, std::int64_t layer,
                                                  double voxel_m) {
  auto frame = std::make_shared<SliceFrame>();
  frame->layer = layer;
  frame->z_world = voxel_m * static_cast<double>(layer);
  frame->has_reference = reference != nullptr;
  frame->has_current = current != nullptr;
  try {
    SliceImage ref, cur;
    if (reference != nullptr) {
      ref = extractSlice(*reference, frame->z_world);
      frame->reference_truncation_m = reference->config().truncation_m;
      frame->reference = tsdLayer(ref, frame->reference_truncation_m);
    }
    if (current != nullptr) {
      cur = extractSlice(*current, frame->z_world);
      frame->current_truncation_m = current->config().truncation_m;
      frame->current = tsdLayer(cur, frame->current_truncation_m);
    }
    if (reference != nullptr && current != nullptr &&
        reference->config().voxel_size_m == current->config().voxel_size_m) {
      frame->difference = differenceLayer(
          differenceOfSlices(ref, frame->reference_truncation_m, cur, frame->current_truncation_m));
      frame->has_difference = true;
    }
  } catch (const std::exception& e) {
    frame->error = QCoreApplication::translate("sw::ui::SliceViewer",
                                               "Cannot extract the slice at z = %1 m: %2")
                       .arg(frame->z_world, 0, 'f', 3)
                       .arg(QString::fromUtf8(e.what()));
  }
  return frame;
}

}  // namespace sw::ui
