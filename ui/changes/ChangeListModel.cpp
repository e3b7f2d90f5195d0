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

QString firstLine(const QString& s) {
  const qsizetype nl = s.indexOf(QLatin1Char('\n'));
  return nl < 0 ? s : s.left(nl) + QStringLiteral(" …");
}

}  // namespace

ChangeListModel::ChangeListModel(QObject* parent)
    : QAbstractTableModel(parent),
      m_kind_icons{kindIcon(ChangeKind::Gain), kindIcon(ChangeKind::Loss)},
      m_status_icons{statusIcon(ReviewStatus::Pending), statusIcon(ReviewStatus::Confirmed),
                     statusIcon(ReviewStatus::Rejected)} {}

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
      if (column == KindColumn || column == StatusColumn || column == NoteColumn)
        return static_cast<int>(Qt::AlignLeft | Qt::AlignVCenter);
      return static_cast<int>(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::ForegroundRole:
      if (column == KindColumn) return QBrush(kindColour(c.kind));
      if (column == StatusColumn && r.status != ReviewStatus::Pending)
        return QBrush(statusColour(r.status));
      return {};
    case Qt::DecorationRole:
      if (column == KindColumn) return m_kind_icons[static_cast<std::size_t>(c.kind)];
      if (column == StatusColumn) return m_status_icons[static_cast<std::size_t>(r.status)];
      return {};
    case Qt::FontRole:
      if (column == StatusColumn && r.status == ReviewStatus::Confirmed) {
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
      return tr("%1 m").arg(c.depth_m, 0, 'f', 2);
    case BearingColumn:
      // Rounded to whole degrees, 359.6 reads 0°, not 360°.
      return tr("%1°").arg(static_cast<int>(std::lround(c.bearing_deg)) % 360);
    case KindColumn:
      return kindName(c.kind);
    case SizeColumn:
      // Three significant digits for the small areas most changes have (0.023 m²).
      return tr("%1 m²").arg(c.area_m2, 0, 'f', c.area_m2 < 1 ? 3 : c.area_m2 < 100 ? 2 : 1);
    case DisplacementColumn:
      return tr("%1 mm").arg(c.max_displacement_m * 1000, 0, 'f', 1);
    case ScoreColumn:
      return QString::number(c.score, 'f', 2);
    case StatusColumn:
      return statusName(r.status);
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
    case ScoreColumn:
      return c.score;
    case StatusColumn:
      return static_cast<int>(r.status);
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
          .arg(c.area_m2, 0, 'f', 3)
          .arg(c.box.extent.x(), 0, 'f', 2)
          .arg(c.box.extent.y(), 0, 'f', 2)
          .arg(c.box.extent.z(), 0, 'f', 2)
          .arg(c.volume_m3, 0, 'f', 4);
    case DisplacementColumn:
      return tr("Displacement of the wall: %1 mm (95th percentile), %2 mm on average")
          .arg(c.max_displacement_m * 1000, 0, 'f', 1)
          .arg(c.mean_displacement_m * 1000, 0, 'f', 1);
    case ScoreColumn:
      return tr("How far the change stands above the detection limit (0 to 1)");
    case StatusColumn:
      return decisionSummary(r);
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
      case ScoreColumn:
        return tr("Score");
      case StatusColumn:
        return tr("Status");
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
      case ScoreColumn:
        return tr("How far the change stands above the detection limit (0 to 1)");
      case StatusColumn:
        return tr("The inspector's decision: pending, confirmed or rejected");
      case NoteColumn:
        return tr("The inspector's note");
      default:
        return {};
    }
  }
  if (role == Qt::TextAlignmentRole)
    return static_cast<int>(
        (section == KindColumn || section == StatusColumn || section == NoteColumn
             ? Qt::AlignLeft
             : Qt::AlignRight) |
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
