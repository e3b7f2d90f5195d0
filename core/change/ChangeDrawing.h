#pragma once
// Internal to DevelopedView.cpp and CrossSection.cpp (not a public API): what the change pictures
// draw beyond the shared annotation style (core/tsd/Annotation.h): the colours of the two change
// kinds, haloed labels, legend swatches and the PNG output.

#include <array>
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "core/change/Changes.h"
#include "core/tsd/Annotation.h"

namespace sw::draw {

inline cv::Scalar bgr(const std::array<std::uint8_t, 3>& c) {
  return {static_cast<double>(c[2]), static_cast<double>(c[1]), static_cast<double>(c[0])};
}
inline cv::Scalar kindColour(ChangeKind kind) {
  return bgr(kindRgb(kind));
}

// The same on a white halo, for labels drawn over data.
void haloText(cv::Mat& img, const std::string& s, cv::Point top_left, double scale, int thickness,
              const cv::Scalar& colour);

// printf into a std::string.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// Height of drawScaleBar's drawing.
int scaleBarHeight(const Style& st, double label_scale);
int northArrowWidth(const Style& st);

// A swatch with a label to its right; returns the width used.
int drawSwatch(cv::Mat& img, cv::Point top_left, const cv::Scalar& fill, const std::string& label,
               const Style& st, double label_scale);
// A short line sample (for an outline colour) with a label; returns the width used.
int drawLineSample(cv::Mat& img, cv::Point top_left, const cv::Scalar& colour, int thickness,
                   const std::string& label, const Style& st, double label_scale);
int swatchWidth(const std::string& label, const Style& st, double label_scale);

// PNG bytes (throws std::runtime_error when OpenCV cannot encode), and their atomic write.
std::vector<std::uint8_t> encodePng(const cv::Mat& image, const char* what);
void writeBytesAtomically(const std::filesystem::path& path,
                          const std::vector<std::uint8_t>& bytes);

}  // namespace sw::draw
