#pragma once
// The slice viewer (issue 6): the paper's red/blue z-slices of the reference and the current
// volume beside their difference, three panes that always show the same world window (north up,
// east right), with colour legends, a scale bar, the depth in large type and the values under
// the cursor.
//
// Depth: the mouse wheel over a pane and the Up/Down keys step one voxel layer, PageUp/PageDown
// kPageLayers layers, Home/End go to the top and the bottom; a vertical slider and a spin box
// (metres below the collar, = -z world) do the same. Ctrl+wheel zooms about the cursor, dragging
// with the left or middle button pans, a double-click or "Fit" shows the whole shaft.
//
// Slices are extracted and coloured on worker threads (SliceLoader): the newest request wins,
// recent layers are cached and the neighbours prefetched, so the GUI thread never waits.

#include <QPointF>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "core/change/Changes.h"
#include "ui/slice/SliceFrame.h"

// Only declared: core's volume headers bring TBB, whose tbb::detail::d1::event::emit() collides
// with Qt's `emit` macro in code that includes Qt first.
namespace sw {
class TsdVolume;
}  // namespace sw

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QTimer;

namespace sw::ui {

class SliceLoader;
class SliceLegend;
class SlicePane;

class SliceViewer : public QWidget {
  Q_OBJECT

 public:
  enum class Pane { Reference = 0, Current = 1, Difference = 2 };
  static constexpr int kPageLayers = 10;  // PageUp/PageDown: 0.2 m at 2 cm voxels

  explicit SliceViewer(QWidget* parent = nullptr);
  ~SliceViewer() override;

  // Either may be null (its pane says so). The difference needs both with one voxel size. The
  // depth is kept when it lies within the new volumes, else the top layer is shown; the view is
  // fitted to the new volumes.
  void setVolumes(std::shared_ptr<const TsdVolume> reference,
                  std::shared_ptr<const TsdVolume> current);

  // Changes outlined where their z range meets the shown layer: the footprint of the box in the
  // slice plane, in the kind colour. Clicking inside one emits changeClicked.
  void setChangeMarkers(std::vector<DetectedChange> changes);
  void setSelectedChange(int id);  // 0: none
  int selectedChange() const { return m_selected; }
  // Selects a change, steps to its depth and centres the view on it, zooming in to about four
  // footprints (at least 2.5 m) across when the view shows much more than that.
  void showChange(int id);
  // Outlines a change that the check against the campaigns' points dismissed (grey, dotted)
  // and moves the view to it as showChange does; nullopt removes the outline. Selects none.
  void showDismissed(std::optional<DetectedChange> change);
  const std::optional<DetectedChange>& dismissedShown() const { return m_dismissed; }

  // Metres below the collar of the layer asked for last (snapped to the voxel lattice).
  double depth() const;
  double minimumDepth() const;
  double maximumDepth() const;
  double layerStepM() const { return m_voxel_m; }

  // The view every pane shows: the world point at the pane centres and the zoom.
  void fitView();
  void centreOn(double x_world, double y_world);
  void setZoom(double pixels_per_metre);  // about the pane centres
  double pixelsPerMetre() const { return m_px_per_m; }
  QPointF viewCentre() const { return m_centre; }
  // A world point (x, y metres) in this widget's coordinates within a pane, and back.
  QPointF mapFromWorld(Pane pane, double x_world, double y_world) const;
  QPointF mapToWorld(Pane pane, const QPointF& viewer_pos) const;

  // The frame on screen (null before the first) and the text of the cursor readout.
  std::shared_ptr<const SliceFrame> shownFrame() const { return m_frame; }
  QString readoutText() const;
  const SliceLoader& loader() const { return *m_loader; }

 public slots:
  void setDepth(double depth_m);

 signals:
  // The depth changed (by the user or setDepth), metres below the collar. Not emitted when a
  // request snaps to the layer already shown.
  void depthChanged(double depth_m);
  // The pictures of the newest requested depth are painted (or, when the viewer is hidden, ready);
  // latency from the request (key, wheel, control or setDepth) to then, milliseconds. Once per
  // request that changed the depth; requests overtaken by newer ones before they were shown
  // never are.
  void sliceShown(double depth_m, double latency_ms);
  // A click inside a change outline (the change is selected too).
  void changeClicked(int id);

 protected:
  void keyPressEvent(QKeyEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  // LanguageChange: every text again, in the new language and its number format.
  void changeEvent(QEvent* event) override;

 private:
  friend class SlicePane;
  friend class SliceLegend;

  std::int64_t layerOfDepth(double depth_m) const;
  double depthOfLayer(std::int64_t layer) const { return -m_voxel_m * static_cast<double>(layer); }
  void requestLayer(std::int64_t layer, std::int64_t step);
  void stepLayers(std::int64_t delta) { requestLayer(m_layer + delta, delta); }
  void frameReady(std::shared_ptr<const SliceFrame> frame);
  void panePainted(int pane_index, const SliceFrame* frame);
  void retranslateUi();
  void updateControls();
  void updateReadout();
  void setReadout(const QString& text);
  void updatePanes();

  // From the panes (pane-local positions).
  void paneWheel(SlicePane* pane, QPointF pos, int angle_delta_y, bool zoom);
  void panePan(QPointF delta_px);
  void paneHover(SlicePane* pane, std::optional<QPointF> pos);
  void paneClicked(SlicePane* pane, QPointF pos);
  void zoomAbout(SlicePane* pane, QPointF pos, double factor);
  // World (x, y) of a pane-local position, and back; all panes share the view.
  QPointF paneToWorld(const SlicePane* pane, QPointF pos) const;
  QPointF worldToPane(const SlicePane* pane, QPointF xy_world) const;
  int changeAt(QPointF xy_world) const;
  // Steps to the box's depth and centres the view on it (showChange).
  void frameBox(const Box3& box);
  std::optional<QPointF> hoverWorld() const;

  std::shared_ptr<const TsdVolume> m_reference, m_current;
  double m_voxel_m = 0.02;
  std::int64_t m_min_layer = 0, m_max_layer = 0;
  bool m_has_range = false;
  QRectF m_world_bounds;  // xy of every block of both volumes (x right, y up)
  std::int64_t m_layer = 0;
  std::optional<double> m_wanted_depth;  // asked for before there were volumes

  std::shared_ptr<const SliceFrame> m_frame;
  SliceLoader* m_loader = nullptr;
  QTimer* m_loading_timer = nullptr;
  bool m_loading = false;
  qint64 m_request_ns = 0;  // when the newest layer was asked for (monotonic clock)
  bool m_shown_pending = false;
  int m_painted_mask = 0;

  QPointF m_centre;  // world xy at the centre of each pane's data area
  double m_px_per_m = 100;
  int m_wheel_accumulator = 0;
  // The cursor, pane-local, so that the readout follows when the view moves under it.
  std::optional<QPointF> m_hover_pos;
  int m_hover_pane = -1;

  std::vector<DetectedChange> m_changes;
  int m_selected = 0;
  std::optional<DetectedChange> m_dismissed;

  QLabel* m_depth_title = nullptr;
  QLabel* m_hint = nullptr;
  QLabel* m_spin_label = nullptr;
  QDoubleSpinBox* m_spin = nullptr;
  QPushButton* m_fit = nullptr;
  QSlider* m_slider = nullptr;
  SlicePane* m_panes[3] = {nullptr, nullptr, nullptr};
  SliceLegend* m_legend = nullptr;
  QLabel* m_readout = nullptr;
  QString m_readout_text;  // unelided
};

}  // namespace sw::ui
