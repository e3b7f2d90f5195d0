#pragma once
// The changes of the volumes that the check against the campaigns' own points dismissed
// (changes.json "dismissed", docs/change-detection.md "Checked against the points"), for the
// inspector to look at: a button that says how many there are and opens the list (closed by
// default), and the list itself, read-only (depth, bearing, kind, size, the displacement in the
// volumes and how far the points stand out). Selecting one emits dismissedSelected, and the main
// window moves the views to it. Hidden when there are none. A dismissed change takes no
// decision: it is not a change.

#include <QWidget>
#include <vector>

#include "core/change/Changes.h"

class QLabel;
class QTableView;
class QToolButton;

namespace sw::ui {

class ChangeListModel;

class DismissedPanel : public QWidget {
  Q_OBJECT

 public:
  explicit DismissedPanel(QWidget* parent = nullptr);

  // Replaces the list (ids 1, 2, ... by depth, as in changes.json); closes it.
  void setChanges(std::vector<DetectedChange> dismissed);
  int count() const;
  ChangeListModel* model() const { return m_model; }
  QTableView* table() const { return m_table; }
  QToolButton* toggle() const { return m_toggle; }

  bool isOpen() const;
  void setOpen(bool open);
  int selectedId() const;  // the current row's change, 0 when there is none
  // Opens the list and selects the dismissed change `id` without emitting dismissedSelected;
  // false when there is none.
  bool select(int id);
  void clearSelection();

 signals:
  void dismissedSelected(int id);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();

  ChangeListModel* m_model = nullptr;
  QToolButton* m_toggle = nullptr;
  QLabel* m_hint = nullptr;
  QTableView* m_table = nullptr;
  bool m_selecting = false;
};

}  // namespace sw::ui
