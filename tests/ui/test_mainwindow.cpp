#include <QLabel>
#include <QPlainTextEdit>
#include <QStatusBar>
#include <QtTest>

#include "core/campaign/Campaign.h"
#include "support/TestSupport.h"
#include "ui/MainWindow.h"

class TestMainWindow : public QObject {
  Q_OBJECT

 private slots:
  void describesTheLoadedCampaigns() {
    sw::test::TempDir tmp;
    sw::Campaign c;
    c.name = QStringLiteral("May survey").toStdString();
    sw::Frame f;
    f.file = "frames/0.ply";
    f.T_world_sensor.translation() = Eigen::Vector3d(0, 0, -12.5);
    c.frames.push_back(f);
    sw::saveCampaign(c, tmp / "ref");

    sw::ui::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openCampaign(QString::fromStdString((tmp / "ref").string()), true));
    const auto* text = window.findChild<QPlainTextEdit*>();
    QVERIFY(text != nullptr);
    QVERIFY(text->toPlainText().contains(QStringLiteral("May survey")));
    QVERIFY(text->toPlainText().contains(QStringLiteral("12.50 m")));
    const auto* status = window.statusBar()->findChild<QLabel*>();
    QVERIFY(status != nullptr);
    QCOMPARE(status->text(), QStringLiteral("reference: loaded | current: none"));
  }
};

QTEST_MAIN(TestMainWindow)
#include "test_mainwindow.moc"
