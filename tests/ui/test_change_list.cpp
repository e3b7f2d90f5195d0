// The change list (ui/changes): model and proxy pass QAbstractItemModelTester, sorting is
// numeric, the filters count right, C and R decide on the selected change but not while the
// note is typed, undo and redo restore the decision, and decisions survive saving, reloading and
// a re-run of the detection.
// clang-format off
// Core first: ChangesFile.h reaches TBB, which declares a function `emit` (Qt's macro).
#include "core/change/ChangesFile.h"
#include "core/change/ReviewFile.h"
// clang-format on

#include <QAbstractItemModelTester>
#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTableView>
#include <QUndoStack>
#include <QtTest>

#include "support/TestSupport.h"
#include "ui/changes/ChangeFilterModel.h"
#include "ui/changes/ChangeListModel.h"
#include "ui/changes/ChangeListPanel.h"
#include "ui/changes/ReviewStore.h"

namespace {

using sw::ChangeKind;
using sw::ReviewStatus;
using sw::ui::ChangeFilterModel;
using sw::ui::ChangeListModel;
using sw::ui::ChangeListPanel;

sw::DetectedChange change(int id, ChangeKind kind, double depth_m, double area_m2, double score) {
  sw::DetectedChange c;
  c.id = id;
  c.kind = kind;
  c.depth_m = depth_m;
  c.box.center = {0.1 * id, -0.2 * id, -depth_m};
  c.box.extent = {0.05, 0.4, 0.5};
  c.area_m2 = area_m2;
  c.volume_m3 = area_m2 * 0.03;
  c.max_displacement_m = 0.04 + 0.01 * id;
  c.mean_displacement_m = 0.02;
  c.bearing_deg = 45.0 * id;
  c.score = score;
  return c;
}

// Depths whose text sorts differently from their value ("100.00 m" < "9.50 m"), areas in
// another order than the ids.
std::vector<sw::DetectedChange> sampleChanges() {
  return {change(1, ChangeKind::Loss, 9.5, 0.30, 0.91),
          change(2, ChangeKind::Gain, 10.25, 2.5, 0.42),
          change(3, ChangeKind::Loss, 23.75, 0.04, 0.65),
          change(4, ChangeKind::Gain, 100.0, 11.0, 0.18),
          change(5, ChangeKind::Loss, 101.5, 0.9, 0.50)};
}

std::vector<int> idsInOrder(const QAbstractItemModel& m) {
  std::vector<int> ids;
  for (int r = 0; r < m.rowCount(); ++r)
    ids.push_back(m.index(r, 0).data(ChangeListModel::ChangeIdRole).toInt());
  return ids;
}

// A changes.json written by core, as `inspect` would.
void writeChanges(const std::filesystem::path& path, const std::vector<sw::DetectedChange>& changes,
                  double merge_gap_m = 0.2) {
  sw::ChangeSet set;
  set.limit.registration_source = "measured";
  set.changes = changes;
  sw::ChangeConfig config;
  config.merge_gap_m = merge_gap_m;
  sw::ChangesSources sources;
  sources.reference = "reference";
  sources.current = "current";
  sources.extra_parameters = {{"voxel_m", 0.02}};
  sw::saveChanges(path, sw::changesToJson(set, config, sources));
}

QString qpath(const std::filesystem::path& p) {
  return QString::fromStdString(p.string());
}

// The table row (in view order) showing change `id`, -1 when hidden.
int viewRowOf(const ChangeListPanel& panel, int id) {
  const auto ids = idsInOrder(*panel.filterModel());
  const auto it = std::find(ids.begin(), ids.end(), id);
  return it == ids.end() ? -1 : static_cast<int>(it - ids.begin());
}

void clickRow(ChangeListPanel& panel, int view_row) {
  QTableView* t = panel.table();
  const QRect r = t->visualRect(panel.filterModel()->index(view_row, ChangeListModel::DepthColumn));
  QTest::mouseClick(t->viewport(), Qt::LeftButton, {}, r.center());
}

QString statusText(const ChangeListPanel& panel, int id) {
  const int row = panel.model()->rowOfChange(id);
  return panel.model()->index(row, ChangeListModel::StatusColumn).data().toString();
}

// As text, so that QCOMPARE can print it ("confirmed").
QString status(const ChangeListPanel& panel, int id) {
  return QString::fromLatin1(
      sw::toString(panel.model()->review(panel.model()->rowOfChange(id)).status));
}

}  // namespace

class TestChangeList : public QObject {
  Q_OBJECT

 private slots:
  void modelsPassTheModelTester() {
    ChangeListModel model;
    ChangeFilterModel filter;
    filter.setSourceModel(&model);
    QAbstractItemModelTester t1(&model, QAbstractItemModelTester::FailureReportingMode::Fatal);
    QAbstractItemModelTester t2(&filter, QAbstractItemModelTester::FailureReportingMode::Fatal);
    model.setChanges(sampleChanges());
    QCOMPARE(model.rowCount(), 5);
    QCOMPARE(model.columnCount(), int(ChangeListModel::ColumnCount));
    filter.sort(ChangeListModel::SizeColumn, Qt::DescendingOrder);
    sw::ChangeReview r;
    r.status = ReviewStatus::Confirmed;
    r.note = "bolt sheared";
    QVERIFY(model.setReview(4, r));
    QVERIFY(!model.setReview(4, r));   // unchanged: nothing emitted
    QVERIFY(!model.setReview(99, r));  // no such change
    filter.setStatusFilter(ReviewStatus::Pending);
    QCOMPARE(filter.rowCount(), 4);
    filter.setKindFilter(ChangeKind::Loss);
    filter.setMinimumScore(0.5);
    filter.setNoteFilter(QStringLiteral("x"));
    filter.clearFilters();
    model.setChanges({});
    QCOMPARE(filter.rowCount(), 0);
    model.setChanges(sampleChanges());
    QCOMPARE(filter.rowCount(), 5);
  }

  void cellsShowUnitsAndSortKeysAreNumbers() {
    ChangeListModel model;
    model.setChanges(sampleChanges());
    const auto cell = [&](int row, int column, int role = Qt::DisplayRole) {
      return model.index(row, column).data(role);
    };
    QCOMPARE(cell(0, ChangeListModel::DepthColumn).toString(), QStringLiteral("9.50 m"));
    QCOMPARE(cell(0, ChangeListModel::BearingColumn).toString(), QStringLiteral("45°"));
    QCOMPARE(cell(1, ChangeListModel::SizeColumn).toString(), QStringLiteral("2.50 m²"));
    QCOMPARE(cell(2, ChangeListModel::SizeColumn).toString(), QStringLiteral("0.040 m²"));
    QCOMPARE(cell(0, ChangeListModel::DisplacementColumn).toString(), QStringLiteral("50.0 mm"));
    QCOMPARE(cell(0, ChangeListModel::ScoreColumn).toString(), QStringLiteral("0.91"));
    QCOMPARE(cell(0, ChangeListModel::KindColumn).toString(), QStringLiteral("Loss"));
    QCOMPARE(cell(1, ChangeListModel::KindColumn).toString(), QStringLiteral("Gain"));
    QCOMPARE(cell(0, ChangeListModel::StatusColumn).toString(), QStringLiteral("Pending"));
    QCOMPARE(cell(0, ChangeListModel::DepthColumn, ChangeListModel::SortRole).typeId(),
             QMetaType::Double);
    QCOMPARE(cell(3, ChangeListModel::DepthColumn, ChangeListModel::SortRole).toDouble(), 100.0);
    QCOMPARE(cell(3, ChangeListModel::SizeColumn, ChangeListModel::SortRole).toDouble(), 11.0);
    QCOMPARE(cell(2, ChangeListModel::ScoreColumn, ChangeListModel::ChangeIdRole).toInt(), 3);
    // The box extents are in the size cell's tooltip; the kind is drawn in its colour.
    QVERIFY(cell(0, ChangeListModel::SizeColumn, Qt::ToolTipRole)
                .toString()
                .contains(QStringLiteral("0.05 × 0.40 × 0.50 m")));
    QCOMPARE(cell(1, ChangeListModel::KindColumn, Qt::ForegroundRole).value<QBrush>().color(),
             QColor(170, 0, 170));
    QCOMPARE(cell(0, ChangeListModel::KindColumn, Qt::ForegroundRole).value<QBrush>().color(),
             QColor(0, 135, 60));
    QVERIFY(!cell(0, ChangeListModel::StatusColumn, Qt::DecorationRole).value<QIcon>().isNull());
    QCOMPARE(model.headerData(ChangeListModel::DepthColumn, Qt::Horizontal).toString(),
             QStringLiteral("Depth"));

    // A decision: dataChanged for the whole row, then reviewChanged with the id.
    QSignalSpy data_changed(&model, &QAbstractItemModel::dataChanged);
    QSignalSpy review_changed(&model, &ChangeListModel::reviewChanged);
    sw::ChangeReview r;
    r.status = ReviewStatus::Rejected;
    QVERIFY(model.setReview(3, r));
    QCOMPARE(data_changed.count(), 1);
    QCOMPARE(data_changed[0][0].toModelIndex(), model.index(2, 0));
    QCOMPARE(data_changed[0][1].toModelIndex(), model.index(2, ChangeListModel::NoteColumn));
    QCOMPARE(review_changed.count(), 1);
    QCOMPARE(review_changed[0][0].toInt(), 3);
    QCOMPARE(cell(2, ChangeListModel::StatusColumn).toString(), QStringLiteral("Rejected"));
  }

  void sortsNumericallyByDepthAndSize() {
    ChangeListModel model;
    model.setChanges(sampleChanges());
    ChangeFilterModel filter;
    filter.setSourceModel(&model);
    filter.sort(ChangeListModel::DepthColumn, Qt::DescendingOrder);
    QCOMPARE(idsInOrder(filter), (std::vector<int>{5, 4, 3, 2, 1}));  // text would put 9.50 first
    filter.sort(ChangeListModel::SizeColumn, Qt::AscendingOrder);
    QCOMPARE(idsInOrder(filter), (std::vector<int>{3, 1, 5, 2, 4}));
    filter.sort(ChangeListModel::SizeColumn, Qt::DescendingOrder);
    QCOMPARE(idsInOrder(filter), (std::vector<int>{4, 2, 5, 1, 3}));
    filter.sort(ChangeListModel::ScoreColumn, Qt::DescendingOrder);
    QCOMPARE(idsInOrder(filter), (std::vector<int>{1, 3, 5, 2, 4}));
  }

  void filtersCountTheRightRows() {
    ChangeListModel model;
    model.setChanges(sampleChanges());
    ChangeFilterModel filter;
    filter.setSourceModel(&model);
    sw::ChangeReview confirmed, rejected;
    confirmed.status = ReviewStatus::Confirmed;
    confirmed.note = "Spalling, about 7 cm";
    rejected.status = ReviewStatus::Rejected;
    rejected.note = "cable tray moved";
    model.setReview(1, confirmed);
    model.setReview(4, rejected);

    filter.setKindFilter(ChangeKind::Gain);
    QCOMPARE(filter.rowCount(), 2);
    filter.setKindFilter(ChangeKind::Loss);
    QCOMPARE(filter.rowCount(), 3);
    filter.setKindFilter(std::nullopt);
    filter.setStatusFilter(ReviewStatus::Pending);
    QCOMPARE(filter.rowCount(), 3);
    filter.setStatusFilter(ReviewStatus::Confirmed);
    QCOMPARE(idsInOrder(filter), (std::vector<int>{1}));
    filter.setStatusFilter(ReviewStatus::Rejected);
    QCOMPARE(idsInOrder(filter), (std::vector<int>{4}));
    filter.setStatusFilter(std::nullopt);
    filter.setMinimumScore(0.5);  // 0.50 itself passes
    QCOMPARE(idsInOrder(filter), (std::vector<int>{1, 3, 5}));
    filter.setMinimumScore(0.0);
    filter.setNoteFilter(QStringLiteral("SPALL"));  // any case
    QCOMPARE(idsInOrder(filter), (std::vector<int>{1}));
    filter.setNoteFilter(QStringLiteral("c"));
    QCOMPARE(filter.rowCount(), 2);
    // Filters combine; a decision that no longer matches leaves the list.
    filter.setNoteFilter(QString());
    filter.setKindFilter(ChangeKind::Loss);
    filter.setStatusFilter(ReviewStatus::Pending);
    QCOMPARE(idsInOrder(filter), (std::vector<int>{3, 5}));
    model.setReview(3, rejected);
    QCOMPARE(idsInOrder(filter), (std::vector<int>{5}));
    QVERIFY(filter.isFiltering());
    filter.clearFilters();
    QCOMPARE(filter.rowCount(), 5);
  }

  void filterControlsDriveTheProxy() {
    ChangeListPanel panel;
    panel.model()->setChanges(sampleChanges());
    auto* kind = panel.findChild<QComboBox*>(QStringLiteral("kindFilter"));
    QVERIFY(kind != nullptr);
    kind->setCurrentIndex(1);  // gain
    QCOMPARE(panel.filterModel()->rowCount(), 2);
    kind->setCurrentIndex(0);
    panel.findChild<QDoubleSpinBox*>(QStringLiteral("scoreFilter"))->setValue(0.6);
    QCOMPARE(panel.filterModel()->rowCount(), 2);
    QCOMPARE(panel.findChild<QLabel*>(QStringLiteral("countLabel"))->text(),
             QStringLiteral("2 of 5 shown: 0 confirmed, 0 rejected, 5 pending"));
    panel.findChild<QDoubleSpinBox*>(QStringLiteral("scoreFilter"))->setValue(0);
    panel.findChild<QComboBox*>(QStringLiteral("statusFilter"))->setCurrentIndex(2);
    QCOMPARE(panel.filterModel()->rowCount(), 0);
    panel.findChild<QLineEdit*>(QStringLiteral("noteFilter"))->setText(QStringLiteral("x"));
    QCOMPARE(panel.filterModel()->noteFilter(), QStringLiteral("x"));
  }

  void selectingARowEmitsChangeSelected() {
    ChangeListPanel panel;
    panel.resize(700, 400);
    panel.model()->setChanges(sampleChanges());
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QSignalSpy selected(&panel, &ChangeListPanel::changeSelected);
    panel.table()->sortByColumn(ChangeListModel::DepthColumn, Qt::DescendingOrder);
    clickRow(panel, 1);  // the second deepest: change 4
    QCOMPARE(selected.count(), 1);
    QCOMPARE(selected[0][0].toInt(), 4);
    QCOMPARE(panel.selectedChangeId(), 4);
    clickRow(panel, 1);  // the same row again: no new signal
    QCOMPARE(selected.count(), 1);
    QTest::keyClick(panel.table(), Qt::Key_Down);
    QCOMPARE(selected.count(), 2);
    QCOMPARE(selected[1][0].toInt(), 3);

    // From outside (a click in the 3D view): selected, shown though filtered, no signal back.
    panel.filterModel()->setKindFilter(ChangeKind::Loss);
    QVERIFY(panel.selectChange(2));  // a gain, hidden by the filter
    QCOMPARE(panel.selectedChangeId(), 2);
    QVERIFY(!panel.filterModel()->isFiltering());
    QCOMPARE(selected.count(), 2);
    QVERIFY(!panel.selectChange(77));
  }

  void keysCAndRDecideOnTheSelectedChange() {
    ChangeListPanel panel;
    panel.setInspector(QStringLiteral("jdoe"));
    panel.resize(700, 400);
    panel.model()->setChanges(sampleChanges());
    panel.show();
    panel.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&panel));
    QSignalSpy changed(&panel, &ChangeListPanel::reviewChanged);
    panel.table()->setFocus();
    clickRow(panel, viewRowOf(panel, 2));
    QTest::keyClick(panel.table(), Qt::Key_C);
    QCOMPARE(status(panel, 2), QStringLiteral("confirmed"));
    QCOMPARE(statusText(panel, 2), QStringLiteral("Confirmed"));
    const sw::ChangeReview& r = panel.model()->review(panel.model()->rowOfChange(2));
    QCOMPARE(QString::fromStdString(r.inspector), QStringLiteral("jdoe"));
    QVERIFY(sw::isIsoUtcTimestamp(r.decided_at));
    QCOMPARE(changed.count(), 1);
    QCOMPARE(changed[0][0].toInt(), 2);

    clickRow(panel, viewRowOf(panel, 5));
    QTest::keyClick(panel.table(), Qt::Key_R);
    QCOMPARE(status(panel, 5), QStringLiteral("rejected"));
    QCOMPARE(statusText(panel, 5), QStringLiteral("Rejected"));
    QCOMPARE(status(panel, 2), QStringLiteral("confirmed"));  // the other one stays
    QTest::keyClick(panel.table(), Qt::Key_C);                // rejected → confirmed
    QCOMPARE(status(panel, 5), QStringLiteral("confirmed"));
    QTest::keyClick(panel.table(), Qt::Key_C);  // already confirmed: no new undo step
    QCOMPARE(panel.undoStack()->count(), 3);

    // Typing "c" and "r" into the note field is text, not a decision.
    clickRow(panel, viewRowOf(panel, 3));
    auto* note = panel.findChild<QLineEdit*>(QStringLiteral("noteEdit"));
    QVERIFY(note != nullptr);
    note->setFocus();
    QTest::keyClicks(note, QStringLiteral("crack"));
    QCOMPARE(note->text(), QStringLiteral("crack"));
    QCOMPARE(status(panel, 3), QStringLiteral("pending"));
    QTest::keyClick(note, Qt::Key_Return);  // commits the note as one undo step
    const sw::ChangeReview& n = panel.model()->review(panel.model()->rowOfChange(3));
    QCOMPARE(QString::fromStdString(n.note), QStringLiteral("crack"));
    QVERIFY(n.status == ReviewStatus::Pending);
    QCOMPARE(panel.model()->index(2, ChangeListModel::NoteColumn).data().toString(),
             QStringLiteral("crack"));
    QCOMPARE(panel.undoStack()->count(), 4);
  }

  void undoAndRedoRestoreTheDecision() {
    ChangeListPanel panel;
    panel.model()->setChanges(sampleChanges());
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QUndoStack* undo = panel.undoStack();
    QVERIFY(panel.selectChange(1));
    panel.confirmSelected();
    panel.setNoteOfSelected(QStringLiteral("spalling"));
    QVERIFY(panel.selectChange(4));
    panel.rejectSelected();
    QCOMPARE(undo->count(), 3);
    QCOMPARE(undo->undoText(), QStringLiteral("Reject change 4"));

    undo->undo();
    QCOMPARE(status(panel, 4), QStringLiteral("pending"));
    QVERIFY(panel.model()->review(panel.model()->rowOfChange(4)).isBlank());
    QCOMPARE(statusText(panel, 4), QStringLiteral("Pending"));
    undo->undo();
    QVERIFY(panel.model()->review(0).note.empty());
    QCOMPARE(status(panel, 1), QStringLiteral("confirmed"));
    undo->undo();
    QCOMPARE(status(panel, 1), QStringLiteral("pending"));
    undo->redo();
    undo->redo();
    undo->redo();
    QCOMPARE(status(panel, 1), QStringLiteral("confirmed"));
    QCOMPARE(QString::fromStdString(panel.model()->review(0).note), QStringLiteral("spalling"));
    QCOMPARE(status(panel, 4), QStringLiteral("rejected"));
    QCOMPARE(statusText(panel, 4), QStringLiteral("Rejected"));
  }

  void decidingUnderAStatusFilterMovesOnToTheNextChange() {
    ChangeListPanel panel;
    panel.model()->setChanges(sampleChanges());
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.findChild<QComboBox*>(QStringLiteral("statusFilter"))->setCurrentIndex(1);  // pending
    QSignalSpy selected(&panel, &ChangeListPanel::changeSelected);
    clickRow(panel, 1);  // change 2
    panel.confirmSelected();
    QCOMPARE(panel.filterModel()->rowCount(), 4);
    QCOMPARE(panel.selectedChangeId(), 3);  // the one that took its place
    QCOMPARE(selected.count(), 2);
    QCOMPARE(selected[1][0].toInt(), 3);
  }

  void decisionsSurviveSavingReloadingAndARerun() {
    sw::test::TempDir dir;
    const auto changes_json = dir / "changes.json";
    writeChanges(changes_json, sampleChanges());
    {
      ChangeListPanel panel;
      panel.setInspector(QStringLiteral("A. Müller"));
      QVERIFY(panel.openChanges(qpath(changes_json)));
      QCOMPARE(panel.model()->rowCount(), 5);
      QCOMPARE(panel.bannerText(), QString());
      QVERIFY(panel.selectChange(3));
      panel.confirmSelected();
      panel.setNoteOfSelected(QStringLiteral("Spalling below the bunton, äöü"));
      QVERIFY(panel.selectChange(5));
      panel.rejectSelected();
    }
    QVERIFY(std::filesystem::exists(dir / "review.json"));  // saved as decided
    const sw::ReviewDocument saved = sw::loadReview(dir / "review.json");
    QCOMPARE(saved.decisions.size(), std::size_t{2});
    QCOMPARE(QString::fromStdString(saved.decisions[0].review.inspector),
             QStringLiteral("A. Müller"));

    {
      ChangeListPanel panel;
      QVERIFY(panel.openChanges(qpath(changes_json)));
      QCOMPARE(status(panel, 3), QStringLiteral("confirmed"));
      QCOMPARE(QString::fromStdString(panel.model()->review(2).note),
               QStringLiteral("Spalling below the bunton, äöü"));
      QCOMPARE(status(panel, 5), QStringLiteral("rejected"));
      QCOMPARE(status(panel, 1), QStringLiteral("pending"));
      QCOMPARE(panel.store()->loadReport().restored, 2);
      QCOMPARE(panel.bannerText(), QString());  // nothing to warn about
      QCOMPARE(panel.undoStack()->count(), 0);
    }

    // A re-run with the same parameters that no longer finds change 5, and finds change 3 4 cm
    // away under another number: 3's decision follows, 5's is reported and kept.
    std::vector<sw::DetectedChange> rerun = sampleChanges();
    rerun.erase(rerun.begin() + 4);
    rerun[2].box.center += Eigen::Vector3d(0.04, 0, 0);
    rerun[2].id = 7;
    writeChanges(changes_json, rerun);
    {
      ChangeListPanel panel;
      QVERIFY(panel.openChanges(qpath(changes_json)));
      QCOMPARE(status(panel, 7), QStringLiteral("confirmed"));
      QCOMPARE(panel.store()->loadReport().orphaned, 1);
      QVERIFY2(panel.bannerText().contains(QStringLiteral("change 5 (loss at 101.50 m, rejected)")),
               qPrintable(panel.bannerText()));
      QVERIFY(panel.selectChange(1));
      panel.confirmSelected();  // saves; the orphan stays in the file
    }
    const sw::ReviewDocument after = sw::loadReview(dir / "review.json");
    QCOMPARE(after.decisions.size(), std::size_t{2});
    QCOMPARE(after.orphaned.size(), std::size_t{1});
    QCOMPARE(after.orphaned[0].change_id, 5);

    // Other parameters: nothing is applied, the banner says why, and the first decision keeps
    // the old file aside before it replaces it.
    writeChanges(changes_json, rerun, 0.3);
    {
      ChangeListPanel panel;
      QVERIFY(panel.openChanges(qpath(changes_json)));
      QCOMPARE(status(panel, 7), QStringLiteral("pending"));
      QCOMPARE(panel.store()->loadReport().set_aside, 3);
      QVERIFY2(panel.bannerText().contains(QStringLiteral("merge_gap_m was 0.2, now 0.3")),
               qPrintable(panel.bannerText()));
      QVERIFY(panel.selectChange(2));
      panel.rejectSelected();
    }
    int aside = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
      if (entry.path().filename().string().rfind("review.other-parameters-", 0) == 0) {
        ++aside;
        QCOMPARE(sw::loadReview(entry.path()).decisions.size(), std::size_t{2});
      }
    QCOMPARE(aside, 1);
    const sw::ReviewDocument replaced = sw::loadReview(dir / "review.json");
    QCOMPARE(replaced.decisions.size(), std::size_t{1});
    QVERIFY(replaced.orphaned.empty());
  }

  void unreadableFilesAreReportedNamingTheFile() {
    sw::test::TempDir dir;
    ChangeListPanel panel;
    QVERIFY(!panel.openChanges(qpath(dir / "changes.json")));
    QVERIFY2(panel.bannerText().contains(QStringLiteral("changes.json")),
             qPrintable(panel.bannerText()));

    writeChanges(dir / "changes.json", sampleChanges());
    sw::test::writeFile(dir / "review.json", "{\"format\": \"shaftwatch-review\", \"version\": 7}");
    QVERIFY(panel.openChanges(qpath(dir / "changes.json")));
    QVERIFY(panel.store()->loadReport().unreadable);
    QVERIFY2(panel.bannerText().contains(
                 QStringLiteral("version: version 7 was written by a newer ShaftWatch")),
             qPrintable(panel.bannerText()));
    QVERIFY(panel.selectChange(1));
    panel.confirmSelected();
    QCOMPARE(sw::loadReview(dir / "review.json").decisions.size(), std::size_t{1});
    int aside = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
      if (entry.path().filename().string().rfind("review.unreadable-", 0) == 0) {
        ++aside;
        QVERIFY(sw::test::readFile(entry.path()) ==
                "{\"format\": \"shaftwatch-review\", \"version\": 7}");
      }
    QCOMPARE(aside, 1);
  }
};

QTEST_MAIN(TestChangeList)
#include "test_change_list.moc"
