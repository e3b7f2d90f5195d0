#pragma once
// The detected changes and the inspector's decision on each, as a table: one row per change,
// in the order of changes.json (by depth). DisplayRole is text with units, numbers in the
// interface language's locale ("12,35 m" in German); SortRole gives the plain number (a
// severity's rank, an ISO date) so that sorting by depth, size or severity is by value.

#include <QAbstractTableModel>
#include <QColor>
#include <QIcon>
#include <array>
#include <vector>

#include "core/change/Changes.h"
#include "core/change/Review.h"

namespace sw::ui {

class ChangeListModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column {
    IdColumn,
    DepthColumn,
    BearingColumn,
    KindColumn,
    SizeColumn,
    DisplacementColumn,
    PointsColumn,  // how far the change stands out of the campaigns' points (the check's figure)
    ScoreColumn,
    StatusColumn,
    SeverityColumn,
    ActionColumn,
    DeadlineColumn,
    NoteColumn,
    ColumnCount
  };
  enum Role {
    SortRole = Qt::UserRole + 1,  // double, int or QString: what the column sorts by
    ChangeIdRole,                 // int, on every column
  };

  explicit ChangeListModel(QObject* parent = nullptr);

  // Replaces the rows. `reviews` is one per change in the same order, or empty (all pending).
  // Throws std::invalid_argument for any other size.
  void setChanges(std::vector<DetectedChange> changes, std::vector<ChangeReview> reviews = {});
  const std::vector<DetectedChange>& changes() const { return m_changes; }
  const std::vector<ChangeReview>& reviews() const { return m_reviews; }
  const DetectedChange& change(int row) const { return m_changes.at(static_cast<size_t>(row)); }
  const ChangeReview& review(int row) const { return m_reviews.at(static_cast<size_t>(row)); }
  int rowOfChange(int change_id) const;  // -1 when there is none

  // Sets the decision on change `change_id`: dataChanged for its row, then reviewChanged.
  // Returns false (and emits nothing) when there is no such change or nothing would change.
  bool setReview(int change_id, const ChangeReview& review);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

  // After a language change: headers and the translated cells are refetched.
  void retranslate();

  static QString kindName(ChangeKind kind);
  static QString statusName(ReviewStatus status);
  // "Not assessed", "Low", ... "Critical".
  static QString severityName(Severity severity);
  // Readable as text on a light background; more urgent, warmer and darker. None: invalid.
  static QColor severityColour(Severity severity);
  // The same within a sentence ("change 3: gain at 8.01 m"); languages differ in whether the
  // word is capitalised there, so these are strings of their own, not kindName().toLower().
  static QString kindWord(ChangeKind kind);
  static QString statusWord(ReviewStatus status);
  // Kind colours as in the change pictures (core/change/ChangeDrawing.h), status colours of the
  // list; both readable as text on a light background.
  static QColor kindColour(ChangeKind kind);
  static QColor statusColour(ReviewStatus status);
  static QIcon kindIcon(ChangeKind kind);
  static QIcon statusIcon(ReviewStatus status);
  // Four rising bars, as many filled as the rank (low 1 .. critical 4), in the severity colour:
  // the shape tells the severity without the colour. None: four empty bars.
  static QIcon severityIcon(Severity severity);
  // "Confirmed by jdoe on 2026-05-04 09:15 UTC", "Not reviewed yet", ...
  static QString decisionSummary(const ChangeReview& review);

 signals:
  void reviewChanged(int change_id);

 private:
  QVariant display(const DetectedChange& c, const ChangeReview& r, int column) const;
  QVariant sortKey(const DetectedChange& c, const ChangeReview& r, int column) const;
  QVariant toolTip(const DetectedChange& c, const ChangeReview& r, int column) const;

  std::vector<DetectedChange> m_changes;
  std::vector<ChangeReview> m_reviews;
  std::array<QIcon, 2> m_kind_icons;      // by ChangeKind
  std::array<QIcon, 3> m_status_icons;    // by ReviewStatus
  std::array<QIcon, 5> m_severity_icons;  // by Severity
};

}  // namespace sw::ui
