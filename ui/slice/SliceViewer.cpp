// TBB (through core's volume headers) before any Qt header: tbb::detail::d1::event::emit()
// collides with Qt's `emit` macro.
#include "core/change/DevelopedView.h"
#include "core/tsd/Slice.h"
#include "core/tsd/TsdVolume.h"
// Qt after core.
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QResizeEvent>
#include <QSignalBlocker>
#include <QSlider>
#include <QTimer>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>

#include "ui/ChangeKindColour.h"
#include "ui/settings/NumberFormat.h"
#include "ui/slice/SliceLoader.h"
#include "ui/slice/SliceViewer.h"

namespace sw::ui {
namespace {

constexpr double kZoomStep = 1.25;         // per wheel notch with Ctrl
constexpr double kMaxPixelsPerVoxel = 64;  // zoom limit
constexpr double kFitMargin = 0.04;        // of the pane, on each side, when fitted
constexpr int kLoadingDelayMs = 150;       // before "loading" is shown over the old pictures
constexpr int kClickSlopPx = 4;            // a press and release closer than this is a click
constexpr double kOutlineOutsetPx = 4;     // change outlines drawn this far outside the box
constexpr double kChangeWindowM = 2.5;     // least width of the view showChange zooms to
const QChar kMinus(0x2212);

qint64 nowNs() {
  static QElapsedTimer clock;
  if (!clock.isValid()) clock.start();
  return clock.nsecsElapsed();
}

QColor qcolour(const std::array<std::uint8_t, 3>& c) {
  return {c[0], c[1], c[2]};
}

// "+12.3 mm" / "−4.0 mm" from metres, with a real minus sign, in the locale's number format.
QString signedMm(double v_m) {
  return localSignedNumber(v_m * 1000.0, 1) + QStringLiteral(" mm");
}

// The footprint of an oriented box seen from above: the convex hull of its corners' x, y
// (Andrew's monotone chain).
QPolygonF footprintXY(const Box3& box) {
  std::vector<QPointF> p;
  for (int k = 0; k < 8; ++k) {
    Eigen::Vector3d c = box.center;
    for (int a = 0; a < 3; ++a)
      c += (((k >> a) & 1) != 0 ? 0.5 : -0.5) * box.extent[a] * box.axes.row(a).transpose();
    p.emplace_back(c.x(), c.y());
  }
  std::sort(p.begin(), p.end(), [](const QPointF& a, const QPointF& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const QPointF& o, const QPointF& a, const QPointF& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<QPointF> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0)
      --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0)
      --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k > 1 ? k - 1 : k);
  return QPolygonF(QList<QPointF>(hull.begin(), hull.end()));
}

// A convex polygon grown by `d` (pixels) along its edge normals, so that an outline frames the
// voxels of a change instead of covering them.
QPolygonF outsetConvex(const QPolygonF& poly, double d) {
  const int n = static_cast<int>(poly.size());
  if (n < 3) {
    // A point or a segment: a square or a box around it.
    const QRectF r = poly.boundingRect().adjusted(-d, -d, d, d);
    return QPolygonF(r);
  }
  double area2 = 0;
  for (int i = 0; i < n; ++i) {
    const QPointF& a = poly[i];
    const QPointF& b = poly[(i + 1) % n];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  const double side = area2 > 0 ? 1.0 : -1.0;  // outward normals point right of the edges then
  std::vector<QPointF> normal(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const QPointF e = poly[(i + 1) % n] - poly[i];
    const double len = std::hypot(e.x(), e.y());
    normal[static_cast<std::size_t>(i)] =
        len > 0 ? QPointF(e.y(), -e.x()) * (side / len) : QPointF(0, 0);
  }
  QPolygonF out;
  for (int i = 0; i < n; ++i) {
    // Vertex i joins edges i - 1 and i: move it along the bisector so both edges move by d.
    const QPointF n0 = normal[static_cast<std::size_t>((i + n - 1) % n)];
    const QPointF n1 = normal[static_cast<std::size_t>(i)];
    const QPointF m = n0 + n1;
    const double dot = QPointF::dotProduct(m, n1);
    out << (dot > 1e-6 ? poly[i] + m * (d / dot) : poly[i] + n1 * d);
  }
  return out;
}

bool meetsLayer(const DetectedChange& c, double z_world, double voxel_m) {
  return z_world >= c.z_min - 0.5 * voxel_m && z_world <= c.z_max + 0.5 * voxel_m;
}

}  // namespace

// ---- one pane -------------------------------------------------------------------------------

class SlicePane : public QWidget {
 public:
  SlicePane(SliceViewer* viewer, int index) : QWidget(viewer), m_viewer(viewer), m_index(index) {
    setMouseTracking(true);
    setFocusProxy(viewer);
    setMinimumSize(160, 160);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    setAttribute(Qt::WA_OpaquePaintEvent);
  }

  int index() const { return m_index; }
  int captionHeight() const { return fontMetrics().height() + 8; }
  QRectF dataRect() const {
    const int c = captionHeight();
    return QRectF(0, c, width(), std::max(0, height() - c));
  }

 protected:
  void paintEvent(QPaintEvent*) override;
  void wheelEvent(QWheelEvent* e) override {
    m_viewer->paneWheel(this, e->position(), e->angleDelta().y(),
                        (e->modifiers() & Qt::ControlModifier) != 0);
    e->accept();
  }
  void mousePressEvent(QMouseEvent* e) override {
    if (e->button() == Qt::LeftButton || e->button() == Qt::MiddleButton) {
      m_drag_from = m_press_at = e->position();
      m_dragging = true;
      m_moved = false;
      setCursor(Qt::ClosedHandCursor);
    }
    e->accept();
  }
  void mouseMoveEvent(QMouseEvent* e) override {
    if (m_dragging) {
      if ((e->position() - m_press_at).manhattanLength() > kClickSlopPx) m_moved = true;
      if (m_moved) {
        m_viewer->panePan(e->position() - m_drag_from);
        m_drag_from = e->position();
      }
    }
    m_viewer->paneHover(this, e->position());
  }
  void mouseReleaseEvent(QMouseEvent* e) override {
    if (m_dragging && !m_moved && e->button() == Qt::LeftButton)
      m_viewer->paneClicked(this, e->position());
    m_dragging = false;
    unsetCursor();
  }
  void mouseDoubleClickEvent(QMouseEvent* e) override {
    if (e->button() == Qt::LeftButton) m_viewer->fitView();
  }
  void leaveEvent(QEvent*) override { m_viewer->paneHover(this, std::nullopt); }

 private:
  const SliceLayer* layer(const SliceFrame& f) const {
    return m_index == 0 ? &f.reference : m_index == 1 ? &f.current : &f.difference;
  }
  QString caption() const {
    switch (m_index) {
      case 0:
        return SliceViewer::tr("Reference");
      case 1:
        return SliceViewer::tr("Current");
      default:
        return SliceViewer::tr("Difference (current %1 reference)").arg(kMinus);
    }
  }
  // Why the pane shows no data, or an empty string.
  QString emptyMessage(const SliceFrame* f) const;

  SliceViewer* m_viewer;
  int m_index;
  QPointF m_drag_from, m_press_at;
  bool m_dragging = false, m_moved = false;
};

QString SlicePane::emptyMessage(const SliceFrame* f) const {
  const bool has_ref = m_viewer->m_reference != nullptr, has_cur = m_viewer->m_current != nullptr;
  if (m_index == 0 && !has_ref) return SliceViewer::tr("No reference volume");
  if (m_index == 1 && !has_cur) return SliceViewer::tr("No current volume");
  if (m_index == 2) {
    if (!has_ref || !has_cur) return SliceViewer::tr("Needs a reference and a current volume");
    if (m_viewer->m_reference->config().voxel_size_m != m_viewer->m_current->config().voxel_size_m)
      return SliceViewer::tr("Voxel sizes differ (%1 cm and %2 cm): no difference")
          .arg(localNumber(m_viewer->m_reference->config().voxel_size_m * 100, 3, 'g'),
               localNumber(m_viewer->m_current->config().voxel_size_m * 100, 3, 'g'));
  }
  if (f == nullptr) return m_viewer->m_loading ? SliceViewer::tr("Loading…") : QString();
  if (!f->error.isEmpty()) return f->error;
  if (layer(*f)->empty()) return SliceViewer::tr("No data at this depth");
  return {};
}

void SlicePane::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const QPalette& pal = palette();
  const QRectF area = dataRect();
  const SliceFrame* f = m_viewer->m_frame.get();

  // Caption band above the area, never over it.
  p.fillRect(QRectF(0, 0, width(), area.top()), pal.window());
  QFont bold = font();
  bold.setBold(true);
  p.setFont(bold);
  p.setPen(pal.color(QPalette::WindowText));
  p.drawText(QRectF(4, 0, width() - 8, area.top()), Qt::AlignLeft | Qt::AlignVCenter,
             QFontMetrics(bold).elidedText(caption(), Qt::ElideRight, width() - 8));
  p.setFont(font());

  // Unobserved grey everywhere the volume holds nothing, as in every slice picture.
  p.fillRect(area, qcolour(kUnobservedRgb));
  p.save();
  p.setClipRect(area);
  const SliceLayer* l = f != nullptr ? layer(*f) : nullptr;
  if (l != nullptr && !l->empty() && f->error.isEmpty()) {
    // Only the visible pixels, each a crisp square.
    const QPointF tl = m_viewer->paneToWorld(this, area.topLeft());
    const QPointF br = m_viewer->paneToWorld(this, area.bottomRight());
    const int c0 = std::clamp(static_cast<int>(std::floor((tl.x() - l->x0) / l->pixel_m + 0.5)), 0,
                              l->width - 1);
    const int c1 = std::clamp(static_cast<int>(std::floor((br.x() - l->x0) / l->pixel_m + 0.5)), 0,
                              l->width - 1);
    const int r0 = std::clamp(static_cast<int>(std::floor((br.y() - l->y0) / l->pixel_m + 0.5)), 0,
                              l->height - 1);  // southmost area row in view
    const int r1 = std::clamp(static_cast<int>(std::floor((tl.y() - l->y0) / l->pixel_m + 0.5)), 0,
                              l->height - 1);
    const QRect source(c0, l->height - 1 - r1, c1 - c0 + 1, r1 - r0 + 1);
    const QPointF a = m_viewer->worldToPane(
        this, {l->x0 + (c0 - 0.5) * l->pixel_m, l->y0 + (r1 + 0.5) * l->pixel_m});
    const QPointF b = m_viewer->worldToPane(
        this, {l->x0 + (c1 + 0.5) * l->pixel_m, l->y0 + (r0 - 0.5) * l->pixel_m});
    p.setRenderHint(QPainter::SmoothPixmapTransform, false);
    p.drawImage(QRectF(a, b), l->image, source);
  }

  // Change outlines meeting this layer: a white halo under the kind colour.
  if (f != nullptr) {
    p.setRenderHint(QPainter::Antialiasing, true);
    // A box's footprint, outset a little, as a line of `width` on a white halo; returns it.
    const auto outline = [&](const Box3& box, const QColor& colour, double width,
                             Qt::PenStyle style) {
      QPolygonF poly;
      for (const QPointF& q : footprintXY(box))
        poly << m_viewer->worldToPane(this, q);
      poly = outsetConvex(poly, kOutlineOutsetPx);
      p.setBrush(Qt::NoBrush);
      p.setPen(QPen(QColor(255, 255, 255, 230), width + 2.5, Qt::SolidLine, Qt::RoundCap,
                    Qt::RoundJoin));
      p.drawPolygon(poly);
      p.setPen(QPen(colour, width, style, Qt::RoundCap, Qt::RoundJoin));
      p.drawPolygon(poly);
      return poly;
    };
    for (const DetectedChange& c : m_viewer->m_changes) {
      if (!meetsLayer(c, f->z_world, m_viewer->m_voxel_m)) continue;
      const bool selected = c.id == m_viewer->m_selected;
      const QPolygonF poly = outline(c.box, changeKindColour(c.kind), selected ? 3.5 : 2.0,
                                     selected ? Qt::SolidLine : Qt::DashLine);
      // The id beside the outline's top-right corner, on a halo.
      const QRectF bb = poly.boundingRect();
      const QString id = QString::number(c.id);
      QFont f_id = font();
      f_id.setBold(true);
      QPainterPath path;
      path.addText(bb.right() + 4, bb.top() + QFontMetrics(f_id).ascent(), f_id, id);
      p.setPen(QPen(Qt::white, 3));
      p.drawPath(path);
      p.fillPath(path, changeKindColour(c.kind));
    }
    // A dismissed change looked at: grey and dotted, on the same halo.
    if (const std::optional<DetectedChange>& c = m_viewer->m_dismissed;
        c && meetsLayer(*c, f->z_world, m_viewer->m_voxel_m))
      outline(c->box, QColor(90, 90, 90), 2.5, Qt::DotLine);
    p.setRenderHint(QPainter::Antialiasing, false);
  }

  // The point under the cursor in another pane, so that the three can be compared.
  if (const std::optional<QPointF> hover = m_viewer->hoverWorld();
      hover && m_viewer->m_hover_pane != m_index) {
    const QPointF c = m_viewer->worldToPane(this, *hover);
    for (const auto& [colour, pen_w] :
         {std::pair{QColor(Qt::white), 3}, std::pair{QColor(Qt::black), 1}}) {
      p.setPen(QPen(colour, pen_w));
      p.drawLine(c + QPointF(-9, 0), c + QPointF(-3, 0));
      p.drawLine(c + QPointF(3, 0), c + QPointF(9, 0));
      p.drawLine(c + QPointF(0, -9), c + QPointF(0, -3));
      p.drawLine(c + QPointF(0, 3), c + QPointF(0, 9));
    }
  }
  p.restore();

  // A message in the middle when there is nothing to show (or the slice is late).
  QString message = emptyMessage(f);
  if (message.isEmpty() && m_viewer->m_loading) message = SliceViewer::tr("Loading…");
  if (!message.isEmpty()) {
    const QRectF box = area.adjusted(12, 12, -12, -12);
    QRectF text_rect = p.boundingRect(box, Qt::AlignCenter | Qt::TextWordWrap, message);
    text_rect.adjust(-8, -5, 8, 5);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 215));
    p.drawRoundedRect(text_rect, 4, 4);
    p.setPen(QColor(40, 40, 40));
    p.drawText(box, Qt::AlignCenter | Qt::TextWordWrap, message);
  }
  p.setPen(pal.color(QPalette::Mid));
  p.setBrush(Qt::NoBrush);
  p.drawRect(area.adjusted(0, 0, -1, -1));
  p.end();
  m_viewer->panePainted(m_index, f);
}

// ---- the legend strip -------------------------------------------------------------------------

// Under each pane: the scale bar and north arrow (reference), the tsd colours (current) and the
// difference colours (difference), so that each legend sits below the picture it explains. Each
// has a caption line, a colour bar with a swatch beside it, and the values under the bar.
class SliceLegend : public QWidget {
 public:
  explicit SliceLegend(SliceViewer* viewer) : QWidget(viewer), m_viewer(viewer) {
    setFixedHeight(3 * fontMetrics().height() + 12);
  }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  struct Bar {
    QString caption, swatch;
    // Labels of the left end, the middle and the right end; the short forms are used when the
    // long ones do not fit the bar.
    QString left, centre, right, left_short, right_short;
    std::function<QColor(double)> colour;  // of t in [-1, 1]
  };
  void drawBar(QPainter& p, const QRectF& section, const Bar& bar) const;
  QRectF section(int i) const {
    const QWidget* pane = m_viewer->m_panes[i];
    const QPoint tl = pane->mapTo(m_viewer, QPoint(0, 0)) - mapTo(m_viewer, QPoint(0, 0));
    return QRectF(tl.x() + 4, 2, pane->width() - 8, height() - 4);
  }

  SliceViewer* m_viewer;
};

void SliceLegend::drawBar(QPainter& p, const QRectF& s, const Bar& b) const {
  const QFontMetrics fm(font());
  const QColor ink = palette().color(QPalette::WindowText);
  const double line = fm.height();
  p.setPen(palette().color(QPalette::PlaceholderText));
  p.drawText(QRectF(s.left(), s.top(), s.width(), line), Qt::AlignLeft | Qt::AlignVCenter,
             fm.elidedText(b.caption, Qt::ElideRight, static_cast<int>(s.width())));

  const double swatch_w = 12 + 5 + fm.horizontalAdvance(b.swatch);
  const QRectF bar(s.left(), s.top() + line + 3, std::max(60.0, s.width() - swatch_w - 14), 12);
  const int n = static_cast<int>(bar.width());
  for (int i = 0; i < n; ++i)
    p.fillRect(QRectF(bar.left() + i, bar.top(), 1, bar.height()),
               b.colour(-1.0 + 2.0 * (i + 0.5) / n));
  p.setPen(ink);
  p.setBrush(Qt::NoBrush);
  p.drawRect(bar);
  for (const double x : {bar.left(), bar.center().x(), bar.right()})
    p.drawLine(QPointF(x, bar.bottom()), QPointF(x, bar.bottom() + 3));

  // Labels: the long forms when they fit beside the middle one with a gap, else the short ends.
  const double gap = 10;
  const double half = bar.width() / 2 - fm.horizontalAdvance(b.centre) / 2.0;
  const bool long_fits =
      fm.horizontalAdvance(b.left) + gap <= half && fm.horizontalAdvance(b.right) + gap <= half;
  const QString left = long_fits ? b.left : b.left_short;
  const QString right = long_fits ? b.right : b.right_short;
  const QRectF labels(bar.left(), bar.bottom() + 4, bar.width(), line);
  p.drawText(labels, Qt::AlignLeft | Qt::AlignTop, left);
  p.drawText(labels, Qt::AlignRight | Qt::AlignTop, right);
  if (fm.horizontalAdvance(left) + gap <= half && fm.horizontalAdvance(right) + gap <= half)
    p.drawText(labels, Qt::AlignHCenter | Qt::AlignTop, b.centre);

  const QRectF sw(bar.right() + 14, bar.top(), 12, 12);
  p.fillRect(sw, qcolour(kUnobservedRgb));
  p.drawRect(sw);
  p.drawText(QRectF(sw.right() + 5, sw.top() - 4, s.right() - sw.right() - 5, sw.height() + 8),
             Qt::AlignLeft | Qt::AlignVCenter, b.swatch);
}

void SliceLegend::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().window());
  const QFontMetrics fm(font());
  const QColor ink = palette().color(QPalette::WindowText);
  const SliceViewer& v = *m_viewer;
  const double line = fm.height();

  // Scale bar (a round length of 1/5 .. 1/3 of the pane) and north arrow.
  {
    const QRectF s = section(0);
    const double width_m = v.m_panes[0]->width() / v.m_px_per_m;
    const double len_m = scaleBarLengthM(width_m);
    const double len_px = len_m * v.m_px_per_m;
    const QString label = len_m >= 1
                              ? SliceViewer::tr("%1 m").arg(localNumber(len_m, 4, 'g'))
                              : SliceViewer::tr("%1 cm").arg(localNumber(len_m * 100, 4, 'g'));
    p.setPen(palette().color(QPalette::PlaceholderText));
    p.drawText(QRectF(s.left(), s.top(), s.width(), line), Qt::AlignLeft | Qt::AlignVCenter,
               SliceViewer::tr("Scale"));
    const double y = s.top() + line + 3;
    p.setPen(ink);
    p.fillRect(QRectF(s.left(), y, len_px / 2, 8), ink);
    p.fillRect(QRectF(s.left() + len_px / 2, y, len_px / 2, 8), Qt::white);
    p.drawRect(QRectF(s.left(), y, len_px, 8));
    p.drawText(QRectF(s.left(), y + 12, len_px + 100, line), Qt::AlignLeft | Qt::AlignTop, label);
    // North arrow right of the bar, with its letter above.
    const double ax = s.left() + len_px + 36;
    QPainterPath arrow;
    arrow.moveTo(ax, y - 2);
    arrow.lineTo(ax - 6, y + line + 8);
    arrow.lineTo(ax, y + line + 3);
    arrow.lineTo(ax + 6, y + line + 8);
    arrow.closeSubpath();
    p.setRenderHint(QPainter::Antialiasing, true);
    p.fillPath(arrow, ink);
    p.setRenderHint(QPainter::Antialiasing, false);
    p.drawText(QRectF(ax - 20, s.top(), 40, line), Qt::AlignHCenter | Qt::AlignVCenter,
               SliceViewer::tr("N"));
    const QRectF note(ax + 16, y, s.right() - ax - 16, line + 8);
    p.setPen(palette().color(QPalette::PlaceholderText));
    p.drawText(note, Qt::AlignLeft | Qt::AlignVCenter,
               fm.elidedText(SliceViewer::tr("north up, east right"), Qt::ElideRight,
                             static_cast<int>(note.width())));
  }

  // The tsd colours: signed distance at the ends of the truncation band (millimetres).
  {
    const double t = v.m_frame && v.m_frame->reference_truncation_m > 0
                         ? v.m_frame->reference_truncation_m
                     : v.m_reference ? v.m_reference->config().truncation_m
                     : v.m_current   ? v.m_current->config().truncation_m
                                     : 0.06;
    const QString mm = QString::number(std::lround(t * 1000));
    Bar b;
    b.caption = SliceViewer::tr("Signed distance to the wall");
    b.swatch = SliceViewer::tr("unobserved");
    b.left = SliceViewer::tr("%1%2 mm rock").arg(kMinus).arg(mm);
    b.left_short = SliceViewer::tr("%1%2 mm").arg(kMinus).arg(mm);
    b.centre = SliceViewer::tr("wall");
    b.right = SliceViewer::tr("free +%1 mm").arg(mm);
    b.right_short = SliceViewer::tr("+%1 mm").arg(mm);
    b.colour = [](double x) { return qcolour(sliceColorRgb(static_cast<float>(x))); };
    drawBar(p, section(1), b);
  }

  // The difference colours: red for material gained, as in the developed view.
  {
    const double r = kSliceDifferenceRange_m;
    const QString mm = QString::number(std::lround(r * 1000));
    Bar b;
    b.caption = SliceViewer::tr("Current %1 reference, where both saw the voxel").arg(kMinus);
    b.swatch = SliceViewer::tr("not in both");
    b.left = SliceViewer::tr("%1%2 mm gain").arg(kMinus).arg(mm);
    b.left_short = SliceViewer::tr("%1%2 mm").arg(kMinus).arg(mm);
    b.centre = QStringLiteral("0");
    b.right = SliceViewer::tr("loss +%1 mm").arg(mm);
    b.right_short = SliceViewer::tr("+%1 mm").arg(mm);
    b.colour = [r](double x) {
      return qcolour(displacementColorRgb(static_cast<float>(-x * r), r));
    };
    drawBar(p, section(2), b);
  }
}

// ---- the viewer -------------------------------------------------------------------------------

SliceViewer::SliceViewer(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  m_loader = new SliceLoader(this);
  connect(m_loader, &SliceLoader::frameReady, this, &SliceViewer::frameReady);
  m_loading_timer = new QTimer(this);
  m_loading_timer->setSingleShot(true);
  m_loading_timer->setInterval(kLoadingDelayMs);
  connect(m_loading_timer, &QTimer::timeout, this, [this] {
    m_loading = true;
    updatePanes();
  });

  m_depth_title = new QLabel(this);
  m_depth_title->setObjectName(QStringLiteral("depthTitle"));
  QFont big = font();
  big.setPointSizeF(big.pointSizeF() * 1.7);
  big.setBold(true);
  m_depth_title->setFont(big);
  m_depth_title->setTextFormat(Qt::PlainText);

  m_hint = new QLabel(this);
  m_hint->setObjectName(QStringLiteral("stepHint"));
  m_hint->setWordWrap(true);
  m_hint->setForegroundRole(QPalette::PlaceholderText);

  m_spin = new QDoubleSpinBox(this);
  m_spin->setObjectName(QStringLiteral("depthSpin"));
  m_spin->setKeyboardTracking(false);
  m_spin->setAccelerated(true);
  m_spin_label = new QLabel(this);
  m_spin_label->setObjectName(QStringLiteral("depthLabel"));
  m_spin_label->setBuddy(m_spin);
  connect(m_spin, &QDoubleSpinBox::valueChanged, this, [this](double d) {
    const std::int64_t l = layerOfDepth(d);
    requestLayer(l, l - m_layer);
  });

  m_fit = new QPushButton(this);
  m_fit->setObjectName(QStringLiteral("fitButton"));
  connect(m_fit, &QPushButton::clicked, this, &SliceViewer::fitView);

  m_slider = new QSlider(Qt::Vertical, this);
  m_slider->setObjectName(QStringLiteral("depthSlider"));
  // Shallow at the top, as in the shaft; Up moves up (shallower).
  m_slider->setInvertedAppearance(true);
  m_slider->setInvertedControls(true);
  m_slider->setPageStep(kPageLayers);
  connect(m_slider, &QSlider::valueChanged, this, [this](int depth_layer) {
    const std::int64_t l = -static_cast<std::int64_t>(depth_layer);
    requestLayer(l, l - m_layer);
  });

  for (int i = 0; i < 3; ++i)
    m_panes[i] = new SlicePane(this, i);
  m_panes[0]->setObjectName(QStringLiteral("referencePane"));
  m_panes[1]->setObjectName(QStringLiteral("currentPane"));
  m_panes[2]->setObjectName(QStringLiteral("differencePane"));
  m_legend = new SliceLegend(this);
  m_legend->setObjectName(QStringLiteral("sliceLegend"));
  m_readout = new QLabel(this);
  m_readout->setObjectName(QStringLiteral("readout"));
  m_readout->setTextFormat(Qt::PlainText);
  m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_readout->setMinimumWidth(10);
  // One line always, so that the view does not jump when the text comes and goes.
  m_readout->setFixedHeight(m_readout->fontMetrics().height() + 4);

  auto* top = new QHBoxLayout;
  top->addWidget(m_depth_title);
  top->addSpacing(12);
  top->addWidget(m_hint, 1);
  top->addWidget(m_spin_label);
  top->addWidget(m_spin);
  top->addWidget(m_fit);
  auto* middle = new QHBoxLayout;
  middle->setSpacing(6);
  for (SlicePane* pane : m_panes)
    middle->addWidget(pane, 1);
  middle->addWidget(m_slider);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 4);
  layout->setSpacing(4);
  layout->addLayout(top);
  layout->addLayout(middle, 1);
  layout->addWidget(m_legend);
  layout->addWidget(m_readout);
  setMinimumSize(560, 320);
  retranslateUi();
}

SliceViewer::~SliceViewer() = default;

void SliceViewer::retranslateUi() {
  m_spin->setSuffix(tr(" m"));
  m_spin->setToolTip(tr("Depth below the collar"));
  m_spin_label->setText(tr("&Depth:"));
  m_fit->setText(tr("&Fit"));
  m_fit->setToolTip(tr("Show the whole shaft cross-section (double-click a pane)"));
  updateControls();  // the depth title, the hint and the slider's tooltip
  updatePanes();     // captions, messages, legend and readout are drawn from tr() as painted
}

void SliceViewer::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(event);
}

void SliceViewer::setVolumes(std::shared_ptr<const TsdVolume> reference,
                             std::shared_ptr<const TsdVolume> current) {
  const std::optional<double> keep = m_has_range ? std::optional<double>(depth()) : m_wanted_depth;
  m_reference = std::move(reference);
  m_current = std::move(current);
  m_frame.reset();
  m_has_range = false;
  const TsdVolume* lattice = m_reference ? m_reference.get() : m_current.get();
  m_voxel_m = lattice != nullptr ? lattice->config().voxel_size_m : 0.02;

  // The depth range and the xy extent of both volumes' blocks (world).
  double z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo;
  double x_lo = z_lo, x_hi = z_hi, y_lo = z_lo, y_hi = z_hi;
  for (const TsdVolume* v : {m_reference.get(), m_current.get()}) {
    if (v == nullptr) continue;
    if (const std::optional<LayerZRange> r = layerZRange(*v)) {
      z_lo = std::min(z_lo, r->z_min);
      z_hi = std::max(z_hi, r->z_max);
    }
    const double side = v->config().voxel_size_m * kBlockSide;
    for (const BlockIndex& b : v->blockIndices()) {
      const double x = v->origin().x() + side * b.x - 0.5 * v->config().voxel_size_m;
      const double y = v->origin().y() + side * b.y - 0.5 * v->config().voxel_size_m;
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x + side);
      y_lo = std::min(y_lo, y);
      y_hi = std::max(y_hi, y + side);
    }
  }
  if (std::isfinite(z_lo)) {
    m_min_layer = static_cast<std::int64_t>(std::llround(z_lo / m_voxel_m));
    m_max_layer = static_cast<std::int64_t>(std::llround(z_hi / m_voxel_m));
    m_has_range = true;
    m_world_bounds = QRectF(QPointF(x_lo, y_lo), QPointF(x_hi, y_hi));
  } else {
    m_min_layer = m_max_layer = 0;
    m_world_bounds = QRectF(-3, -3, 6, 6);
  }
  m_loader->setVolumes(m_reference, m_current, m_voxel_m);
  m_layer = m_max_layer;  // the top
  if (keep && m_has_range) m_layer = std::clamp(layerOfDepth(*keep), m_min_layer, m_max_layer);
  m_wanted_depth.reset();
  fitView();
  updateControls();
  const std::int64_t l = m_layer;
  if (!m_has_range) {
    m_layer = 0;
    updatePanes();
    updateReadout();
    return;
  }
  m_layer = std::numeric_limits<std::int64_t>::min();  // force the request and the signal
  requestLayer(l, 0);
}

void SliceViewer::setChangeMarkers(std::vector<DetectedChange> changes) {
  m_changes = std::move(changes);
  updatePanes();
}

void SliceViewer::setSelectedChange(int id) {
  if (id == m_selected) return;
  m_selected = id;
  updatePanes();
}

void SliceViewer::showChange(int id) {
  const auto it = std::find_if(m_changes.begin(), m_changes.end(),
                               [id](const DetectedChange& c) { return c.id == id; });
  setSelectedChange(id);
  if (it != m_changes.end()) frameBox(it->box);
}

void SliceViewer::showDismissed(std::optional<DetectedChange> change) {
  m_dismissed = std::move(change);
  if (m_dismissed) {
    m_selected = 0;
    frameBox(m_dismissed->box);
  }
  updatePanes();
}

void SliceViewer::frameBox(const Box3& box) {
  // Centred, with a window of four footprints (at least 2.5 m) across when the view shows more
  // than twice that: the change and the wall around it, not the whole shaft.
  const QRectF fp = footprintXY(box).boundingRect();
  const double window_m = std::max(kChangeWindowM, 4 * std::max(fp.width(), fp.height()));
  const QRectF d = m_panes[0]->dataRect();
  const double want = std::min(d.width(), d.height()) / window_m;
  if (m_px_per_m < 0.5 * want) m_px_per_m = std::min(want, kMaxPixelsPerVoxel / m_voxel_m);
  centreOn(fp.center().x(), fp.center().y());
  setDepth(-box.center.z());
}

double SliceViewer::depth() const {
  return m_has_range ? depthOfLayer(m_layer) : m_wanted_depth.value_or(0.0);
}
double SliceViewer::minimumDepth() const {
  return depthOfLayer(m_max_layer);
}
double SliceViewer::maximumDepth() const {
  return depthOfLayer(m_min_layer);
}

std::int64_t SliceViewer::layerOfDepth(double depth_m) const {
  return static_cast<std::int64_t>(std::llround(-depth_m / m_voxel_m));
}

void SliceViewer::setDepth(double depth_m) {
  if (!std::isfinite(depth_m)) return;
  if (!m_has_range) {
    m_wanted_depth = depth_m;
    return;
  }
  const std::int64_t l = layerOfDepth(depth_m);
  requestLayer(l, l - m_layer);
}

void SliceViewer::requestLayer(std::int64_t layer, std::int64_t step) {
  if (!m_has_range) return;
  layer = std::clamp(layer, m_min_layer, m_max_layer);
  if (layer == m_layer) {
    updateControls();  // a spin box or slider value that snapped to the same layer
    return;
  }
  m_layer = layer;
  m_request_ns = nowNs();
  m_shown_pending = true;
  if (!m_loading) m_loading_timer->start();
  updateControls();
  Q_EMIT depthChanged(depth());
  m_loader->request(layer, std::clamp<std::int64_t>(step, -kPageLayers, kPageLayers), m_min_layer,
                    m_max_layer);
}

void SliceViewer::frameReady(std::shared_ptr<const SliceFrame> frame) {
  if (frame->layer != m_layer) return;  // SliceLoader only announces the newest; be sure
  m_frame = std::move(frame);
  m_loading_timer->stop();
  m_loading = false;
  m_painted_mask = 0;
  updatePanes();
  if (m_shown_pending && !isVisible()) {
    // Nothing will be painted; the frame is as shown as it gets.
    m_shown_pending = false;
    Q_EMIT sliceShown(depth(), static_cast<double>(nowNs() - m_request_ns) * 1e-6);
  }
}

void SliceViewer::panePainted(int pane_index, const SliceFrame* frame) {
  if (!m_shown_pending || frame == nullptr || frame != m_frame.get()) return;
  m_painted_mask |= 1 << pane_index;
  int needed = 0;
  for (int i = 0; i < 3; ++i)
    if (m_panes[i]->isVisible() && !m_panes[i]->size().isEmpty()) needed |= 1 << i;
  if ((m_painted_mask & needed) != needed) return;
  m_shown_pending = false;
  Q_EMIT sliceShown(depth(), static_cast<double>(nowNs() - m_request_ns) * 1e-6);
}

void SliceViewer::updateControls() {
  const bool on = m_has_range;
  m_spin->setEnabled(on);
  m_slider->setEnabled(on);
  m_fit->setEnabled(on);
  {
    const QSignalBlocker b1(m_spin), b2(m_slider);
    m_spin->setDecimals(m_voxel_m >= 0.01 ? 2 : 3);
    m_spin->setSingleStep(m_voxel_m);
    m_spin->setRange(minimumDepth(), maximumDepth());
    m_spin->setValue(depth());
    m_slider->setRange(static_cast<int>(-m_max_layer), static_cast<int>(-m_min_layer));
    m_slider->setValue(static_cast<int>(-m_layer));
  }
  const int decimals = m_voxel_m >= 0.01 ? 2 : 3;
  m_depth_title->setText(on ? tr("Depth %1 m").arg(localNumber(depth(), decimals))
                            : tr("No volume"));
  const QString layer_m = m_voxel_m >= 0.01
                              ? tr("%1 cm").arg(localNumber(m_voxel_m * 100, 3, 'g'))
                              : tr("%1 mm").arg(localNumber(m_voxel_m * 1000, 3, 'g'));
  m_hint->setText(tr("Wheel, %1%2: 1 layer (%3)  ·  PgUp/PgDn: %4 layers (%5 m)  ·  "
                     "Ctrl+wheel: zoom  ·  drag: pan")
                      .arg(QChar(0x2191))
                      .arg(QChar(0x2193))
                      .arg(layer_m)
                      .arg(kPageLayers)
                      .arg(localNumber(kPageLayers * m_voxel_m, 3, 'g')));
  m_slider->setToolTip(
      on ? tr("Depth %1 to %2 m")
               .arg(localNumber(minimumDepth(), decimals), localNumber(maximumDepth(), decimals))
         : tr("Depth"));
}

void SliceViewer::updatePanes() {
  for (SlicePane* pane : m_panes)
    pane->update();
  m_legend->update();
  updateReadout();
}

std::optional<QPointF> SliceViewer::hoverWorld() const {
  if (!m_hover_pos || m_hover_pane < 0) return std::nullopt;
  return paneToWorld(m_panes[m_hover_pane], *m_hover_pos);
}

QString SliceViewer::readoutText() const {
  return m_readout_text;
}

void SliceViewer::setReadout(const QString& text) {
  m_readout_text = text;
  // Elided to the width, with the whole text as the tooltip.
  m_readout->setText(
      m_readout->fontMetrics().elidedText(text, Qt::ElideRight, std::max(10, m_readout->width())));
  m_readout->setToolTip(text);
}

void SliceViewer::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  setReadout(m_readout_text);
}

void SliceViewer::updateReadout() {
  const std::optional<QPointF> hover = hoverWorld();
  if (!hover) {
    setReadout(m_has_range ? tr("Point at a pane for the values under the cursor.") : QString());
    return;
  }
  const QPointF w = *hover;
  auto num = [](double v) { return localSignedNumber(v, 3, false); };
  QString text = tr("x %1 m, y %2 m").arg(num(w.x()), num(w.y()));
  const SliceFrame* f = m_frame.get();
  auto value = [&](const SliceLayer& l, bool exists, double truncation_m) {
    if (!exists) return tr("none");
    const float v =
        f != nullptr ? l.valueAt(w.x(), w.y()) : std::numeric_limits<float>::quiet_NaN();
    if (std::isnan(v)) return tr("unobserved");
    QString s = signedMm(v);
    if (truncation_m > 0 && std::abs(static_cast<double>(v)) >= 0.999 * truncation_m)
      s += tr(" (truncated)");
    return s;
  };
  text += QStringLiteral("   ") +
          tr("reference %1")
              .arg(value(f ? f->reference : SliceLayer{}, m_reference != nullptr,
                         f ? f->reference_truncation_m : 0));
  text +=
      QStringLiteral("   ") + tr("current %1")
                                  .arg(value(f ? f->current : SliceLayer{}, m_current != nullptr,
                                             f ? f->current_truncation_m : 0));
  if (f != nullptr && f->has_difference) {
    const float d = f->difference.valueAt(w.x(), w.y());
    QString s = std::isnan(d) ? tr("not seen by both") : signedMm(d);
    if (!std::isnan(d) && std::abs(static_cast<double>(d)) >= 0.0005)
      s += d < 0 ? tr(" (gain)") : tr(" (loss)");
    text += QStringLiteral("   ") + tr("difference %1").arg(s);
  }
  if (const int id = changeAt(w); id != 0) text += QStringLiteral("   ") + tr("change %1").arg(id);
  setReadout(text);
}

// ---- the shared view --------------------------------------------------------------------------

QPointF SliceViewer::paneToWorld(const SlicePane* pane, QPointF pos) const {
  const QPointF c = pane->dataRect().center();
  return {m_centre.x() + (pos.x() - c.x()) / m_px_per_m,
          m_centre.y() - (pos.y() - c.y()) / m_px_per_m};
}

QPointF SliceViewer::worldToPane(const SlicePane* pane, QPointF xy) const {
  const QPointF c = pane->dataRect().center();
  return {c.x() + (xy.x() - m_centre.x()) * m_px_per_m,
          c.y() - (xy.y() - m_centre.y()) * m_px_per_m};
}

QPointF SliceViewer::mapFromWorld(Pane pane, double x_world, double y_world) const {
  const SlicePane* p = m_panes[static_cast<int>(pane)];
  return worldToPane(p, {x_world, y_world}) + QPointF(p->mapTo(this, QPoint(0, 0)));
}

QPointF SliceViewer::mapToWorld(Pane pane, const QPointF& viewer_pos) const {
  const SlicePane* p = m_panes[static_cast<int>(pane)];
  return paneToWorld(p, viewer_pos - QPointF(p->mapTo(this, QPoint(0, 0))));
}

void SliceViewer::fitView() {
  const QRectF b = m_world_bounds;
  m_centre = b.center();
  const QRectF d = m_panes[0]->dataRect();
  const double w = std::max(50.0, d.width() * (1 - 2 * kFitMargin));
  const double h = std::max(50.0, d.height() * (1 - 2 * kFitMargin));
  m_px_per_m = std::max(
      1e-3, std::min(w / std::max(b.width(), m_voxel_m), h / std::max(b.height(), m_voxel_m)));
  updatePanes();
}

void SliceViewer::centreOn(double x_world, double y_world) {
  m_centre = QPointF(x_world, y_world);
  updatePanes();
}

void SliceViewer::setZoom(double pixels_per_metre) {
  if (!(pixels_per_metre > 0) || !std::isfinite(pixels_per_metre)) return;
  m_px_per_m = std::min(pixels_per_metre, kMaxPixelsPerVoxel / m_voxel_m);
  updatePanes();
}

void SliceViewer::zoomAbout(SlicePane* pane, QPointF pos, double factor) {
  const QPointF w = paneToWorld(pane, pos);
  const QRectF d = pane->dataRect();
  const double fit_w = d.width() / std::max(m_world_bounds.width(), m_voxel_m);
  const double lo = 0.25 * fit_w, hi = kMaxPixelsPerVoxel / m_voxel_m;
  const double s = std::clamp(m_px_per_m * factor, std::min(lo, hi), hi);
  const QPointF c = d.center();
  m_px_per_m = s;
  m_centre = QPointF(w.x() - (pos.x() - c.x()) / s, w.y() + (pos.y() - c.y()) / s);
  updatePanes();
}

void SliceViewer::paneWheel(SlicePane* pane, QPointF pos, int angle_delta_y, bool zoom) {
  m_wheel_accumulator += angle_delta_y;
  const int notches = m_wheel_accumulator / 120;
  if (notches == 0) return;
  m_wheel_accumulator -= notches * 120;
  if (zoom)
    zoomAbout(pane, pos, std::pow(kZoomStep, notches));
  else
    stepLayers(notches);  // wheel away from the user: up the shaft, as a page scrolls up
}

void SliceViewer::panePan(QPointF delta_px) {
  m_centre -= QPointF(delta_px.x() / m_px_per_m, -delta_px.y() / m_px_per_m);
  updatePanes();
}

void SliceViewer::paneHover(SlicePane* pane, std::optional<QPointF> pos) {
  if (pos && pane->dataRect().contains(*pos)) {
    m_hover_pos = *pos;
    m_hover_pane = pane->index();
  } else {
    m_hover_pos.reset();
    m_hover_pane = -1;
  }
  updatePanes();
}

int SliceViewer::changeAt(QPointF xy) const {
  if (!m_frame) return 0;
  for (const DetectedChange& c : m_changes)
    if (meetsLayer(c, m_frame->z_world, m_voxel_m) &&
        footprintXY(c.box).containsPoint(xy, Qt::OddEvenFill))
      return c.id;
  return 0;
}

void SliceViewer::paneClicked(SlicePane* pane, QPointF pos) {
  setFocus(Qt::MouseFocusReason);
  const int id = changeAt(paneToWorld(pane, pos));
  if (id == 0) return;
  setSelectedChange(id);
  Q_EMIT changeClicked(id);
}

void SliceViewer::keyPressEvent(QKeyEvent* event) {
  switch (event->key()) {
    case Qt::Key_Up:
      stepLayers(1);
      break;
    case Qt::Key_Down:
      stepLayers(-1);
      break;
    case Qt::Key_PageUp:
      stepLayers(kPageLayers);
      break;
    case Qt::Key_PageDown:
      stepLayers(-kPageLayers);
      break;
    case Qt::Key_Home:
      requestLayer(m_max_layer, 1);
      break;
    case Qt::Key_End:
      requestLayer(m_min_layer, -1);
      break;
    default:
      QWidget::keyPressEvent(event);
      return;
  }
  event->accept();
}

}  // namespace sw::ui
