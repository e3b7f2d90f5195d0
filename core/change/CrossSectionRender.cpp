// The drawing of a change's cross-section (CrossSection.h) with OpenCV, in the style of the slice
// pictures (ChangeDrawing.h): the whole section and a zoomed inset side by side.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/change/ChangeDrawing.h"
#include "core/change/CrossSection.h"

namespace sw {
namespace {

using draw::Style;

// The reference outline is ink, the current one orange: both read on the faded slice colours.
const cv::Scalar kCurrentColour(0, 110, 230);  // BGR
// The slice colours are faded this far towards white so that the outlines stand out.
constexpr double kFade = 0.72;
constexpr double kFillAlpha = 0.5;
constexpr double kBearingStepDeg = 0.1;    // of the fill between the outlines
constexpr double kFillInflation_m = 0.06;  // the fill may reach this far beyond the box
constexpr double kJump_m = 0.05;           // between rays 0.1 deg apart, metres
// Shorter strips are slivers where an outline runs along the rays (the edge of a bulge), not a
// changed area.
constexpr std::size_t kMinStripRays = 5;

struct View {
  double x0 = 0, y1 = 0, ppm = 1;  // world x of the left edge, y of the top edge, pixels per metre
  int width = 0, height = 0;
  cv::Point2d toPx(const Eigen::Vector2d& p) const {
    return {(p.x() - x0) * ppm, (y1 - p.y()) * ppm};
  }
};

constexpr int kShift = 4;
cv::Point fixedPoint(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x * (1 << kShift))),
          static_cast<int>(std::lround(p.y * (1 << kShift)))};
}

cv::Vec3b faded(const std::array<std::uint8_t, 3>& rgb) {
  auto f = [](std::uint8_t c) {
    return static_cast<std::uint8_t>(std::lround(c + kFade * (255.0 - c)));
  };
  return {f(rgb[2]), f(rgb[1]), f(rgb[0])};
}

void background(cv::Mat& img, const SliceImage& s, const View& v) {
  for (int r = 0; r < img.rows; ++r) {
    cv::Vec3b* line = img.ptr<cv::Vec3b>(r);
    const double y = v.y1 - (r + 0.5) / v.ppm;
    const auto row = static_cast<int>(std::lround((y - s.y0) / s.pixel_m));
    for (int c = 0; c < img.cols; ++c) {
      const double x = v.x0 + (c + 0.5) / v.ppm;
      const auto col = static_cast<int>(std::lround((x - s.x0) / s.pixel_m));
      const bool inside = !s.empty() && col >= 0 && col < s.width && row >= 0 && row < s.height;
      line[c] = faded(inside && s.observed(col, row) ? sliceColorRgb(s.tsd[s.index(col, row)])
                                                     : kUnobservedRgb);
    }
  }
}

void drawOutline(cv::Mat& img, const std::vector<Segment2>& segs, const View& v,
                 const cv::Scalar& colour, int thickness) {
  for (const Segment2& s : segs)
    cv::line(img, fixedPoint(v.toPx(s.a)), fixedPoint(v.toPx(s.b)), colour, thickness, cv::LINE_AA,
             kShift);
}

void dashedPolygon(cv::Mat& img, const std::vector<cv::Point2d>& poly, const cv::Scalar& colour,
                   int thickness, double dash, double gap) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const cv::Point2d a = poly[i], b = poly[(i + 1) % poly.size()];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    for (double s = 0; s < len; s += dash + gap) {
      const double e = std::min(len, s + dash);
      cv::line(img, fixedPoint(a + (b - a) * (s / len)), fixedPoint(a + (b - a) * (e / len)),
               colour, thickness, cv::LINE_AA, kShift);
    }
  }
}

// Polygons (world) between the two outlines, ray by ray from the axis over the bearings of the
// box section: the material gained or lost, as the wall seen from the axis.
std::vector<std::vector<Eigen::Vector2d>> betweenOutlines(const CrossSectionData& d,
                                                          const std::vector<Eigen::Vector2d>& box) {
  std::vector<std::vector<Eigen::Vector2d>> out;
  if (box.empty()) return out;
  const auto bearing = [&](const Eigen::Vector2d& p) {
    return std::atan2(p.x() - d.centre.x(), p.y() - d.centre.y()) * 180 / std::numbers::pi;
  };
  const double b0 = bearing(box.front());
  double lo = 0, hi = 0;
  for (const Eigen::Vector2d& p : box) {
    double db = bearing(p) - b0;
    db -= 360 * std::round(db / 360);
    lo = std::min(lo, db);
    hi = std::max(hi, db);
  }
  constexpr double pad_deg = 2;  // the inflated box clips the fill afterwards
  std::vector<Eigen::Vector2d> ref_pts, cur_pts;
  std::vector<double> ref_r, cur_r;
  auto flush = [&] {
    if (ref_pts.size() >= kMinStripRays) {
      std::vector<Eigen::Vector2d> poly = ref_pts;
      poly.insert(poly.end(), cur_pts.rbegin(), cur_pts.rend());
      out.push_back(std::move(poly));
    }
    ref_pts.clear();
    cur_pts.clear();
    ref_r.clear();
    cur_r.clear();
  };
  for (double db = lo - pad_deg; db <= hi + pad_deg; db += kBearingStepDeg) {
    const double b = b0 + db;
    const auto r_ref = outlineDistance(d.reference, d.centre, b);
    const auto r_cur = outlineDistance(d.current, d.centre, b);
    if (!r_ref || !r_cur) {
      flush();
      continue;
    }
    // A jump between neighbouring rays means another surface took over (an edge, a gap in an
    // outline): the strip ends there instead of drawing a spike.
    if (!ref_r.empty() &&
        (std::abs(*r_ref - ref_r.back()) > kJump_m || std::abs(*r_cur - cur_r.back()) > kJump_m))
      flush();
    ref_r.push_back(*r_ref);
    cur_r.push_back(*r_cur);
    const Eigen::Vector2d dir(std::sin(b * std::numbers::pi / 180),
                              std::cos(b * std::numbers::pi / 180));
    ref_pts.emplace_back(d.centre + *r_ref * dir);
    cur_pts.emplace_back(d.centre + *r_cur * dir);
  }
  flush();
  return out;
}

cv::Mat renderPanel(const CrossSectionData& d, const DetectedChange& change,
                    const std::vector<Eigen::Vector2d>& box, const View& v, const Style& st) {
  cv::Mat img(v.height, v.width, CV_8UC3);
  background(img, d.reference_slice.empty() ? d.current_slice : d.reference_slice, v);
  const cv::Scalar kind = draw::kindColour(change.kind);

  // The changed part: between the outlines, within the (slightly inflated) box section.
  std::vector<cv::Point> box_px;
  for (const Eigen::Vector2d& p : box)
    box_px.push_back(fixedPoint(v.toPx(p)));
  if (!box_px.empty()) {
    cv::Mat between(img.size(), CV_8U, cv::Scalar(0)), inside(img.size(), CV_8U, cv::Scalar(0));
    for (const auto& poly : betweenOutlines(d, box)) {
      std::vector<cv::Point> px;
      for (const Eigen::Vector2d& p : poly)
        px.push_back(fixedPoint(v.toPx(p)));
      const std::vector<std::vector<cv::Point>> polys = {px};
      cv::fillPoly(between, polys, cv::Scalar(255), cv::LINE_8, kShift);
      // The rim too, so that neighbouring strips leave no hairline between them.
      cv::polylines(between, polys, true, cv::Scalar(255), 2, cv::LINE_8, kShift);
    }
    cv::fillPoly(inside, std::vector<std::vector<cv::Point>>{box_px}, cv::Scalar(255), cv::LINE_8,
                 kShift);
    const int grow = static_cast<int>(std::ceil(kFillInflation_m * v.ppm));
    if (grow > 0)
      cv::dilate(inside, inside,
                 cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * grow + 1, 2 * grow + 1}));
    cv::Mat mask;
    cv::bitwise_and(between, inside, mask);
    cv::Mat tinted(img.size(), img.type(), kind);
    cv::Mat blended;
    cv::addWeighted(img, 1 - kFillAlpha, tinted, kFillAlpha, 0, blended);
    blended.copyTo(img, mask);
    std::vector<cv::Point2d> dashed;
    for (const Eigen::Vector2d& p : box)
      dashed.push_back(v.toPx(p));
    dashedPolygon(img, dashed, kind, st.px(2), st.px(8), st.px(5));
  }
  // The current under the reference, wider: where the walls agree both stay visible.
  drawOutline(img, d.current, v, kCurrentColour, st.px(3));
  drawOutline(img, d.reference, v, draw::kInk, st.px(1.5));
  // The shaft axis.
  const cv::Point2d c = v.toPx(d.centre);
  const double arm = st.px(7);
  cv::line(img, fixedPoint(c - cv::Point2d(arm, 0)), fixedPoint(c + cv::Point2d(arm, 0)),
           draw::kInkLight, st.thin(), cv::LINE_AA, kShift);
  cv::line(img, fixedPoint(c - cv::Point2d(0, arm)), fixedPoint(c + cv::Point2d(0, arm)),
           draw::kInkLight, st.thin(), cv::LINE_AA, kShift);
  return img;
}

CrossSectionPanel panelLayout(const View& v, cv::Point at) {
  return {at.x, at.y, v.width, v.height, v.x0, v.y1, v.ppm};
}

void drawPanelScaleBar(cv::Mat& img, const View& v, cv::Point at, const Style& st, double small) {
  const double bar_m = scaleBarLengthM(v.width / v.ppm);
  draw::drawScaleBar(img, static_cast<int>(std::lround(bar_m * v.ppm)), draw::metres(bar_m), at, st,
                     small);
}

}  // namespace

void CrossSectionConfig::validate() const {
  auto bad = [](const std::string& what) { throw std::invalid_argument("cross-section: " + what); };
  if (!(margin_m >= 0) || !std::isfinite(margin_m))
    bad("margin_m must be >= 0, got " + std::to_string(margin_m));
  if (!(inset_half_m >= 0) || !std::isfinite(inset_half_m))
    bad("inset_half_m must be >= 0, got " + std::to_string(inset_half_m));
  if (panel_px < 100 || panel_px > 8000)
    bad("panel_px must be 100 .. 8000, got " + std::to_string(panel_px));
  if (inset_px < 100 || inset_px > 8000)
    bad("inset_px must be 100 .. 8000, got " + std::to_string(inset_px));
}

std::vector<std::uint8_t> encodeCrossSectionPng(const CrossSectionData& d,
                                                const DetectedChange& change,
                                                const CrossSectionConfig& config,
                                                CrossSectionLayout* layout) {
  config.validate();
  if (!change.box.center.allFinite() || !change.box.extent.allFinite() ||
      !change.box.axes.allFinite())
    throw std::invalid_argument("cross-section: change " + std::to_string(change.id) +
                                " has a non-finite box");
  if (d.reference.empty() && d.current.empty())
    throw std::invalid_argument(
        "cross-section: no wall outline at z = " + std::to_string(d.z_world) + " m");
  const std::vector<Eigen::Vector2d> box = boxSection(change.box, d.z_world);

  // The whole section: every outline segment and the box, plus the margin.
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e18), hi = -lo;
  auto grow = [&](const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto* segs : {&d.reference, &d.current})
    for (const Segment2& s : *segs) {
      grow(s.a);
      grow(s.b);
    }
  // The box widens the picture only near the wall: a wrong box must not shrink the shaft.
  const Eigen::Vector2d wall_lo = lo - Eigen::Vector2d::Constant(1.0);
  const Eigen::Vector2d wall_hi = hi + Eigen::Vector2d::Constant(1.0);
  for (const Eigen::Vector2d& p : box)
    grow(p.cwiseMax(wall_lo).cwiseMin(wall_hi));
  lo -= Eigen::Vector2d::Constant(config.margin_m);
  hi += Eigen::Vector2d::Constant(config.margin_m);
  View whole;
  whole.ppm = config.panel_px / std::max(hi.x() - lo.x(), hi.y() - lo.y());
  whole.x0 = lo.x();
  whole.y1 = hi.y();
  // span * (panel / span) can round to just above the panel size: the longer side is the panel.
  auto panelSide = [&](double span_m) {
    return std::clamp(static_cast<int>(std::ceil(span_m * whole.ppm - 1e-6)), 1,
                      static_cast<int>(config.panel_px));
  };
  whole.width = panelSide(hi.x() - lo.x());
  whole.height = panelSide(hi.y() - lo.y());

  // The inset: a square around the box section, when it magnifies enough to be worth it.
  std::optional<View> inset;
  Eigen::Vector2d focus = change.box.center.head<2>();
  double side = 2 * config.inset_half_m;
  if (!box.empty()) {
    Eigen::Vector2d blo = box.front(), bhi = box.front();
    for (const Eigen::Vector2d& p : box) {
      blo = blo.cwiseMin(p);
      bhi = bhi.cwiseMax(p);
    }
    focus = 0.5 * (blo + bhi);
    side = std::max(side, (bhi - blo).maxCoeff() + 0.3);
  }
  if (config.inset_half_m > 0 && config.inset_px / side > 1.5 * whole.ppm) {
    View v;
    v.ppm = config.inset_px / side;
    v.x0 = focus.x() - side / 2;
    v.y1 = focus.y() + side / 2;
    v.width = v.height = config.inset_px;
    inset = v;
  }

  Style st;
  st.u = std::clamp(config.panel_px / 720.0, 1.0, 4.0);
  cv::Mat whole_img = renderPanel(d, change, box, whole, st);
  cv::Mat inset_img;
  if (inset) {
    inset_img = renderPanel(d, change, box, *inset, st);
    const cv::Point2d a = whole.toPx({inset->x0, inset->y1});
    const cv::Point2d b = whole.toPx({inset->x0 + side, inset->y1 - side});
    cv::rectangle(whole_img, fixedPoint(a), fixedPoint(b), draw::kInk, st.thin(), cv::LINE_AA,
                  kShift);
  }

  CrossSectionLayout out;
  if (!config.annotate) {
    const int gap = inset ? st.px(12) : 0;
    const int w = whole.width + (inset ? gap + inset->width : 0);
    const int h = std::max(whole.height, inset ? inset->height : 0);
    cv::Mat img(h, w, CV_8UC3, draw::kPaper);
    whole_img.copyTo(img(cv::Rect(0, 0, whole.width, whole.height)));
    out.whole = panelLayout(whole, {0, 0});
    if (inset) {
      inset_img.copyTo(img(cv::Rect(whole.width + gap, 0, inset->width, inset->height)));
      out.inset = panelLayout(*inset, {whole.width + gap, 0});
    }
    out.image_width = w;
    out.image_height = h;
    if (layout != nullptr) *layout = out;
    return draw::encodePng(img, "cross-section");
  }

  const int pad = st.px(18), t = st.thin();
  const double title_scale = st.font(0.85), small = st.font(0.48);
  const char* kind = toString(change.kind);
  const std::string title = draw::format("change %d: %s at depth %.2f m, bearing %.0f deg",
                                         change.id, kind, change.depth_m, change.bearing_deg);
  const double b = change.bearing_deg;
  const auto r_ref = outlineDistance(d.reference, d.centre, b);
  const auto r_cur = outlineDistance(d.current, d.centre, b);
  std::string apart;
  if (r_ref && r_cur) {
    const double d_cm = 100 * (*r_ref - *r_cur);  // positive: the current wall came in
    apart = draw::format("   current wall %.1f cm %s the reference at %.0f deg", std::abs(d_cm),
                         d_cm >= 0 ? "in front of" : "behind", b);
  }
  const std::string sub =
      draw::format("max %.1f cm, mean %.1f cm   area %.2f m2   score %.2f   slice z = %.3f m%s",
                   100 * change.max_displacement_m, 100 * change.mean_displacement_m,
                   change.area_m2, change.score, d.z_world, apart.c_str());
  const cv::Size title_size = draw::textSize(title, title_scale, st.px(2));
  const cv::Size sub_size = draw::textSize(sub, small, t);
  const int label_h = draw::textSize("0", small, t).height;
  const int arrow_h = st.px(30);
  const int top =
      pad +
      std::max(title_size.height + st.px(12) + sub_size.height, label_h + st.px(6) + arrow_h) + pad;
  const int caption_h = label_h + st.px(8);
  const int panels_y = top + caption_h;
  const int gap = 2 * pad;
  const int panels_w = whole.width + (inset ? gap + inset->width : 0);
  const int panels_h = std::max(whole.height, inset ? inset->height : 0);

  const std::vector<std::string> labels = {config.reference_label, config.current_label,
                                           draw::format("changed part (%s)", kind), "change box"};
  int legend_w = 0;
  for (const std::string& s : labels)
    legend_w += draw::swatchWidth(s, st, small) + st.px(22);
  const int bottom = pad + draw::scaleBarHeight(st, small) + pad + st.px(14) + pad;
  const int width = std::max({pad + panels_w + pad, pad + title_size.width + st.px(60) + pad,
                              pad + sub_size.width + st.px(60) + pad, pad + legend_w + pad});
  const int height = panels_y + panels_h + bottom;
  cv::Mat img(height, width, CV_8UC3, draw::kPaper);

  const cv::Point whole_at(pad, panels_y);
  whole_img.copyTo(img(cv::Rect(whole_at, whole_img.size())));
  cv::rectangle(img, cv::Rect(whole_at - cv::Point(1, 1), whole_img.size() + cv::Size(2, 2)),
                draw::kInkLight, 1);
  draw::text(img, "whole cross-section", {whole_at.x, top}, small, t, draw::kInkLight);
  out.whole = panelLayout(whole, whole_at);
  drawPanelScaleBar(img, whole, {whole_at.x, panels_y + panels_h + pad}, st, small);
  if (inset) {
    const cv::Point inset_at(pad + whole.width + gap, panels_y);
    inset_img.copyTo(img(cv::Rect(inset_at, inset_img.size())));
    cv::rectangle(img, cv::Rect(inset_at - cv::Point(1, 1), inset_img.size() + cv::Size(2, 2)),
                  draw::kInk, 1);
    draw::text(img, draw::format("inset, %.1f x magnified", inset->ppm / whole.ppm),
               {inset_at.x, top}, small, t, draw::kInkLight);
    out.inset = panelLayout(*inset, inset_at);
    drawPanelScaleBar(img, *inset, {inset_at.x, panels_y + panels_h + pad}, st, small);
  }

  draw::text(img, title, {pad, pad}, title_scale, st.px(2), draw::kInk);
  draw::text(img, sub, {pad, pad + title_size.height + st.px(12)}, small, t, draw::kInkLight);
  drawNorthArrow(img, {width - pad - st.px(14), pad}, arrow_h, st);

  // Legend.
  int x = pad;
  const int y = height - pad - st.px(14);
  x += draw::drawLineSample(img, {x, y}, draw::kInk, st.px(2), labels[0], st, small) + st.px(22);
  x +=
      draw::drawLineSample(img, {x, y}, kCurrentColour, st.px(2), labels[1], st, small) + st.px(22);
  cv::Mat swatch(1, 1, CV_8UC3);
  cv::addWeighted(cv::Mat(1, 1, CV_8UC3, draw::kPaper), 1 - kFillAlpha,
                  cv::Mat(1, 1, CV_8UC3, draw::kindColour(change.kind)), kFillAlpha, 0, swatch);
  const cv::Vec3b s = swatch.at<cv::Vec3b>(0, 0);
  x +=
      draw::drawSwatch(img, {x, y}, cv::Scalar(s[0], s[1], s[2]), labels[2], st, small) + st.px(22);
  const int sw = st.px(14);
  dashedPolygon(img,
                {cv::Point2d(x, y), cv::Point2d(x + sw, y), cv::Point2d(x + sw, y + sw),
                 cv::Point2d(x, y + sw)},
                draw::kindColour(change.kind), st.px(2), st.px(5), st.px(3));
  draw::text(img, labels[3], {x + sw + st.px(9), y + (sw - label_h) / 2}, small, t, draw::kInk);

  out.image_width = img.cols;
  out.image_height = img.rows;
  if (layout != nullptr) *layout = out;
  return draw::encodePng(img, "cross-section");
}

CrossSectionLayout writeCrossSectionPng(const std::filesystem::path& path,
                                        const TsdVolume& reference, const TsdVolume& current,
                                        const ShaftAxis& axis, const DetectedChange& change,
                                        const CrossSectionConfig& config) {
  config.validate();
  const CrossSectionData d = sampleCrossSection(reference, current, axis, change.box.center.z());
  CrossSectionLayout layout;
  draw::writeBytesAtomically(path, encodeCrossSectionPng(d, change, config, &layout));
  return layout;
}

}  // namespace sw
