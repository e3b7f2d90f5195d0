#include "ui/changes/ChangeListModel.h"

#include <QBrush>
#include <QDateTime>
#include <QFont>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "ui/ChangeKindColour.h"
#include "ui/settings/NumberFormat.h"

namespace sw::ui {
namespace {

QString fromUtf8(const std::string& s) {
  return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

// An icon drawn at 16 and 32 px (for high-density screens); `paint` draws into a square of side
// 1 (painter scaled).
QIcon drawnIcon(const std::function<void(QPainter&)>& paint) {
  QIcon icon;
  for (const int side : {16, 32}) {
    QPixmap pixmap(side, side);
    pixmap.fill(Qt::transparent);
    QPainter p(&pixmap);
    p.setRenderHint(QPainter::Antialiasing);
    p.scale(side, side);
    paint(p);
    p.end();
    icon.addPixmap(pixmap);
  }
  return icon;
}

// A deadline that has passed and still matters (the change is not rejected).
bool isOverdue(const ChangeReview& r) {
  if (r.deadline.empty() || r.status == ReviewStatus::Rejected) return false;
  const QDate date = QDate::fromString(fromUtf8(r.deadline), Qt::ISODate);
  return date.isValid() && date < QDate::currentDate();
}

bool isLeftAligned(int column) {
  switch (column) {
    case ChangeListModel::KindColumn:
    case ChangeListModel::StatusColumn:
    case ChangeListModel::SeverityColumn:
    case ChangeListModel::ActionColumn:
    case ChangeListModel::DeadlineColumn:
    case ChangeListModel::NoteColumn:
      return true;
    default:
      return false;
  }
}

QString firstLine(const QString& s) {
  const qsizetype nl = s.indexOf(QLatin1Char('\n'));
  return nl < 0 ? s : s.left(nl) + QStringLiteral(" …");
}

}  // namespace

ChangeListModel::ChangeListModel(QObject* parent)
    : QAbstractTableModel(parent),
      m_kind_icons{kindIcon(ChangeKind::Gain), kindIcon(ChangeKind::Loss)},
      m_status_icons{statusIcon(ReviewStatus::Pending), statusIcon(ReviewStatus::Confirmed),
                     statusIcon(ReviewStatus::Rejected)},
      m_severity_icons{severityIcon(Severity::None), severityIcon(Severity::Low),
                       severityIcon(Severity::Medium), severityIcon(Severity::High),
                       severityIcon(Severity::Critical)} {}

void ChangeListModel::setChanges(std::vector<DetectedChange> changes,
                                 std::vector<ChangeReview> reviews) {
  if (reviews.empty()) reviews.resize(changes.size());
  if (reviews.size() != changes.size())
    throw std::invalid_argument("ChangeListModel::setChanges: " + std::to_string(reviews.size()) +
                                " reviews for " + std::to_string(changes.size()) + " changes");
  beginResetModel();
  m_changes = std::move(changes);
  m_reviews = std::move(reviews);
  endResetModel();
}

int ChangeListModel::rowOfChange(int change_id) const {
  for (std::size_t i = 0; i < m_changes.size(); ++i)
    if (m_changes[i].id == change_id) return static_cast<int>(i);
  return -1;
}

bool ChangeListModel::setReview(int change_id, const ChangeReview& review) {
  const int row = rowOfChange(change_id);
  if (row < 0 || m_reviews[static_cast<std::size_t>(row)] == review) return false;
  m_reviews[static_cast<std::size_t>(row)] = review;
  Q_EMIT dataChanged(index(row, 0), index(row, ColumnCount - 1));
  Q_EMIT reviewChanged(change_id);
  return true;
}

int ChangeListModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(m_changes.size());
}

int ChangeListModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant ChangeListModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
    return {};
  const auto row = static_cast<std::size_t>(index.row());
  const DetectedChange& c = m_changes[row];
  const ChangeReview& r = m_reviews[row];
  const int column = index.column();
  switch (role) {
    case Qt::DisplayRole:
      return display(c, r, column);
    case SortRole:
      return sortKey(c, r, column);
    case ChangeIdRole:
      return c.id;
    case Qt::ToolTipRole:
      return toolTip(c, r, column);
    case Qt::TextAlignmentRole:
      return static_cast<int>((isLeftAligned(column) ? Qt::AlignLeft : Qt::AlignRight) |
                              Qt::AlignVCenter);
    case Qt::ForegroundRole:
      if (column == KindColumn) return QBrush(kindColour(c.kind));
      if (column == StatusColumn && r.status != ReviewStatus::Pending)
        return QBrush(statusColour(r.status));
      if (column == SeverityColumn && r.severity != Severity::None)
        return QBrush(severityColour(r.severity));
      if (column == DeadlineColumn && isOverdue(r)) return QBrush(QColor(190, 20, 20));
      return {};
    case Qt::DecorationRole:
      if (column == KindColumn) return m_kind_icons[static_cast<std::size_t>(c.kind)];
      if (column == StatusColumn) return m_status_icons[static_cast<std::size_t>(r.status)];
      if (column == SeverityColumn && r.severity != Severity::None)
        return m_severity_icons[static_cast<std::size_t>(r.severity)];
      return {};
    case Qt::FontRole:
      if ((column == StatusColumn && r.status == ReviewStatus::Confirmed) ||
          (column == SeverityColumn && r.severity == Severity::Critical) ||
          (column == DeadlineColumn && isOverdue(r))) {
        QFont f;
        f.setBold(true);
        return f;
      }
      return {};
    default:
      return {};
  }
}

QVariant ChangeListModel::display(const DetectedChange& c, const ChangeReview& r,
                                  int column) const {
  switch (column) {
    case IdColumn:
      return QString::number(c.id);
    case DepthColumn:
      return tr("%1 m").arg(localNumber(c.depth_m, 2));
    case BearingColumn:
      // Rounded to whole degrees, 359.6 reads 0°, not 360°.
      return tr("%1°").arg(static_cast<int>(std::lround(c.bearing_deg)) % 360);
    case KindColumn:
      return kindName(c.kind);
    case SizeColumn:
      // Three significant digits for the small areas most changes have (0.023 m²).
      return tr("%1 m²").arg(localNumber(c.area_m2, c.area_m2 < 1 ? 3 : c.area_m2 < 100 ? 2 : 1));
    case DisplacementColumn:
      return tr("%1 mm").arg(localNumber(c.max_displacement_m * 1000, 1));
    case PointsColumn:
      return c.point_standout_m ? tr("%1 mm").arg(localNumber(*c.point_standout_m * 1000, 1))
                                : QString();
    case ScoreColumn:
      return localNumber(c.score, 2);
    case StatusColumn:
      return statusName(r.status);
    case SeverityColumn:
      // Blank until assessed: a column of "Not assessed" would drown the few that are.
      return r.severity == Severity::None ? QString() : severityName(r.severity);
    case ActionColumn:
      return firstLine(fromUtf8(r.action));
    case DeadlineColumn:
      // ISO dates, as in the files and the decision summary: unambiguous in every language.
      return fromUtf8(r.deadline);
    case NoteColumn:
      return firstLine(fromUtf8(r.note));
    default:
      return {};
  }
}

QVariant ChangeListModel::sortKey(const DetectedChange& c, const ChangeReview& r,
                                  int column) const {
  switch (column) {
    case IdColumn:
      return c.id;
    case DepthColumn:
      return c.depth_m;
    case BearingColumn:
      return c.bearing_deg;
    case KindColumn:
      return static_cast<int>(c.kind);
    case SizeColumn:
      return c.area_m2;
    case DisplacementColumn:
      return c.max_displacement_m;
    case PointsColumn:
      return c.point_standout_m.value_or(-1);  // not checked first
    case ScoreColumn:
      return c.score;
    case StatusColumn:
      return static_cast<int>(r.status);
    case SeverityColumn:
      return static_cast<int>(r.severity);  // by rank: none < low < ... < critical
    case ActionColumn:
      return fromUtf8(r.action).toCaseFolded();
    case DeadlineColumn:
      return fromUtf8(r.deadline);  // ISO dates sort by time as text; none first
    case NoteColumn:
      return fromUtf8(r.note).toCaseFolded();
    default:
      return {};
  }
}

QVariant ChangeListModel::toolTip(const DetectedChange& c, const ChangeReview& r,
                                  int column) const {
  switch (column) {
    case KindColumn:
      return c.kind == ChangeKind::Gain ? tr("Gain: material added to the shaft's free space")
                                        : tr("Loss: material removed from the wall");
    case SizeColumn:
      return tr("Footprint on the wall: %1 m²\nBox: %2 × %3 × %4 m\nVolume: %5 m³")
          .arg(localNumber(c.area_m2, 3), localNumber(c.box.extent.x(), 2),
               localNumber(c.box.extent.y(), 2), localNumber(c.box.extent.z(), 2),
               localNumber(c.volume_m3, 4));
    case DisplacementColumn: {
      QString text = tr("Displacement of the wall: %1 mm (95th percentile), %2 mm on average")
                         .arg(localNumber(c.max_displacement_m * 1000, 1),
                              localNumber(c.mean_displacement_m * 1000, 1));
      if (c.point_standout_m)
        text += QLatin1Char('\n') + tr("Stands out of the campaigns' own points by %1 mm")
                                        .arg(localNumber(*c.point_standout_m * 1000, 1));
      return text;
    }
    case PointsColumn:
      return c.point_standout_m ? tr("Stands out of the campaigns' own points by %1 mm")
                                      .arg(localNumber(*c.point_standout_m * 1000, 1))
                                : tr("Not checked against the campaigns' points");
    case ScoreColumn:
      return tr("How far the change stands above the detection limit (0 to 1)");
    case StatusColumn:
      return decisionSummary(r);
    case SeverityColumn:
      return r.severity == Severity::None ? tr("Not assessed yet") : severityName(r.severity);
    case ActionColumn:
      return r.action.empty() ? QVariant() : QVariant(fromUtf8(r.action));
    case DeadlineColumn:
      if (r.deadline.empty()) return tr("No deadline");
      return isOverdue(r) ? tr("Overdue: the deadline %1 has passed").arg(fromUtf8(r.deadline))
                          : tr("To be done by %1").arg(fromUtf8(r.deadline));
    case NoteColumn:
      return r.note.empty() ? QVariant() : QVariant(fromUtf8(r.note));
    default:
      return {};
  }
}

QVariant ChangeListModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || section < 0 || section >= ColumnCount) return {};
  if (role == Qt::DisplayRole) {
    switch (section) {
      case IdColumn:
        return tr("ID");
      case DepthColumn:
        return tr("Depth");
      case BearingColumn:
        return tr("Bearing");
      case KindColumn:
        return tr("Kind");
      case SizeColumn:
        return tr("Size");
      case DisplacementColumn:
        return tr("Max. disp.");
      case PointsColumn:
        return tr("In points");
      case ScoreColumn:
        return tr("Score");
      case StatusColumn:
        return tr("Status");
      case SeverityColumn:
        return tr("Severity");
      case ActionColumn:
        return tr("Action");
      case DeadlineColumn:
        return tr("Deadline");
      case NoteColumn:
        return tr("Note");
      default:
        return {};
    }
  }
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case IdColumn:
        return tr("Change number, 1, 2, ... by depth");
      case DepthColumn:
        return tr("Depth of the change's centre below the collar (m)");
      case BearingColumn:
        return tr("Bearing of the change about the shaft axis, clockwise from north (°)");
      case KindColumn:
        return tr("Gain: material added to the shaft's free space; loss: material removed");
      case SizeColumn:
        return tr("Footprint on the wall (m²); the box extents are in the cell's tooltip");
      case DisplacementColumn:
        return tr("Largest displacement of the wall (95th percentile, mm)");
      case PointsColumn:
        return tr(
            "How far the change stands out of the campaigns' own points (mm); one that "
            "stands out by less than the detection limit is dismissed");
      case ScoreColumn:
        return tr("How far the change stands above the detection limit (0 to 1)");
      case StatusColumn:
        return tr("The inspector's decision: pending, confirmed or rejected");
      case SeverityColumn:
        return tr("How urgent the finding is: low, medium, high or critical");
      case ActionColumn:
        return tr("What is to be done about it");
      case DeadlineColumn:
        return tr("By when it is to be done (year-month-day); overdue ones in bold red");
      case NoteColumn:
        return tr("The inspector's note");
      default:
        return {};
    }
  }
  if (role == Qt::TextAlignmentRole)
    return static_cast<int>((isLeftAligned(section) ? Qt::AlignLeft : Qt::AlignRight) |
                            Qt::AlignVCenter);
  return {};
}

void ChangeListModel::retranslate() {
  Q_EMIT headerDataChanged(Qt::Horizontal, 0, ColumnCount - 1);
  if (!m_changes.empty()) Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

QString ChangeListModel::kindName(ChangeKind kind) {
  return kind == ChangeKind::Gain ? tr("Gain") : tr("Loss");
}

QString ChangeListModel::statusName(ReviewStatus status) {
  switch (status) {
    case ReviewStatus::Confirmed:
      return tr("Confirmed");
    case ReviewStatus::Rejected:
      return tr("Rejected");
    case ReviewStatus::Pending:
      break;
  }
  return tr("Pending");
}

QString ChangeListModel::severityName(Severity severity) {
  switch (severity) {
    case Severity::Low:
      return tr("Low", "severity");
    case Severity::Medium:
      return tr("Medium", "severity");
    case Severity::High:
      return tr("High", "severity");
    case Severity::Critical:
      return tr("Critical", "severity");
    case Severity::None:
      break;
  }
  return tr("Not assessed", "severity");
}

QColor ChangeListModel::severityColour(Severity severity) {
  switch (severity) {
    case Severity::Low:
      return {70, 105, 140};  // a quiet slate blue
    case Severity::Medium:
      return {170, 115, 0};  // amber, dark enough for text
    case Severity::High:
      return {205, 70, 10};
    case Severity::Critical:
      return {175, 0, 35};  // deep red (also bold in the list)
    case Severity::None:
      break;
  }
  return {};
}

QString ChangeListModel::kindWord(ChangeKind kind) {
  return kind == ChangeKind::Gain ? tr("gain", "within a sentence")
                                  : tr("loss", "within a sentence");
}

QString ChangeListModel::statusWord(ReviewStatus status) {
  switch (status) {
    case ReviewStatus::Confirmed:
      return tr("confirmed", "within a sentence");
    case ReviewStatus::Rejected:
      return tr("rejected", "within a sentence");
    case ReviewStatus::Pending:
      break;
  }
  return tr("pending", "within a sentence");
}

QColor ChangeListModel::kindColour(ChangeKind kind) {
  return changeKindColour(kind);
}

QColor ChangeListModel::statusColour(ReviewStatus status) {
  // A confirmed change is a finding (a warm, strong colour that is neither the red of the
  // displacement scale nor a kind colour); a rejected one is dismissed (grey); a pending one
  // still needs the inspector (amber).
  switch (status) {
    case ReviewStatus::Confirmed:
      return {200, 80, 0};
    case ReviewStatus::Rejected:
      return {110, 110, 110};
    case ReviewStatus::Pending:
      break;
  }
  return {214, 150, 0};
}

QIcon ChangeListModel::kindIcon(ChangeKind kind) {
  // A rounded square in the kind colour, like the legend swatches of the change pictures.
  const QColor colour = kindColour(kind);
  return drawnIcon([&colour](QPainter& p) {
    p.setPen(Qt::NoPen);
    p.setBrush(colour);
    p.drawRoundedRect(QRectF(0.15, 0.15, 0.7, 0.7), 0.15, 0.15);
  });
}

QIcon ChangeListModel::statusIcon(ReviewStatus status) {
  // Shape as well as colour, for colour-blind inspectors: a ring (to do), a tick, a cross.
  // Drawn for each call: callers keep the icon (a static one would outlive the application).
  switch (status) {
    case ReviewStatus::Confirmed:
      return drawnIcon([](QPainter& p) {
        p.setPen(Qt::NoPen);
        p.setBrush(statusColour(ReviewStatus::Confirmed));
        p.drawEllipse(QRectF(0.06, 0.06, 0.88, 0.88));
        QPainterPath tick;
        tick.moveTo(0.28, 0.52);
        tick.lineTo(0.44, 0.68);
        tick.lineTo(0.73, 0.34);
        p.setPen(QPen(Qt::white, 0.13, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.setBrush(Qt::NoBrush);
        p.drawPath(tick);
      });
    case ReviewStatus::Rejected:
      return drawnIcon([](QPainter& p) {
        p.setPen(Qt::NoPen);
        p.setBrush(statusColour(ReviewStatus::Rejected));
        p.drawEllipse(QRectF(0.06, 0.06, 0.88, 0.88));
        p.setPen(QPen(Qt::white, 0.13, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(QPointF(0.33, 0.33), QPointF(0.67, 0.67));
        p.drawLine(QPointF(0.67, 0.33), QPointF(0.33, 0.67));
      });
    case ReviewStatus::Pending:
      break;
  }
  return drawnIcon([](QPainter& p) {
    p.setPen(QPen(statusColour(ReviewStatus::Pending), 0.14));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(QRectF(0.17, 0.17, 0.66, 0.66));
  });
}

QIcon ChangeListModel::severityIcon(Severity severity) {
  const int rank = static_cast<int>(severity);
  const QColor colour =
      severity == Severity::None ? QColor(150, 150, 150) : severityColour(severity);
  return drawnIcon([rank, colour](QPainter& p) {
    constexpr double kWidth = 0.17, kGap = 0.06, kLeft = 0.07;
    for (int i = 0; i < 4; ++i) {
      const double height = 0.3 + 0.18 * i;
      const QRectF bar(kLeft + i * (kWidth + kGap), 0.92 - height, kWidth, height);
      if (i < rank) {
        p.setPen(Qt::NoPen);
        p.setBrush(colour);
      } else {
        p.setPen(QPen(QColor(150, 150, 150), 0.05));
        p.setBrush(Qt::NoBrush);
      }
      p.drawRect(bar);
    }
  });
}

QString ChangeListModel::decisionSummary(const ChangeReview& review) {
  if (review.isBlank()) return tr("Not reviewed yet");
  const QString who =
      review.inspector.empty() ? tr("an unnamed inspector") : fromUtf8(review.inspector);
  const QDateTime when = QDateTime::fromString(fromUtf8(review.decided_at), Qt::ISODate);
  const QString at =
      when.isValid() ? tr("%1 UTC").arg(when.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm")))
                     : QString();
  switch (review.status) {
    case ReviewStatus::Confirmed:
      return at.isEmpty() ? tr("Confirmed by %1").arg(who)
                          : tr("Confirmed by %1 on %2").arg(who, at);
    case ReviewStatus::Rejected:
      return at.isEmpty() ? tr("Rejected by %1").arg(who) : tr("Rejected by %1 on %2").arg(who, at);
    case ReviewStatus::Pending:
      break;
  }
  return at.isEmpty() ? tr("Pending; last edited by %1").arg(who)
                      : tr("Pending; last edited by %1 on %2").arg(who, at);
}

}  // namespace sw::ui
