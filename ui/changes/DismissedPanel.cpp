#include "ui/changes/DismissedPanel.h"

#include <QEvent>
#include <QHeaderView>
#include <QLabel>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/changes/ChangeFilterModel.h"
#include "ui/changes/ChangeListModel.h"
#include "ui/changes/TableSelection.h"

namespace sw::ui {

DismissedPanel::DismissedPanel(QWidget* parent) : QWidget(parent) {
  m_model = new ChangeListModel(this);
  auto* sorted = new ChangeFilterModel(this);  // no filter: sorts by value
  sorted->setSourceModel(m_model);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);
  m_toggle = new QToolButton(this);
  m_toggle->setObjectName(QStringLiteral("dismissedToggle"));
  m_toggle->setCheckable(true);
  m_toggle->setAutoRaise(true);
  m_toggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  m_toggle->setArrowType(Qt::RightArrow);
  layout->addWidget(m_toggle);
  m_hint = new QLabel(this);
  m_hint->setWordWrap(true);
  layout->addWidget(m_hint);

  m_table = new QTableView(this);
  m_table->setObjectName(QStringLiteral("dismissedTable"));
  m_table->setModel(sorted);
  m_table->setSortingEnabled(true);
  m_table->sortByColumn(ChangeListModel::IdColumn, Qt::AscendingOrder);
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setSelectionMode(QAbstractItemView::SingleSelection);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->setAlternatingRowColors(true);
  m_table->setWordWrap(false);
  m_table->verticalHeader()->hide();
  m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 8);
  m_table->horizontalHeader()->setHighlightSections(false);
  // The points' figure beside the volumes', not at the far edge.
  m_table->horizontalHeader()->setStretchLastSection(false);
  // What the check weighed, not what an inspector decides: no score, status or review fields.
  for (const int column : {ChangeListModel::ScoreColumn, ChangeListModel::StatusColumn,
                           ChangeListModel::SeverityColumn, ChangeListModel::ActionColumn,
                           ChangeListModel::DeadlineColumn, ChangeListModel::NoteColumn})
    m_table->setColumnHidden(column, true);
  layout->addWidget(m_table);

  connect(m_toggle, &QToolButton::toggled, this, [this](bool open) { setOpen(open); });
  connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) {
            if (m_selecting) return;
            Q_EMIT dismissedSelected(
                current.isValid() ? current.data(ChangeListModel::ChangeIdRole).toInt() : 0);
          });
  setOpen(false);
  retranslate();
  hide();
}

void DismissedPanel::setChanges(std::vector<DetectedChange> dismissed) {
  m_model->setChanges(std::move(dismissed));
  setOpen(false);
  setVisible(m_model->rowCount() > 0);
  // As high as its rows, up to five, then it scrolls: the changes above keep the room.
  const int rows = std::clamp(m_model->rowCount(), 1, 5);
  m_table->setFixedHeight(m_table->horizontalHeader()->sizeHint().height() +
                          rows * m_table->verticalHeader()->defaultSectionSize() +
                          2 * m_table->frameWidth());
  retranslate();  // the count in the button, and the columns fitted to the new rows
}

int DismissedPanel::count() const {
  return m_model->rowCount();
}

bool DismissedPanel::isOpen() const {
  return m_toggle->isChecked();
}

void DismissedPanel::setOpen(bool open) {
  if (m_toggle->isChecked() != open) {
    m_toggle->setChecked(open);  // comes back here through toggled
    return;
  }
  m_toggle->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
  m_hint->setVisible(open);
  m_table->setVisible(open);
}

int DismissedPanel::selectedId() const {
  // The current row's: a click makes a row current before it selects it, and the listeners of
  // dismissedSelected ask in between.
  const QModelIndex current = m_table->selectionModel()->currentIndex();
  return current.isValid() ? current.data(ChangeListModel::ChangeIdRole).toInt() : 0;
}

bool DismissedPanel::select(int id) {
  const int row = m_model->rowOfChange(id);
  if (row < 0) return false;
  setOpen(true);
  const auto* sorted = static_cast<const ChangeFilterModel*>(m_table->model());
  const QModelIndex index = sorted->mapFromSource(m_model->index(row, 0));
  m_selecting = true;
  selectRowOf(m_table, index);
  m_selecting = false;
  return true;
}

void DismissedPanel::clearSelection() {
  m_selecting = true;
  m_table->selectionModel()->clear();
  m_selecting = false;
}

void DismissedPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void DismissedPanel::retranslate() {
  m_toggle->setText(tr("Dismissed by the campaigns' points (%1)").arg(count()));
  m_toggle->setToolTip(
      tr("Show the changes of the volumes that the campaigns' own points do "
         "not show"));
  m_hint->setText(
      tr("These differ between the volumes, but the surveys' own points stand out "
         "by less than the detection limit there, so they are not counted as "
         "changes. Select one to look at it."));
  m_model->retranslate();
  m_table->resizeColumnsToContents();  // the words changed length
}

}  // namespace sw::ui
