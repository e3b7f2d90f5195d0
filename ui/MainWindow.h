#pragma once
// The main window: a pair of campaigns (reference, current) and the inspection made of them.
// The 3D view of the shaft sits beside the slice viewer and the developed view; the change list
// and the log are docked below. Long work (the inspection pipeline, loading its results) runs
// through the window's JobRunner on worker threads; the status bar shows it, with Cancel.
//
// The window holds a pair of campaigns and their inspection, and optionally a project (.swproj,
// core/project/Project.h) that records them with the site, the inspector and the decisions. With
// a project open, the decisions belong to the project: edits mark it modified, are autosaved a
// few seconds later ("<project>.autosave", ui/project/ProjectStore.h) and are written by Save;
// review.json beside changes.json is left alone. Without one, decisions go to review.json as
// they are made. The report is exported from a saved project, so that its fingerprint can be
// checked against the file.
//
// Selection is one thing in every view: a change picked in the list, the 3D view, the slices or
// the developed view is selected in all of them, and the camera and the slice viewer move to it.

#include <QMainWindow>
#include <QStringList>
#include <functional>
#include <memory>
#include <optional>

#include "core/campaign/Campaign.h"
#include "core/project/Project.h"

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QSplitter;
class QTabWidget;
class QTimer;

namespace sw {
struct InspectionData;
}

namespace sw::ui {

class ChangeListPanel;
class DevelopedViewWidget;
class JobProgressWidget;
struct LoadedInspection;
class JobRunner;
class LogPanel;
class ProjectStore;
struct RecoveryOffer;
class ShaftView;
class SliceViewer;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Loads a campaign directory (or its campaign.json); shows a dialog naming the file and the
  // problem on failure. A new pair forgets the inspection shown.
  bool openCampaign(const QString& directory, bool as_reference);
  // Shows the results of an `inspect` output directory (loaded on a worker thread). Also opens
  // its campaigns when their paths are recorded and still exist.
  void openInspection(const QString& directory);
  // Runs the inspection of the open pair into the output directory (outputDirectory()), then
  // shows it. Steps already done there with the same inputs and settings are kept.
  void runInspection();
  // Where runInspection writes; by default a folder per campaign pair under the application's
  // data directory. Set by --out.
  void setOutputDirectory(const QString& directory) { m_out_dir = directory; }
  QString outputDirectory() const;

  // ---- projects (ui/MainWindowProject.cpp) ----
  // Makes a project of what is open now (campaigns, inspection, decisions made so far), with the
  // site and inspector given; untitled until saved. Replaces an open project (ask first:
  // maybeSaveProject()).
  void newProject(const sw::ProjectSite& site, const QString& inspector);
  // Opens a .swproj: its campaigns, and its inspection with the project's decisions. An autosave
  // newer than the file is offered first (askRecovery). Problems found on the disk (a campaign
  // changed since, an inspection to re-run) are logged and shown without blocking. False, with a
  // dialog naming the file and the problem, when it cannot be read; nothing is changed then.
  bool openProject(const QString& path);
  // Saves to the project's file, or asks for one when untitled. False when not saved.
  bool saveProject();
  bool saveProjectAs(const QString& path);
  // Writes the report of the saved project (saving it first when modified) on a worker
  // thread. False when there is nothing to report or it cannot start.
  bool exportReport(const QString& pdf_path);
  // Offers the newest autosave of an untitled project that a crashed session left.
  void offerUntitledRecovery();
  // Whether to restore an autosave: a dialog by default; tests answer it themselves.
  void setRecoveryQuestion(std::function<bool(const RecoveryOffer&)> ask) {
    m_ask_recovery = std::move(ask);
  }
  const sw::Project* project() const { return m_project ? &*m_project : nullptr; }
  QString projectPath() const { return m_project_path; }
  bool isProjectModified() const { return m_project_dirty; }
  ProjectStore* projectStore() const { return m_project_store.get(); }

  // Selects a change in every view and moves the 3D camera and the slice viewer to it. False
  // when no change has that id.
  bool selectChange(int id);
  // Shows a change that the check against the campaigns' points dismissed (its number in
  // changes.json's "dismissed") in every view, as selectChange does; it is selected in the
  // dismissed list and no change is. False when there is none with that number.
  bool selectDismissed(int id);
  int dismissedShown() const { return m_dismissed_shown; }  // 0: none
  // Moves the slice viewer (and the 3D slice plane) to a depth below the collar, metres.
  void showDepth(double depth_m);

  // Runs the event loop until no job runs and the 3D view has prepared its surfaces, or the time
  // is up. For scripting and tests.
  bool waitUntilIdle(int timeout_ms);
  // The whole window as shown, the 3D scene included (a native window that a widget grab does
  // not see).
  QImage grabWindowImage();

  // A job failed since the window opened (scripted runs exit with status 1).
  bool hadFailure() const { return m_failed; }

  // For tests and the scripted screenshots.
  ShaftView* shaftView() const { return m_view3d; }
  SliceViewer* sliceViewer() const { return m_slices; }
  DevelopedViewWidget* developedView() const { return m_developed; }
  ChangeListPanel* changeList() const { return m_changes; }
  LogPanel* logPanel() const { return m_log; }
  JobRunner* jobs() const { return m_jobs; }
  QTabWidget* viewTabs() const { return m_tabs; }
  const InspectionData* inspection() const { return m_data.get(); }
  QString statusText() const;

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  void createActions();
  void createMenus();
  void createDocks();
  void retranslate();
  void chooseCampaign(bool as_reference);
  void chooseInspection();
  void showSettings();
  void showAbout();
  void loadInspection(const QString& directory, const QString& title);
  void showInspection(std::shared_ptr<LoadedInspection> loaded);
  void clearInspection();
  void onChangeSelected(int id);
  void onDismissedSelected(int id);
  // The views no longer show a dismissed change.
  void leaveDismissed();
  const DetectedChange* findDismissed(int id) const;
  // The 3D boxes of the changes, coloured by their decisions, and of the dismissed change shown.
  void updateChangeBoxes();
  void onReviewChanged(int id);
  void colourChangeBox(int id);
  void colourChangeBoxes();  // every change's box by its decision
  // Projects (ui/MainWindowProject.cpp).
  void createProjectActions();
  void retranslateProject();
  void chooseNewProject();
  void chooseProject();
  bool chooseProjectFileToSave();
  void editProjectDetails();
  void chooseReport();
  // Asks to save a modified project; false when the inspector cancels.
  bool maybeSaveProject(const QString& title);
  void closeProject();
  void markProjectModified();
  void setProjectClean();
  void writeAutosave();
  void adoptCampaign(bool as_reference);
  void adoptInspection(const QString& directory, const nlohmann::json& parameters);
  void showProjectProblems(const std::vector<std::string>& problems);
  void updateTitle();
  const ReviewDocument* projectReviewFor(const QString& directory) const;
  void addRecent(const QString& entry);
  void updateRecentMenu();
  void openRecent(const QString& entry);
  void refresh();
  void elideStatus();

  std::optional<Campaign> m_reference;
  std::optional<Campaign> m_current;
  QString m_reference_dir, m_current_dir;
  QString m_out_dir;
  std::shared_ptr<const InspectionData> m_data;
  int m_selected = 0;
  int m_dismissed_shown = 0;
  bool m_selecting = false;
  bool m_failed = false;

  std::optional<sw::Project> m_project;
  QString m_project_path;  // empty while untitled
  bool m_project_dirty = false;
  std::unique_ptr<ProjectStore> m_project_store;
  QTimer* m_autosave_timer = nullptr;
  std::function<bool(const RecoveryOffer&)> m_ask_recovery;

  JobRunner* m_jobs = nullptr;
  ShaftView* m_view3d = nullptr;
  SliceViewer* m_slices = nullptr;
  DevelopedViewWidget* m_developed = nullptr;
  QTabWidget* m_tabs = nullptr;
  QSplitter* m_splitter = nullptr;
  ChangeListPanel* m_changes = nullptr;
  LogPanel* m_log = nullptr;
  QDockWidget* m_changes_dock = nullptr;
  QDockWidget* m_log_dock = nullptr;
  JobProgressWidget* m_progress = nullptr;
  QLabel* m_status = nullptr;
  QString m_status_text;

  QMenu* m_file_menu = nullptr;
  QMenu* m_recent_menu = nullptr;
  QMenu* m_edit_menu = nullptr;
  QMenu* m_view_menu = nullptr;
  QMenu* m_inspection_menu = nullptr;
  QMenu* m_help_menu = nullptr;
  QAction* m_new_project = nullptr;
  QAction* m_open_project = nullptr;
  QAction* m_save_project = nullptr;
  QAction* m_save_project_as = nullptr;
  QAction* m_project_details = nullptr;
  QAction* m_export_report = nullptr;
  QAction* m_open_reference = nullptr;
  QAction* m_open_current = nullptr;
  QAction* m_open_inspection = nullptr;
  QAction* m_run = nullptr;
  QAction* m_cancel = nullptr;
  QAction* m_settings = nullptr;
  QAction* m_quit = nullptr;
  QAction* m_undo = nullptr;
  QAction* m_redo = nullptr;
  QAction* m_fit_all = nullptr;
  QAction* m_look_down = nullptr;
  QAction* m_look_at = nullptr;
  QAction* m_about = nullptr;
};

}  // namespace sw::ui
