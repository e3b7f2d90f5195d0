// The red/blue rendering of a slice (paper section VI) with its annotations, drawn with OpenCV so
// that headless commands need no display (TOOLCHAIN.md item 6).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "core/tsd/Annotation.h"
#include "core/tsd/Slice.h"
#include "core/util/FileIO.h"

namespace sw {
namespace {

// Beyond this the PNG would be hundreds of megabytes; the scale-up stops here.
constexpr int kMaxImageSidePx = 16384;

using Rgb = std::array<std::uint8_t, 3>;

// Colour ends of each side: brightest at the surface, darker (never black) at |tsd| = 1, so
// that observed free space stays clearly blue and rock clearly red next to the grey of
// unobserved voxels.
constexpr std::array<float, 3> kRockNear = {255, 72, 52}, kRockFar = {112, 14, 12};
constexpr std::array<float, 3> kFreeNear = {52, 118, 255}, kFreeFar = {14, 32, 112};

using draw::kInk;
using draw::kInkLight;
using draw::kPaper;
using draw::metres;
using draw::Style;
using draw::text;
using draw::textSize;

cv::Vec3b bgr(const Rgb& c) {
  return {c[2], c[1], c[0]};
}

std::string twoDecimals(double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", value);
  return buf;
}

void validate(const SliceImage& slice, const SliceRenderOptions& options) {
  if (slice.empty())
    throw std::invalid_argument("cannot draw an empty slice (the volume has no block there)");
  const std::size_t n =
      static_cast<std::size_t>(slice.width) * static_cast<std::size_t>(slice.height);
  if (slice.width < 0 || slice.height < 0 || slice.width > kMaxSliceSidePx ||
      slice.height > kMaxSliceSidePx || slice.tsd.size() != n || slice.weight.size() != n)
    throw std::invalid_argument("slice of " + std::to_string(slice.width) + " x " +
                                std::to_string(slice.height) +
                                " pixels has inconsistent tsd/weight arrays");
  if (!(slice.pixel_m > 0) || !std::isfinite(slice.pixel_m))
    throw std::invalid_argument("slice pixel size must be positive");
  if (options.min_size_px < 1 || options.min_size_px > kMaxImageSidePx)
    throw std::invalid_argument("minimum image size must be between 1 and " +
                                std::to_string(kMaxImageSidePx) + " pixels, got " +
                                std::to_string(options.min_size_px));
}

// The data alone, north up, each voxel a scale x scale square.
cv::Mat renderData(const SliceImage& slice, int scale) {
  cv::Mat img(slice.height * scale, slice.width * scale, CV_8UC3);
  for (int row = 0; row < slice.height; ++row) {
    cv::Vec3b* line = img.ptr<cv::Vec3b>((slice.height - 1 - row) * scale);
    for (int col = 0; col < slice.width; ++col) {
      const std::size_t i = slice.index(col, row);
      const cv::Vec3b c = bgr(slice.weight[i] == 0 ? kUnobservedRgb : sliceColorRgb(slice.tsd[i]));
      std::fill(line + col * scale, line + (col + 1) * scale, c);
    }
    for (int r = 1; r < scale; ++r)
      img.row((slice.height - 1 - row) * scale)
          .copyTo(img.row((slice.height - 1 - row) * scale + r));
  }
  return img;
}

// The colour legend: a gradient from tsd -1 to +1 with three labels under it, then a grey
// swatch for unobserved voxels. Sizes in image pixels.
struct Legend {
  std::string left = "-1 (rock)", centre = "0 (surface)", right = "+1 (free)";
  std::string unobserved = "unobserved";
  int gradient_w = 0, gradient_h = 0, swatch = 0, gap = 0, unobserved_w = 0;
  int width() const { return gradient_w + gap + swatch + gap / 3 + unobserved_w; }
};

Legend layoutLegend(const Style& st, double label_scale) {
  Legend l;
  const int t = st.thin();
  const int wl = textSize(l.left, label_scale, t).width;
  const int wc = textSize(l.centre, label_scale, t).width;
  const int wr = textSize(l.right, label_scale, t).width;
  // Labels sit under their ticks: the centre one must clear the two end ones.
  l.gradient_w = std::max(st.px(260), 2 * (std::max(wl, wr) + wc / 2 + st.px(22)));
  l.gradient_h = st.px(14);
  l.swatch = st.px(14);
  l.gap = st.px(28);
  l.unobserved_w = textSize(l.unobserved, label_scale, t).width;
  return l;
}

void drawLegend(cv::Mat& img, const Legend& l, cv::Point top_left, const Style& st,
                double label_scale) {
  const int t = st.thin();
  const cv::Rect bar(top_left, cv::Size(l.gradient_w, l.gradient_h));
  for (int x = 0; x < bar.width; ++x) {
    const float tsd = -1.0f + 2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(bar.width);
    const cv::Vec3b c = bgr(sliceColorRgb(tsd));
    cv::line(img, {bar.x + x, bar.y}, {bar.x + x, bar.y + bar.height - 1}, cv::Scalar(c), 1);
  }
  cv::rectangle(img, bar, kInk, t);
  const int tick_y = bar.y + bar.height;
  const int label_y = tick_y + st.px(9);
  for (int i = 0; i < 3; ++i) {
    const int x = bar.x + (bar.width - 1) * i / 2;
    cv::line(img, {x, tick_y}, {x, tick_y + st.px(4)}, kInk, t);
  }
  text(img, l.left, {bar.x, label_y}, label_scale, t, kInk);
  const int wc = textSize(l.centre, label_scale, t).width;
  text(img, l.centre, {bar.x + bar.width / 2 - wc / 2, label_y}, label_scale, t, kInk);
  const int wr = textSize(l.right, label_scale, t).width;
  text(img, l.right, {bar.x + bar.width - wr, label_y}, label_scale, t, kInk);

  const cv::Rect swatch(bar.x + bar.width + l.gap, bar.y, l.swatch, l.swatch);
  img(swatch).setTo(cv::Scalar(bgr(kUnobservedRgb)));
  cv::rectangle(img, swatch, kInk, t);
  const int th = textSize(l.unobserved, label_scale, t).height;
  text(img, l.unobserved, {swatch.x + swatch.width + l.gap / 3, swatch.y + (l.swatch - th) / 2},
       label_scale, t, kInk);
}

using draw::drawNorthArrow;
using draw::drawScaleBar;

cv::Mat annotate(const cv::Mat& data, const SliceImage& slice, int scale, cv::Rect* data_rect) {
  Style st;
  st.u = std::clamp(std::min(data.cols, data.rows) / 640.0, 1.0, 4.0);
  const int pad = st.px(18);
  const double title_scale = st.font(0.85), small = st.font(0.48);
  const int t = st.thin();

  // Title band: depth, then the facts a reader needs to trust the picture.
  double depth = -slice.z_world;
  if (std::abs(depth) < 0.005) depth = 0;  // no "-0.00"
  const std::string title = "depth " + twoDecimals(depth) + " m";
  char sub[160];
  std::snprintf(sub, sizeof sub, "z = %.3f m   voxel %.3f m   %d x %d voxels   %.1f%% observed",
                slice.z_world, slice.pixel_m, slice.width, slice.height,
                100.0 * slice.observedFraction());
  const cv::Size title_size = textSize(title, title_scale, st.px(2));
  const cv::Size sub_size = textSize(sub, small, t);
  const int arrow_h = st.px(30);
  const int top_h = pad +
                    std::max(title_size.height + st.px(12) + sub_size.height,
                             textSize("N", st.font(0.6), st.px(2)).height + st.px(6) + arrow_h) +
                    pad;

  // Legend band under the data: scale bar on the left, colour legend on the right.
  const Legend legend = layoutLegend(st, small);
  const double width_m = slice.width * slice.pixel_m;
  const double bar_m = scaleBarLengthM(width_m);
  const std::string bar_label = metres(bar_m);
  const int bar_px = static_cast<int>(std::lround(bar_m / slice.pixel_m * scale));
  const int bar_w = std::max(bar_px, textSize(bar_label, small, t).width);
  const int bottom_h =
      pad + legend.gradient_h + st.px(9) + textSize("(", small, t).height + st.px(8) + pad;
  const int bottom_needed = pad + bar_w + st.px(40) + legend.width() + pad;
  const int title_needed = pad + std::max(title_size.width, sub_size.width) + st.px(60) + pad;

  const int width = std::max({data.cols + 2 * pad, bottom_needed, title_needed});
  const int height = top_h + data.rows + bottom_h;
  cv::Mat img(height, width, CV_8UC3, kPaper);
  const cv::Rect rect((width - data.cols) / 2, top_h, data.cols, data.rows);
  data.copyTo(img(rect));
  cv::rectangle(img, rect - cv::Point(1, 1) + cv::Size(2, 2), kInkLight, 1);
  *data_rect = rect;

  text(img, title, {pad, pad}, title_scale, st.px(2), kInk);
  text(img, sub, {pad, pad + title_size.height + st.px(12)}, small, t, kInkLight);
  drawNorthArrow(img, {width - pad - st.px(14), pad}, arrow_h, st);

  const int band_y = top_h + data.rows + pad;
  // The bar starts at the data's west edge so that it reads against the picture above it,
  // unless a narrow picture would push it into the legend.
  const int legend_x = width - pad - legend.width();
  const int bar_x = std::max(pad, std::min(rect.x, legend_x - st.px(40) - bar_w));
  drawScaleBar(img, bar_px, bar_label, {bar_x, band_y - st.px(4)}, st, small);
  drawLegend(img, legend, {legend_x, band_y}, st, small);
  return img;
}

}  // namespace

// Consecutive candidates are at most 1.5 apart, less than the 5/3 span of the interval, so one
// always fits; the plainer numbers are tried first.
double scaleBarLengthM(double width_m) {
  if (!(width_m > 0) || !std::isfinite(width_m))
    throw std::invalid_argument("scale bar for a width of " + std::to_string(width_m) + " m");
  const double lo = width_m / 5, hi = width_m / 3;
  for (const double mantissa : {1.0, 2.0, 5.0, 2.5, 1.5, 3.0, 4.0, 6.0, 8.0}) {
    // The largest mantissa * 10^n not above hi; rounding slack so that 1/3 of 3 m gives 1 m.
    const double decade = std::pow(10.0, std::floor(std::log10(hi / mantissa) + 1e-9));
    const double length = mantissa * decade;
    if (length >= lo * (1 - 1e-9) && length <= hi * (1 + 1e-9)) return length;
  }
  return hi;
}

Rgb sliceColorRgb(float tsd) {
  if (std::isnan(tsd)) return kUnobservedRgb;
  const float a = std::clamp(std::abs(tsd), 0.0f, 1.0f);
  // A gentle curve keeps the band near the surface bright and the far field evenly dark.
  const float f = std::sqrt(a);
  const auto& near = tsd < 0 ? kRockNear : kFreeNear;
  const auto& far = tsd < 0 ? kRockFar : kFreeFar;
  Rgb c;
  for (int i = 0; i < 3; ++i)
    c[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(
        std::lround(near[static_cast<std::size_t>(i)] +
                    f * (far[static_cast<std::size_t>(i)] - near[static_cast<std::size_t>(i)])));
  return c;
}

std::vector<std::uint8_t> encodeSlicePng(const SliceImage& slice, const SliceRenderOptions& options,
                                         SliceRenderLayout* layout) {
  validate(slice, options);
  const int short_side = std::min(slice.width, slice.height);
  const int long_side = std::max(slice.width, slice.height);
  const int wanted = (options.min_size_px + short_side - 1) / short_side;
  const int scale = std::clamp(wanted, 1, std::max(1, kMaxImageSidePx / long_side));
  const cv::Mat data = renderData(slice, scale);

  cv::Mat image = data;
  cv::Rect data_rect(0, 0, data.cols, data.rows);
  if (options.annotate) image = annotate(data, slice, scale, &data_rect);

  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", image, png, {cv::IMWRITE_PNG_COMPRESSION, 6}))
    throw std::runtime_error("PNG encoding of the slice failed");
  if (layout != nullptr)
    *layout = {image.cols,      image.rows,       data_rect.x, data_rect.y,
               data_rect.width, data_rect.height, scale};
  return png;
}

SliceRenderLayout writeSlicePng(const std::filesystem::path& path, const SliceImage& slice,
                                const SliceRenderOptions& options) {
  SliceRenderLayout layout;
  const std::vector<std::uint8_t> png = encodeSlicePng(slice, options, &layout);
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  });
  return layout;
}

}  // namespace sw
