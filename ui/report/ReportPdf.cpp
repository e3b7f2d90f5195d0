#include "ui/report/ReportPdf.h"

#include <QBuffer>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QImage>
#include <QImageReader>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>

#include "core/change/ReviewFile.h"
#include "ui/ChangeKindColour.h"
#include "ui/report/ReportFigures.h"

namespace sw::ui {
namespace {

// changes.json's registration_source in words; another value (a newer writer's) as it stands.
QString registrationSource(const std::string& source) {
  if (source == "measured") return ReportPdf::tr("measured");
  if (source == "given") return ReportPdf::tr("given");
  return QString::fromStdString(source);
}

const QColor kInk(30, 30, 30);
const QColor kMuted(100, 100, 100);
const QColor kRule(170, 170, 170);
const QColor kHeaderFill(232, 236, 241);
const QColor kStripe(246, 247, 249);
const QColor kNoticeFill(255, 243, 205);
const QColor kNoticeRule(214, 160, 20);
const QColor kAccent(30, 70, 120);
const QColor kSevere(170, 25, 25);

QString qs(const std::string& s) {
  return QString::fromStdString(s);
}

// Long unbroken tokens (hashes, paths) get break opportunities (zero-width spaces) after each
// '/' and every 16 characters, so that word wrapping does not clip them at the column's edge.
QString breakable(const QString& text) {
  constexpr int kRun = 16;
  QString out;
  int run = 0;
  for (const QChar ch : text) {
    out += ch;
    if (ch.isSpace()) {
      run = 0;
      continue;
    }
    if (ch == QLatin1Char('/') || ++run >= kRun) {
      out += QChar(0x200B);
      run = 0;
    }
  }
  return out;
}

// "2026-05-06T10:02:00Z" as "2026-05-06 10:02 UTC"; anything else as it is.
QString decidedAt(const std::string& iso) {
  const QDateTime t = QDateTime::fromString(qs(iso), Qt::ISODate);
  if (!t.isValid()) return qs(iso);
  return t.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm")) + QStringLiteral(" UTC");
}

struct Column {
  QString title;
  double fraction;  // of the table's width
  Qt::Alignment align = Qt::AlignLeft;
};

struct Cell {
  Cell(QString t = {}, std::optional<QColor> c = std::nullopt, bool b = false, QString s = {})
      : text(std::move(t)), colour(c), bold(b), sub(std::move(s)) {}
  QString text;
  std::optional<QColor> colour;  // text colour
  bool bold = false;
  QString sub;  // a second line in smaller muted type (a unit, a key), may be empty
};

struct Table {
  std::vector<Column> columns;
  std::vector<std::vector<Cell>> rows;
  double font_pt = 8.5;
  double width = 1.0;     // of the content width, from its left edge
  bool sub_mono = false;  // the cells' second lines in the monospaced face
};

// A key and its value beside it; `mono` is a line in the monospaced face under the value (a
// hash), and may be the whole value.
struct KeyValue {
  QString key, value, mono;
};

// Page geometry, fonts and the running cursor; starts new pages and draws the footer of each.
class Composer {
 public:
  Composer(QPdfWriter& writer, QPainter& painter, int dpi, QString footer_left,
           QString fingerprint12, int total_pages, bool dry)
      : m_writer(writer),
        m_p(painter),
        m_dpi(dpi),
        m_footer_left(std::move(footer_left)),
        m_fingerprint12(std::move(fingerprint12)),
        m_total(total_pages),
        m_dry(dry) {
    const double w = writer.width(), h = writer.height();
    m_content = QRectF(mm(20), mm(18), w - mm(40), h - mm(18) - mm(22));
    m_y = m_content.top();
  }

  double mm(double v) const { return v * m_dpi / 25.4; }
  double pt(double v) const { return v * m_dpi / 72.0; }
  const QRectF& content() const { return m_content; }
  double y() const { return m_y; }
  void setY(double y) { m_y = y; }
  void space(double h) { m_y += h; }
  double remaining() const { return m_content.bottom() - m_y; }
  bool atTop() const { return m_y <= m_content.top() + 1; }
  int page() const { return m_page; }
  QPainter& painter() { return m_p; }
  bool dry() const { return m_dry; }

  QFont font(double size_pt, bool bold = false, bool mono = false) const {
    QFont f(mono ? QStringLiteral("DejaVu Sans Mono") : QStringLiteral("DejaVu Sans"));
    f.setPointSizeF(size_pt);
    f.setBold(bold);
    // Any letter spacing other than none makes Qt's shaper leave out the ligatures (fi, fl,
    // ff): with them pdftotext and a reader's search see "conﬁrmed" for "confirmed". A
    // hundredth of a point is invisible.
    f.setLetterSpacing(QFont::AbsoluteSpacing, pt(0.01));
    return f;
  }

  void newPage() {
    footer();
    m_writer.newPage();
    ++m_page;
    m_y = m_content.top();
  }
  void ensure(double h) {
    if (m_y + h > m_content.bottom() && !atTop()) newPage();
  }
  void finish() { footer(); }

  double textHeight(const QString& text, const QFont& f, double width) const {
    if (text.isEmpty()) return 0;
    const QFontMetricsF fm(f, &m_writer);
    return fm.boundingRect(QRectF(0, 0, width, 1e7), Qt::TextWordWrap, text).height();
  }

  void paragraph(const QString& text, const QFont& f, const QColor& colour = kInk,
                 double after_pt = 5) {
    const double h = textHeight(text, f, m_content.width());
    ensure(h);
    m_p.setFont(f);
    m_p.setPen(colour);
    m_p.drawText(QRectF(m_content.left(), m_y, m_content.width(), h), Qt::TextWordWrap, text);
    m_y += h + pt(after_pt);
  }

  // A section heading, kept with at least `keep_mm` of what follows.
  void heading(const QString& text, int level, double keep_mm = 40) {
    const QFont f = font(level == 1 ? 15 : 11.5, true);
    const double h = textHeight(text, f, m_content.width());
    ensure(h + mm(keep_mm));
    if (!atTop()) m_y += pt(level == 1 ? 10 : 6);
    m_p.setFont(f);
    m_p.setPen(level == 1 ? kAccent : kInk);
    m_p.drawText(QRectF(m_content.left(), m_y, m_content.width(), h), Qt::TextWordWrap, text);
    m_y += h + pt(2);
    if (level == 1) {
      m_p.setPen(QPen(kAccent, pt(0.8)));
      m_p.drawLine(QPointF(m_content.left(), m_y), QPointF(m_content.right(), m_y));
      m_y += pt(6);
    } else {
      m_y += pt(3);
    }
  }

  // Key-value rows: keys in a column of `key_mm`, values wrapped beside them.
  void keyValues(const std::vector<KeyValue>& rows, double key_mm = 45, double size_pt = 10,
                 double left = -1, double width = -1) {
    const double x = left < 0 ? m_content.left() : left;
    const double w = width < 0 ? m_content.width() : width;
    const QFont kf = font(size_pt, true), vf = font(size_pt), mf = font(size_pt - 2, false, true);
    for (const KeyValue& row : rows) {
      const double vw = w - mm(key_mm);
      const QString shown = breakable(row.value);
      const QString mono = breakable(row.mono);
      const double vh = textHeight(shown, vf, vw);
      const double mh = textHeight(mono, mf, vw);
      const double h = std::max(textHeight(row.key, kf, mm(key_mm) - mm(2)), vh + mh);
      ensure(h);
      m_p.setPen(kMuted);
      m_p.setFont(kf);
      m_p.drawText(QRectF(x, m_y, mm(key_mm) - mm(2), h), Qt::TextWordWrap, row.key);
      m_p.setPen(kInk);
      m_p.setFont(vf);
      if (!shown.isEmpty())
        m_p.drawText(QRectF(x + mm(key_mm), m_y, vw, vh), Qt::TextWordWrap, shown);
      if (!mono.isEmpty()) {
        m_p.setFont(mf);
        // A hash alone is set on the value's baseline.
        const double dy = shown.isEmpty() ? QFontMetricsF(vf, &m_writer).ascent() -
                                                QFontMetricsF(mf, &m_writer).ascent()
                                          : vh + pt(1);
        m_p.drawText(QRectF(x + mm(key_mm), m_y + dy, vw, mh), Qt::TextWordWrap, mono);
      }
      m_y += h + pt(2.5);
    }
  }

  void notice(const QString& text) {
    const QFont f = font(10);
    const double pad = mm(3);
    const double h = textHeight(text, f, m_content.width() - 2 * pad - mm(2)) + 2 * pad;
    ensure(h);
    const QRectF r(m_content.left(), m_y, m_content.width(), h);
    m_p.fillRect(r, kNoticeFill);
    m_p.fillRect(QRectF(r.left(), r.top(), mm(1.2), r.height()), kNoticeRule);
    m_p.setFont(f);
    m_p.setPen(kInk);
    m_p.drawText(r.adjusted(pad + mm(2), pad, -pad, -pad), Qt::TextWordWrap, text);
    m_y += h + pt(8);
  }

  void table(const Table& t) {
    const QFont body = font(t.font_pt), bold = font(t.font_pt, true);
    const QFont sub = font(t.font_pt - 1.5, false, t.sub_mono);
    const double pad_x = mm(1.2), pad_y = mm(0.9);
    const double table_w = m_content.width() * t.width;
    std::vector<double> xs, ws;
    double x = m_content.left();
    for (const Column& c : t.columns)
      ws.push_back(c.fraction * table_w);
    fitColumns(t, body, bold, sub, pad_x, ws);
    for (const double w : ws) {
      xs.push_back(x);
      x += w;
    }
    const auto cellHeights = [&](const Cell& cell, const QFont& f, double w) {
      const double th = textHeight(cell.text, cell.bold ? bold : f, w);
      return std::pair{th, textHeight(cell.sub, sub, w)};
    };
    const auto rowHeight = [&](const std::vector<Cell>& cells, const QFont& f) {
      double h = 0;
      for (std::size_t i = 0; i < cells.size() && i < ws.size(); ++i) {
        const auto [th, sh] = cellHeights(cells[i], f, ws[i] - 2 * pad_x);
        h = std::max(h, th + sh);
      }
      return h + 2 * pad_y;
    };
    std::vector<Cell> header;
    for (const Column& c : t.columns)
      header.push_back({c.title, std::nullopt, true});
    const double header_h = rowHeight(header, bold);
    const auto drawRow = [&](const std::vector<Cell>& cells, double h, const QFont& f,
                             std::optional<QColor> fill) {
      if (fill) m_p.fillRect(QRectF(m_content.left(), m_y, table_w, h), *fill);
      for (std::size_t i = 0; i < cells.size() && i < ws.size(); ++i) {
        const Cell& cell = cells[i];
        const double cw = ws[i] - 2 * pad_x;
        const auto [th, sh] = cellHeights(cell, f, cw);
        const int align = Qt::TextWordWrap | t.columns[i].align | Qt::AlignTop;
        m_p.setFont(cell.bold ? bold : f);
        m_p.setPen(cell.colour.value_or(kInk));
        m_p.drawText(QRectF(xs[i] + pad_x, m_y + pad_y, cw, th), align, cell.text);
        if (!cell.sub.isEmpty()) {
          m_p.setFont(sub);
          m_p.setPen(kMuted);
          m_p.drawText(QRectF(xs[i] + pad_x, m_y + pad_y + th, cw, sh), align, cell.sub);
        }
      }
      m_y += h;
    };
    const auto rule = [&] {
      m_p.setPen(QPen(kRule, pt(0.6)));
      m_p.drawLine(QPointF(m_content.left(), m_y), QPointF(m_content.left() + table_w, m_y));
    };
    const auto drawHeader = [&] {
      drawRow(header, header_h, bold, kHeaderFill);
      rule();
    };
    const double first_h = t.rows.empty() ? 0 : rowHeight(t.rows.front(), body);
    ensure(header_h + first_h);
    drawHeader();
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const double h = rowHeight(t.rows[r], body);
      if (m_y + h > m_content.bottom()) {
        rule();
        newPage();
        drawHeader();  // the header row again on every page the table continues on
      }
      drawRow(t.rows[r], h, body, r % 2 == 1 ? std::optional<QColor>(kStripe) : std::nullopt);
    }
    rule();
    m_y += pt(8);
  }

  // An image fitted into `box` (keeping its aspect), top-aligned and centred; returns the rect.
  QRectF image(const QImage& img, const QRectF& box) {
    if (img.isNull()) return {};
    const double s = std::min(box.width() / img.width(), box.height() / img.height());
    const QRectF r(box.left() + (box.width() - img.width() * s) / 2, box.top(), img.width() * s,
                   img.height() * s);
    if (!m_dry) m_p.drawImage(r, img);
    m_p.setPen(QPen(kRule, pt(0.4)));
    m_p.setBrush(Qt::NoBrush);
    m_p.drawRect(r);
    return r;
  }

  // The height of `img` fitted into `box`.
  static double fittedHeight(QSize img, const QSizeF& box) {
    if (img.isEmpty()) return 0;
    return img.height() * std::min(box.width() / img.width(), box.height() / img.height());
  }

 private:
  QPdfWriter& m_writer;
  QPainter& m_p;
  int m_dpi;
  QString m_footer_left, m_fingerprint12;
  int m_total;
  bool m_dry;
  QRectF m_content;
  double m_y = 0;
  int m_page = 1;

  // Widens the columns too narrow for their longest word (a translation's, a bold header's) at
  // the expense of those with room to spare, so that no word is cut or runs into its neighbour.
  void fitColumns(const Table& t, const QFont& body, const QFont& bold, const QFont& sub,
                  double pad_x, std::vector<double>& ws) const {
    const auto widest = [&](const QString& text, const QFont& f) {
      const QFontMetricsF fm(f, &m_writer);
      double w = 0;
      for (const QString& line : text.split(QLatin1Char('\n')))
        for (const QString& word : line.split(QLatin1Char(' '), Qt::SkipEmptyParts))
          w = std::max(w, fm.horizontalAdvance(word));
      return w;
    };
    std::vector<double> need(ws.size(), 0);
    for (std::size_t i = 0; i < ws.size(); ++i) {
      need[i] = widest(t.columns[i].title, bold);
      for (const std::vector<Cell>& row : t.rows) {
        if (i >= row.size()) continue;
        need[i] = std::max(
            {need[i], widest(row[i].text, row[i].bold ? bold : body), widest(row[i].sub, sub)});
      }
      need[i] = need[i] * 1.02 + 2 * pad_x;
    }
    double deficit = 0, slack = 0;
    for (std::size_t i = 0; i < ws.size(); ++i) {
      deficit += std::max(0.0, need[i] - ws[i]);
      slack += std::max(0.0, ws[i] - need[i]);
    }
    if (deficit <= 0 || slack <= 0) return;
    const double take = std::min(1.0, deficit / slack);
    for (std::size_t i = 0; i < ws.size(); ++i)
      ws[i] = ws[i] < need[i]
                  ? (deficit <= slack ? need[i] : ws[i] + (need[i] - ws[i]) * slack / deficit)
                  : ws[i] - (ws[i] - need[i]) * take;
  }

  // The site (elided to what is left) on the left, the fingerprint and the page on the right.
  void footer() {
    const QFont f = font(7.5);
    const QFontMetricsF fm(f, &m_writer);
    const double y = m_content.bottom() + mm(8);
    m_p.setPen(QPen(kRule, pt(0.5)));
    m_p.drawLine(QPointF(m_content.left(), y), QPointF(m_content.right(), y));
    m_p.setFont(f);
    m_p.setPen(kMuted);
    const double base = y + mm(1.5) + fm.ascent();
    const QString right = ReportPdf::tr("Fingerprint %1").arg(m_fingerprint12) +
                          QStringLiteral("  ·  ") +
                          ReportPdf::tr("Page %1 of %2").arg(m_page).arg(m_total);
    const double right_w = fm.horizontalAdvance(right);
    m_p.drawText(QPointF(m_content.left(), base),
                 fm.elidedText(m_footer_left, Qt::ElideRight, m_content.width() - right_w - mm(8)));
    m_p.drawText(QPointF(m_content.right() - right_w, base), right);
  }
};

QImage loadImage(const std::filesystem::path& p) {
  if (p.empty()) return {};
  QImageReader reader(QString::fromStdString(p.string()));
  return reader.read();
}

// A figure of a change's page: an image file, or a picture drawn for the box it gets.
struct Figure {
  QImage image;                       // fixed aspect (a file)
  std::function<QImage(QSize)> draw;  // or drawn to the box's size
  QString caption;
  int span = 1;  // in thirds of the content width
  bool present() const { return !image.isNull() || static_cast<bool>(draw); }
};

// The report's body, drawn once to count the pages and once for real.
class Writer {
 public:
  Writer(const ReportData& d, const std::vector<ChangePatch>& patches, const ReportPdfOptions& o,
         QDateTime made_at)
      : m_d(d), m_patches(patches), m_o(o), m_loc(o.locale), m_made_at(std::move(made_at)) {}

  int draw(QPdfWriter& writer, int total_pages, bool dry) const {
    QPainter painter(&writer);
    if (!painter.isActive()) throw std::runtime_error("cannot paint on the PDF");
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    QString left = ReportPdf::tr("ShaftWatch inspection report");
    if (!m_d.title_site.empty())
      left = qs(m_d.title_site) + QStringLiteral("  ·  ") + ReportPdf::tr("Inspection report");
    Composer c(writer, painter, m_o.resolution_dpi, left, qs(m_d.fingerprint.substr(0, 12)),
               total_pages, dry);
    m_section = 0;
    cover(c);
    c.newPage();
    registration(c);
    c.newPage();
    summary(c);
    findings(c);
    location(c);
    confirmed(c);
    rejected(c);
    signOff(c);
    c.finish();
    painter.end();
    return c.page();
  }

 private:
  const ReportData& m_d;
  const std::vector<ChangePatch>& m_patches;
  const ReportPdfOptions& m_o;
  QLocale m_loc;
  QDateTime m_made_at;
  mutable int m_section = 0;

  QString section(const QString& title) const {
    return QStringLiteral("%1  %2").arg(++m_section).arg(title);
  }
  QString num(double v, int decimals) const {
    QString s = m_loc.toString(std::abs(v), 'f', decimals);
    // A true minus sign, and never "-0.00".
    if (v < 0 && s != m_loc.toString(0.0, 'f', decimals)) s.prepend(QChar(0x2212));
    return s;
  }
  // A count with its thousands grouped by a thin space (the C locale groups nothing).
  QString count(std::size_t v) const {
    if (m_loc.language() != QLocale::C) return m_loc.toString(static_cast<qulonglong>(v));
    QString digits = QString::number(v);
    for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3)
      digits.insert(i, QChar(0x2009));
    return digits;
  }
  QString metres(double v, int decimals = 2) const {
    return ReportPdf::tr("%1 m").arg(num(v, decimals));
  }
  QString millimetres(double v_m, int decimals = 1) const {
    return ReportPdf::tr("%1 mm").arg(num(v_m * 1000, decimals));
  }
  QString degrees(double v, int decimals = 1) const {
    return ReportPdf::tr("%1°").arg(num(v, decimals));
  }
  static QString kindName(ChangeKind k) {
    return k == ChangeKind::Gain ? ReportPdf::tr("gain") : ReportPdf::tr("loss");
  }
  static QString statusName(ReviewStatus s) {
    switch (s) {
      case ReviewStatus::Confirmed:
        return ReportPdf::tr("confirmed");
      case ReviewStatus::Rejected:
        return ReportPdf::tr("rejected");
      case ReviewStatus::Pending:
        break;
    }
    return ReportPdf::tr("pending");
  }
  static QString severityName(Severity s) {
    switch (s) {
      case Severity::Low:
        return ReportPdf::tr("low");
      case Severity::Medium:
        return ReportPdf::tr("medium");
      case Severity::High:
        return ReportPdf::tr("high");
      case Severity::Critical:
        return ReportPdf::tr("critical");
      case Severity::None:
        break;
    }
    return ReportPdf::tr("not assessed");
  }
  static std::optional<QColor> severityColour(Severity s) {
    return s >= Severity::High ? std::optional<QColor>(kSevere) : std::nullopt;
  }
  static QString orDash(const std::string& s) { return s.empty() ? QStringLiteral("–") : qs(s); }
  static QString decidedBy(const ChangeReview& r) {
    if (r.inspector.empty() && r.decided_at.empty()) return QStringLiteral("–");
    return ReportPdf::tr("%1, %2").arg(orDash(r.inspector), decidedAt(r.decided_at));
  }

  KeyValue campaignRow(const QString& key, const ReportCampaign& c) const {
    QStringList first;
    first << (c.name.empty() ? ReportPdf::tr("(unnamed)") : qs(c.name));
    QStringList facts;
    if (!c.date.empty()) facts << ReportPdf::tr("surveyed %1").arg(qs(c.date));
    if (c.frames == 1)
      facts << ReportPdf::tr("1 frame");
    else if (c.frames > 1)
      facts << ReportPdf::tr("%1 frames").arg(c.frames);
    QString s = first.join(QString());
    if (!facts.isEmpty()) s += QStringLiteral("\n") + facts.join(QStringLiteral(" · "));
    s += QStringLiteral("\n") +
         (c.path.empty() ? ReportPdf::tr("(directory not found)") : qs(c.path.string()));
    const QString mono = c.manifest_sha256.empty()
                             ? QString()
                             : ReportPdf::tr("SHA-256 %1").arg(qs(c.manifest_sha256));
    return {key, s, mono};
  }

  // ---------------------------------------------------------------- parameters
  // The detection parameters of changes.json by name, in the order an inspector reads them, with
  // units; keys this build does not know follow as they are.
  struct ParameterLabel {
    const char* key;
    const char* label;
    // PlainOrOff: a plain number that turns a rule off at 0, shown as "off" there.
    enum Unit { Millimetres, SquareMetres, Voxels, Plain, PlainOrOff } unit;
    const char* when_null;  // shown for null
  };
  static const std::vector<ParameterLabel>& parameterLabels() {
    static const std::vector<ParameterLabel> labels = {
        {"voxel_size_m", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Voxel size"),
         ParameterLabel::Millimetres, nullptr},
        {"truncation_m", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Truncation distance"),
         ParameterLabel::Millimetres, nullptr},
        {"free_space_m", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Free-space band"),
         ParameterLabel::Millimetres, nullptr},
        {"threshold_m", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Detection threshold"),
         ParameterLabel::Millimetres, QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "LoD95")},
        {"min_threshold_m", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Smallest threshold"),
         ParameterLabel::Millimetres, nullptr},
        {"registration_m", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Registration error"),
         ParameterLabel::Millimetres, QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "measured")},
        {"smoothing_m", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Smoothing window"),
         ParameterLabel::Millimetres, nullptr},
        {"min_area_m2", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Smallest change"),
         ParameterLabel::SquareMetres, nullptr},
        {"false_rate_per_100m",
         QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "False changes allowed per 100 m"),
         ParameterLabel::Plain, nullptr},
        {"merge_gap_m", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Merge gap"),
         ParameterLabel::Millimetres, nullptr},
        {"join_gap_m", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Join gap"),
         ParameterLabel::Millimetres, nullptr},
        {"max_displacement_m", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Search distance"),
         ParameterLabel::Millimetres, nullptr},
        {"opening_px", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Opening radius"),
         ParameterLabel::Voxels, nullptr},
        {"closing_px", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Closing radius"),
         ParameterLabel::Voxels, nullptr},
        {"min_weight", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Fewest observations, at most"),
         ParameterLabel::Plain, nullptr},
        {"min_weight_ratio", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Weight ratio"),
         ParameterLabel::PlainOrOff, nullptr},
        {"min_typical_weight", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Typical weight"),
         ParameterLabel::Plain, nullptr},
        {"min_uncovered_area_m2", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Smallest one-sided area"),
         ParameterLabel::SquareMetres, nullptr},
        {"point_check", QT_TRANSLATE_NOOP("sw::ui::ReportPdf", "Checked against the points"),
         ParameterLabel::Plain, nullptr},
    };
    return labels;
  }

  // The shortest text of a number that reads back as the same (0.02, not 0.020000).
  QString shortest(double v) const {
    return m_loc.toString(v, 'g', QLocale::FloatingPointShortest);
  }

  QString parameterValue(const nlohmann::json& v) const {
    if (v.is_null()) return ReportPdf::tr("automatic");
    if (v.is_boolean()) return v.get<bool>() ? ReportPdf::tr("yes") : ReportPdf::tr("no");
    if (v.is_number_float()) return shortest(v.get<double>());
    if (v.is_number()) return m_loc.toString(v.get<qlonglong>());
    if (v.is_string()) return qs(v.get<std::string>());
    return qs(parametersFingerprint(v));
  }

  QString labelledValue(const ParameterLabel& l, const nlohmann::json& v) const {
    if (v.is_null() && l.when_null != nullptr)
      return ReportPdf::tr("automatic (%1)").arg(ReportPdf::tr(l.when_null));
    if (!v.is_number()) return parameterValue(v);
    const double x = v.get<double>();
    switch (l.unit) {
      case ParameterLabel::Millimetres:
        return ReportPdf::tr("%1 mm").arg(shortest(std::round(x * 1e6) / 1e3));
      case ParameterLabel::SquareMetres:
        return ReportPdf::tr("%1 m²").arg(shortest(x));
      case ParameterLabel::Voxels:
        return x == 1 ? ReportPdf::tr("1 voxel") : ReportPdf::tr("%1 voxels").arg(shortest(x));
      case ParameterLabel::PlainOrOff:
        if (x == 0) return ReportPdf::tr("off");
        break;
      case ParameterLabel::Plain:
        break;
    }
    return parameterValue(v);
  }

  void parameters(Composer& c) const {
    const nlohmann::json& params = m_d.changes.parameters;
    if (!params.is_object() || params.empty()) return;
    c.heading(ReportPdf::tr("Detection parameters"), 2, 30);
    c.paragraph(ReportPdf::tr("As recorded in changes.json; the key of each is in small type."),
                c.font(8.5), kMuted, 4);
    std::vector<Cell> items;
    std::vector<Cell> values;
    for (const ParameterLabel& l : parameterLabels()) {
      const auto it = params.find(l.key);
      if (it == params.end()) continue;
      items.push_back({ReportPdf::tr(l.label), std::nullopt, false, QString::fromLatin1(l.key)});
      values.push_back({labelledValue(l, *it)});
    }
    for (auto it = params.begin(); it != params.end(); ++it) {
      const auto known = std::find_if(parameterLabels().begin(), parameterLabels().end(),
                                      [&](const ParameterLabel& l) { return it.key() == l.key; });
      if (known != parameterLabels().end()) continue;
      items.push_back({qs(it.key())});
      values.push_back({parameterValue(it.value())});
    }
    // Two columns of pairs, read down the left column first.
    const std::size_t half = (items.size() + 1) / 2;
    Table t;
    t.font_pt = 8.5;
    t.sub_mono = true;
    t.columns = {{ReportPdf::tr("Parameter"), 0.29},
                 {ReportPdf::tr("Value"), 0.21},
                 {ReportPdf::tr("Parameter"), 0.29},
                 {ReportPdf::tr("Value"), 0.21}};
    for (std::size_t i = 0; i < half; ++i) {
      std::vector<Cell> row = {items[i], values[i]};
      if (i + half < items.size()) row.insert(row.end(), {items[i + half], values[i + half]});
      t.rows.push_back(row);
    }
    c.table(t);
  }

  // ---------------------------------------------------------------- cover
  void cover(Composer& c) const {
    QPainter& p = c.painter();
    p.setFont(c.font(9, true));
    p.setPen(kAccent);
    p.drawText(QPointF(c.content().left(), c.y() + c.pt(9)),
               ReportPdf::tr("SHAFT INSPECTION REPORT"));
    c.space(c.pt(18));
    QStringList title;
    for (const std::string* part : {&m_d.site.mine, &m_d.site.shaft})
      if (!part->empty()) title << qs(*part);
    c.paragraph(title.isEmpty() ? ReportPdf::tr("Unnamed site") : title.join(QStringLiteral(", ")),
                c.font(22, true), kInk, 2);
    if (!m_d.site.compartment.empty()) c.paragraph(qs(m_d.site.compartment), c.font(13), kInk, 2);
    QString sub = ReportPdf::tr("Change detection between two surveys of the shaft wall");
    if (!m_d.reference.date.empty() && !m_d.current.date.empty())
      sub = ReportPdf::tr("Survey of %1 compared with the survey of %2")
                .arg(qs(m_d.current.date), qs(m_d.reference.date));
    c.paragraph(sub, c.font(12), kMuted, 14);

    if (!m_d.has_decisions)
      c.notice(ReportPdf::tr(
          "Made from an inspection folder, not a project: no decisions are recorded, so every "
          "change is pending. This report lists what was detected; it is not a record of an "
          "examination and has no sign-off."));
    else if (m_d.counts.pending == 1)
      c.notice(ReportPdf::tr("1 change is still pending: the examination is not complete."));
    else if (m_d.counts.pending > 1)
      c.notice(ReportPdf::tr("%1 changes are still pending: the examination is not complete.")
                   .arg(m_d.counts.pending));

    const std::vector<KeyValue> rows = {
        {ReportPdf::tr("Mine"), orDash(m_d.site.mine), {}},
        {ReportPdf::tr("Shaft"), orDash(m_d.site.shaft), {}},
        {ReportPdf::tr("Compartment"), orDash(m_d.site.compartment), {}},
        {ReportPdf::tr("Inspector"), orDash(m_d.inspector), {}},
        campaignRow(ReportPdf::tr("Reference survey"), m_d.reference),
        campaignRow(ReportPdf::tr("Current survey"), m_d.current),
        {m_d.from_project ? ReportPdf::tr("Project") : ReportPdf::tr("Inspection folder"),
         qs(m_d.source.string()),
         {}},
        {ReportPdf::tr("Software"),
         ReportPdf::tr("ShaftWatch %1").arg(qs(m_d.software_version)),
         {}},
        {ReportPdf::tr("Report made"),
         m_made_at.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm")) + QStringLiteral(" UTC"),
         {}},
        {ReportPdf::tr("Fingerprint"), {}, qs(m_d.fingerprint)},
    };
    c.keyValues(rows, 40);
    for (const std::string& w : m_d.warnings)
      c.notice(ReportPdf::tr("Warning: %1").arg(qs(w)));
    parameters(c);
  }

  // ---------------------------------------------------------------- registration
  void registration(Composer& c) const {
    c.heading(section(ReportPdf::tr("Registration quality")), 1);
    const ReportAlignment& a = m_d.alignment;
    if (!a.present || a.frames.empty()) {
      c.paragraph(ReportPdf::tr("No alignment record (aligned/alignment.json) was found in the "
                                "inspection folder."),
                  c.font(10));
      return;
    }
    const QString frames = a.frames.size() == 1 ? ReportPdf::tr("1 frame")
                                                : ReportPdf::tr("%1 frames").arg(a.frames.size());
    c.paragraph(
        ReportPdf::tr("The navigation of the current survey drifts along the shaft. Before the "
                      "comparison, each of its %1 was registered to the reference survey and "
                      "its pose corrected by a rigid transform (T_fix); %2 converged, %3 "
                      "degenerate (the wall there did not constrain every direction). The "
                      "correction reaches %4 and %5 at the bottom of the survey, %6 and %7 at "
                      "most. Median residual RMS of the registration: %8.")
            .arg(frames)
            .arg(a.converged)
            .arg(a.degenerate)
            .arg(metres(a.final_correction_m, 3), degrees(a.final_correction_deg, 2),
                 metres(a.max_correction_m, 3), degrees(a.max_correction_deg, 2),
                 millimetres(a.median_rms_m)),
        c.font(10));
    if (a.pooled > 0) {
      const QString reach = metres(0.5 * a.pool_m, 2);
      c.paragraph(static_cast<std::size_t>(a.pooled) >= a.frames.size()
                      ? ReportPdf::tr("The frames were profiles, too thin along the shaft to be "
                                      "registered alone; each was registered together with the "
                                      "frames within %1 of it.")
                            .arg(reach)
                      : ReportPdf::tr("%1 of the frames were profiles, too thin along the shaft "
                                      "to be registered alone; each was registered together "
                                      "with the frames within %2 of it.")
                            .arg(a.pooled)
                            .arg(reach),
                  c.font(10));
    }

    PlotSeries horizontal{ReportPdf::tr("horizontal |Δx, Δy|"), QColor(31, 119, 180), {}};
    PlotSeries vertical{ReportPdf::tr("vertical Δz"), QColor(214, 39, 40), {}, true};
    PlotSeries rotation{ReportPdf::tr("rotation angle of T_fix"), QColor(148, 103, 189), {}};
    PlotSeries rms{ReportPdf::tr("residual RMS"), QColor(44, 160, 44), {}};
    PlotSeries degenerate{
        ReportPdf::tr("degenerate or not converged"), QColor(214, 39, 40), {}, false, true};
    for (const ReportAlignmentFrame& f : a.frames) {
      const double h = std::hypot(f.translation_m[0], f.translation_m[1]);
      horizontal.points.emplace_back(f.depth_m, h * 100);
      vertical.points.emplace_back(f.depth_m, f.translation_m[2] * 100);
      rotation.points.emplace_back(f.depth_m, f.correction_deg);
      rms.points.emplace_back(f.depth_m, f.rms_m * 1000);
      if (f.degenerate || !f.converged) degenerate.points.emplace_back(f.depth_m, f.rms_m * 1000);
    }
    const QString depth = ReportPdf::tr("depth below the collar (m)");
    // Three plots share what is left of the page.
    const double gap = c.mm(6);
    const double plot_h = std::clamp((c.remaining() - 2 * gap) / 3, c.mm(55), c.mm(72));
    const auto plot = [&](PlotSpec spec) {
      c.ensure(plot_h);
      drawLinePlot(c.painter(), QRectF(c.content().left(), c.y(), c.content().width(), plot_h),
                   spec, c.pt(1), m_loc);
      c.space(plot_h + gap);
    };
    plot({ReportPdf::tr("Drift correction along the shaft: translation"),
          depth,
          ReportPdf::tr("correction (cm)"),
          {horizontal, vertical},
          true});
    plot({ReportPdf::tr("Drift correction along the shaft: rotation"),
          depth,
          ReportPdf::tr("rotation (°)"),
          {rotation},
          true});
    std::vector<PlotSeries> rms_series = {rms};
    if (!degenerate.points.empty()) rms_series.push_back(degenerate);
    plot({ReportPdf::tr("Registration residual"), depth, ReportPdf::tr("RMS (mm)"), rms_series,
          true});
  }

  // ---------------------------------------------------------------- summary
  void summary(Composer& c) const {
    c.heading(section(ReportPdf::tr("Summary")), 1, 60);
    const ReportCounts& n = m_d.counts;
    const int total = n.gain + n.loss;
    QString detected = total == 0   ? ReportPdf::tr("No change was detected.")
                       : total == 1 ? ReportPdf::tr("1 change was detected.")
                                    : ReportPdf::tr("%1 changes were detected.").arg(total);
    if (!m_d.has_decisions && total > 0)
      detected += QStringLiteral(" ") + ReportPdf::tr("No decisions recorded: all are pending.");
    c.paragraph(detected, c.font(10));
    Table t;
    t.font_pt = 9;
    t.width = 0.8;
    t.columns = {{ReportPdf::tr("By kind"), 0.19},     {QString(), 0.09, Qt::AlignRight},
                 {ReportPdf::tr("By status"), 0.24},   {QString(), 0.09, Qt::AlignRight},
                 {ReportPdf::tr("By severity"), 0.30}, {QString(), 0.09, Qt::AlignRight}};
    const auto number = [](int v) { return Cell{QString::number(v)}; };
    const std::vector<std::pair<QString, int>> kinds = {{kindName(ChangeKind::Gain), n.gain},
                                                        {kindName(ChangeKind::Loss), n.loss},
                                                        {ReportPdf::tr("total"), total}};
    const std::vector<std::pair<QString, int>> statuses = {
        {statusName(ReviewStatus::Pending), n.pending},
        {statusName(ReviewStatus::Confirmed), n.confirmed},
        {statusName(ReviewStatus::Rejected), n.rejected}};
    std::vector<std::pair<Severity, int>> severities;
    for (const Severity s :
         {Severity::Critical, Severity::High, Severity::Medium, Severity::Low, Severity::None})
      severities.push_back({s, n.severity[static_cast<std::size_t>(s)]});
    for (std::size_t i = 0; i < severities.size(); ++i) {
      std::vector<Cell> row(6);
      if (i < kinds.size()) {
        row[0] = {kinds[i].first,
                  i < 2 ? std::optional<QColor>(
                              changeKindColour(i == 0 ? ChangeKind::Gain : ChangeKind::Loss))
                        : std::nullopt,
                  true};
        row[1] = {QString::number(kinds[i].second), std::nullopt, i == 2};
      }
      if (i < statuses.size()) row[2] = {statuses[i].first}, row[3] = number(statuses[i].second);
      const auto [severity, k] = severities[i];
      row[4] = {severityName(severity), k > 0 ? severityColour(severity) : std::nullopt};
      row[5] = number(k);
      t.rows.push_back(row);
    }
    c.table(t);

    c.heading(ReportPdf::tr("Detection limit"), 2, 30);
    const DetectionLimit& l = m_d.changes.set.limit;
    if (!m_d.changes.has_detection_limit) {
      c.paragraph(ReportPdf::tr("changes.json records no detection limit."), c.font(10));
    } else {
      std::vector<KeyValue> rows = {
          {ReportPdf::tr("Threshold used"),
           millimetres(l.threshold_m) + QStringLiteral(" ") +
               (l.fixed ? ReportPdf::tr("(given)") : ReportPdf::tr("(computed: LoD95)")),
           {}},
          {ReportPdf::tr("LoD95"),
           ReportPdf::tr("%1 = 1.96 × (surface noise + registration)").arg(millimetres(l.lod95_m)),
           {}},
          {ReportPdf::tr("Surface noise"),
           ReportPdf::tr("%1 (robust sigma on %2 wall voxels where both surveys agree)")
               .arg(millimetres(l.surface_noise_m), count(l.samples)),
           {}},
          {ReportPdf::tr("Registration"),
           ReportPdf::tr("%1 (%2)").arg(millimetres(l.registration_m),
                                        registrationSource(l.registration_source)),
           {}},
          {ReportPdf::tr("Systematic offset"), millimetres(l.bias_m, 1), {}},
      };
      if (l.min_excess_volume_m3 > 0)
        rows.push_back(
            {ReportPdf::tr("False-alarm limit"),
             ReportPdf::tr("%1 L above the threshold (area × excess displacement), from the "
                           "tail of %2 clusters; %3 turned away")
                 .arg(num(l.min_excess_volume_m3 * 1e3, 2), count(l.clusters),
                      count(l.below_excess)),
             {}});
      if (l.min_weight_used > 0)
        rows.push_back(
            {ReportPdf::tr("Sightings"),
             ReportPdf::tr("voxels compared where each survey saw them %1 or more times "
                           "(three quarters of the walls were seen %2 or more times by the "
                           "reference, %3 or more by the current)")
                 .arg(l.min_weight_used)
                 .arg(l.reference_wall_weight)
                 .arg(l.current_wall_weight),
             {}});
      if (l.points_checked) {
        const std::vector<DetectedChange>& dismissed = m_d.changes.set.dismissed;
        QString text;
        if (dismissed.empty()) {
          text = ReportPdf::tr(
              "every change stands out of both surveys' own points by the threshold or more");
        } else {
          // The first few by depth; changes.json lists them all.
          constexpr std::size_t kListed = 5;
          QStringList where;
          for (const DetectedChange& d : dismissed) {
            if (static_cast<std::size_t>(where.size()) == kListed) {
              where << ReportPdf::tr("%1 more in changes.json")
                           .arg(count(dismissed.size() - kListed));
              break;
            }
            where << ReportPdf::tr("%1 at %2 m (%3 in the volumes, %4 in the points)")
                         .arg(ReportPdf::tr(toString(d.kind)), num(d.depth_m, 1),
                              millimetres(d.max_displacement_m),
                              millimetres(d.point_standout_m.value_or(0)));
          }
          text = (dismissed.size() == 1
                      ? ReportPdf::tr("1 change of the volumes dismissed, which the surveys' own "
                                      "points do not show: %1")
                      : ReportPdf::tr("%1 changes of the volumes dismissed, which the surveys' "
                                      "own points do not show: %2")
                            .arg(count(dismissed.size())))
                     .arg(where.join(QStringLiteral("; ")));
        }
        rows.push_back({ReportPdf::tr("Checked against the points"), text, {}});
      }
      if (m_d.changes.has_coverage) {
        const CoverageSummary& cov = m_d.changes.set.coverage;
        rows.push_back({ReportPdf::tr("Wall compared"),
                        ReportPdf::tr("%1 m²; seen by the reference only %2 m², by the current "
                                      "only %3 m², by both too few times to compare %4 m²")
                            .arg(num(cov.compared_m2, 0), num(cov.reference_only_m2, 1),
                                 num(cov.current_only_m2, 1), num(cov.sparse_m2, 1)),
                        {}});
      }
      c.keyValues(rows, 40);
      c.paragraph(ReportPdf::tr("Changes smaller than the threshold cannot be told from noise "
                                "and registration error, and are not reported."),
                  c.font(8.5), kMuted);
    }
  }

  // ---------------------------------------------------------------- findings table
  void findings(Composer& c) const {
    c.heading(section(ReportPdf::tr("Findings")), 1, 50);
    if (m_d.findings.empty()) {
      c.paragraph(ReportPdf::tr("No change above the detection limit was found."), c.font(10));
      return;
    }
    c.paragraph(ReportPdf::tr("Depth below the collar; bearing clockwise from grid north about "
                              "the shaft axis; size is the box's length × width on the wall, "
                              "with the changed area under it; max is the 95th percentile of the "
                              "wall's displacement."),
                c.font(8.5), kMuted, 4);
    Table t;
    t.font_pt = 8;
    t.columns = {{ReportPdf::tr("ID"), 0.035, Qt::AlignRight},
                 {ReportPdf::tr("Depth\n(m)"), 0.07, Qt::AlignRight},
                 {ReportPdf::tr("Bearing\n(°)"), 0.085, Qt::AlignRight},
                 {ReportPdf::tr("Kind"), 0.055},
                 {ReportPdf::tr("Size (m)"), 0.115},
                 {ReportPdf::tr("Max\n(mm)"), 0.06, Qt::AlignRight},
                 {ReportPdf::tr("Severity"), 0.085},
                 {ReportPdf::tr("Status"), 0.095},
                 {ReportPdf::tr("Action"), 0.165},
                 {ReportPdf::tr("Note"), 0.235}};
    for (const ReportFinding& f : m_d.findings) {
      const ChangeReview& r = f.review;
      // No-break spaces keep "0.34 × 0.19" on one line of its narrow column.
      const Cell size(ReportPdf::tr("%1\u00a0×\u00a0%2").arg(num(f.length_m, 2), num(f.width_m, 2)),
                      std::nullopt, false,
                      ReportPdf::tr("%1\u00a0m²").arg(num(f.change.area_m2, 3)));
      t.rows.push_back(
          {{QString::number(f.change.id), std::nullopt, true},
           {num(f.change.depth_m, 2)},
           {num(f.change.bearing_deg, 1)},
           {kindName(f.change.kind), changeKindColour(f.change.kind), true},
           size,
           {num(f.change.max_displacement_m * 1000, 1)},
           {r.severity == Severity::None ? QStringLiteral("–") : severityName(r.severity),
            severityColour(r.severity), r.severity >= Severity::High},
           {statusName(r.status), std::nullopt, r.status == ReviewStatus::Confirmed},
           {qs(r.action), std::nullopt, false,
            r.deadline.empty() ? QString() : ReportPdf::tr("by %1").arg(qs(r.deadline))},
           {qs(r.note)}});
    }
    c.table(t);
  }

  // ---------------------------------------------------------------- location of the changes
  void location(Composer& c) const {
    if (m_d.findings.empty()) return;
    const QImage view = c.dry() ? QImage() : loadImage(m_d.developed_view);
    const QSize size = c.dry() ? QImageReader(qs(m_d.developed_view.string())).size() : view.size();
    if (size.isEmpty()) return;
    const QString note = ReportPdf::tr(
        "The wall unrolled: bearing across (north at 0°, east at 90°), depth down, "
        "the current survey's displacement from the reference in colour (red: "
        "gain, blue: loss). Every change is outlined with its id, whatever its "
        "status.");
    const QFont f = c.font(8.5);
    // On a page of its own when less than two thirds of one is left.
    c.heading(section(ReportPdf::tr("Location of the changes")), 1,
              c.content().height() * 2 / 3 / c.mm(1));
    c.paragraph(note, f, kMuted, 4);
    const QSizeF box(c.content().width(), c.remaining() - c.mm(2));
    const double h = Composer::fittedHeight(size, box);
    const QRectF target(c.content().left(), c.y(), c.content().width(), h);
    if (c.dry())
      c.image(QImage(size, QImage::Format_RGB32), target);
    else
      c.image(view, target);
    c.space(h + c.mm(4));
  }

  // ---------------------------------------------------------------- confirmed changes
  void confirmed(Composer& c) const {
    std::vector<const ReportFinding*> list;
    for (const ReportFinding& f : m_d.findings)
      if (f.review.status == ReviewStatus::Confirmed) list.push_back(&f);
    // Each confirmed change on a page of its own, the first under the section's heading.
    if (!list.empty() && !c.atTop()) c.newPage();
    c.heading(section(ReportPdf::tr("Confirmed changes")), 1, 20);
    if (list.empty()) {
      c.paragraph(m_d.has_decisions ? ReportPdf::tr("No change has been confirmed.")
                                    : ReportPdf::tr("No decisions recorded: no change is "
                                                    "confirmed."),
                  c.font(10));
      return;
    }
    bool first = true;
    for (const ReportFinding* f : list) {
      if (!first) c.newPage();
      first = false;
      change(c, *f);
    }
  }

  const ChangePatch* patchFor(int id) const {
    for (const ChangePatch& p : m_patches)
      if (p.change_id == id) return &p;
    return nullptr;
  }

  // A row of figures in thirds of the content width, top-aligned, each with its caption below;
  // a file keeps its aspect, a drawn picture gets the row's height (or `drawn_h` when the row has
  // no file).
  void figureRow(Composer& c, const std::vector<Figure>& row, double max_h, double drawn_h) const {
    std::vector<const Figure*> figs;
    int spans = 0;
    for (const Figure& f : row)
      if (f.present()) figs.push_back(&f), spans += f.span;
    if (figs.empty()) return;
    const double gap = c.mm(5);
    const double third = (c.content().width() - 2 * gap) / 3;
    const auto width = [&](int span) { return span * third + (span - 1) * gap; };
    double h = 0;
    for (const Figure* f : figs)
      if (!f->image.isNull())
        h = std::max(h, Composer::fittedHeight(f->image.size(), QSizeF(width(f->span), max_h)));
    if (h == 0) h = drawn_h;
    const QFont cf = c.font(8);
    double caption_h = 0;
    for (const Figure* f : figs)
      caption_h = std::max(caption_h, c.textHeight(f->caption, cf, width(f->span)));
    c.ensure(h + c.mm(1.5) + caption_h);
    // Centred as a group when the row does not fill the width.
    double x = c.content().left() + (c.content().width() - width(spans)) / 2;
    QPainter& p = c.painter();
    for (const Figure* f : figs) {
      const QRectF box(x, c.y(), width(f->span), h);
      if (!f->image.isNull()) {
        c.image(f->image, box);
      } else {
        const double px_per_mm = 7;  // about 180 dpi: sharp in print, small in the file
        const QSize px(static_cast<int>(box.width() / c.mm(1) * px_per_mm),
                       static_cast<int>(box.height() / c.mm(1) * px_per_mm));
        c.image(c.dry() ? QImage(px, QImage::Format_RGB32) : f->draw(px), box);
      }
      // Captions on one line across the row, whatever the heights of the pictures above them.
      p.setFont(cf);
      p.setPen(kMuted);
      p.drawText(QRectF(box.left(), box.top() + h + c.mm(1.5), box.width(), caption_h),
                 Qt::TextWordWrap | Qt::AlignHCenter | Qt::AlignTop, f->caption);
      x += box.width() + gap;
    }
    c.space(h + c.mm(1.5) + caption_h + c.mm(5));
  }

  void change(Composer& c, const ReportFinding& f) const {
    const DetectedChange& d = f.change;
    const ChangeReview& r = f.review;
    c.heading(ReportPdf::tr("Change %1: %2 at %3 depth, bearing %4")
                  .arg(d.id)
                  .arg(kindName(d.kind), metres(d.depth_m), degrees(d.bearing_deg)),
              2, 80);
    // Facts left, decision right.
    const double top = c.y();
    const double half = c.content().width() / 2 - c.mm(3);
    c.keyValues(
        {{ReportPdf::tr("Size"),
          ReportPdf::tr("%1 × %2 m on the wall, area %3 m², volume %4 m³")
              .arg(num(f.length_m, 2), num(f.width_m, 2), num(d.area_m2, 3), num(d.volume_m3, 4)),
          {}},
         {ReportPdf::tr("Displacement"),
          ReportPdf::tr("max %1, mean %2")
              .arg(millimetres(d.max_displacement_m), millimetres(d.mean_displacement_m)),
          {}},
         {ReportPdf::tr("Score"), num(d.score, 2), {}},
         {ReportPdf::tr("Box centre"),
          ReportPdf::tr("x %1, y %2, z %3 m")
              .arg(num(d.box.center.x(), 3), num(d.box.center.y(), 3), num(d.box.center.z(), 3)),
          {}}},
        28, 9, c.content().left(), half);
    const double left_end = c.y();
    c.setY(top);
    c.keyValues({{ReportPdf::tr("Severity"), severityName(r.severity), {}},
                 {ReportPdf::tr("Action"), orDash(r.action), {}},
                 {ReportPdf::tr("Deadline"), orDash(r.deadline), {}},
                 {ReportPdf::tr("Note"), orDash(r.note), {}},
                 {ReportPdf::tr("Decided"), decidedBy(r), {}}},
                22, 9, c.content().left() + half + c.mm(6), half);
    c.setY(std::max(left_end, c.y()) + c.mm(4));

    // Plan views (the cross-section, then the slice pair) in the left two thirds, the wall
    // around the change (developed view, oblique view) in the right third.
    const ChangePatch* patch = patchFor(d.id);
    const bool wall = patch != nullptr && !patch->grid.empty();
    Figure section{loadImage(f.cross_section),
                   {},
                   ReportPdf::tr("Cross-section at the change: reference wall black, current "
                                 "wall orange, an enlarged inset on the right"),
                   2};
    Figure crop, oblique;
    if (wall) {
      crop = {{},
              [&](QSize px) { return renderDevelopedCrop(*patch, d, px, m_loc); },
              ReportPdf::tr("Developed view: the wall around the change unrolled"),
              1};
      oblique = {{},
                 [&](QSize px) { return renderObliqueView(*patch, d, px, m_loc); },
                 ReportPdf::tr("The same wall in an oblique view, the change's box outlined"),
                 1};
    }
    const double square = (c.content().width() - c.mm(10)) / 3;
    figureRow(c, {section, crop}, c.mm(95), square * 1.2);
    Figure ref{loadImage(f.slice_reference),
               {},
               ReportPdf::tr("Reference survey: the slice through the change"),
               1};
    Figure cur{loadImage(f.slice_current),
               {},
               ReportPdf::tr("Current survey (aligned): the same slice"),
               1};
    figureRow(c, {ref, cur, oblique}, c.mm(80), square * 1.2);
    if (!wall)
      c.paragraph(ReportPdf::tr("The volumes were not available: no developed view or oblique "
                                "view of the wall around this change."),
                  c.font(8.5), kMuted);
  }

  // ---------------------------------------------------------------- rejected
  void rejected(Composer& c) const {
    c.heading(section(ReportPdf::tr("Rejected changes")), 1, 40);
    Table t;
    t.font_pt = 8.5;
    t.columns = {{ReportPdf::tr("ID"), 0.04, Qt::AlignRight},
                 {ReportPdf::tr("Depth\n(m)"), 0.075, Qt::AlignRight},
                 {ReportPdf::tr("Bearing\n(°)"), 0.085, Qt::AlignRight},
                 {ReportPdf::tr("Kind"), 0.06},
                 {ReportPdf::tr("Max\n(mm)"), 0.065, Qt::AlignRight},
                 {ReportPdf::tr("Reason"), 0.455},
                 {ReportPdf::tr("Decided by"), 0.22}};
    for (const ReportFinding& f : m_d.findings) {
      if (f.review.status != ReviewStatus::Rejected) continue;
      const ChangeReview& r = f.review;
      t.rows.push_back({{QString::number(f.change.id), std::nullopt, true},
                        {num(f.change.depth_m, 2)},
                        {num(f.change.bearing_deg, 1)},
                        {kindName(f.change.kind), changeKindColour(f.change.kind), true},
                        {num(f.change.max_displacement_m * 1000, 1)},
                        {r.note.empty() ? ReportPdf::tr("(no reason given)") : qs(r.note),
                         r.note.empty() ? std::optional<QColor>(kMuted) : std::nullopt},
                        {orDash(r.inspector), std::nullopt, false,
                         r.decided_at.empty() ? QString() : decidedAt(r.decided_at)}});
    }
    if (t.rows.empty())
      c.paragraph(ReportPdf::tr("No change was rejected."), c.font(10));
    else
      c.table(t);

    if (!m_d.unmatched_decisions.empty()) {
      c.heading(ReportPdf::tr("Decisions without a change"), 2, 30);
      c.paragraph(ReportPdf::tr("These decisions of the project match no change of the "
                                "inspection (the detection was re-run or its parameters "
                                "changed). They are not counted above."),
                  c.font(8.5), kMuted, 4);
      Table u;
      u.font_pt = 8.5;
      u.columns = {{ReportPdf::tr("ID"), 0.06, Qt::AlignRight},
                   {ReportPdf::tr("Depth (m)"), 0.10, Qt::AlignRight},
                   {ReportPdf::tr("Kind"), 0.08},
                   {ReportPdf::tr("Status"), 0.12},
                   {ReportPdf::tr("Note"), 0.64}};
      for (const ReviewRecord& r : m_d.unmatched_decisions)
        u.rows.push_back({{QString::number(r.change_id)},
                          {num(r.depth_m, 2)},
                          {kindName(r.kind)},
                          {statusName(r.review.status)},
                          {qs(r.review.note)}});
      c.table(u);
    }
  }

  // ---------------------------------------------------------------- sign-off
  void signOff(Composer& c) const {
    c.heading(section(ReportPdf::tr("Sign-off")), 1, 95);
    if (!m_d.has_decisions)
      c.notice(
          ReportPdf::tr("No decisions are recorded in an inspection folder: open it as a "
                        "project, decide on every change, and make the report from the "
                        "project to sign it."));
    c.paragraph(ReportPdf::tr("I have examined the changes listed in this report. The decisions, "
                              "actions and deadlines above are mine."),
                c.font(10), kInk, 10);
    QPainter& p = c.painter();
    const double left = c.content().left();
    const double line_w = c.mm(75);
    const auto field = [&](const QString& label, const QString& value, double x, double y) {
      p.setFont(c.font(8));
      p.setPen(kMuted);
      p.drawText(QPointF(x, y + c.mm(13)), label);
      p.setFont(c.font(11));
      p.setPen(kInk);
      if (!value.isEmpty()) p.drawText(QPointF(x, y + c.mm(7)), value);
      p.setPen(QPen(kInk, c.pt(0.7)));
      p.drawLine(QPointF(x, y + c.mm(9)), QPointF(x + line_w, y + c.mm(9)));
    };
    const double y = c.y();
    field(ReportPdf::tr("Inspector (name)"), qs(m_d.inspector), left, y);
    field(ReportPdf::tr("Date"), QString(), left + line_w + c.mm(20), y);
    field(ReportPdf::tr("Signature"), QString(), left, y + c.mm(22));
    c.setY(y + c.mm(44));
    c.heading(ReportPdf::tr("Fingerprint"), 2, 25);
    c.paragraph(qs(m_d.fingerprint), c.font(10, true, true), kInk, 4);
    c.paragraph(ReportPdf::tr("SHA-256 over the campaigns' manifests, changes.json, the "
                              "parameters and the decisions. Run \u201cshaftwatch report\u201d on "
                              "the project to check this report: it prints the project's "
                              "fingerprint as it is now, and the same fingerprint means that "
                              "this report matches the project."),
                c.font(8.5), kMuted);
  }
};

}  // namespace

ReportPdf::ReportPdf(const ReportData& data, std::vector<ChangePatch> patches,
                     ReportPdfOptions options)
    : m_data(data), m_patches(std::move(patches)), m_options(std::move(options)) {}

QByteArray ReportPdf::render(int* pages) const {
  const QDateTime made_at =
      m_options.made_at.isValid() ? m_options.made_at : QDateTime::currentDateTimeUtc();
  const Writer body(m_data, m_patches, m_options, made_at);
  const auto pass = [&](QIODevice& device, int total, bool dry) {
    QPdfWriter writer(&device);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageOrientation(QPageLayout::Portrait);
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    writer.setResolution(m_options.resolution_dpi);
    writer.setTitle(
        tr("Shaft inspection report: %1").arg(QString::fromStdString(m_data.title_site)));
    writer.setCreator(tr("ShaftWatch %1").arg(QString::fromStdString(m_data.software_version)));
    return body.draw(writer, total, dry);
  };
  // First pass without images, to count the pages for "Page N of M".
  QBuffer dry;
  dry.open(QIODevice::WriteOnly);
  const int total = pass(dry, 0, true);
  QBuffer out;
  out.open(QIODevice::WriteOnly);
  const int written = pass(out, total, false);
  if (pages != nullptr) *pages = written;
  return out.data();
}

int ReportPdf::write(const QString& path) const {
  int pages = 0;
  const QByteArray bytes = render(&pages);
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
    throw std::runtime_error(QFileInfo(path).fileName().toStdString() +
                             ": cannot write: " + file.errorString().toStdString());
  return pages;
}

}  // namespace sw::ui
