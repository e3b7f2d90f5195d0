#pragma once
// Row selection in the change tables (the change list and the dismissed list): one change per
// row, identified by ChangeListModel::ChangeIdRole.

#include <QItemSelectionModel>
#include <QModelIndex>
#include <QTableView>

#include "ui/changes/ChangeListModel.h"

namespace sw::ui {

// The id of the change in the table's selected row, 0 when no row is selected.
inline int selectedChangeIdIn(const QTableView* table) {
  const QItemSelectionModel* selection = table->selectionModel();
  const QModelIndex current = selection->currentIndex();
  if (!current.isValid() || !selection->isRowSelected(current.row())) return 0;
  return current.data(ChangeListModel::ChangeIdRole).toInt();
}

// Makes the row of `index` (the table's own model) the only selected one and scrolls to it.
inline void selectRowOf(QTableView* table, const QModelIndex& index) {
  table->selectionModel()->setCurrentIndex(
      index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  table->scrollTo(index);
}

}  // namespace sw::ui
