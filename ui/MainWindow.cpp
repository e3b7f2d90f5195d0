#include "ui/MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QStatusBar>

#include "core/util/Error.h"

namespace sw::ui {
namespace {

QString describe(const Campaign& c, const QString& role) {
  QString text = role + QStringLiteral(": ") + QString::fromStdString(c.directory.string()) +
                 QLatin1Char('\n');
  if (!c.name.empty()) text += QObject::tr("  name: %1\n").arg(QString::fromStdString(c.name));
  if (!c.date.empty()) text += QObject::tr("  date: %1\n").arg(QString::fromStdString(c.date));
  text += QObject::tr("  sensor: %1, %n frame(s)\n", nullptr, static_cast<int>(c.frames.size()))
              .arg(QString::fromLatin1(toString(c.sensor)));
  if (!c.frames.empty()) {
    const double z0 = c.frames.front().T_world_sensor.translation().z();
    const double z1 = c.frames.back().T_world_sensor.translation().z();
    text += QObject::tr("  sensor depth: %1 m to %2 m\n").arg(-z0, 0, 'f', 2).arg(-z1, 0, 'f', 2);
  }
  return text;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("ShaftWatch"));
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("Open &reference campaign..."), this, [this] { chooseCampaign(true); });
  file->addAction(tr("Open &current campaign..."), this, [this] { chooseCampaign(false); });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, qApp, &QApplication::quit);

  m_description = new QPlainTextEdit(this);
  m_description->setReadOnly(true);
  setCentralWidget(m_description);
  m_status = new QLabel(this);
  statusBar()->addPermanentWidget(m_status);
  resize(1000, 700);
  refresh();
}

bool MainWindow::openCampaign(const QString& directory, bool as_reference) {
  try {
    Campaign c = loadCampaign(directory.toStdString());
    (as_reference ? m_reference : m_current) = std::move(c);
    refresh();
    return true;
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot open campaign"), QString::fromUtf8(e.what()));
    return false;
  }
}

void MainWindow::chooseCampaign(bool as_reference) {
  const QString dir = QFileDialog::getExistingDirectory(
      this, as_reference ? tr("Reference campaign") : tr("Current campaign"));
  if (!dir.isEmpty()) openCampaign(dir, as_reference);
}

void MainWindow::refresh() {
  QString text;
  if (m_reference) text += describe(*m_reference, tr("Reference"));
  if (m_current)
    text +=
        (text.isEmpty() ? QString() : QStringLiteral("\n")) + describe(*m_current, tr("Current"));
  if (text.isEmpty()) text = tr("Open a reference and a current campaign from the File menu.");
  m_description->setPlainText(text);
  m_status->setText(
      tr("reference: %1 | current: %2")
          .arg(m_reference ? tr("loaded") : tr("none"), m_current ? tr("loaded") : tr("none")));
}

}  // namespace sw::ui
