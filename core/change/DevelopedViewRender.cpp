// The drawing of the developed view (DevelopedView.h) with OpenCV, in the style of the slice
// pictures (ChangeDrawing.h): the displacement colours, the change footprints with their ids,
// bearing and depth axes, a title and the legend.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/change/ChangeDrawing.h"
#include "core/change/DevelopedView.h"
#include "core/tsd/Slice.h"

namespace sw {
namespace {

using Rgb = std::array<std::uint8_t, 3>;
using draw::Style;

// ColorBrewer RdBu (11 classes), from -1 (loss, blue) to +1 (gain, red): red is material, as
// rock is red in the slice pictures.
constexpr std::array<Rgb, 11> kRdBu = {{{5, 48, 97},
                                        {33, 102, 172},
                                        {67, 147, 195},
                                        {146, 197, 222},
                                        {209, 229, 240},
                                        {247, 247, 247},
                                        {253, 219, 199},
                                        {244, 165, 130},
                                        {214, 96, 77},
                                        {178, 24, 43},
                                        {103, 0, 31}}};
constexpr int kMaxImageSidePx = 16384;

// "No data" (neither campaign saw the wall) is hatched, unlike any colour of the scale.
void hatch(cv::Mat& img, const cv::Rect& r, int period) {
  for (int y = r.y; y < r.y + r.height; ++y)
    for (int x = r.x; x < r.x + r.width; ++x)
      img.at<cv::Vec3b>(y, x) =
          (x + y) % period < period / 3 ? cv::Vec3b(200, 200, 200) : cv::Vec3b(244, 244, 244);
}

cv::Mat renderData(const DisplacementGrid& g, int scale, double range_m, int hatch_period) {
  cv::Mat img(g.height * scale, g.width * scale, CV_8UC3);
  const cv::Scalar grey = draw::bgr(kUnobservedRgb);
  for (int row = 0; row < g.height; ++row)
    for (int col = 0; col < g.width; ++col) {
      const std::size_t i = g.index(col, row);
      const cv::Rect r(col * scale, row * scale, scale, scale);
      switch (g.coverage[i]) {
        case WallCoverage::Compared:
          img(r).setTo(draw::bgr(displacementColorRgb(g.displacement_m[i], range_m)));
          break;
        case WallCoverage::None:
          hatch(img, r, hatch_period);
          break;
        default:
          img(r).setTo(grey);
      }
    }
  return img;
}

// The footprint of a box on the developed view: the convex hull of its corners in (bearing,
// z), the bearings unwrapped about the centre's bearing.
std::vector<cv::Point2d> footprint(const Box3& box, const ShaftAxis& axis) {
  const double b0 = axis.bearingDeg(box.center);
  std::vector<cv::Point2f> corners;
  for (int k = 0; k < 8; ++k) {
    Eigen::Vector3d p = box.center;
    for (int a = 0; a < 3; ++a)
      p += (((k >> a) & 1) != 0 ? 0.5 : -0.5) * box.extent[a] * box.axes.row(a).transpose();
    double b = axis.bearingDeg(p) - b0;
    b -= 360.0 * std::round(b / 360.0);
    corners.emplace_back(static_cast<float>(b0 + b), static_cast<float>(p.z()));
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(corners, hull);
  return {hull.begin(), hull.end()};
}

constexpr int kShift = 4;  // sub-pixel bits for cv::polylines

struct Axes {
  int scale = 1;
  double col_px = 1, row_px = 1;  // data pixels per degree, per metre of depth
};

// Outlines into the data image (which clips them) and their polygons in image pixels.
void drawOutlines(cv::Mat& data, const DisplacementGrid& g, const ChangeSet& changes,
                  const ShaftAxis& axis, const Axes& ax, const Style& st, cv::Point offset,
                  std::vector<FootprintOutline>* outlines) {
  const int line = st.px(2);
  const int min_side = st.px(10);
  const double label_scale = st.font(0.5);
  for (const DetectedChange& c : changes.changes) {
    if (!c.box.center.allFinite() || !c.box.extent.allFinite() || !c.box.axes.allFinite())
      throw std::invalid_argument("developed view: change " + std::to_string(c.id) +
                                  " has a non-finite box");
    std::vector<cv::Point2d> fp = footprint(c.box, axis);
    FootprintOutline out;
    out.id = c.id;
    out.kind = c.kind;
    double b_lo = 1e9, b_hi = -1e9;
    out.z_min = 1e18;
    out.z_max = -1e18;
    for (const cv::Point2d& p : fp) {
      b_lo = std::min(b_lo, p.x);
      b_hi = std::max(b_hi, p.x);
      out.z_min = std::min(out.z_min, p.y);
      out.z_max = std::max(out.z_max, p.y);
    }
    const double wrap = 360.0 * std::floor(b_lo / 360.0);
    out.bearing_min_deg = b_lo - wrap;
    out.bearing_max_deg = b_hi - wrap;
    // Data pixels; a tiny footprint is drawn as a box of min_side so that it stays visible.
    // Clamped well outside the data, so that a huge box stays within int pixel coordinates.
    const double lim = 4.0 * std::max(data.cols, data.rows);
    std::vector<cv::Point2d> px;
    for (const cv::Point2d& p : fp)
      px.emplace_back(std::clamp((p.x - wrap) * ax.col_px, -lim, lim),
                      std::clamp((g.z_top - p.y) * ax.row_px, -lim, lim));
    const cv::Rect2d bb = cv::boundingRect(std::vector<cv::Point2f>(px.begin(), px.end()));
    if (bb.width < min_side || bb.height < min_side) {
      const cv::Point2d m(bb.x + bb.width / 2, bb.y + bb.height / 2);
      const double hw = std::max(bb.width, 1.0 * min_side) / 2;
      const double hh = std::max(bb.height, 1.0 * min_side) / 2;
      px = {{m.x - hw, m.y - hh}, {m.x + hw, m.y - hh}, {m.x + hw, m.y + hh}, {m.x - hw, m.y + hh}};
    }
    const double period = 360.0 * ax.col_px;
    for (const double shift : {0.0, -period, period}) {
      double x_lo = 1e18, x_hi = -1e18;
      for (const cv::Point2d& p : px) {
        x_lo = std::min(x_lo, p.x + shift);
        x_hi = std::max(x_hi, p.x + shift);
      }
      if (x_hi < 0 || x_lo > data.cols) continue;
      std::vector<cv::Point> poly;
      std::vector<Eigen::Vector2d> poly_image;
      for (const cv::Point2d& p : px) {
        poly.emplace_back(static_cast<int>(std::lround((p.x + shift) * (1 << kShift))),
                          static_cast<int>(std::lround(p.y * (1 << kShift))));
        poly_image.emplace_back(p.x + shift + offset.x, p.y + offset.y);
      }
      const std::vector<std::vector<cv::Point>> polys = {poly};
      cv::polylines(data, polys, true, draw::kPaper, line + 2 * st.thin(), cv::LINE_AA, kShift);
      cv::polylines(data, polys, true, draw::kindColour(c.kind), line, cv::LINE_AA, kShift);
      out.polygons_px.push_back(std::move(poly_image));

      // The id to the right of the outline, or to its left near the east edge.
      const std::string label = std::to_string(c.id);
      const cv::Size ls = draw::textSize(label, label_scale, st.px(2));
      int x = static_cast<int>(x_hi) + st.px(5);
      if (x + ls.width > data.cols) x = static_cast<int>(x_lo) - st.px(5) - ls.width;
      double y_top = 1e18;
      for (const cv::Point2d& p : px)
        y_top = std::min(y_top, p.y);
      const int y = std::clamp(static_cast<int>(y_top), 0, std::max(0, data.rows - ls.height));
      draw::haloText(data, label, {x, y}, label_scale, st.px(2), draw::kindColour(c.kind));
    }
    outlines->push_back(std::move(out));
  }
}

double niceStep(double min_step) {
  for (const double s :
       {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0})
    if (s >= min_step) return s;
  return 1000.0 * std::ceil(min_step / 1000.0);
}

std::string bearingLabel(int deg) {
  switch (deg) {
    case 0:
    case 360:
      return draw::format("%d N", deg);
    case 90:
      return "90 E";
    case 180:
      return "180 S";
    case 270:
      return "270 W";
    default:
      return std::to_string(deg);
  }
}

// The displacement scale: a gradient from -range to +range with three labels under it.
struct ScaleLegend {
  std::string left, centre = "0", right;
  int width = 0, height = 0;
};

void drawScale(cv::Mat& img, const ScaleLegend& l, cv::Point top_left, double range_m,
               const Style& st, double label_scale) {
  const int t = st.thin();
  const cv::Rect bar(top_left, cv::Size(l.width, st.px(14)));
  for (int x = 0; x < bar.width; ++x) {
    const double d = range_m * (-1.0 + 2.0 * (x + 0.5) / bar.width);
    cv::line(img, {bar.x + x, bar.y}, {bar.x + x, bar.y + bar.height - 1},
             draw::bgr(displacementColorRgb(static_cast<float>(d), range_m)), 1);
  }
  cv::rectangle(img, bar, draw::kInk, t);
  const int tick_y = bar.y + bar.height;
  for (int i = 0; i < 5; ++i) {
    const int x = bar.x + (bar.width - 1) * i / 4;
    cv::line(img, {x, tick_y}, {x, tick_y + st.px(i % 2 == 0 ? 5 : 3)}, draw::kInk, t);
  }
  const int label_y = tick_y + st.px(9);
  draw::text(img, l.left, {bar.x, label_y}, label_scale, t, draw::kInk);
  const int wc = draw::textSize(l.centre, label_scale, t).width;
  draw::text(img, l.centre, {bar.x + bar.width / 2 - wc / 2, label_y}, label_scale, t, draw::kInk);
  const int wr = draw::textSize(l.right, label_scale, t).width;
  draw::text(img, l.right, {bar.x + bar.width - wr, label_y}, label_scale, t, draw::kInk);
}

}  // namespace

std::array<std::uint8_t, 3> displacementColorRgb(float displacement_m, double range_m) {
  if (std::isnan(displacement_m) || !(range_m > 0)) return kUnobservedRgb;
  const double t = std::clamp(static_cast<double>(displacement_m) / range_m, -1.0, 1.0);
  const double q = (t + 1) * 5;  // 0 .. 10 over the stops
  const auto i = std::min<std::size_t>(9, static_cast<std::size_t>(q));
  const double f = q - static_cast<double>(i);
  Rgb c;
  for (std::size_t k = 0; k < 3; ++k)
    c[k] =
        static_cast<std::uint8_t>(std::lround(kRdBu[i][k] + f * (kRdBu[i + 1][k] - kRdBu[i][k])));
  return c;
}

Eigen::Vector2d DevelopedViewLayout::toImage(double bearing_deg, double z_world) const {
  return {data_x + bearing_deg / 360.0 * data_width,
          data_y + (z_top - z_world) / (z_top - z_bottom) * data_height};
}

double DevelopedViewLayout::bearingAt(double x_px) const {
  return (x_px - data_x) / data_width * 360.0;
}

double DevelopedViewLayout::zAt(double y_px) const {
  return z_top - (y_px - data_y) / data_height * (z_top - z_bottom);
}

int DevelopedViewLayout::changeAt(double x_px, double y_px) const {
  for (const FootprintOutline& o : outlines)
    for (const std::vector<Eigen::Vector2d>& poly : o.polygons_px) {
      // Even-odd rule.
      bool inside = false;
      for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Eigen::Vector2d& a = poly[i];
        const Eigen::Vector2d& b = poly[j];
        if ((a.y() > y_px) != (b.y() > y_px) &&
            x_px < (b.x() - a.x()) * (y_px - a.y()) / (b.y() - a.y()) + a.x())
          inside = !inside;
      }
      if (inside) return o.id;
    }
  return 0;
}

std::vector<std::uint8_t> encodeDevelopedViewPng(const DisplacementGrid& grid,
                                                 const ChangeSet& changes, const ShaftAxis& axis,
                                                 const DevelopedViewConfig& config,
                                                 DevelopedViewLayout* layout) {
  config.validate();
  const std::size_t n = static_cast<std::size_t>(std::max(grid.width, 0)) *
                        static_cast<std::size_t>(std::max(grid.height, 0));
  if (grid.empty() || grid.displacement_m.size() != n || grid.coverage.size() != n ||
      !(grid.row_m > 0) || !(grid.col_deg > 0))
    throw std::invalid_argument("developed view: the displacement grid is empty or inconsistent");
  if (axis.empty()) throw std::invalid_argument("developed view: the shaft axis is empty");

  const int short_side = std::min(grid.width, grid.height);
  const int long_side = std::max(grid.width, grid.height);
  const int scale = std::clamp((config.min_size_px + short_side - 1) / short_side, 1,
                               std::max(1, kMaxImageSidePx / long_side));
  Style st;
  st.u = std::clamp(std::min(grid.width * scale, 1600) / 640.0, 1.0, 4.0);
  cv::Mat data = renderData(grid, scale, config.colour_range_m, st.px(9));
  Axes ax;
  ax.scale = scale;
  ax.col_px = scale / grid.col_deg;
  ax.row_px = scale / grid.row_m;

  DevelopedViewLayout out;
  out.z_top = grid.z_top;
  out.z_bottom = grid.zBottom();
  out.data_width = data.cols;
  out.data_height = data.rows;
  if (!config.annotate) {
    drawOutlines(data, grid, changes, axis, ax, st, {0, 0}, &out.outlines);
    out.image_width = data.cols;
    out.image_height = data.rows;
    if (layout != nullptr) *layout = out;
    return draw::encodePng(data, "developed view");
  }

  const int pad = st.px(18), t = st.thin(), tick = st.px(6);
  const double title_scale = st.font(0.85), small = st.font(0.48);
  const double depth_top = -grid.z_top, depth_bottom = -grid.zBottom();
  const std::string title =
      config.title.empty() ? std::string("Developed view of the shaft wall") : config.title;
  const std::string sub = draw::format(
      "current minus reference   depth %.2f to %.2f m   unrolled at radius %.2f m   cell %.1f cm "
      "arc x %.1f cm   %.0f%% compared   %zu changes",
      std::abs(depth_top) < 0.005 ? 0.0 : depth_top, depth_bottom, grid.radius_m,
      grid.col_deg * std::numbers::pi / 180 * grid.radius_m * 100, grid.row_m * 100,
      100 * grid.comparedFraction(), changes.changes.size());
  const cv::Size title_size = draw::textSize(title, title_scale, st.px(2));
  const cv::Size sub_size = draw::textSize(sub, small, t);
  const int label_h = draw::textSize("0", small, t).height;

  // Depth ticks: a round step at least ~55 px apart.
  const double step = niceStep(st.px(55) / ax.row_px);
  int depth_label_w = 0;
  std::vector<double> depths;
  for (double d = std::ceil(depth_top / step - 1e-9) * step; d <= depth_bottom + 1e-9; d += step) {
    depths.push_back(d);
    depth_label_w = std::max(
        depth_label_w, draw::textSize(draw::metres(std::abs(d) < 1e-9 ? 0 : d), small, t).width);
  }
  const std::string depth_caption = "depth";
  const int north_half = draw::textSize(bearingLabel(0), small, t).width / 2;
  const int caption_w = draw::textSize(depth_caption, small, t).width;
  const int left =
      pad + std::max(depth_label_w + st.px(6) + tick, caption_w + st.px(12) + north_half);
  const int top =
      pad + title_size.height + st.px(12) + sub_size.height + st.px(18) + label_h + st.px(6) + tick;
  const int bottom = tick + st.px(6) + label_h + pad;

  // The legend column right of the data: the scale, then coverage and outline samples.
  ScaleLegend scale_legend;
  const double cm = config.colour_range_m * 100;
  scale_legend.left = draw::format("-%g cm (loss)", cm);
  scale_legend.right = draw::format("+%g cm (gain)", cm);
  scale_legend.width =
      std::max(st.px(280), 2 * (draw::textSize(scale_legend.right, small, t).width + st.px(40)));
  const std::vector<std::string> captions = {"displacement of the wall",
                                             draw::format("clipped beyond %g cm", cm)};
  const std::vector<std::string> swatch_labels = {"seen by one campaign only", "seen by neither",
                                                  "gain (outline, id)", "loss (outline, id)"};
  int column_w = scale_legend.width;
  for (const std::string& s : captions)
    column_w = std::max(column_w, draw::textSize(s, small, t).width);
  for (const std::string& s : swatch_labels)
    column_w = std::max(column_w, draw::swatchWidth(s, st, small));
  const int column_x = left + data.cols + north_half + st.px(36);

  const int width = std::max(
      {column_x + column_w + pad, pad + title_size.width + pad, pad + sub_size.width + pad});
  const int row_step = st.px(14) + st.px(12);
  const int legend_h = 3 * label_h + st.px(12 + 14 + 9 + 10 + 26 + 10 + 14) + 3 * row_step;
  const int height = top + std::max(data.rows + bottom, legend_h + pad);
  cv::Mat img(height, width, CV_8UC3, draw::kPaper);
  const cv::Point origin(left, top);
  drawOutlines(data, grid, changes, axis, ax, st, origin, &out.outlines);
  data.copyTo(img(cv::Rect(origin, data.size())));
  cv::rectangle(img, cv::Rect(origin - cv::Point(1, 1), data.size() + cv::Size(2, 2)),
                draw::kInkLight, 1);

  draw::text(img, title, {pad, pad}, title_scale, st.px(2), draw::kInk);
  draw::text(img, sub, {pad, pad + title_size.height + st.px(12)}, small, t, draw::kInkLight);

  // Bearing ticks every 45 degrees, labelled above and below the data.
  const int label_top = top - 1 - tick - st.px(6) - label_h;
  for (int deg = 0; deg <= 360; deg += 45) {
    const int x = left + static_cast<int>(std::lround(deg * ax.col_px));
    const bool major = deg % 90 == 0;
    const int len = major ? tick : tick / 2;
    cv::line(img, {x, top - 1}, {x, top - 1 - len}, draw::kInk, t);
    cv::line(img, {x, top + data.rows}, {x, top + data.rows + len}, draw::kInk, t);
    const std::string label = bearingLabel(deg);
    const int w = draw::textSize(label, small, t).width;
    const cv::Scalar& ink = major ? draw::kInk : draw::kInkLight;
    draw::text(img, label, {x - w / 2, label_top}, small, t, ink);
    draw::text(img, label, {x - w / 2, top + data.rows + tick + st.px(6)}, small, t, ink);
  }
  for (const double d : depths) {
    const int y = top + static_cast<int>(std::lround((d - depth_top) * ax.row_px));
    cv::line(img, {left - 1, y}, {left - 1 - tick, y}, draw::kInk, t);
    const std::string label = draw::metres(std::abs(d) < 1e-9 ? 0 : d);
    const int w = draw::textSize(label, small, t).width;
    draw::text(img, label, {left - 1 - tick - st.px(6) - w, y - label_h / 2}, small, t, draw::kInk);
  }
  draw::text(img, depth_caption, {left - north_half - st.px(12) - caption_w, label_top}, small, t,
             draw::kInkLight);

  int y = top;
  draw::text(img, captions[0], {column_x, y}, small, t, draw::kInk);
  y += label_h + st.px(12);
  drawScale(img, scale_legend, {column_x, y}, config.colour_range_m, st, small);
  y += st.px(14) + st.px(9) + label_h + st.px(10);
  draw::text(img, captions[1], {column_x, y}, small, t, draw::kInkLight);
  y += label_h + st.px(26);
  draw::drawSwatch(img, {column_x, y}, draw::bgr(kUnobservedRgb), swatch_labels[0], st, small);
  y += row_step;
  const cv::Rect hatch_swatch(column_x, y, st.px(14), st.px(14));
  hatch(img, hatch_swatch, st.px(9));
  cv::rectangle(img, hatch_swatch, draw::kInk, t);
  draw::text(img, swatch_labels[1],
             {column_x + st.px(14) + st.px(9), y + (st.px(14) - label_h) / 2}, small, t,
             draw::kInk);
  y += row_step + st.px(10);
  draw::drawLineSample(img, {column_x, y}, draw::kindColour(ChangeKind::Gain), st.px(2),
                       swatch_labels[2], st, small);
  y += row_step;
  draw::drawLineSample(img, {column_x, y}, draw::kindColour(ChangeKind::Loss), st.px(2),
                       swatch_labels[3], st, small);

  out.image_width = img.cols;
  out.image_height = img.rows;
  out.data_x = origin.x;
  out.data_y = origin.y;
  if (layout != nullptr) *layout = out;
  return draw::encodePng(img, "developed view");
}

DevelopedViewLayout writeDevelopedViewPng(const std::filesystem::path& path,
                                          const DisplacementGrid& grid, const ChangeSet& changes,
                                          const ShaftAxis& axis,
                                          const DevelopedViewConfig& config) {
  DevelopedViewLayout layout;
  draw::writeBytesAtomically(path, encodeDevelopedViewPng(grid, changes, axis, config, &layout));
  return layout;
}

}  // namespace sw
