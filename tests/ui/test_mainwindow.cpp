// The whole app under Xvfb (issue 6, "A GUI test"): the demo campaigns opened, the inspection
// run through the window's own job system, a change selected, 20 slices stepped, one change
// confirmed and one rejected; the pictures checked and saved. With SHAFTWATCH_UPDATE_SCREENSHOTS=1
// they are written into docs/screenshots/, otherwise into the test's temporary directory.
#include "core/sim/Presets.h"
#include "core/sim/Simulator.h"
#include "core/sim/Truth.h"
// clang-format off
#include <QtTest>
// clang-format on

#include <QAbstractItemModel>
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableView>
#include <QToolButton>
#include <QUndoStack>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "support/TestSupport.h"
#include "ui/MainWindow.h"
#include "ui/changes/ChangeListModel.h"
#include "ui/changes/ChangeListPanel.h"
#include "ui/changes/DismissedPanel.h"
#include "ui/jobs/EventLoopMonitor.h"
#include "ui/jobs/JobRunner.h"
#include "ui/log/LogPanel.h"
#include "ui/settings/Translation.h"
#include "ui/slice/SliceViewer.h"
#include "ui/view3d/ShaftView.h"
#include "ui/view3d/VtkWindow.h"

namespace {

QString str(const std::filesystem::path& p) {
  return QString::fromStdString(p.string());
}

QString screenshotDir(const sw::test::TempDir& tmp) {
  if (qEnvironmentVariable("SHAFTWATCH_UPDATE_SCREENSHOTS") == QLatin1String("1"))
    return QStringLiteral(SHAFTWATCH_SOURCE_DIR) + QStringLiteral("/docs/screenshots");
  return str(tmp.path());
}

// Distinct colours in a region, counted on a 4-pixel grid.
int distinctColours(const QImage& image, const QRect& region) {
  QSet<QRgb> seen;
  for (int y = region.top(); y <= region.bottom(); y += 4)
    for (int x = region.left(); x <= region.right(); x += 4)
      seen.insert(image.pixel(x, y));
  return static_cast<int>(seen.size());
}

// Pixels near `centre` (within `radius`) that are the selection's yellow outline.
int highlightPixels(const QImage& image, QPoint centre, int radius) {
  int n = 0;
  for (int y = centre.y() - radius; y <= centre.y() + radius; ++y)
    for (int x = centre.x() - radius; x <= centre.x() + radius; ++x) {
      if (!image.rect().contains(x, y)) continue;
      const QColor c = QColor::fromRgb(image.pixel(x, y));
      if (c.red() > 200 && c.green() > 180 && c.blue() < 90) ++n;
    }
  return n;
}

}  // namespace

class TestMainWindow : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);  // recent files and settings stay out of $HOME
    m_tmp = std::make_unique<sw::test::TempDir>();
    sw::sim::simulate(sw::sim::presetConfig("demo", 1), m_tmp->path() / "demo");
  }
  void cleanupTestCase() { m_tmp.reset(); }

  // The window icon is compiled into the library in every size Application.cpp sets.
  void embedsTheWindowIcon() {
    for (const int size : {16, 24, 32, 48, 64, 128, 256}) {
      const QImage icon(QStringLiteral(":/icons/shaftwatch-%1.png").arg(size));
      QCOMPARE(icon.size(), QSize(size, size));
    }
  }

  void runsTheInspectionReviewsChangesAndShowsThem() {
    const auto& tmp = *m_tmp;
    sw::ui::MainWindow window;
    window.resize(1500, 940);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openCampaign(str(tmp.path() / "demo" / "reference"), true));
    QVERIFY(window.openCampaign(str(tmp.path() / "demo" / "current"), false));
    QVERIFY(window.statusText().contains(QStringLiteral("frame")));

    // The whole pipeline through the window's jobs, with the event loop watched while the
    // inspection job (fusion, alignment, detection) runs, and separately while the results are
    // loaded and handed to the views (docs/performance.md has both).
    window.setOutputDirectory(str(tmp.path() / "inspection"));
    sw::ui::EventLoopMonitor during_job, loading;
    QObject::connect(window.jobs(), &sw::ui::JobRunner::finished, &window, [&](const QString&) {
      if (during_job.isRunning()) {
        during_job.stop();
        loading.start();
      }
    });
    during_job.start();
    window.runInspection();
    QVERIFY(window.jobs()->isBusy());
    QVERIFY(window.waitUntilIdle(600'000));
    loading.stop();
    QVERIFY2(!window.hadFailure(), "a job failed");
    qInfo("event loop during the inspection job: %s", qPrintable(during_job.summary()));
    qInfo("event loop while loading and showing the results: %s", qPrintable(loading.summary()));
    QVERIFY2(during_job.ticks() > 100, qPrintable(during_job.summary()));
    QVERIFY2(during_job.maxStallMs() < 100, qPrintable(during_job.summary()));
    QVERIFY(window.inspection() != nullptr);
    // The slices open at the top of the wall (the demo's first metre), not at the top of the
    // volume, which lies above the collar (measured: 0.10 m against -0.10 m).
    const double opened_at = window.sliceViewer()->depth();
    QVERIFY2(opened_at > 0 && opened_at < 1, qPrintable(QString::number(opened_at)));

    // Every required demo change is in the list (the demo has 4, plus the optional bunton).
    sw::ui::ChangeListPanel* list = window.changeList();
    const int rows = list->model()->rowCount();
    QVERIFY2(rows >= 4, qPrintable(QString::number(rows)));

    // Select the largest change: the list, the 3D view and the slices follow.
    int biggest = 0;
    double area = 0;
    for (int r = 0; r < rows; ++r)
      if (list->model()->change(r).area_m2 > area) {
        area = list->model()->change(r).area_m2;
        biggest = list->model()->change(r).id;
      }
    QVERIFY(window.selectChange(biggest));
    QCOMPARE(list->selectedChangeId(), biggest);
    QCOMPARE(window.shaftView()->selectedChange(), biggest);
    QCOMPARE(window.sliceViewer()->selectedChange(), biggest);
    const sw::DetectedChange& chosen = list->model()->change(list->model()->rowOfChange(biggest));
    QVERIFY(std::abs(window.sliceViewer()->depth() - chosen.depth_m) < 0.05);
    QVERIFY(window.waitUntilIdle(60'000));
    QTest::qWait(800);  // the 3D view returns to full resolution after settling

    // The 3D view shows something, and the selected box is on screen and highlighted.
    const QImage shot = window.grabWindowImage();
    const QRect scene = window.shaftView()->sceneRect().translated(
        window.shaftView()->mapTo(&window, QPoint(0, 0)));
    QVERIFY2(distinctColours(shot, scene) > 50, "the 3D view is (nearly) one colour");
    const auto centre = window.shaftView()->projectToWidget(chosen.box.center);
    QVERIFY(centre.has_value());
    const QPoint at = window.shaftView()->mapTo(&window, centre->toPoint());
    QVERIFY2(scene.contains(at), "the selected change is outside the 3D view");
    QVERIFY2(highlightPixels(shot, at, 150) > 100, "no highlighted box near the selection");
    const QString dir = screenshotDir(tmp);
    QVERIFY(shot.save(dir + QStringLiteral("/main-window.png")));
    QVERIFY(window.shaftView()->grabImage().save(dir + QStringLiteral("/3d-view-selection.png")));
    QVERIFY(window.sliceViewer()->grab().save(dir + QStringLiteral("/slice-viewer-change.png")));

    // Twenty slices stepped with PageDown, each shown within 100 ms of the key press.
    sw::ui::SliceViewer* slices = window.sliceViewer();
    QSignalSpy shown(slices, &sw::ui::SliceViewer::sliceShown);
    QSignalSpy moved(slices, &sw::ui::SliceViewer::depthChanged);
    const double start_depth = slices->depth();
    for (int i = 0; i < 20; ++i) {
      const int before = static_cast<int>(shown.count());
      QTest::keyClick(slices, Qt::Key_Down);
      QVERIFY(QTest::qWaitFor([&] { return shown.count() > before; }, 2000));
      const double latency = shown.last().at(1).toDouble();
      QVERIFY2(latency < 100,
               qPrintable(QStringLiteral("slice %1 took %2 ms").arg(i).arg(latency)));
    }
    QCOMPARE(moved.count(), 20);
    QVERIFY(std::abs(slices->depth() - (start_depth + 20 * slices->layerStepM())) < 1e-6);
    // The 3D slice plane followed.
    const auto plane = window.shaftView()->slicePlaneBounds();
    QVERIFY(plane.has_value());
    QVERIFY(std::abs((*plane)[4] + slices->depth()) < 0.03);

    // Confirm the selected change, reject another, through the panel's actions (the C and R keys
    // on the table are tested in test_change_list.cpp).
    list->confirmAction()->trigger();
    const int other = list->model()->change(list->model()->rowOfChange(biggest) == 0 ? 1 : 0).id;
    QVERIFY(window.selectChange(other));
    list->rejectAction()->trigger();
    QVERIFY(list->model()->review(list->model()->rowOfChange(biggest)).status ==
            sw::ReviewStatus::Confirmed);
    QVERIFY(list->model()->review(list->model()->rowOfChange(other)).status ==
            sw::ReviewStatus::Rejected);
    // Undo brings the rejected one back to pending.
    list->undoStack()->undo();
    QVERIFY(list->model()->review(list->model()->rowOfChange(other)).status ==
            sw::ReviewStatus::Pending);
    list->undoStack()->redo();

    // The whole shaft with every change's box, coloured by kind and decision.
    window.shaftView()->fitAll();
    QVERIFY(window.waitUntilIdle(60'000));
    QTest::qWait(800);
    const QImage all = window.shaftView()->grabImage();
    int boxes_on_screen = 0;
    for (int r = 0; r < rows; ++r) {
      const auto p = window.shaftView()->projectToScene(list->model()->change(r).box.center);
      if (p && QRectF(QPointF(0, 0), QSizeF(all.size()) / all.devicePixelRatio()).contains(*p))
        ++boxes_on_screen;
    }
    QCOMPARE(boxes_on_screen, rows);
    QVERIFY(all.save(dir + QStringLiteral("/3d-view-boxes.png")));

    // A change that the check against the campaigns' points dismissed is named in the log when
    // the results are opened (written into changes.json here: the demo's points dismiss none).
    const std::filesystem::path changes_json = tmp.path() / "inspection" / "changes.json";
    nlohmann::json doc = nlohmann::json::parse(sw::test::readFile(changes_json));
    QVERIFY(doc.at("dismissed").empty());
    nlohmann::json dismissed = doc.at("changes").at(0);
    // Moved to 12.5 m, box and changed voxels alike.
    const double dz = -12.5 - dismissed["center"][2].get<double>();
    dismissed["depth_m"] = 12.5;
    dismissed["center"][2] = -12.5;
    for (const char* key : {"z_min", "z_max"})
      if (dismissed.contains(key)) dismissed[key] = dismissed[key].get<double>() + dz;
    dismissed["point_standout_m"] = 0.0031;
    doc["dismissed"] = nlohmann::json::array({dismissed});
    sw::test::writeFile(changes_json, doc.dump(1));

    // The decisions survive opening the same results again.
    window.openInspection(str(tmp.path() / "inspection"));
    QVERIFY(window.waitUntilIdle(120'000));
    const QString log = window.logPanel()->visibleText();
    QVERIFY2(
        log.contains(QStringLiteral("Dismissed by the check against the campaigns' points: a ")) &&
            log.contains(QStringLiteral("at 12.50 m")) &&
            log.contains(QStringLiteral("3.1 mm in the points")),
        qPrintable(log.right(2000)));
    QVERIFY(list->model()->review(list->model()->rowOfChange(biggest)).status ==
            sw::ReviewStatus::Confirmed);
    QVERIFY(list->model()->review(list->model()->rowOfChange(other)).status ==
            sw::ReviewStatus::Rejected);

    // The dismissed change is listed apart, closed until asked for; choosing it in that list
    // shows it in the 3D view (a dashed grey box) and the slices, and selects no change.
    sw::ui::DismissedPanel* dismissed_list = list->dismissedPanel();
    QVERIFY(dismissed_list->isVisible());
    QVERIFY(!dismissed_list->isOpen());
    QCOMPARE(dismissed_list->count(), 1);
    QVERIFY2(dismissed_list->toggle()->text().contains(QStringLiteral("(1)")),
             qPrintable(dismissed_list->toggle()->text()));
    QCOMPARE(
        dismissed_list->model()->index(0, sw::ui::ChangeListModel::PointsColumn).data().toString(),
        QStringLiteral("3.1 mm"));
    dismissed_list->toggle()->click();
    QVERIFY(dismissed_list->table()->isVisible());
    dismissed_list->table()->selectRow(0);
    QCOMPARE(window.dismissedShown(), 1);
    QCOMPARE(list->selectedChangeId(), 0);
    QCOMPARE(window.shaftView()->selectedChange(), -1);
    QCOMPARE(window.sliceViewer()->selectedChange(), 0);
    QVERIFY(window.sliceViewer()->dismissedShown().has_value());
    QVERIFY2(std::abs(window.sliceViewer()->depth() - 12.5) < 0.05,
             qPrintable(QString::number(window.sliceViewer()->depth())));
    QVERIFY(window.waitUntilIdle(60'000));
    QTest::qWait(800);
    QVERIFY(window.grabWindowImage().save(dir + QStringLiteral("/main-window-dismissed.png")));
    // Back to a change: the dismissed one leaves every view.
    QVERIFY(window.selectChange(biggest));
    QCOMPARE(window.dismissedShown(), 0);
    QCOMPARE(dismissed_list->selectedId(), 0);
    QVERIFY(!window.sliceViewer()->dismissedShown().has_value());
    QCOMPARE(window.shaftView()->selectedChange(), biggest);
    // A click on its box in the 3D view comes as its negative id.
    QVERIFY(window.selectChange(-1));
    QCOMPARE(dismissed_list->selectedId(), 1);
    QVERIFY(!window.selectDismissed(2));

    // The German interface.
    QVERIFY(sw::ui::installTranslation(*qApp, QStringLiteral("de")));
    QTest::qWait(200);
    QCOMPARE(window.viewTabs()->tabText(1), QStringLiteral("Abwicklung"));
    QVERIFY(window.selectChange(biggest));
    QVERIFY(window.waitUntilIdle(60'000));
    QTest::qWait(800);
    QVERIFY(window.grabWindowImage().save(dir + QStringLiteral("/main-window-de.png")));
    QVERIFY(sw::ui::installTranslation(*qApp, QStringLiteral("en")));
  }

  void refusesABrokenCampaignWithItsName() {
    sw::test::TempDir tmp;
    sw::test::writeFile(tmp / "broken" / "campaign.json", "{\"frames\": 3}");
    sw::ui::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(!window.openCampaign(str(tmp.path() / "broken"), true));
    QVERIFY(window.hadFailure());
    QTRY_VERIFY(QApplication::activeModalWidget() != nullptr ||
                !window.findChildren<QMessageBox*>().isEmpty());
    const auto boxes = window.findChildren<QMessageBox*>();
    QVERIFY(!boxes.isEmpty());
    const QString text =
        boxes.front()->text() + QLatin1Char('\n') + boxes.front()->informativeText();
    QVERIFY2(text.contains(QStringLiteral("campaign.json")) &&
                 text.contains(QStringLiteral("missing key")),
             qPrintable(text));
  }

 private:
  std::unique_ptr<sw::test::TempDir> m_tmp;
};

int main(int argc, char** argv) {
  sw::ui::setDefaultVtkSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("ShaftWatch-test"));
  TestMainWindow test;
  return QTest::qExec(&test, argc, argv);
}
#include "test_mainwindow.moc"
