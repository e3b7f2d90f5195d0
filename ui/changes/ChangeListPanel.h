#pragma once
// The change list of the main window: filters above, the sortable table of changes, and below
// it the decision on the selected change (Confirm with C, Reject with R; severity, action,
// deadline and a note; who decided and when). Every committed edit is one undoable step
// (undoStack(), for the Edit menu) that stamps the inspector and the time, and is saved to the
// review.json beside the changes.json as it is made (ReviewStore). Text fields commit on Enter or
// when they lose the focus, the severity when it is chosen, the deadline when it is switched on
// or off, picked in the calendar, or typed and left.

#include <QString>
#include <QWidget>

#include "core/change/Review.h"
#include "core/change/ReviewFile.h"

class QAction;
class QBoxLayout;
class QCheckBox;
class QComboBox;
class QDateEdit;
class QDoubleSpinBox;
class QFrame;
class QGridLayout;
class QHBoxLayout;
class QGroupBox;
class QLabel;
class QLineEdit;
class QTableView;
class QToolButton;
class QUndoStack;
class QModelIndex;

namespace sw::ui {

class ChangeFilterModel;
class ChangeListModel;
class DismissedPanel;
class ReviewStore;

class ChangeListPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ChangeListPanel(QWidget* parent = nullptr);

  // Loads DIR/changes.json and the decisions of DIR/review.json (ReviewStore::open). What the
  // inspector should know (earlier decisions that found no change, a review.json made with
  // other parameters) shows in a banner above the list. Returns false when changes.json cannot
  // be read; the banner then names the file and the problem, and errorString() holds it.
  // With `project_review`, the decisions come from a project instead and review.json is left
  // alone (ReviewStore::openWithReview); the main window saves them with the project.
  bool openChanges(const QString& changes_json, const ReviewDocument* project_review = nullptr);
  QString errorString() const { return m_error; }
  // An empty list (no inspection): nothing is saved anywhere until openChanges().
  void clearChanges();
  QString bannerText() const;  // "" when the banner is hidden

  // Recorded with every decision ("who"); the login name by default.
  void setInspector(const QString& name) { m_inspector = name; }
  QString inspector() const { return m_inspector; }

  int selectedChangeId() const;  // 0 when no change is selected

  ChangeListModel* model() const { return m_model; }
  ChangeFilterModel* filterModel() const { return m_filter; }
  ReviewStore* store() const { return m_store; }
  QTableView* table() const { return m_table; }
  // Below the list: the changes the check against the campaigns' points dismissed.
  DismissedPanel* dismissedPanel() const { return m_dismissed; }
  // The main window adds its undo and redo actions (QUndoStack::createUndoAction) to the Edit
  // menu; the panel has none of its own, so Ctrl+Z is never ambiguous.
  QUndoStack* undoStack() const { return m_undo; }
  // Shortcuts C and R, active while the table or the decision box has the focus (the note field
  // takes typed letters for itself).
  QAction* confirmAction() const { return m_confirm; }
  QAction* rejectAction() const { return m_reject; }

 public slots:
  // Selects the change (from outside: a click in the 3D view). Filters that hide it are
  // cleared. Does not emit changeSelected. Returns false when there is no such change.
  bool selectChange(int change_id);
  // No change selected (the inspector looks at a dismissed one). Does not emit changeSelected.
  void clearSelection();
  void confirmSelected();
  void rejectSelected();
  // Each sets one field of the selected change as one undoable edit (nothing when there is no
  // selection or nothing would change) and shows it in the decision box.
  void setNoteOfSelected(const QString& note);
  void setSeverityOfSelected(sw::Severity severity);
  void setActionOfSelected(const QString& action);
  // `deadline`: "YYYY-MM-DD", or empty for none; any other text is ignored.
  void setDeadlineOfSelected(const QString& deadline);

 signals:
  // The inspector selected a change in the list (the main window moves the 3D camera and the
  // slice viewer to it).
  void changeSelected(int change_id);
  // A decision changed: made, edited, undone or redone.
  void reviewChanged(int change_id);

 protected:
  void changeEvent(QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void buildFilterBar(QWidget* bar);
  void buildDecisionBox();
  // The filters in one row or two, the decision box below or beside the table, by the width.
  void arrange();
  void placeFilters(bool one_row);
  void retranslate();
  void applyFilters();
  void clearFilterControls();
  void fitColumns();
  void updateCount();
  void showBanner(const QString& text, bool error);
  void onCurrentRowChanged(const QModelIndex& current);
  void refreshDecisionBox();
  void decide(ReviewStatus status);
  // The edits typed into the decision box and not committed yet (before another change is
  // shown or decided on).
  void commitPendingEdits();
  void commitNote();
  void commitAction();
  void commitSeverity();
  void commitDeadline();
  // Pushes `after` (stamped with the inspector and the time) for the change the decision box
  // shows, unless it equals the present review.
  void commitEdit(ChangeReview after, const QString& text);
  void pushReview(int change_id, const ChangeReview& after, const QString& text);

  ChangeListModel* m_model = nullptr;
  ChangeFilterModel* m_filter = nullptr;
  ReviewStore* m_store = nullptr;
  QUndoStack* m_undo = nullptr;
  QAction* m_confirm = nullptr;
  QAction* m_reject = nullptr;

  QComboBox* m_kind_combo = nullptr;
  QComboBox* m_status_combo = nullptr;
  QComboBox* m_severity_filter = nullptr;
  QDoubleSpinBox* m_score_spin = nullptr;
  QLineEdit* m_note_filter = nullptr;
  QLabel* m_count = nullptr;
  QFrame* m_banner = nullptr;
  QLabel* m_banner_text = nullptr;
  QToolButton* m_banner_close = nullptr;
  QHBoxLayout* m_filter_row1 = nullptr;
  QHBoxLayout* m_filter_row2 = nullptr;
  QBoxLayout* m_body = nullptr;
  QTableView* m_table = nullptr;
  DismissedPanel* m_dismissed = nullptr;
  QGroupBox* m_decision = nullptr;
  QLabel* m_title = nullptr;
  QToolButton* m_confirm_button = nullptr;
  QToolButton* m_reject_button = nullptr;
  QLabel* m_who = nullptr;
  QLabel* m_severity_label = nullptr;
  QComboBox* m_severity_combo = nullptr;
  QCheckBox* m_deadline_check = nullptr;
  QDateEdit* m_deadline_edit = nullptr;
  QLabel* m_action_label = nullptr;
  QLineEdit* m_action_edit = nullptr;
  QLabel* m_note_label = nullptr;
  QLineEdit* m_note_edit = nullptr;

  QString m_inspector;
  QString m_error;
  int m_current_id = 0;    // the selected change, as last announced
  int m_editing_id = 0;    // the change the decision box shows
  QString m_note_shown;    // the note text as put into the note field
  QString m_action_shown;  // the same for the action
  bool m_selecting_from_outside = false;
  bool m_filters_in_one_row = false;
  bool m_decision_beside = false;
};

}  // namespace sw::ui
