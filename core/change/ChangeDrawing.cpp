// What the change pictures draw beyond the shared annotation style (ChangeDrawing.h).
#include "core/change/ChangeDrawing.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "core/util/FileIO.h"

namespace sw::draw {

void haloText(cv::Mat& img, const std::string& s, cv::Point top_left, double scale, int thickness,
              const cv::Scalar& colour) {
  const cv::Size size = textSize(s, scale, thickness);
  const cv::Point base = top_left + cv::Point(0, size.height);
  cv::putText(img, s, base, kFont, scale, kPaper, thickness + 2 * std::max(1, thickness),
              cv::LINE_AA);
  cv::putText(img, s, base, kFont, scale, colour, thickness, cv::LINE_AA);
}

std::string format(const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

int scaleBarHeight(const Style& st, double label_scale) {
  return textSize("0", label_scale, st.thin()).height + st.px(8) + st.px(7);
}

int northArrowWidth(const Style& st) {
  return textSize("N", st.font(0.6), st.px(2)).width;
}

int swatchWidth(const std::string& label, const Style& st, double label_scale) {
  return st.px(14) + st.px(9) + textSize(label, label_scale, st.thin()).width;
}

int drawSwatch(cv::Mat& img, cv::Point top_left, const cv::Scalar& fill, const std::string& label,
               const Style& st, double label_scale) {
  const int t = st.thin();
  const int side = st.px(14);
  const cv::Rect swatch(top_left, cv::Size(side, side));
  img(swatch).setTo(fill);
  cv::rectangle(img, swatch, kInk, t);
  const int th = textSize(label, label_scale, t).height;
  text(img, label, {swatch.x + side + st.px(9), swatch.y + (side - th) / 2}, label_scale, t, kInk);
  return swatchWidth(label, st, label_scale);
}

int drawLineSample(cv::Mat& img, cv::Point top_left, const cv::Scalar& colour, int thickness,
                   const std::string& label, const Style& st, double label_scale) {
  const int t = st.thin();
  const int side = st.px(14);
  const int y = top_left.y + side / 2;
  cv::line(img, {top_left.x, y}, {top_left.x + side, y}, colour, thickness, cv::LINE_AA);
  const int th = textSize(label, label_scale, t).height;
  text(img, label, {top_left.x + side + st.px(9), top_left.y + (side - th) / 2}, label_scale, t,
       kInk);
  return swatchWidth(label, st, label_scale);
}

std::vector<std::uint8_t> encodePng(const cv::Mat& image, const char* what) {
  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", image, png, {cv::IMWRITE_PNG_COMPRESSION, 6}))
    throw std::runtime_error(std::string("PNG encoding of the ") + what + " failed");
  return png;
}

void writeBytesAtomically(const std::filesystem::path& path,
                          const std::vector<std::uint8_t>& bytes) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  });
}

}  // namespace sw::draw
