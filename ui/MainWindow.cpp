// TBB (through core's volume headers) before any Qt header: Qt's `emit` macro would break
// tbb::detail::d1::event::emit().
#include "core/pipeline/Inspection.h"
#include "core/pipeline/InspectionData.h"
#include "core/project/InspectionParameters.h"
#include "core/project/ProjectFile.h"
#include "core/tsd/Slice.h"
#include "core/util/Error.h"
// clang-format off
#include "ui/MainWindow.h"
// clang-format on

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QCryptographicHash>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QUrl>
#include <cmath>
#include <optional>

#include "ui/changes/ChangeListModel.h"
#include "ui/changes/ChangeListPanel.h"
#include "ui/changes/DismissedPanel.h"
#include "ui/changes/ReviewStore.h"
#include "ui/developed/DevelopedViewData.h"
#include "ui/developed/DevelopedViewWidget.h"
#include "ui/jobs/JobErrorDialog.h"
#include "ui/jobs/JobProgressWidget.h"
#include "ui/jobs/JobRunner.h"
#include "ui/log/LogPanel.h"
#include "ui/project/ProjectStore.h"
#include "ui/settings/AppSettings.h"
#include "ui/settings/NumberFormat.h"
#include "ui/settings/SettingsDialog.h"
#include "ui/slice/SliceViewer.h"
#include "ui/view3d/ChangeBoxes.h"
#include "ui/view3d/ShaftView.h"

namespace sw::ui {

// What the loading job hands to the GUI thread.
struct LoadedInspection {
  std::shared_ptr<const InspectionData> data;
  DevelopedViewData developed;
};

namespace {

namespace fs = std::filesystem;

constexpr int kMaxRecent = 8;
// Recent entries: "inspection\tDIR" or "pair\tREFERENCE\tCURRENT".
const QString kRecentKey = QStringLiteral("ui/recent");

fs::path toPath(const QString& s) {
  return fs::path(s.toStdString());
}
QString fromPath(const fs::path& p) {
  return QString::fromStdString(p.string());
}

QString campaignText(const Campaign& c) {
  const QString name =
      c.name.empty() ? fromPath(c.directory.filename()) : QString::fromStdString(c.name);
  return MainWindow::tr("%1 (%n frame(s))", nullptr, static_cast<int>(c.frames.size())).arg(name);
}

// Depth range of a campaign's sensor positions below the collar, metres.
std::pair<double, double> sensorDepths(const Campaign& c) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Frame& f : c.frames) {
    const double depth = -f.T_world_sensor.translation().z();
    lo = std::min(lo, depth);
    hi = std::max(hi, depth);
  }
  return {lo, hi};
}

std::vector<ChangeBox> changeBoxes(const InspectionData& data) {
  std::vector<ChangeBox> boxes;
  if (!data.changes) return boxes;
  for (const DetectedChange& c : data.changes->set.changes)
    boxes.push_back(ChangeBox{c.id, c.kind, ReviewStatus::Pending, c.box});
  return boxes;
}

// The depth (metres below the collar) of the highest stretch of wall the shaft axis was fitted
// to; nullopt without an axis.
std::optional<double> wallTopDepth(const InspectionData& data) {
  if (!data.axis) return std::nullopt;
  const std::vector<ShaftAxis::Sample>& s = data.axis->samples();
  for (auto it = s.rbegin(); it != s.rend(); ++it)
    if (it->fit != ShaftAxis::Fit::Interpolated) return -it->z;
  return std::nullopt;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("MainWindow"));
  setAcceptDrops(true);
  m_jobs = new JobRunner(this);
  m_project_store = std::make_unique<ProjectStore>();
  m_autosave_timer = new QTimer(this);
  m_autosave_timer->setSingleShot(true);
  m_autosave_timer->setInterval(3000);
  connect(m_autosave_timer, &QTimer::timeout, this, &MainWindow::writeAutosave);

  m_view3d = new ShaftView(this);
  m_slices = new SliceViewer(this);
  m_developed = new DevelopedViewWidget(this);
  m_tabs = new QTabWidget(this);
  m_tabs->addTab(m_slices, QString());
  m_tabs->addTab(m_developed, QString());
  m_splitter = new QSplitter(Qt::Horizontal, this);
  m_splitter->addWidget(m_view3d);
  m_splitter->addWidget(m_tabs);
  m_splitter->setStretchFactor(0, 4);
  m_splitter->setStretchFactor(1, 5);
  setCentralWidget(m_splitter);

  createDocks();
  createActions();
  createProjectActions();
  createMenus();

  m_progress = new JobProgressWidget(this);
  m_progress->setRunner(m_jobs);
  m_status = new QLabel(this);
  m_status->setObjectName(QStringLiteral("loadedStatus"));
  m_status->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  statusBar()->addWidget(m_status, 1);
  statusBar()->addPermanentWidget(m_progress);

  connect(m_slices, &SliceViewer::depthChanged, m_view3d, &ShaftView::setSliceDepth);
  connect(m_slices, &SliceViewer::changeClicked, this, [this](int id) { selectChange(id); });
  connect(m_view3d, &ShaftView::changeClicked, this, [this](int id) { selectChange(id); });
  connect(m_developed, &DevelopedViewWidget::changeClicked, this,
          [this](int id) { selectChange(id); });
  connect(m_changes, &ChangeListPanel::changeSelected, this, &MainWindow::onChangeSelected);
  connect(m_changes->dismissedPanel(), &DismissedPanel::dismissedSelected, this,
          &MainWindow::onDismissedSelected);
  connect(m_changes, &ChangeListPanel::reviewChanged, this, &MainWindow::onReviewChanged);
  connect(m_jobs, &JobRunner::busyChanged, this, [this](bool busy) {
    m_cancel->setEnabled(busy);
    refresh();
  });
  // The runner logs every job's start and end; failures also open a dialog naming the problem.
  connect(m_jobs, &JobRunner::failed, this, [this] { m_failed = true; });
  showJobErrorsFrom(m_jobs, this);

  retranslate();
  resize(1500, 940);
  // The views get most of the height; the list shows about six rows above the decision box.
  resizeDocks({m_changes_dock}, {370}, Qt::Vertical);
  m_changes_dock->raise();
  updateRecentMenu();
  refresh();
}

MainWindow::~MainWindow() {
  // The autosave stays when the window goes with unsaved changes: that is what recovery offers.
  if (m_project_dirty && m_autosave_timer->isActive()) writeAutosave();
}

void MainWindow::createDocks() {
  m_changes = new ChangeListPanel(this);
  m_changes->setInspector(QString::fromLocal8Bit(qgetenv("USER")));
  m_changes_dock = new QDockWidget(this);
  m_changes_dock->setObjectName(QStringLiteral("changesDock"));
  m_changes_dock->setWidget(m_changes);
  m_changes_dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::BottomDockWidgetArea, m_changes_dock);

  m_log = new LogPanel(this);
  m_log_dock = new QDockWidget(this);
  m_log_dock->setObjectName(QStringLiteral("logDock"));
  m_log_dock->setWidget(m_log);
  addDockWidget(Qt::BottomDockWidgetArea, m_log_dock);
  tabifyDockWidget(m_changes_dock, m_log_dock);
}

void MainWindow::createActions() {
  m_open_reference = new QAction(this);
  m_open_reference->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  connect(m_open_reference, &QAction::triggered, this, [this] { chooseCampaign(true); });
  m_open_current = new QAction(this);
  m_open_current->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  connect(m_open_current, &QAction::triggered, this, [this] { chooseCampaign(false); });
  m_open_inspection = new QAction(this);
  m_open_inspection->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_I));
  connect(m_open_inspection, &QAction::triggered, this, &MainWindow::chooseInspection);
  m_run = new QAction(this);
  m_run->setShortcut(QKeySequence(Qt::Key_F5));
  connect(m_run, &QAction::triggered, this, &MainWindow::runInspection);
  m_cancel = new QAction(this);
  m_cancel->setShortcut(QKeySequence(Qt::Key_Escape));
  m_cancel->setEnabled(false);
  connect(m_cancel, &QAction::triggered, m_jobs, &JobRunner::cancel);
  m_settings = new QAction(this);
  m_settings->setShortcut(QKeySequence::Preferences);
  connect(m_settings, &QAction::triggered, this, &MainWindow::showSettings);
  m_quit = new QAction(this);
  m_quit->setShortcut(QKeySequence::Quit);
  connect(m_quit, &QAction::triggered, this, &QWidget::close);

  m_undo = m_changes->undoStack()->createUndoAction(this);
  m_undo->setShortcut(QKeySequence::Undo);
  m_redo = m_changes->undoStack()->createRedoAction(this);
  m_redo->setShortcut(QKeySequence::Redo);

  m_fit_all = new QAction(this);
  m_fit_all->setShortcut(QKeySequence(Qt::Key_Home));
  connect(m_fit_all, &QAction::triggered, m_view3d, &ShaftView::fitAll);
  m_look_down = new QAction(this);
  connect(m_look_down, &QAction::triggered, m_view3d, &ShaftView::lookDownShaft);
  m_look_at = new QAction(this);
  m_look_at->setShortcut(QKeySequence(Qt::Key_F));
  connect(m_look_at, &QAction::triggered, m_view3d, &ShaftView::lookAtSelection);
  m_about = new QAction(this);
  connect(m_about, &QAction::triggered, this, &MainWindow::showAbout);
}

void MainWindow::createMenus() {
  m_file_menu = menuBar()->addMenu(QString());
  m_file_menu->addAction(m_new_project);
  m_file_menu->addAction(m_open_project);
  m_file_menu->addAction(m_save_project);
  m_file_menu->addAction(m_save_project_as);
  m_file_menu->addSeparator();
  m_file_menu->addAction(m_open_reference);
  m_file_menu->addAction(m_open_current);
  m_file_menu->addAction(m_open_inspection);
  m_recent_menu = m_file_menu->addMenu(QString());
  m_file_menu->addSeparator();
  m_file_menu->addAction(m_project_details);
  m_file_menu->addAction(m_export_report);
  m_file_menu->addSeparator();
  m_file_menu->addAction(m_settings);
  m_file_menu->addSeparator();
  m_file_menu->addAction(m_quit);

  m_edit_menu = menuBar()->addMenu(QString());
  m_edit_menu->addAction(m_undo);
  m_edit_menu->addAction(m_redo);
  m_edit_menu->addSeparator();
  m_edit_menu->addAction(m_changes->confirmAction());
  m_edit_menu->addAction(m_changes->rejectAction());

  m_view_menu = menuBar()->addMenu(QString());
  m_view_menu->addAction(m_fit_all);
  m_view_menu->addAction(m_look_down);
  m_view_menu->addAction(m_look_at);
  m_view_menu->addSeparator();
  m_view_menu->addAction(m_changes_dock->toggleViewAction());
  m_view_menu->addAction(m_log_dock->toggleViewAction());

  m_inspection_menu = menuBar()->addMenu(QString());
  m_inspection_menu->addAction(m_run);
  m_inspection_menu->addAction(m_cancel);

  m_help_menu = menuBar()->addMenu(QString());
  m_help_menu->addAction(m_about);

  QToolBar* bar = addToolBar(QString());
  bar->setObjectName(QStringLiteral("mainToolBar"));
  bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  bar->addAction(m_open_project);
  bar->addAction(m_save_project);
  bar->addSeparator();
  bar->addAction(m_open_reference);
  bar->addAction(m_open_current);
  bar->addAction(m_open_inspection);
  bar->addSeparator();
  bar->addAction(m_run);
  bar->addAction(m_cancel);
  bar->addSeparator();
  bar->addAction(m_export_report);
  bar->addAction(m_settings);
}

void MainWindow::retranslate() {
  updateTitle();
  retranslateProject();
  m_tabs->setTabText(0, tr("Slices"));
  m_tabs->setTabText(1, tr("Developed view"));
  m_changes_dock->setWindowTitle(tr("Changes"));
  m_log_dock->setWindowTitle(tr("Log"));
  m_file_menu->setTitle(tr("&File"));
  m_recent_menu->setTitle(tr("Open &recent"));
  m_edit_menu->setTitle(tr("&Edit"));
  m_view_menu->setTitle(tr("&View"));
  m_inspection_menu->setTitle(tr("&Inspection"));
  m_help_menu->setTitle(tr("&Help"));
  m_open_reference->setText(tr("Open &reference campaign..."));
  m_open_reference->setToolTip(tr("The earlier campaign: the shaft as it was"));
  m_open_current->setText(tr("Open &current campaign..."));
  m_open_current->setToolTip(tr("The later campaign, compared with the reference"));
  m_open_inspection->setText(tr("Open &inspection results..."));
  m_open_inspection->setToolTip(tr("A folder written by an earlier inspection"));
  m_run->setText(tr("&Run inspection"));
  m_run->setToolTip(tr("Fuse, align and compare the two campaigns (F5)"));
  m_cancel->setText(tr("&Cancel"));
  m_settings->setText(tr("&Settings..."));
  m_quit->setText(tr("&Quit"));
  m_undo->setText(tr("&Undo decision"));
  m_redo->setText(tr("&Redo decision"));
  m_fit_all->setText(tr("&Fit all"));
  m_look_down->setText(tr("Look &down the shaft"));
  m_look_at->setText(tr("Look at the &selection"));
  m_about->setText(tr("&About ShaftWatch"));
  updateRecentMenu();
  refresh();
}

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QMainWindow::changeEvent(event);
}

bool MainWindow::openCampaign(const QString& directory, bool as_reference) {
  try {
    Campaign c = loadCampaign(toPath(directory));
    (as_reference ? m_reference : m_current) = std::move(c);
    (as_reference ? m_reference_dir : m_current_dir) = QFileInfo(directory).absoluteFilePath();
    adoptCampaign(as_reference);
    sw::logInfo(tr("Opened the %1 campaign %2")
                    .arg(as_reference ? tr("reference") : tr("current"), directory)
                    .toStdString());
    if (m_reference && m_current)
      addRecent(QStringLiteral("pair\t%1\t%2").arg(m_reference_dir, m_current_dir));
    refresh();
    return true;
  } catch (const std::exception& e) {
    m_failed = true;
    showJobError(this, tr("Opening the campaign"), QString::fromUtf8(e.what()));
    return false;
  }
}

void MainWindow::chooseCampaign(bool as_reference) {
  const QString dir = QFileDialog::getExistingDirectory(
      this, as_reference ? tr("Reference campaign") : tr("Current campaign"));
  if (!dir.isEmpty()) openCampaign(dir, as_reference);
}

void MainWindow::chooseInspection() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Inspection results"));
  if (!dir.isEmpty()) openInspection(dir);
}

QString MainWindow::outputDirectory() const {
  if (!m_out_dir.isEmpty()) return m_out_dir;
  // A project keeps its inspection where it was, or beside the project file.
  if (m_project && !m_project->inspection_dir.empty()) return fromPath(m_project->inspection_dir);
  if (m_project && !m_project_path.isEmpty()) {
    const QFileInfo file(m_project_path);
    return file.dir().filePath(file.completeBaseName() + QStringLiteral("-inspection"));
  }
  // One folder per pair of campaigns, so that running again resumes.
  const QByteArray key = (m_reference_dir + QLatin1Char('\n') + m_current_dir).toUtf8();
  const QString hash = QString::fromLatin1(
      QCryptographicHash::hash(key, QCryptographicHash::Sha256).toHex().left(8));
  const QString name = QFileInfo(m_reference_dir).fileName() + QStringLiteral("-vs-") +
                       QFileInfo(m_current_dir).fileName() + QLatin1Char('-') + hash;
  return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) +
         QStringLiteral("/inspections/") + name;
}

void MainWindow::runInspection() {
  if (!m_reference || !m_current) {
    QMessageBox::information(this, tr("Run inspection"),
                             tr("Open a reference and a current campaign first."));
    return;
  }
  InspectionConfig config;
  config.reference = toPath(m_reference_dir);
  config.current = toPath(m_current_dir);
  config.out_dir = toPath(outputDirectory());
  AppSettings::load().applyTo(config);
  const QString out = outputDirectory();
  sw::logInfo(tr("Inspection results go to %1").arg(out).toStdString());
  // The results are loaded only when the run succeeded: a failed or cancelled run leaves the
  // inspection shown before, and one dialog about what went wrong.
  m_jobs->startWithResult(
      tr("Running the inspection"),
      [config](Progress& progress) {
        fs::create_directories(config.out_dir.parent_path());
        return sw::runInspection(config, progress).steps.size();
      },
      this,
      [this, out, parameters = inspectionParameters(config)](std::size_t) {
        adoptInspection(out, parameters);
        loadInspection(out, tr("Loading the results"));
      });
}

void MainWindow::openInspection(const QString& directory) {
  const QString dir = QFileInfo(directory).absoluteFilePath();
  adoptInspection(dir, nlohmann::json());
  loadInspection(dir, tr("Loading the inspection"));
}

void MainWindow::loadInspection(const QString& directory, const QString& title) {
  m_jobs->startWithResult(
      title,
      [dir = toPath(directory)](Progress& progress) {
        auto loaded = std::make_shared<LoadedInspection>();
        loaded->data = std::make_shared<const InspectionData>(loadInspectionData(dir, progress));
        // The developed view's outlines and picture take a while on a long shaft: here, not on
        // the GUI thread.
        const InspectionData& d = *loaded->data;
        if (d.axis && !d.developed.empty() && d.changes)
          loaded->developed =
              developedViewData(std::make_shared<const DisplacementGrid>(d.developed),
                                d.changes->set.changes, *d.axis, loaded->developed.colour_range_m);
        return loaded;
      },
      this,
      [this, directory](std::shared_ptr<LoadedInspection> loaded) {
        addRecent(QStringLiteral("inspection\t%1").arg(directory));
        showInspection(std::move(loaded));
      });
}

void MainWindow::showInspection(std::shared_ptr<LoadedInspection> loaded) {
  clearInspection();
  m_data = loaded->data;
  const InspectionData& d = *m_data;
  m_view3d->setReferenceMesh(d.reference_mesh);
  if (d.current_mesh) {
    // Shares the loaded displacement (aliasing m_data) rather than copying millions of floats.
    m_view3d->setCurrentMesh(d.current_mesh, std::shared_ptr<const std::vector<float>>(
                                                 m_data, &d.current_displacement_m));
  }
  m_view3d->setChanges(changeBoxes(d));
  if (d.current_mesh) m_view3d->setSurfaceMode(ShaftView::SurfaceMode::Displacement);
  m_slices->setVolumes(d.reference, d.current);
  // The slices open at the top of the wall, not at the top of the volume: above the collar a
  // scanner leaves little but free space and specks.
  if (const std::optional<double> top = wallTopDepth(d)) showDepth(*top);
  if (d.changes) {
    // A project made before its inspection had run takes the parameters it was run with.
    if (m_project && m_project->parameters.empty()) {
      m_project->parameters = d.changes->parameters;
      markProjectModified();
    }
    m_slices->setChangeMarkers(d.changes->set.changes);
    if (!m_changes->openChanges(fromPath(d.paths.changes),
                                projectReviewFor(fromPath(d.paths.out_dir))))
      showJobError(this, tr("Opening the change list"), m_changes->errorString());
    // Decisions carried over from an earlier review colour the boxes.
    colourChangeBoxes();
    // What the check against the campaigns' own points turned away is listed apart, below the
    // changes; the log says where it was and why.
    for (const DetectedChange& c : d.changes->set.dismissed)
      sw::logInfo(tr("Dismissed by the check against the campaigns' points: a %1 at %2 m, bearing "
                     "%3°, %4 mm in the volumes but %5 mm in the points")
                      .arg(tr(toString(c.kind)), localNumber(c.depth_m, 2),
                           localNumber(c.bearing_deg, 0),
                           localNumber(c.max_displacement_m * 1e3, 1),
                           localNumber(c.point_standout_m.value_or(0) * 1e3, 1))
                      .toStdString());
  }
  if (!loaded->developed.empty())
    m_developed->setData(std::move(loaded->developed));
  else
    m_developed->clear(tr("The developed view needs both volumes of a finished inspection."));
  refresh();
}

void MainWindow::clearInspection() {
  m_data.reset();
  m_selected = 0;
  m_dismissed_shown = 0;
  m_slices->showDismissed(std::nullopt);
  m_view3d->clear();
  m_slices->setVolumes(nullptr, nullptr);
  m_slices->setChangeMarkers({});
  m_developed->clear();
}

bool MainWindow::selectChange(int id) {
  if (id < 0) return selectDismissed(-id);  // a dismissed change's box in the 3D view
  if (!m_data || !m_data->changes) return false;
  const auto& changes = m_data->changes->set.changes;
  const auto it = std::find_if(changes.begin(), changes.end(),
                               [id](const DetectedChange& c) { return c.id == id; });
  if (it == changes.end()) return false;
  if (!m_selecting) {
    m_selecting = true;
    m_changes->selectChange(id);
    m_selecting = false;
  }
  onChangeSelected(id);
  return true;
}

void MainWindow::onChangeSelected(int id) {
  if (id != 0) leaveDismissed();
  if (id == m_selected && id != 0) return;
  m_selected = id;
  m_view3d->selectChange(id);
  m_developed->setSelectedChange(id);
  if (id == 0) {
    m_slices->setSelectedChange(0);
    return;
  }
  m_view3d->lookAtSelection();
  m_slices->showChange(id);
  m_view3d->setSliceDepth(m_slices->depth());
  if (!m_selecting) {
    m_selecting = true;
    m_changes->selectChange(id);
    m_selecting = false;
  }
}

const DetectedChange* MainWindow::findDismissed(int id) const {
  if (id == 0 || !m_data || !m_data->changes) return nullptr;
  for (const DetectedChange& c : m_data->changes->set.dismissed)
    if (c.id == id) return &c;
  return nullptr;
}

bool MainWindow::selectDismissed(int id) {
  if (findDismissed(id) == nullptr) return false;
  m_changes->dismissedPanel()->select(id);
  onDismissedSelected(id);
  return true;
}

void MainWindow::onDismissedSelected(int id) {
  const DetectedChange* c = findDismissed(id);
  if (c == nullptr) {
    leaveDismissed();
    return;
  }
  m_changes->clearSelection();
  m_selected = 0;
  m_developed->setSelectedChange(0);
  m_slices->setSelectedChange(0);
  m_dismissed_shown = id;
  updateChangeBoxes();
  m_view3d->selectChange(-id);
  m_view3d->lookAtSelection();
  m_slices->showDismissed(*c);
  m_view3d->setSliceDepth(m_slices->depth());
}

void MainWindow::leaveDismissed() {
  if (m_dismissed_shown == 0) return;
  m_dismissed_shown = 0;
  m_changes->dismissedPanel()->clearSelection();
  m_slices->showDismissed(std::nullopt);
  updateChangeBoxes();
}

void MainWindow::updateChangeBoxes() {
  if (!m_data) return;
  std::vector<ChangeBox> boxes = changeBoxes(*m_data);
  if (const DetectedChange* c = findDismissed(m_dismissed_shown))
    boxes.push_back(ChangeBox{-c->id, c->kind, ReviewStatus::Pending, c->box, true});
  m_view3d->setChanges(std::move(boxes));
  colourChangeBoxes();
}

void MainWindow::colourChangeBoxes() {
  if (!m_data || !m_data->changes) return;
  for (const DetectedChange& c : m_data->changes->set.changes)
    colourChangeBox(c.id);
}

void MainWindow::onReviewChanged(int id) {
  colourChangeBox(id);
  if (m_project && m_changes->store()->belongsToProject()) {
    m_project->review = m_changes->store()->document();
    markProjectModified();
  }
}

void MainWindow::colourChangeBox(int id) {
  const int row = m_changes->model()->rowOfChange(id);
  if (row >= 0) m_view3d->setChangeStatus(id, m_changes->model()->review(row).status);
}

void MainWindow::showDepth(double depth_m) {
  m_slices->setDepth(depth_m);
  m_view3d->setSliceDepth(m_slices->depth());
}

bool MainWindow::waitUntilIdle(int timeout_ms) {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < timeout_ms) {
    const int left = static_cast<int>(timeout_ms - clock.elapsed());
    if (!m_jobs->waitForIdle(left)) return false;
    if (!m_view3d->isPreparing() && !m_jobs->isBusy()) {
      // Let queued results land and the views repaint.
      QApplication::processEvents(QEventLoop::AllEvents, 50);
      if (!m_view3d->isPreparing() && !m_jobs->isBusy()) return true;
    }
    QApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 20);
  }
  return false;
}

QImage MainWindow::grabWindowImage() {
  QImage image = grab().toImage();
  const QImage scene = m_view3d->grabImage();
  if (!scene.isNull()) {
    QPainter painter(&image);
    const QRect r = m_view3d->sceneRect().translated(m_view3d->mapTo(this, QPoint(0, 0)));
    painter.drawImage(QRectF(r.topLeft(), QSizeF(r.size())), scene,
                      QRectF(0, 0, scene.width(), scene.height()));
  }
  return image;
}

void MainWindow::showSettings() {
  editSettings(this);
  refresh();
}

void MainWindow::showAbout() {
  QMessageBox::about(
      this, tr("About ShaftWatch"),
      tr("<h3>ShaftWatch %1</h3><p>Change detection in vertical mine shafts: two measurement "
         "campaigns are fused into truncated signed distance volumes, the later one is aligned "
         "to the earlier one, and the shaft wall is compared slice by slice.</p>")
          .arg(QStringLiteral(SHAFTWATCH_VERSION)));
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList dirs;
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile()) dirs << url.toLocalFile();
  for (const QString& dir : dirs) {
    if (dir.endsWith(QLatin1String(kProjectFileExtension))) {
      if (maybeSaveProject(tr("Open project"))) openProject(dir);
      continue;
    }
    if (isInspectionDirectory(toPath(dir))) {
      openInspection(dir);
      continue;
    }
    // The first campaign dropped on an empty window is the reference; after that, the current.
    const bool as_reference = !m_reference || (dirs.size() == 2 && dir == dirs.front());
    openCampaign(dir, as_reference);
  }
  event->acceptProposedAction();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (m_jobs->isBusy()) {
    const auto answer = QMessageBox::question(
        this, tr("Quit ShaftWatch"),
        tr("%1 is still running. Cancel it and quit? Steps already finished are kept and "
           "are not redone next time.")
            .arg(m_jobs->currentTitle()));
    if (answer != QMessageBox::Yes) {
      event->ignore();
      return;
    }
    m_jobs->cancel();
  }
  if (!maybeSaveProject(tr("Quit ShaftWatch"))) {
    event->ignore();
    return;
  }
  event->accept();
}

void MainWindow::addRecent(const QString& entry) {
  QSettings settings;
  QStringList recent = settings.value(kRecentKey).toStringList();
  recent.removeAll(entry);
  recent.prepend(entry);
  while (recent.size() > kMaxRecent)
    recent.removeLast();
  settings.setValue(kRecentKey, recent);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  if (m_recent_menu == nullptr) return;
  m_recent_menu->clear();
  const QStringList recent = QSettings().value(kRecentKey).toStringList();
  for (const QString& entry : recent) {
    const QStringList parts = entry.split(QLatin1Char('\t'));
    QString text;
    if (parts.size() == 2 && parts[0] == QLatin1String("project"))
      text = tr("Project %1").arg(QFileInfo(parts[1]).fileName());
    else if (parts.size() == 2 && parts[0] == QLatin1String("inspection"))
      text = tr("Inspection %1").arg(parts[1]);
    else if (parts.size() == 3 && parts[0] == QLatin1String("pair"))
      text = tr("%1 and %2").arg(QFileInfo(parts[1]).fileName(), QFileInfo(parts[2]).fileName());
    else
      continue;
    QAction* action = m_recent_menu->addAction(text);
    action->setToolTip(parts.mid(1).join(QStringLiteral(" | ")));
    connect(action, &QAction::triggered, this, [this, entry] { openRecent(entry); });
  }
  m_recent_menu->setEnabled(!m_recent_menu->isEmpty());
}

void MainWindow::openRecent(const QString& entry) {
  const QStringList parts = entry.split(QLatin1Char('\t'));
  if (parts.size() == 2 && parts[0] == QLatin1String("project")) {
    if (maybeSaveProject(tr("Open project"))) openProject(parts[1]);
  } else if (parts.size() == 2) {
    openInspection(parts[1]);
  } else if (parts.size() == 3) {
    if (openCampaign(parts[1], true)) openCampaign(parts[2], false);
  }
}

QString MainWindow::statusText() const {
  return m_status_text;
}

// The status line is cut with "…" rather than widening the window; the tool tip has it whole.
void MainWindow::elideStatus() {
  m_status->setText(
      m_status->fontMetrics().elidedText(m_status_text, Qt::ElideRight, m_status->width()));
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  elideStatus();
}

void MainWindow::refresh() {
  if (m_status == nullptr) return;
  QStringList parts;
  if (m_data && !m_reference && !m_current)
    parts << tr("Inspection %1").arg(fromPath(m_data->paths.out_dir.filename()));
  if (m_reference) {
    const auto [lo, hi] = sensorDepths(*m_reference);
    parts << tr("Reference: %1").arg(campaignText(*m_reference));
    if (std::isfinite(lo))
      parts << tr("shaft %1 m to %2 m (%3 m)")
                   .arg(localNumber(lo, 1), localNumber(hi, 1), localNumber(hi - lo, 1));
  } else if (!m_data) {
    parts << tr("No reference");
  }
  if (m_current)
    parts << tr("Current: %1").arg(campaignText(*m_current));
  else if (!m_data)
    parts << tr("no current");
  if (m_data && m_data->reference) {
    const double voxel = m_data->reference->config().voxel_size_m;
    parts << tr("voxel %1 mm").arg(localNumber(voxel * 1e3, 0));
    if (const auto range = layerZRange(*m_data->reference))
      parts << tr("volume %1 m to %2 m")
                   .arg(localNumber(-range->z_max, 1), localNumber(-range->z_min, 1));
    if (m_data->changes) {
      const ChangeSet& set = m_data->changes->set;
      parts << tr("%n change(s)", nullptr, static_cast<int>(set.changes.size()));
      // The volumes' changes that the campaigns' own points did not show (changes.json).
      if (!set.dismissed.empty())
        parts << tr("%n dismissed by the campaigns' points", nullptr,
                    static_cast<int>(set.dismissed.size()));
    } else
      parts << tr("not compared yet");
  } else {
    parts << tr("voxel %1 mm (settings)").arg(localNumber(AppSettings::load().voxel_m * 1e3, 0));
  }
  m_status_text = parts.join(QStringLiteral("  ·  "));
  m_status->setToolTip(m_status_text);
  elideStatus();
  m_run->setEnabled(m_reference && m_current && !m_jobs->isBusy());
  m_save_project->setEnabled(m_project.has_value());
  m_save_project_as->setEnabled(m_project.has_value());
  m_project_details->setEnabled(m_project.has_value());
  m_export_report->setEnabled(m_data && m_data->changes && !m_jobs->isBusy());
}

}  // namespace sw::ui
