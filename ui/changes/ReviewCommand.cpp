#include "ui/changes/ReviewCommand.h"

#include "ui/changes/ChangeListModel.h"

namespace sw::ui {

ReviewCommand::ReviewCommand(ChangeListModel* model, int change_id, ChangeReview before,
                             ChangeReview after, const QString& text)
    : QUndoCommand(text),
      m_model(model),
      m_change_id(change_id),
      m_before(std::move(before)),
      m_after(std::move(after)) {}

void ReviewCommand::redo() {
  m_model->setReview(m_change_id, m_after);
}

void ReviewCommand::undo() {
  m_model->setReview(m_change_id, m_before);
}

}  // namespace sw::ui
