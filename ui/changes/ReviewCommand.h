#pragma once
// An undoable edit of one change's decision (confirm, reject, note). It names the change by id,
// so it stays right however the list is sorted or filtered.

#include <QUndoCommand>

#include "core/change/Review.h"

namespace sw::ui {

class ChangeListModel;

class ReviewCommand : public QUndoCommand {
 public:
  // `model` must outlive the command (the panel owns both and clears the stack first).
  ReviewCommand(ChangeListModel* model, int change_id, ChangeReview before, ChangeReview after,
                const QString& text);

  void redo() override;
  void undo() override;
  int changeId() const { return m_change_id; }

 private:
  ChangeListModel* m_model;
  int m_change_id;
  ChangeReview m_before;
  ChangeReview m_after;
};

}  // namespace sw::ui
