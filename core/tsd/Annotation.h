#pragma once
// Internal to core (not a public API): the annotation style of every picture ShaftWatch draws with
// OpenCV (the slices, the developed view, the cross-sections): paper and ink, fonts in
// proportion to one unit, text placed by its top-left corner, a survey-plan scale bar and a north
// arrow, so that every picture of a report reads the same.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

namespace sw::draw {

const cv::Scalar kPaper(255, 255, 255);  // BGR
const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kInkLight(110, 110, 110);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// Sizes of the annotation in proportion to one unit, so that large images keep legible text.
struct Style {
  double u = 1;
  int px(double v) const;
  double font(double v) const { return v * u; }
  int thin() const { return px(1); }
};

cv::Size textSize(const std::string& s, double scale, int thickness, int* baseline = nullptr);
// Text with its top-left corner at `top_left` (cv::putText takes the baseline's left end).
void text(cv::Mat& img, const std::string& s, cv::Point top_left, double scale, int thickness,
          const cv::Scalar& colour);
std::string metres(double length_m);  // "1.5 m"

// A map-style bar of `length_px`, half ink and half paper, with its length written above;
// top-left at `top_left`.
void drawScaleBar(cv::Mat& img, int length_px, const std::string& label, cv::Point top_left,
                  const Style& st, double label_scale);
// "N" over an arrow pointing up the image, `height` pixels long, centred on top_centre.x.
void drawNorthArrow(cv::Mat& img, cv::Point top_centre, int height, const Style& st);

}  // namespace sw::draw
