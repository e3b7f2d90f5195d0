#pragma once
// The main window: a pair of campaigns (reference, current) and the inspection made of them.
// The 3D view of the shaft sits beside the slice viewer and the developed view; the change list
// and the log are docked below. Long work (the inspection pipeline, loading its results) runs
// through the window's JobRunner on worker threads; the status bar shows it, with Cancel.
//
// Selection is one thing in every view: a change picked in the list, the 3D view, the slices or
// the developed view is selected in all of them, and the camera and the slice viewer move to it.

#include <QMainWindow>
#include <QStringList>
#include <functional>
#include <memory>
#include <optional>

#include "core/campaign/Campaign.h"

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QSplitter;
class QTabWidget;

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

  // Selects a change in every view and moves the 3D camera and the slice viewer to it. False
  // when no change has that id.
  bool selectChange(int id);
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
  void onReviewChanged(int id);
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
  bool m_selecting = false;
  bool m_failed = false;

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
