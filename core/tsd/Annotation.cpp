#include "core/tsd/Annotation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sw::draw {

int Style::px(double v) const {
  return std::max(1, static_cast<int>(std::lround(v * u)));
}

cv::Size textSize(const std::string& s, double scale, int thickness, int* baseline) {
  int b = 0;
  const cv::Size size = cv::getTextSize(s, kFont, scale, thickness, &b);
  if (baseline != nullptr) *baseline = b;
  return size;
}

void text(cv::Mat& img, const std::string& s, cv::Point top_left, double scale, int thickness,
          const cv::Scalar& colour) {
  const cv::Size size = textSize(s, scale, thickness);
  cv::putText(img, s, top_left + cv::Point(0, size.height), kFont, scale, colour, thickness,
              cv::LINE_AA);
}

std::string metres(double length_m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g m", length_m);
  return buf;
}

void drawScaleBar(cv::Mat& img, int length_px, const std::string& label, cv::Point top_left,
                  const Style& st, double label_scale) {
  const int t = st.thin();
  const cv::Size ls = textSize(label, label_scale, t);
  text(img, label, {top_left.x + (length_px - ls.width) / 2, top_left.y}, label_scale, t, kInk);
  const cv::Rect bar(top_left.x, top_left.y + ls.height + st.px(8), length_px, st.px(7));
  // Two halves, black and white, as on a survey plan.
  img(cv::Rect(bar.x, bar.y, bar.width / 2, bar.height)).setTo(kInk);
  img(cv::Rect(bar.x + bar.width / 2, bar.y, bar.width - bar.width / 2, bar.height)).setTo(kPaper);
  cv::rectangle(img, bar, kInk, t);
}

void drawNorthArrow(cv::Mat& img, cv::Point top_centre, int height, const Style& st) {
  const double scale = st.font(0.6);
  const int thick = st.px(2);
  const cv::Size ns = textSize("N", scale, thick);
  text(img, "N", {top_centre.x - ns.width / 2, top_centre.y}, scale, thick, kInk);
  const int y0 = top_centre.y + ns.height + st.px(6);
  cv::arrowedLine(img, {top_centre.x, y0 + height}, {top_centre.x, y0}, kInk, thick, cv::LINE_AA, 0,
                  0.35);
}

}  // namespace sw::draw
