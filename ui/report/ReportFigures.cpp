#include "ui/report/ReportFigures.h"

#include <QCoreApplication>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/change/DevelopedView.h"
#include "ui/ChangeKindColour.h"
#include "ui/report/ReportPdf.h"  // the figures' texts are the report's (ReportPdf::tr)

namespace sw::ui {
namespace {

const QColor kInk(40, 40, 40);
const QColor kMuted(100, 100, 100);
const QColor kGrid(225, 225, 225);
const QColor kUnobserved(190, 190, 190);
const QColor kNeither(235, 235, 235);

// A round tick step (1, 2 or 5 times a power of ten) giving about `ticks` intervals.
double niceStep(double range, int ticks) {
  if (!(range > 0)) return 1;
  const double raw = range / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * p) return m * p;
  return 10 * p;
}

// The largest round value (1, 2 or 5 times a power of ten) not above `v` (> 0).
double niceFloor(double v) {
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (const double m : {5.0, 2.0, 1.0})
    if (m * p <= v * (1 + 1e-9)) return m * p;
  return p;
}

int decimalsFor(double step) {
  return std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
}

// Signed numbers with a true minus sign (U+2212), as typeset text has it.
QString signedNumber(const QLocale& locale, double v, int decimals, bool plus = false) {
  QString s = locale.toString(std::abs(v), 'f', decimals);
  if (v < 0 && s != locale.toString(0.0, 'f', decimals)) return QChar(0x2212) + s;
  return plus && v > 0 ? QStringLiteral("+") + s : s;
}

QColor displacementColour(float d_m, double range_m) {
  const auto rgb = displacementColorRgb(d_m, range_m);
  return QColor(rgb[0], rgb[1], rgb[2]);
}

// Colour range: the developed view's 5 cm, widened for large changes so that they do not
// saturate into one flat colour.
double colourRange(const DetectedChange& c) {
  return std::max(0.05, std::ceil(c.max_displacement_m * 1.2 * 100) / 100);
}

// The font of the pictures' labels: a pixel size from the picture's smaller side, so that the
// labels print at about 7 pt whatever the picture's shape.
QFont pictureFont(QSize size) {
  QFont font(QStringLiteral("DejaVu Sans"));
  font.setPixelSize(std::max(11, std::min(size.width(), size.height()) / 22));
  return font;
}

// Height of the colour bar and its labels (drawColourBar) in pixels of `fm`: the words above it,
// the numbers below.
double colourBarHeight(const QFontMetricsF& fm) {
  return fm.height() + 2 + fm.height() * 0.55 + 3 + fm.height();
}

// The bar fills `r` horizontally; its words sit on r.top(), the bar under them.
void drawColourBar(QPainter& p, const QRectF& r, double range_m, const QLocale& locale) {
  const QFontMetricsF fm(p.font());
  const QRectF bar(r.left(), r.top() + fm.height() + 2, r.width(), fm.height() * 0.55);
  const int n = 64;
  for (int i = 0; i < n; ++i) {
    const double d = (static_cast<double>(i) / (n - 1) * 2 - 1) * range_m;
    p.fillRect(
        QRectF(bar.left() + bar.width() * i / n, bar.top(), bar.width() / n + 0.5, bar.height()),
        displacementColour(static_cast<float>(d), range_m));
  }
  p.setPen(QPen(kInk, 1));
  p.setBrush(Qt::NoBrush);
  p.drawRect(bar);
  const QString loss = ReportPdf::tr("loss"), gain = ReportPdf::tr("gain");
  p.drawText(QPointF(bar.left(), r.top() + fm.ascent()), loss);
  p.drawText(QPointF(bar.right() - fm.horizontalAdvance(gain), r.top() + fm.ascent()), gain);
  const double y = bar.bottom() + 3 + fm.ascent();
  const int mm = static_cast<int>(std::lround(range_m * 1000));
  const QString left = signedNumber(locale, -mm, 0);
  const QString right = ReportPdf::tr("%1 mm").arg(signedNumber(locale, mm, 0, true));
  p.drawText(QPointF(bar.left(), y), left);
  const QString mid = QStringLiteral("0");
  p.drawText(QPointF(bar.center().x() - fm.horizontalAdvance(mid) / 2, y), mid);
  p.drawText(QPointF(bar.right() - fm.horizontalAdvance(right), y), right);
}

// Text centred on a point (horizontally), its top at the point.
void drawTextBelow(QPainter& p, const QFontMetricsF& fm, QPointF at, const QString& text) {
  p.drawText(QPointF(at.x() - fm.horizontalAdvance(text) / 2, at.y() + fm.ascent()), text);
}

}  // namespace

AxisRange axisRange(double lo, double hi, int ticks) {
  if (!(hi - lo > 1e-12)) hi = lo + 1;
  const double span = hi - lo;
  AxisRange a;
  // The round step nearest to span / ticks (in ratio), above or below it.
  const double raw = span / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  a.step = p;
  for (const double m : {2.0, 5.0, 10.0})
    if (std::abs(std::log(m * p / raw)) < std::abs(std::log(a.step / raw))) a.step = m * p;
  a.lo = std::floor(lo / a.step + 1e-9) * a.step;
  a.hi = std::ceil(hi / a.step - 1e-9) * a.step;
  // A data range that just crosses a tick (a series at -0.3 with others up to 77) would get a
  // whole empty step below or above it: a margin of 3 % of the span instead.
  if (lo - a.lo > 0.25 * span) a.lo = lo - 0.03 * span;
  if (a.hi - hi > 0.25 * span) a.hi = hi + 0.03 * span;
  return a;
}

void drawLinePlot(QPainter& p, const QRectF& rect, const PlotSpec& spec, double pt,
                  const QLocale& locale) {
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  QFont font = p.font();
  font.setPointSizeF(8);
  font.setBold(false);
  p.setFont(font);
  const QFontMetricsF fm(font);
  QFont title_font = font;
  title_font.setPointSizeF(9);
  title_font.setBold(true);
  const QFontMetricsF tfm(title_font);

  // Data range.
  double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const PlotSeries& s : spec.series)
    for (const QPointF& q : s.points) {
      x0 = std::min(x0, q.x());
      x1 = std::max(x1, q.x());
      y0 = std::min(y0, q.y());
      y1 = std::max(y1, q.y());
    }
  if (x0 > x1) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (spec.y_from_zero) y0 = std::min(y0, 0.0), y1 = std::max(y1, 0.0);
  if (x1 - x0 < 1e-9) x1 = x0 + 1;
  if (y1 - y0 < 1e-9) y1 = y0 + 1;
  // x spans the data (depths from the collar when the data starts near it).
  if (x0 > 0 && x0 < 0.2 * (x1 - x0)) x0 = 0;
  const double xs = niceStep(x1 - x0, 8);
  const AxisRange ya = axisRange(y0, y1, 5);
  y0 = ya.lo, y1 = ya.hi;
  const double ys = ya.step;
  const double y_first = std::ceil(y0 / ys - 1e-9) * ys;
  const auto yTicks = [&](const auto& f) {
    for (double y = y_first; y <= y1 + ys * 1e-6; y += ys)
      f(std::abs(y) < ys * 1e-6 ? 0.0 : y);
  };

  // Layout: title, legend, plot area with tick labels left and below, axis labels.
  double top = rect.top();
  p.setFont(title_font);
  p.setPen(kInk);
  p.drawText(QPointF(rect.left(), top + tfm.ascent()), spec.title);
  top += tfm.height() + 3 * pt;
  p.setFont(font);
  double lx = rect.left();
  for (const PlotSeries& s : spec.series) {
    const double cy = top + fm.height() / 2;
    QPen pen(s.colour, 1.5 * pt);
    if (s.dashed) pen.setStyle(Qt::DashLine);
    p.setPen(pen);
    if (s.markers) {
      p.setBrush(s.colour);
      p.drawEllipse(QPointF(lx + 6 * pt, cy), 2 * pt, 2 * pt);
    } else {
      p.drawLine(QPointF(lx, cy), QPointF(lx + 12 * pt, cy));
    }
    p.setPen(kInk);
    p.drawText(QPointF(lx + 15 * pt, top + fm.ascent()), s.label);
    lx += 15 * pt + fm.horizontalAdvance(s.label) + 12 * pt;
  }
  top += fm.height() + 4 * pt;

  double label_w = 0;
  yTicks([&](double y) {
    label_w = std::max(label_w, fm.horizontalAdvance(signedNumber(locale, y, decimalsFor(ys))));
  });
  const QRectF area(rect.left() + fm.height() + label_w + 6 * pt, top,
                    rect.width() - (fm.height() + label_w + 6 * pt) - 4 * pt,
                    rect.bottom() - top - 2 * fm.height() - 6 * pt);
  const auto map = [&](QPointF q) {
    return QPointF(area.left() + (q.x() - x0) / (x1 - x0) * area.width(),
                   area.bottom() - (q.y() - y0) / (y1 - y0) * area.height());
  };

  // Grid and ticks.
  p.setPen(QPen(kGrid, 0.5 * pt));
  const double x_first = std::ceil(x0 / xs - 1e-9) * xs;
  for (double x = x_first; x <= x1 + xs * 1e-6; x += xs)
    p.drawLine(map({x, y0}), map({x, y1}));
  yTicks([&](double y) { p.drawLine(map({x0, y}), map({x1, y})); });
  p.setPen(QPen(kInk, 0.75 * pt));
  p.setBrush(Qt::NoBrush);
  p.drawRect(area);
  if (y0 < 0 && y1 > 0) {
    p.setPen(QPen(QColor(150, 150, 150), 0.75 * pt));
    p.drawLine(map({x0, 0}), map({x1, 0}));
  }
  p.setPen(kInk);
  for (double x = x_first; x <= x1 + xs * 1e-6; x += xs) {
    const QString s = locale.toString(x, 'f', decimalsFor(xs));
    const QPointF q = map({x, y0});
    p.drawLine(q, q + QPointF(0, 2 * pt));
    p.drawText(QPointF(q.x() - fm.horizontalAdvance(s) / 2, q.y() + 3 * pt + fm.ascent()), s);
  }
  yTicks([&](double y) {
    const QString s = signedNumber(locale, y, decimalsFor(ys));
    const QPointF q = map({x0, y});
    p.drawLine(q, q - QPointF(2 * pt, 0));
    p.drawText(QPointF(q.x() - 3 * pt - fm.horizontalAdvance(s), q.y() + fm.ascent() / 2.5), s);
  });
  p.drawText(QPointF(area.center().x() - fm.horizontalAdvance(spec.x_label) / 2,
                     area.bottom() + 4 * pt + fm.height() + fm.ascent()),
             spec.x_label);
  p.save();
  p.translate(rect.left() + fm.ascent(),
              area.center().y() + fm.horizontalAdvance(spec.y_label) / 2);
  p.rotate(-90);
  p.drawText(QPointF(0, 0), spec.y_label);
  p.restore();

  // Series, clipped to the plot area.
  p.setClipRect(area.adjusted(-2 * pt, -2 * pt, 2 * pt, 2 * pt));
  for (const PlotSeries& s : spec.series) {
    if (s.markers) {
      p.setPen(Qt::NoPen);
      p.setBrush(s.colour);
      for (const QPointF& q : s.points)
        p.drawEllipse(map(q), 2 * pt, 2 * pt);
      continue;
    }
    QPen pen(s.colour, 1.5 * pt);
    if (s.dashed) pen.setStyle(Qt::DashLine);
    pen.setJoinStyle(Qt::RoundJoin);
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    QPolygonF line;
    for (const QPointF& q : s.points)
      line << map(q);
    p.drawPolyline(line);
  }
  p.restore();
}

QImage renderDevelopedCrop(const ChangePatch& patch, const DetectedChange& change, QSize size,
                           const QLocale& locale) {
  QImage out(size, QImage::Format_RGB32);
  out.fill(Qt::white);
  const DisplacementGrid& g = patch.grid;
  if (g.empty()) return out;
  const double range_m = colourRange(change);

  QPainter p(&out);
  p.setRenderHint(QPainter::Antialiasing);
  const QFont font = pictureFont(size);
  p.setFont(font);
  const QFontMetricsF fm(font);

  // Layout: the depth axis title (turned) and tick labels left of the data, bearing tick labels
  // and the axis title below it, then the colour bar; the whole block centred in the picture.
  const double tick = std::max(4.0, fm.height() * 0.3);
  const double depth_w = fm.horizontalAdvance(QStringLiteral("00.0"));
  const double margin_l = fm.height() + 6 + depth_w + tick + 4;
  const double margin_r = fm.horizontalAdvance(QStringLiteral("00")) + 8;  // the id label
  const double below =
      tick + 3 + fm.height() + 2 + fm.height() + fm.height() * 0.9 + colourBarHeight(fm);
  const double avail_w = size.width() - margin_l - margin_r;
  const double avail_h = size.height() - below - fm.height();
  // Cells are drawn square in metres of wall (the arc of a column and the height of a row). A
  // picture taller than the window shows more of the wall above and below it, as far as the
  // grid reaches.
  PatchWindow w = patchWindow(patch);
  const double arc_m = g.col_deg * std::numbers::pi / 180 * patch.radius_m;
  if (avail_w > 0 && avail_h > 0) {
    const int wanted = std::min(
        g.height, static_cast<int>(std::floor(w.cols * arc_m / g.row_m * avail_h / avail_w)));
    if (wanted > w.rows) {
      const int row0 = std::clamp(w.row0 - (wanted - w.rows) / 2, 0, g.height - wanted);
      w.row0 = row0;
      w.rows = wanted;
    }
  }
  QImage cells(w.cols, w.rows, QImage::Format_RGB32);
  for (int r = 0; r < w.rows; ++r)
    for (int c = 0; c < w.cols; ++c) {
      const int col = (((w.col0 + c) % g.width) + g.width) % g.width;
      const std::size_t i = g.index(col, w.row0 + r);
      QColor colour = kUnobserved;
      if (g.coverage[i] == WallCoverage::Compared)
        colour = displacementColour(g.displacement_m[i], range_m);
      else if (g.coverage[i] == WallCoverage::None)
        colour = kNeither;
      cells.setPixel(c, r, colour.rgb());
    }
  const double aspect = (w.cols * arc_m) / (w.rows * g.row_m);
  double dw = avail_w, dh = avail_w / aspect;
  if (dh > avail_h) dh = avail_h, dw = avail_h * aspect;
  const double block_h = dh + below;
  const QRectF data(margin_l + (avail_w - dw) / 2, (size.height() - block_h) / 2, dw, dh);
  p.drawImage(data, cells);
  p.setPen(QPen(kInk, 1));
  p.setBrush(Qt::NoBrush);
  p.drawRect(data);

  const double b0 = w.col0 * g.col_deg, b1 = (w.col0 + w.cols) * g.col_deg;
  const double z_top = g.z_top - w.row0 * g.row_m, z_bot = g.z_top - (w.row0 + w.rows) * g.row_m;
  const double bs = niceStep(b1 - b0, 4), zs = niceStep(z_top - z_bot, 5);
  const auto map = [&](double bearing, double z) {
    return QPointF(data.left() + (bearing - b0) / (b1 - b0) * data.width(),
                   data.top() + (z_top - z) / (z_top - z_bot) * data.height());
  };
  // Footprint, on a white halo so that it reads on any colour.
  const QRectF box(map(patch.bearing_min_deg, patch.z_max),
                   map(patch.bearing_max_deg, patch.z_min));
  p.setPen(QPen(Qt::white, 5));
  p.drawRect(box);
  p.setPen(QPen(changeKindColour(change.kind), 2.5));
  p.drawRect(box);
  p.setPen(kInk);
  const QString id = QString::number(change.id);
  p.fillRect(QRectF(box.right() + 3, box.top(), fm.horizontalAdvance(id) + 6, fm.height()),
             Qt::white);
  p.drawText(QPointF(box.right() + 6, box.top() + fm.ascent()), id);

  // Bearing ticks below, depth ticks left (numbers only: the units are in the axis titles).
  for (double b = std::ceil(b0 / bs) * bs; b <= b1 + 1e-9; b += bs) {
    double shown = std::fmod(b, 360.0);
    if (shown < 0) shown += 360;
    const QPointF q = map(b, z_bot);
    p.drawLine(q, q + QPointF(0, tick));
    drawTextBelow(p, fm, q + QPointF(0, tick + 2), locale.toString(shown, 'f', decimalsFor(bs)));
  }
  for (double z = std::ceil(z_bot / zs) * zs; z <= z_top + 1e-9; z += zs) {
    const QPointF q = map(b0, z);
    const QString s = locale.toString(-z + 0.0, 'f', decimalsFor(zs));
    p.drawLine(q, q - QPointF(tick, 0));
    p.drawText(QPointF(q.x() - tick - 3 - fm.horizontalAdvance(s), q.y() + fm.ascent() / 2.5), s);
  }
  const double title_y = data.bottom() + tick + 3 + fm.height() + 2;
  drawTextBelow(p, fm, QPointF(data.center().x(), title_y), ReportPdf::tr("bearing (°)"));
  p.save();
  const QString depth_title = ReportPdf::tr("depth (m)");
  p.translate(data.left() - tick - 6 - depth_w - fm.descent(),
              data.center().y() + fm.horizontalAdvance(depth_title) / 2);
  p.rotate(-90);
  p.drawText(QPointF(0, 0), depth_title);
  p.restore();
  const double bar_w = std::max(data.width(), avail_w * 0.85);
  drawColourBar(p,
                QRectF(data.center().x() - bar_w / 2, title_y + fm.height() + fm.height() * 0.9,
                       bar_w, colourBarHeight(fm)),
                range_m, locale);
  return out;
}

QImage renderObliqueView(const ChangePatch& patch, const DetectedChange& change, QSize size,
                         const QLocale& locale) {
  QImage out(size, QImage::Format_RGB32);
  out.fill(Qt::white);
  const DisplacementGrid& g = patch.grid;
  if (g.empty()) return out;
  const PatchWindow w = patchWindow(patch);
  if (w.cols < 2 || w.rows < 2) return out;
  const double range_m = colourRange(change);
  const double arc_m = g.col_deg * std::numbers::pi / 180 * patch.radius_m;
  const double side_m = std::max(w.cols * arc_m, w.rows * g.row_m);
  // Exaggeration: the largest displacement stands out by a tenth of the window, at least x1.
  const double exaggeration =
      std::max(1.0, std::round(side_m / 10 / std::max(change.max_displacement_m, 1e-3)));

  // Heights per grid node (cell centres), gaps in the data filled from their neighbours (a
  // cell only one campaign saw is grey, but sits at the height around it, not in a pit).
  // Clipped at the colour range as the colours are: a single wild cell beside the change (an
  // edge of a bunton) would otherwise stand out as a needle above everything else.
  const std::vector<double> heights = windowHeights(patch, w);
  const auto height = [&](int c, int r) {
    return std::clamp(heights[static_cast<std::size_t>(r * w.cols + c)], -range_m, range_m) *
           exaggeration;
  };
  // Heights smoothed over 3 x 3 cells for the shading only: the wall's noise of a few
  // millimetres on 2 cm cells would otherwise speckle the light.
  const auto smooth = [&](int c, int r) {
    double sum = 0;
    int n = 0;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int rr = std::clamp(r + dr, 0, w.rows - 1), cc = std::clamp(c + dc, 0, w.cols - 1);
        sum += height(cc, rr);
        ++n;
      }
    return sum / n;
  };
  // Wall coordinates (metres): u along the arc (east to the right, seen from the shaft), v up,
  // h towards the viewer (into the shaft: a gain comes out). Centred on the window.
  const double u_mid = w.cols * arc_m / 2, v_mid = w.rows * g.row_m / 2;
  const auto wall = [&](double c, double r, double h) {
    return std::array<double, 3>{c * arc_m - u_mid, v_mid - r * g.row_m, h};
  };
  // Oblique view: turned 25 degrees about the vertical, looking 35 degrees down.
  const double yaw = 25 * std::numbers::pi / 180, pitch = 35 * std::numbers::pi / 180;
  const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  struct Projected {
    double x, y, depth;
  };
  const auto project = [&](const std::array<double, 3>& q) {
    const double u = q[0] * cy - q[2] * sy;  // yaw about v
    const double h = q[0] * sy + q[2] * cy;
    const double v = q[1] * cp - h * sp;  // pitch about u
    const double d = q[1] * sp + h * cp;  // towards the viewer
    return Projected{u, -v, d};
  };

  // Two triangles per cell of nodes (a quad over a cliff is not flat, and would fold over
  // itself), painted back to front.
  struct Triangle {
    std::array<QPointF, 3> corners;
    double depth;
    QColor colour;
  };
  std::vector<Triangle> triangles;
  triangles.reserve(2 * static_cast<std::size_t>(w.cols) * static_cast<std::size_t>(w.rows));
  double x_min = 1e9, x_max = -1e9, y_min = 1e9, y_max = -1e9;
  const auto grow = [&](const Projected& pr) {
    x_min = std::min(x_min, pr.x), x_max = std::max(x_max, pr.x);
    y_min = std::min(y_min, pr.y), y_max = std::max(y_max, pr.y);
  };
  // Light from the upper left, in front of the wall (unit vector in wall coordinates).
  const std::array<double, 3> light = {-0.45, 0.55, 0.70};
  const auto triangle = [&](const std::array<std::array<int, 2>, 3>& nodes) {
    std::array<std::array<double, 3>, 3> q, s;
    double sum = 0;
    int known = 0;
    for (int k = 0; k < 3; ++k) {
      const auto [c, r] = nodes[k];
      q[k] = wall(c, r, height(c, r));
      s[k] = wall(c, r, smooth(c, r));
      const float v = windowDisplacement(patch, w, c, r);
      if (std::isfinite(v)) sum += static_cast<double>(v), ++known;
    }
    // Normal of the smoothed surface (h towards the viewer is +).
    const std::array<double, 3> e1 = {s[1][0] - s[0][0], s[1][1] - s[0][1], s[1][2] - s[0][2]};
    const std::array<double, 3> e2 = {s[2][0] - s[0][0], s[2][1] - s[0][1], s[2][2] - s[0][2]};
    std::array<double, 3> n = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                               e1[0] * e2[1] - e1[1] * e2[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0)
      for (double& x : n)
        x /= len;
    if (n[2] < 0)
      for (double& x : n)
        x = -x;
    const double lambert = std::max(0.0, n[0] * light[0] + n[1] * light[1] + n[2] * light[2]);
    const double shade = 0.55 + 0.45 * lambert;
    QColor base =
        known > 0 ? displacementColour(static_cast<float>(sum / known), range_m) : kUnobserved;
    const auto dim = [shade](float channel) {
      return static_cast<float>(static_cast<double>(channel) * shade);
    };
    base = QColor::fromRgbF(dim(base.redF()), dim(base.greenF()), dim(base.blueF()));
    Triangle t;
    double depth = 0;
    for (int k = 0; k < 3; ++k) {
      const Projected pr = project(q[k]);
      t.corners[k] = QPointF(pr.x, pr.y);
      depth += pr.depth / 3;
      grow(pr);
    }
    t.depth = depth;
    t.colour = base;
    triangles.push_back(t);
  };
  for (int r = 0; r + 1 < w.rows; ++r)
    for (int c = 0; c + 1 < w.cols; ++c) {
      triangle({{{c, r}, {c + 1, r}, {c + 1, r + 1}}});
      triangle({{{c, r}, {c + 1, r + 1}, {c, r + 1}}});
    }
  if (triangles.empty()) return out;
  std::sort(triangles.begin(), triangles.end(),
            [](const Triangle& a, const Triangle& b) { return a.depth < b.depth; });

  // The relief scale: a round length of displacement (at most the change's), standing out of
  // the wall at the top left corner of the window (towards the viewer is to the lower left, away
  // from the patch and its labels).
  const double relief_m = niceFloor(std::max(change.max_displacement_m, 1e-3));
  const std::array<double, 3> relief_foot = wall(0, 0, 0);
  const std::array<double, 3> relief_top = wall(0, 0, relief_m * exaggeration);
  grow(project(relief_top));

  QPainter p(&out);
  p.setRenderHint(QPainter::Antialiasing);
  const QFont font = pictureFont(size);
  p.setFont(font);
  const QFontMetricsF fm(font);
  const QString relief_text =
      relief_m >= 0.01 ? ReportPdf::tr("%1 cm").arg(locale.toString(relief_m * 100, 'f', 0))
                       : ReportPdf::tr("%1 mm").arg(locale.toString(relief_m * 1000, 'f', 0));
  const double caption_h = 2 * fm.height() + 6;
  // Room for the bearing labels below the window, the depth labels right of it and the relief
  // scale's label left of it.
  const double pad_l = fm.horizontalAdvance(relief_text) + 10;
  const double pad_r = fm.horizontalAdvance(QStringLiteral("00.0") + ReportPdf::tr(" m")) + 16;
  const double pad_t = fm.height();
  const double pad_b = 2.2 * fm.height() + 8;
  const double scale = std::min((size.width() - pad_l - pad_r) / (x_max - x_min),
                                (size.height() - caption_h - pad_t - pad_b) / (y_max - y_min));
  const QPointF offset(
      pad_l + (size.width() - pad_l - pad_r - scale * (x_max - x_min)) / 2 - scale * x_min,
      pad_t + (size.height() - caption_h - pad_t - pad_b - scale * (y_max - y_min)) / 2 -
          scale * y_min);
  const auto screen = [&](const QPointF& q) { return offset + q * scale; };
  const auto at = [&](const std::array<double, 3>& q) {
    const Projected pr = project(q);
    return screen(QPointF(pr.x, pr.y));
  };
  for (const Triangle& t : triangles) {
    QPolygonF poly;
    for (const QPointF& c : t.corners)
      poly << screen(c);
    p.setPen(QPen(t.colour, 0.8));  // closes the hairline gaps between neighbours
    p.setBrush(t.colour);
    p.drawPolygon(poly);
  }

  // The change's box: footprint on the wall, raised to the largest displacement.
  const double deg_to_col = 1.0 / g.col_deg;
  const double c0 = patch.bearing_min_deg * deg_to_col - w.col0 - 0.5;
  const double c1 = patch.bearing_max_deg * deg_to_col - w.col0 - 0.5;
  const double r0 = (g.z_top - patch.z_max) / g.row_m - w.row0 - 0.5;
  const double r1 = (g.z_top - patch.z_min) / g.row_m - w.row0 - 0.5;
  const double h =
      (change.kind == ChangeKind::Gain ? 1 : -1) * change.max_displacement_m * exaggeration;
  const std::array<std::array<double, 2>, 4> base = {{{c0, r0}, {c1, r0}, {c1, r1}, {c0, r1}}};
  const auto corner = [&](int k, double hh) { return at(wall(base[k][0], base[k][1], hh)); };
  for (const auto& [colour, width] :
       {std::pair{QColor(Qt::white), 4.5}, std::pair{changeKindColour(change.kind), 2.0}}) {
    p.setPen(QPen(colour, width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(Qt::NoBrush);
    for (int k = 0; k < 4; ++k) {
      p.drawLine(corner(k, 0), corner((k + 1) % 4, 0));
      p.drawLine(corner(k, h), corner((k + 1) % 4, h));
      p.drawLine(corner(k, 0), corner(k, h));
    }
  }

  // Scales: bearings along the bottom edge, depths along the right edge, the relief bar.
  const double tick = std::max(4.0, fm.height() * 0.3);
  p.setPen(QPen(kInk, 1));
  const double b0 = (w.col0 + 0.5) * g.col_deg, b1 = (w.col0 + w.cols - 0.5) * g.col_deg;
  const double bs = niceStep(b1 - b0, 4);
  for (double b = std::ceil(b0 / bs) * bs; b <= b1 + 1e-9; b += bs) {
    const QPointF q = at(wall((b - b0) / g.col_deg, w.rows - 1, 0));
    p.drawLine(q, q + QPointF(0, tick));
    double shown = std::fmod(b, 360.0);
    if (shown < 0) shown += 360;
    drawTextBelow(p, fm, q + QPointF(0, tick + 1),
                  locale.toString(shown, 'f', decimalsFor(bs)) + QStringLiteral("°"));
  }
  const double z0 = g.z_top - (w.row0 + 0.5) * g.row_m;  // node row 0
  const double z1 = z0 - (w.rows - 1) * g.row_m;
  const double zs = niceStep(z0 - z1, 4);
  for (double z = std::ceil(z1 / zs) * zs; z <= z0 + 1e-9; z += zs) {
    const QPointF q = at(wall(w.cols - 1, (z0 - z) / g.row_m, 0));
    p.drawLine(q, q + QPointF(tick, 0));
    p.drawText(QPointF(q.x() + tick + 3, q.y() + fm.ascent() / 2.5),
               locale.toString(-z + 0.0, 'f', decimalsFor(zs)) + ReportPdf::tr(" m"));
  }
  {
    const QPointF a = at(relief_foot), b = at(relief_top);
    p.setPen(QPen(kInk, 2, Qt::SolidLine, Qt::FlatCap));
    p.drawLine(a, b);
    const QPointF d = b - a;
    const double len = std::hypot(d.x(), d.y());
    if (len > 0) {
      const QPointF n(-d.y() / len * tick * 0.7, d.x() / len * tick * 0.7);
      p.setPen(QPen(kInk, 1));
      p.drawLine(a - n, a + n);
      p.drawLine(b - n, b + n);
    }
    p.drawText(QPointF(b.x() - fm.horizontalAdvance(relief_text) - 4, b.y() + fm.ascent()),
               relief_text);
  }

  p.setPen(kInk);
  const QString caption = exaggeration > 1
                              ? ReportPdf::tr("Seen from the shaft; relief exaggerated ×%1")
                                    .arg(locale.toString(exaggeration, 'f', 0))
                              : ReportPdf::tr("Seen from the shaft; relief to scale");
  p.drawText(QRectF(0, size.height() - caption_h, size.width(), caption_h),
             Qt::AlignHCenter | Qt::AlignVCenter | Qt::TextWordWrap, caption);
  return out;
}

}  // namespace sw::ui
