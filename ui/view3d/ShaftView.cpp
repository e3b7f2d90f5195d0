// TBB (through core's volume headers) before any Qt header: Qt's `emit` macro would break
// tbb::detail::d1::event::emit().
#include "core/change/DevelopedView.h"
#include "core/tsd/Mesh.h"
#include "core/tsd/Slice.h"
#include "ui/view3d/MeshLod.h"
#include "ui/view3d/SurfaceLayer.h"
// clang-format off
#include "ui/view3d/ShaftView.h"
// clang-format on

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLight.h>
#include <vtkLookupTable.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkVariant.h>

#include <QAction>
#include <QComboBox>
#include <QFont>
#include <QFontMetricsF>
#include <QFutureWatcher>
#include <QLabel>
#include <QStandardItemModel>
#include <QThreadPool>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <QtConcurrent>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "ui/settings/NumberFormat.h"
#include "ui/view3d/DepthRuler.h"
#include "ui/view3d/ViewColours.h"
#include "ui/view3d/ViewGeometry.h"
#include "ui/view3d/VtkCallback.h"
#include "ui/view3d/VtkWindow.h"

namespace sw::ui {
namespace {

// Trackball camera as in ParaView (left: rotate, middle or shift-left: pan, right or wheel: zoom,
// ctrl-left: spin), with the keys VTK's style would act on reduced to 'r' (fit all): 'w', 's',
// '3', 'e', 'q' and the like would switch the whole scene to wireframe, stereo or quit the event
// loop.
class ShaftInteractorStyle final : public vtkInteractorStyleTrackballCamera {
 public:
  static ShaftInteractorStyle* New();
  vtkTypeMacro(ShaftInteractorStyle,
               vtkInteractorStyleTrackballCamera) std::function<void()> on_reset;

  void OnChar() override {
    const char key = this->Interactor->GetKeyCode();
    if ((key == 'r' || key == 'R') && on_reset) on_reset();
  }

 protected:
  ShaftInteractorStyle() = default;
};
vtkStandardNewMacro(ShaftInteractorStyle)

    struct LodResult {
  std::shared_ptr<const MeshLod> lod;
  QString error;
};

// The surfaces' triangles and the slice plane sit in the scene renderer; the ghost outlines, box
// labels, depth ruler and legend in an overlay layer on top that shares the camera.
constexpr double kFitMargin = 0.06;
constexpr double kFitAzimuthDeg = 35;    // fit-all view from the south-east...
constexpr double kFitElevationDeg = 20;  // ...and a little above

Eigen::Vector3d fitDirection() {
  const double az = kFitAzimuthDeg * std::numbers::pi / 180;
  const double el = kFitElevationDeg * std::numbers::pi / 180;
  return {std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el)};
}

}  // namespace

struct ShaftView::Internals {
  vtkNew<vtkRenderer> scene;
  vtkNew<vtkRenderer> overlay;
  vtkNew<vtkLookupTable> lut;
  vtkNew<vtkScalarBarActor> legend;
  vtkNew<vtkTextActor> status;
  vtkNew<vtkCellPicker> picker;
  vtkSmartPointer<ShaftInteractorStyle> style;
  std::unique_ptr<SurfaceLayer> reference, current;
  std::unique_ptr<ChangeBoxes> boxes;
  std::unique_ptr<DepthRuler> ruler;
  vtkNew<vtkActor> slice_plane, slice_outline;
  vtkNew<vtkBillboardTextActor3D> slice_label;
  std::array<Eigen::Vector3d, 4> slice_corners;  // scene frame

  struct Slot {
    std::shared_ptr<const TriangleMesh> mesh;
    std::shared_ptr<const std::vector<float>> displacement;  // null when unknown
    Bounds3d bounds;                                         // scene frame
    int generation = 0;
    bool preparing = false;
  };
  Slot ref_slot, cur_slot;
  // The levels of detail are built here, not in QThreadPool::globalInstance(): Qt's raster
  // painting splits its work over the global pool and waits for it, so two long builds there
  // froze every widget's repaint for seconds when an inspection was loaded.
  QThreadPool lod_pool;
  std::optional<Eigen::Vector3d> offset;  // world minus scene
  Bounds3d bounds;                        // of the surfaces, scene frame
  QString error;

  Slot& slot(bool of_current) { return of_current ? cur_slot : ref_slot; }
  SurfaceLayer& layer(bool of_current) { return of_current ? *current : *reference; }
};

ShaftView::ShaftView(QWidget* parent) : QWidget(parent), m(std::make_unique<Internals>()) {
  // One build per surface at a time; below the GUI thread, which must keep drawing.
  m->lod_pool.setMaxThreadCount(2);
  m->lod_pool.setThreadPriority(QThread::LowPriority);
  m_window = new VtkWindow;
  m_container = QWidget::createWindowContainer(m_window, this);
  m_container->setFocusPolicy(Qt::StrongFocus);
  m_container->setMinimumSize(200, 150);

  m_toolbar = new QToolBar(this);
  m_toolbar->setIconSize(QSize(16, 16));
  m_toolbar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  m_surface_label = new QLabel(m_toolbar);
  m_toolbar->addWidget(m_surface_label);
  m_mode_box = new QComboBox(m_toolbar);
  m_mode_box->setObjectName(QStringLiteral("surfaceMode"));
  // Texts by retranslateUi(); the data is the mode.
  for (const SurfaceMode mode :
       {SurfaceMode::Reference, SurfaceMode::Current, SurfaceMode::Displacement})
    m_mode_box->addItem(QString(), static_cast<int>(mode));
  m_mode_box->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  m_toolbar->addWidget(m_mode_box);
  connect(m_mode_box, &QComboBox::activated, this, [this](int index) {
    setSurfaceMode(static_cast<SurfaceMode>(m_mode_box->itemData(index).toInt()));
  });
  m_toolbar->addSeparator();
  m_fit_all = m_toolbar->addAction(QString(), this, &ShaftView::fitAll);
  m_fit_all->setObjectName(QStringLiteral("fitAllAction"));
  m_look_down = m_toolbar->addAction(QString(), this, &ShaftView::lookDownShaft);
  m_look_down->setObjectName(QStringLiteral("lookDownAction"));
  m_look_selection = m_toolbar->addAction(QString(), this, &ShaftView::lookAtSelection);
  m_look_selection->setObjectName(QStringLiteral("lookAtSelectionAction"));
  m_look_selection->setEnabled(false);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(m_toolbar);
  layout->addWidget(m_container, 1);

  m_settle_timer = new QTimer(this);
  m_settle_timer->setSingleShot(true);
  connect(m_settle_timer, &QTimer::timeout, this, [this] { setInteracting(false); });

  // ---- the VTK scene ----
  vtkRenderWindow* rw = m_window->renderWindow();
  rw->SetNumberOfLayers(2);
  rw->AddRenderer(m->scene);
  rw->AddRenderer(m->overlay);
  m->overlay->SetLayer(1);
  m->overlay->InteractiveOff();
  m->overlay->SetActiveCamera(m->scene->GetActiveCamera());

  vtkRenderer* scene = m->scene;
  scene->GradientBackgroundOn();
  auto top = colours::unit(colours::kBackgroundTop);
  auto bottom = colours::unit(colours::kBackgroundBottom);
  scene->SetBackground2(top.data());
  scene->SetBackground(bottom.data());
  // A headlight (the wall facing the camera is never dark, also inside the tube) and a fill light
  // from the upper left, so that relief reads; both follow the camera. Both faces are lit.
  scene->AutomaticLightCreationOff();
  scene->TwoSidedLightingOn();
  vtkNew<vtkLight> head;
  head->SetLightTypeToHeadlight();
  head->SetIntensity(0.75);
  scene->AddLight(head);
  vtkNew<vtkLight> fill;
  fill->SetLightTypeToCameraLight();
  fill->SetPosition(-0.8, 0.9, 0.6);
  fill->SetFocalPoint(0, 0, 0);
  fill->SetIntensity(0.4);
  scene->AddLight(fill);
  scene->GetActiveCamera()->SetViewAngle(30);

  m->reference = std::make_unique<SurfaceLayer>(scene, m->lut);
  m->current = std::make_unique<SurfaceLayer>(scene, m->lut);
  m->boxes = std::make_unique<ChangeBoxes>(scene, m->overlay);
  m->ruler = std::make_unique<DepthRuler>(m->overlay);

  // The slice plane: translucent light blue with a brighter rim and its depth written at a corner.
  for (vtkActor* a : {m->slice_plane.GetPointer(), m->slice_outline.GetPointer()}) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
    a->SetMapper(mapper);
    a->PickableOff();
    a->VisibilityOff();
    auto c = colours::unit(colours::kSlicePlane);
    a->GetProperty()->SetColor(c.data());
    a->GetProperty()->SetLighting(false);
    scene->AddActor(a);
  }
  m->slice_plane->GetProperty()->SetOpacity(0.22);
  m->slice_outline->GetProperty()->SetLineWidth(2);
  m->slice_label->PickableOff();
  m->slice_label->ForceOpaqueOn();
  m->slice_label->VisibilityOff();
  {
    vtkTextProperty* p = m->slice_label->GetTextProperty();
    p->SetFontFamilyToArial();
    p->SetFontSize(13);
    p->SetBold(true);
    p->SetColor(1, 1, 1);
    auto c = colours::unit(colours::kSlicePlane);
    p->SetBackgroundColor(c[0] * 0.35, c[1] * 0.35, c[2] * 0.35);
    p->SetBackgroundOpacity(1.0);
    p->SetJustificationToLeft();
    p->SetVerticalJustificationToBottom();
  }
  m->slice_label->SetDisplayOffset(6, 4);
  m->overlay->AddActor(m->slice_label);

  // The displacement colour scale: the developed view's colours (displacementColorRgb) sampled
  // into a table over +-range, in millimetres so that the legend reads in mm.
  setDisplacementRange(m_displacement_range_m);
  m->legend->SetLookupTable(m->lut);
  m->legend->SetNumberOfLabels(5);
  m->legend->SetLabelFormat("%.0f");
  m->legend->UnconstrainedFontSizeOn();
  // Placed in pixels before each frame (beforeRender), at the right edge of the view.
  m->legend->SetBarRatio(0.2);
  m->legend->SetTextPositionToPrecedeScalarBar();
  m->legend->DrawAnnotationsOn();
  m->legend->SetAnnotationLeaderPadding(6);
  for (vtkTextProperty* p : {m->legend->GetTitleTextProperty(), m->legend->GetLabelTextProperty(),
                             m->legend->GetAnnotationTextProperty()}) {
    auto c = colours::unit(colours::kRuler);
    p->SetColor(c.data());
    p->SetFontFamilyToArial();
    p->SetShadow(false);
    p->SetItalic(false);
    // Dark plates, as the ruler's: the legend stays readable over a light wall.
    p->SetBackgroundColor(0.13, 0.14, 0.17);
    p->SetBackgroundOpacity(1.0);
  }
  m->legend->GetTitleTextProperty()->SetFontSize(14);
  m->legend->GetTitleTextProperty()->SetBold(true);
  m->legend->GetLabelTextProperty()->SetFontSize(13);
  m->legend->GetLabelTextProperty()->SetBold(false);
  m->legend->GetAnnotationTextProperty()->SetFontSize(13);
  m->legend->GetAnnotationTextProperty()->SetBold(false);
  m->legend->VisibilityOff();
  m->legend->PickableOff();
  m->overlay->AddViewProp(m->legend);

  m->status->GetTextProperty()->SetFontSize(16);
  m->status->GetTextProperty()->SetFontFamilyToArial();
  m->status->GetTextProperty()->SetJustificationToCentered();
  m->status->GetTextProperty()->SetVerticalJustificationToCentered();
  m->status->GetTextProperty()->SetColor(0.9, 0.9, 0.9);
  m->status->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  m->status->SetPosition(0.5, 0.5);
  m->overlay->AddViewProp(m->status);

  m->picker->PickFromListOn();
  m->picker->SetTolerance(0.002);

  m->style = vtkSmartPointer<ShaftInteractorStyle>::New();
  m->style->on_reset = [this] { fitAll(); };
  // The surfaces are drawn coarse while the camera moves and in full again a moment after it
  // stopped (a wheel step is a whole interaction of its own, so the delay spans a scroll). A
  // press starts an interaction in VTK's style, but only a camera that moves switches the level:
  // a click on a box must not flash the coarse surface.
  observe(m->style, vtkCommand::StartInteractionEvent, [this](vtkObject*, unsigned long, void*) {
    m_settle_timer->stop();
    m_camera_mtime = m->scene->GetActiveCamera()->GetMTime();
  });
  observe(m->style, vtkCommand::InteractionEvent, [this](vtkObject*, unsigned long, void*) {
    m_auto_camera = false;
    if (!m_interacting) setInteracting(true);
  });
  observe(m->style, vtkCommand::EndInteractionEvent, [this](vtkObject*, unsigned long, void*) {
    if (m->scene->GetActiveCamera()->GetMTime() != m_camera_mtime) {
      m_auto_camera = false;
      if (!m_interacting) setInteracting(true);
    }
    if (m_interacting) m_settle_timer->start(m_lod_options.settle_ms);
  });
  m_window->interactor()->SetInteractorStyle(m->style);
  m->style->SetDefaultRenderer(scene);
  m_start_tag = observe(rw, vtkCommand::StartEvent,
                        [this](vtkObject*, unsigned long, void*) { beforeRender(); });

  connect(m_window, &VtkWindow::frameRendered, this, &ShaftView::frameRendered);
  connect(m_window, &VtkWindow::clicked, this, &ShaftView::handleClick);
  // Until the inspector moves the camera, the first fit-all follows the view's shape (it was
  // framed before the window had its size).
  connect(m_window, &VtkWindow::resized, this, [this] {
    if (m_auto_camera) fitAll();
  });
  updateModeChoices();
  retranslateUi();
}

void ShaftView::retranslateUi() {
  m_surface_label->setText(tr("Surface:"));
  m_mode_box->setItemText(m_mode_box->findData(static_cast<int>(SurfaceMode::Reference)),
                          tr("Reference"));
  m_mode_box->setItemText(m_mode_box->findData(static_cast<int>(SurfaceMode::Current)),
                          tr("Current"));
  m_mode_box->setItemText(m_mode_box->findData(static_cast<int>(SurfaceMode::Displacement)),
                          tr("Displacement"));
  m_mode_box->setToolTip(tr("Which surface the 3D view shows"));
  m_fit_all->setText(tr("Fit all"));
  m_fit_all->setToolTip(tr("Show the whole shaft (R)"));
  m_look_down->setText(tr("Look down the shaft"));
  m_look_down->setToolTip(tr("View from above the collar along the shaft axis"));
  m_look_selection->setText(tr("Look at selection"));
  m_look_selection->setToolTip(tr("Frame the selected change from inside the shaft"));
  m->legend->SetTitle(tr("Displacement (mm)").toUtf8().constData());
  {
    // The notes are Arial at 13 points (72 dpi: pixels), as set above; a little more for the
    // leader's padding and a margin to the window's edge.
    QFont font(QStringLiteral("Arial"));
    font.setPixelSize(14);
    const QFontMetricsF fm(font);
    m_legend_margin_px =
        24 + std::max(fm.horizontalAdvance(tr("gain")), fm.horizontalAdvance(tr("loss")));
  }
  m->ruler->retranslate();
  updateSliceLabel();
  setDisplacementRange(m_displacement_range_m);  // the "gain" and "loss" ends of the scale
  updateSurfaces();                              // the message in an empty view
}

void ShaftView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(event);
}

QString ShaftView::displacementLegendTitle() const {
  return QString::fromUtf8(m->legend->GetTitle());
}

QString ShaftView::sliceLabelText() const {
  if (!m->slice_label->GetVisibility() || m->slice_label->GetInput() == nullptr) return {};
  return QString::fromUtf8(m->slice_label->GetInput());
}

QString ShaftView::statusText() const {
  if (!m->status->GetVisibility() || m->status->GetInput() == nullptr) return {};
  return QString::fromUtf8(m->status->GetInput());
}

ShaftView::~ShaftView() {
  // The window (a child) outlives this body: no callback may reach the parts destroyed here.
  m_window->renderWindow()->RemoveObserver(m_start_tag);
  m->style->RemoveAllObservers();
  m->style->on_reset = nullptr;
  m_window->disconnect(this);
  // The layers' actors belong to the renderers of the window; free them while it still exists.
  m->reference.reset();
  m->current.reset();
  m->boxes.reset();
  m->ruler.reset();
}

// ---- meshes -------------------------------------------------------------------------------

void ShaftView::setReferenceMesh(std::shared_ptr<const TriangleMesh> mesh) {
  setMesh(false, std::move(mesh), nullptr);
}

void ShaftView::setCurrentMesh(std::shared_ptr<const TriangleMesh> mesh,
                               std::shared_ptr<const std::vector<float>> displacement_m) {
  setMesh(true, std::move(mesh), std::move(displacement_m));
}

void ShaftView::setMesh(bool current, std::shared_ptr<const TriangleMesh> mesh,
                        std::shared_ptr<const std::vector<float>> disp) {
  Internals::Slot& slot = m->slot(current);
  ++slot.generation;
  slot.mesh = std::move(mesh);
  slot.displacement = std::move(disp);
  slot.bounds = {};
  m->layer(current).clear();
  m->error.clear();
  if (slot.mesh == nullptr || slot.mesh->empty()) {
    slot.preparing = false;
    updateSceneBounds();
    updateModeChoices();
    updateSurfaces();
    return;
  }
  if (!m->offset) {
    // Whole metres horizontally, none vertically (scene z stays world z).
    const Eigen::Vector3d o = slot.mesh->origin;
    m->offset = Eigen::Vector3d(std::round(o.x()), std::round(o.y()), 0);
    m->boxes->setSceneOffset(*m->offset);
  }
  // The bounds now (a pass over the vertices), so that the camera frames the shaft at once.
  Bounds3d b = bounds(*slot.mesh);
  b.min -= *m->offset;
  b.max -= *m->offset;
  slot.bounds = b;
  slot.preparing = true;
  updateSceneBounds();
  if (!m_camera_placed) {
    fitAll();
    m_auto_camera = true;  // refined once the levels of detail know the shaft without specks
  }

  MeshLodConfig config;
  config.scene_offset = *m->offset;
  config.band_height_m = m_lod_options.band_height_m;
  config.coarse_triangles =
      m_lod_options.enabled ? m_lod_options.coarse_triangles : slot.mesh->triangles.size();
  const int generation = slot.generation;
  auto* watcher = new QFutureWatcher<LodResult>(this);
  connect(watcher, &QFutureWatcher<LodResult>::finished, this,
          [this, watcher, current, generation] {
            const LodResult r = watcher->result();
            watcher->deleteLater();
            Internals::Slot& s = m->slot(current);
            if (generation != s.generation) return;  // a newer mesh came meanwhile
            s.preparing = false;
            if (r.lod == nullptr) {
              m->error = tr("Cannot show the %1 surface: %2")
                             .arg(current ? tr("current") : tr("reference"), r.error);
            } else {
              m->layer(current).setLod(r.lod);
              // Without stray specks: the slice plane and ruler hug the shaft.
              s.bounds = r.lod->robust_bounds;
              updateSceneBounds();
              if (m_auto_camera) fitAll();
            }
            onLodReady();
          });
  watcher->setFuture(QtConcurrent::run(
      &m->lod_pool, [mesh = slot.mesh, disp = slot.displacement, config]() -> LodResult {
        try {
          return {std::make_shared<const MeshLod>(buildMeshLod(mesh, disp, config)), {}};
        } catch (const std::exception& e) {
          return {nullptr, QString::fromUtf8(e.what())};
        }
      }));
  updateModeChoices();
  updateSurfaces();
}

void ShaftView::onLodReady() {
  updateModeChoices();
  updateSurfaces();
  Q_EMIT surfaceReady();
}

bool ShaftView::isPreparing() const {
  return m->ref_slot.preparing || m->cur_slot.preparing || m->reference->hasPendingFine() ||
         m->current->hasPendingFine();
}

void ShaftView::clear() {
  setMesh(false, nullptr, nullptr);
  setMesh(true, nullptr, nullptr);
  m->boxes->setChanges({});
  m->offset.reset();
  m_camera_placed = false;
  m_auto_camera = false;
  clearSlice();
  m_look_selection->setEnabled(false);
  requestRender();
}

void ShaftView::updateSceneBounds() {
  m->bounds = {};
  m->bounds.extend(m->ref_slot.bounds);
  m->bounds.extend(m->cur_slot.bounds);
  m->ruler->setBounds(m->bounds);
  if (m_slice_depth) setSliceDepth(*m_slice_depth);
}

// ---- modes and levels of detail -------------------------------------------------------------

void ShaftView::setSurfaceMode(SurfaceMode mode) {
  m_mode = mode;
  updateModeChoices();
  updateSurfaces();
}

void ShaftView::updateModeChoices() {
  const bool has_ref = m->ref_slot.mesh != nullptr;
  const bool has_cur = m->cur_slot.mesh != nullptr;
  const bool has_disp =
      has_cur && m->cur_slot.displacement != nullptr && !m->cur_slot.displacement->empty();
  auto* model = qobject_cast<QStandardItemModel*>(m_mode_box->model());
  if (model != nullptr) {
    model->item(0)->setEnabled(has_ref);
    model->item(1)->setEnabled(has_cur);
    model->item(2)->setEnabled(has_disp);
  }
  m_mode_box->setCurrentIndex(m_mode_box->findData(static_cast<int>(m_mode)));
}

void ShaftView::setDisplacementRange(double range_m) {
  if (!(range_m > 0)) return;
  m_displacement_range_m = range_m;
  constexpr int kColours = 256;
  m->lut->SetNumberOfTableValues(kColours);
  for (int i = 0; i < kColours; ++i) {
    const double d = (2.0 * (i + 0.5) / kColours - 1.0) * range_m;
    const auto rgb = displacementColorRgb(static_cast<float>(d), range_m);
    m->lut->SetTableValue(i, rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0, 1.0);
  }
  m->lut->SetTableRange(-1000 * range_m, 1000 * range_m);
  m->lut->SetNanColor(kUnobservedRgb[0] / 255.0, kUnobservedRgb[1] / 255.0,
                      kUnobservedRgb[2] / 255.0, 1.0);
  // The ends of the scale say what the sign means.
  m->lut->ResetAnnotations();
  m->lut->SetAnnotation(vtkVariant(1000 * range_m), tr("gain").toStdString());
  m->lut->SetAnnotation(vtkVariant(-1000 * range_m), tr("loss").toStdString());
  m->lut->Build();
  requestRender();
}

void ShaftView::setLodOptions(const LodOptions& options) {
  m_lod_options = options;
  // Rebuild the levels with the new budgets.
  if (m->ref_slot.mesh) setMesh(false, m->ref_slot.mesh, m->ref_slot.displacement);
  if (m->cur_slot.mesh) setMesh(true, m->cur_slot.mesh, m->cur_slot.displacement);
}

void ShaftView::setInteracting(bool interacting) {
  m_interacting = interacting;
  // While moving, no translucent faces (see ChangeBoxes::setFacesVisible); the outlines of the
  // boxes and of the slice plane stay.
  m->boxes->setFacesVisible(!interacting);
  m->slice_plane->SetVisibility(!interacting && m_slice_depth ? 1 : 0);
  updateSurfaces();
}

void ShaftView::updateSurfaces() {
  // The mode asked for, or the surface there is when its own is missing.
  bool show_current = m_mode != SurfaceMode::Reference;
  if (show_current && m->current->empty() && !m->reference->empty()) show_current = false;
  if (!show_current && m->reference->empty() && !m->current->empty()) show_current = true;
  const bool colours = show_current && m_mode == SurfaceMode::Displacement &&
                       m->current->lod() != nullptr && m->current->lod()->has_displacement;
  m->reference->setVisible(!show_current);
  m->current->setVisible(show_current);
  m->current->setDisplacementColouring(colours);
  m->legend->SetVisibility(colours ? 1 : 0);
  chooseLevelsOfDetail();

  QString status;
  if (!m->error.isEmpty())
    status = m->error;
  else if ((show_current ? m->cur_slot : m->ref_slot).preparing)
    status = tr("Preparing the 3D surface...");
  else if (m->reference->empty() && m->current->empty())
    status = tr("No surface loaded");
  m->status->SetInput(status.toUtf8().constData());
  m->status->SetVisibility(status.isEmpty() ? 0 : 1);
  requestRender();
}

void ShaftView::chooseLevelsOfDetail() {
  // Which bands are drawn at full resolution, by screen-space error: a band's coarse level is
  // off by about a cluster (MeshLod::cluster_m); seen from the camera that is err_px pixels.
  // While the camera moves everything is coarse (the frame rate matters, and detail cannot be
  // followed anyway). At rest, the visible bands with the largest error get full resolution,
  // the ones at the slice depth first, as long as the drawn triangles stay within the still
  // budget. Bands outside the view cost nothing (VTK culls actors outside the frustum).
  vtkCamera* camera = m->scene->GetActiveCamera();
  const int* size = m->scene->GetSize();
  double planes[24];
  camera->GetFrustumPlanes(m->scene->GetTiledAspectRatio(), planes);
  double eye[3];
  camera->GetPosition(eye);
  const Eigen::Vector3d cam(eye[0], eye[1], eye[2]);
  const double tan_half = std::tan(0.5 * camera->GetViewAngle() * std::numbers::pi / 180);
  const double height_px = std::max(1, size[1]);
  for (SurfaceLayer* layer : {m->reference.get(), m->current.get()}) {
    const MeshLod* lod = layer->lod();
    if (lod == nullptr || lod->bandCount() == 0) continue;
    if (!m_lod_options.enabled) {
      layer->showFine();
      continue;
    }
    if (m_interacting || lod->coarse_triangles == lod->fine_triangles) {
      layer->showCoarse();
      continue;
    }
    struct Candidate {
      std::size_t band;
      double priority;
    };
    std::vector<Candidate> candidates;
    std::size_t total = 0;
    for (std::size_t b = 0; b < lod->bandCount(); ++b) {
      if (lod->coarse[b].empty() && lod->fineTriangleCount(b) == 0) continue;
      const int band = static_cast<int>(b);
      const Eigen::Vector3d lo(lod->robust_bounds.min.x(), lod->robust_bounds.min.y(),
                               std::max(lod->bounds.min.z(), lod->bandBottom(band)));
      const Eigen::Vector3d hi(lod->robust_bounds.max.x(), lod->robust_bounds.max.y(),
                               std::min(lod->bounds.max.z(), lod->bandTop(band)));
      bool outside = false;
      for (int p = 0; p < 6 && !outside; ++p) {
        const double* q = &planes[4 * p];
        // The box corner furthest along the plane's inward normal.
        const Eigen::Vector3d v(q[0] >= 0 ? hi.x() : lo.x(), q[1] >= 0 ? hi.y() : lo.y(),
                                q[2] >= 0 ? hi.z() : lo.z());
        outside = q[0] * v.x() + q[1] * v.y() + q[2] * v.z() + q[3] < 0;
      }
      if (outside) continue;
      total += lod->coarse[b].triangleCount();
      const double distance =
          std::max(0.05, (cam - cam.cwiseMax(lo).cwiseMin(hi)).norm());  // 0 inside the box
      const double err_px = lod->cluster_m * height_px / (2 * distance * tan_half);
      if (err_px < 0.75) continue;  // coarse looks the same from here
      const double centre_z = 0.5 * (lo.z() + hi.z());
      const bool at_slice =
          m_slice_depth && std::abs(-*m_slice_depth - centre_z) <= 1.5 * lod->band_height_m;
      candidates.push_back({b, err_px * (at_slice ? 4.0 : 1.0)});
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.priority > b.priority; });
    std::vector<bool> fine(lod->bandCount(), false);
    for (const Candidate& c : candidates) {
      const std::size_t extra =
          lod->fineTriangleCount(c.band) -
          std::min(lod->fineTriangleCount(c.band), lod->coarse[c.band].triangleCount());
      if (total + extra > m_lod_options.still_triangles) continue;
      total += extra;
      fine[c.band] = true;
    }
    layer->showLevels(fine, 2 * m_lod_options.still_triangles);
  }
  // Fine bands are built a budget per frame (SurfaceLayer::kFineTrianglesPerFrame); the rest
  // come after the next frame, so that the GUI never waits for a whole shaft's upload.
  if ((m->reference->hasPendingFine() || m->current->hasPendingFine()) && !m_fine_scheduled) {
    m_fine_scheduled = true;
    QTimer::singleShot(30, this, [this] {
      m_fine_scheduled = false;
      if (m_interacting) return;
      chooseLevelsOfDetail();
      requestRender();
    });
  }
}

std::size_t ShaftView::drawnTriangles() const {
  return m->reference->drawnTriangles() + m->current->drawnTriangles();
}

ShaftView::MeshStats ShaftView::meshStats(bool current) const {
  MeshStats s;
  const MeshLod* lod = (current ? m->current : m->reference)->lod();
  if (lod == nullptr) return s;
  s.fine_triangles = lod->fine_triangles;
  s.coarse_triangles = lod->coarse_triangles;
  s.cluster_m = lod->cluster_m;
  s.seconds = lod->seconds;
  return s;
}

// ---- changes -------------------------------------------------------------------------------

void ShaftView::setChanges(std::vector<ChangeBox> changes) {
  if (!m->offset && !changes.empty()) {
    const Eigen::Vector3d c = changes.front().box.center;
    m->offset = Eigen::Vector3d(std::round(c.x()), std::round(c.y()), 0);
    m->boxes->setSceneOffset(*m->offset);
  }
  m->boxes->setChanges(std::move(changes));
  m->picker->InitializePickList();
  for (vtkProp* p : m->boxes->pickableProps())
    m->picker->AddPickList(p);
  m_look_selection->setEnabled(m->boxes->selected() != 0);
  requestRender();
}

void ShaftView::setChangeStatus(int id, ReviewStatus status) {
  if (m->boxes->setStatus(id, status)) requestRender();
}

void ShaftView::selectChange(int id) {
  m->boxes->select(id);
  m_look_selection->setEnabled(m->boxes->selected() != 0);
  requestRender();
}

int ShaftView::selectedChange() const {
  return m->boxes->selected();
}

void ShaftView::handleClick(QPoint device_pos) {
  if (m->boxes->changes().empty()) return;
  const int* size = m_window->renderWindow()->GetSize();
  // VTK's display coordinates start at the bottom.
  const int x = device_pos.x(), y = size[1] - 1 - device_pos.y();
  // The faces may be hidden while the camera settles; the picker only hits visible props.
  m->boxes->setFacesVisible(true);
  const int hit = m->picker->Pick(x, y, 0, m->scene);
  m->boxes->setFacesVisible(!m_interacting);
  if (hit == 0) return;
  const int id = m->boxes->idOf(m->picker->GetViewProp());
  if (id != 0) Q_EMIT changeClicked(id);
}

// ---- slice ---------------------------------------------------------------------------------

void ShaftView::setSliceDepth(double depth_m) {
  m_slice_depth = depth_m;
  Bounds3d b = m->bounds;
  b.extend(m->boxes->bounds());
  if (b.empty()) {
    b.extend(Eigen::Vector3d(-2.5, -2.5, 0));
    b.extend(Eigen::Vector3d(2.5, 2.5, 0));
  }
  // Across the shaft and a little beyond its wall, so the plane reads as a cut.
  const Eigen::Vector2d c = 0.5 * (b.min.head<2>() + b.max.head<2>());
  const Eigen::Vector2d half =
      0.5 * (b.max.head<2>() - b.min.head<2>()) * 1.15 + Eigen::Vector2d::Constant(0.1);
  const double z = -depth_m;
  const std::array<Eigen::Vector3d, 4> corners = {
      Eigen::Vector3d(c.x() - half.x(), c.y() - half.y(), z),
      Eigen::Vector3d(c.x() + half.x(), c.y() - half.y(), z),
      Eigen::Vector3d(c.x() + half.x(), c.y() + half.y(), z),
      Eigen::Vector3d(c.x() - half.x(), c.y() + half.y(), z)};
  auto points = vtkSmartPointer<vtkPoints>::New();
  for (const auto& p : corners)
    points->InsertNextPoint(p.data());
  const vtkIdType quad[4] = {0, 1, 2, 3};
  const vtkIdType loop[5] = {0, 1, 2, 3, 0};
  auto plane = vtkSmartPointer<vtkPolyData>::New();
  plane->SetPoints(points);
  plane->SetPolys(vtkSmartPointer<vtkCellArray>::New());
  plane->GetPolys()->InsertNextCell(4, quad);
  auto outline = vtkSmartPointer<vtkPolyData>::New();
  outline->SetPoints(points);
  outline->SetLines(vtkSmartPointer<vtkCellArray>::New());
  outline->GetLines()->InsertNextCell(5, loop);
  static_cast<vtkPolyDataMapper*>(m->slice_plane->GetMapper())->SetInputData(plane);
  static_cast<vtkPolyDataMapper*>(m->slice_outline->GetMapper())->SetInputData(outline);
  m->slice_plane->SetVisibility(m_interacting ? 0 : 1);
  m->slice_outline->VisibilityOn();
  Eigen::Vector3d label_at = corners[1];
  m->slice_label->SetPosition(label_at.data());
  m->slice_corners = corners;
  updateSliceLabel();
  m->slice_label->VisibilityOn();
  // The fine window follows the slice once stepping pauses.
  if (!m_interacting) m_settle_timer->start(m_lod_options.settle_ms);
  requestRender();
}

void ShaftView::updateSliceLabel() {
  if (!m_slice_depth) return;
  m->slice_label->SetInput(
      tr("Slice %1 m").arg(localNumber(*m_slice_depth, 2)).toUtf8().constData());
  requestRender();
}

void ShaftView::clearSlice() {
  m_slice_depth.reset();
  m->slice_plane->VisibilityOff();
  m->slice_outline->VisibilityOff();
  m->slice_label->VisibilityOff();
  requestRender();
}

std::optional<std::array<double, 6>> ShaftView::slicePlaneBounds() const {
  if (!m_slice_depth) return std::nullopt;
  std::array<double, 6> b{};
  m->slice_plane->GetBounds(b.data());
  const Eigen::Vector3d o = m->offset.value_or(Eigen::Vector3d::Zero());
  for (int a = 0; a < 3; ++a) {
    b[static_cast<std::size_t>(2 * a)] += o[a];
    b[static_cast<std::size_t>(2 * a + 1)] += o[a];
  }
  return b;
}

bool ShaftView::isDisplacementLegendVisible() const {
  return m->legend->GetVisibility() != 0;
}

void ShaftView::setRulerVisible(bool visible) {
  m->ruler->setVisible(visible);
  requestRender();
}

QStringList ShaftView::rulerLabels() const {
  return m->ruler->labels();
}

// ---- camera --------------------------------------------------------------------------------

void ShaftView::fitAll() {
  Bounds3d b = m->bounds;
  b.extend(m->boxes->bounds());
  if (b.empty()) return;
  const Eigen::Vector3d centre = 0.5 * (b.min + b.max);
  frameCamera(m->scene, centre, fitDirection(), Eigen::Vector3d::UnitZ(), boundsCorners(b),
              kFitMargin);
  m_camera_placed = true;
  resetClipping();
  updateSurfaces();
}

void ShaftView::lookDownShaft() {
  m_auto_camera = false;
  Bounds3d b = m->bounds;
  if (b.empty()) b = m->boxes->bounds();
  if (b.empty()) return;
  // Above the collar on the axis, looking down, north up; the collar's ring fills the view.
  const Eigen::Vector3d centre(0.5 * (b.min.x() + b.max.x()), 0.5 * (b.min.y() + b.max.y()),
                               b.max.z());
  Bounds3d ring = b;
  ring.min.z() = ring.max.z();
  frameCamera(m->scene, centre, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(),
              boundsCorners(ring), 0.08);
  m_camera_placed = true;
  resetClipping();
  updateSurfaces();
}

void ShaftView::lookAtSelection() {
  m_auto_camera = false;
  const ChangeBox* change = m->boxes->find(m->boxes->selected());
  if (change == nullptr) return;
  const Box3 box = m->boxes->sceneBox(*change);
  const auto corners = boxCorners(box);
  const Eigen::Vector3d c = box.center;
  // The shaft axis at the box's depth: the centre of the shown surface's band there, else the
  // middle of the bounds.
  Eigen::Vector2d axis = 0.5 * (m->bounds.min.head<2>() + m->bounds.max.head<2>());
  for (SurfaceLayer* layer : {m->reference.get(), m->current.get()}) {
    const MeshLod* lod = layer->lod();
    if (lod == nullptr || lod->band_centre_xy.empty()) continue;
    const Eigen::Vector2d a = lod->band_centre_xy[static_cast<std::size_t>(lod->bandAt(c.z()))];
    if (a.allFinite()) {
      axis = a;
      break;
    }
  }
  if (m->bounds.empty()) axis = c.head<2>();
  const Eigen::Vector2d radial = c.head<2>() - axis;
  const double r = radial.norm();
  // A change on the wall is framed from inside the shaft, looking outward at it and a little
  // down; one near the axis (a fallen block, a bunton) from the fit-all side.
  Eigen::Vector3d to_camera = fitDirection();
  if (r > 0.3) to_camera = Eigen::Vector3d(-radial.x() / r, -radial.y() / r, 0.35).normalized();
  const double distance =
      frameCamera(m->scene, c, to_camera, Eigen::Vector3d::UnitZ(), corners, 0.45);
  if (r > 0.3) {
    // Stay inside the shaft: at most 70 % of the radius beyond the axis. The view then covers
    // less than the margin asked for, never the wall behind the camera.
    const double horizontal = to_camera.head<2>().norm();
    const double max_distance = 1.7 * r / horizontal;
    if (distance > max_distance) {
      const Eigen::Vector3d position = c + max_distance * to_camera;
      m->scene->GetActiveCamera()->SetPosition(position.data());
    }
  }
  m_camera_placed = true;
  resetClipping();
  updateSurfaces();
}

void ShaftView::orbit(double azimuth_deg) {
  m->scene->GetActiveCamera()->Azimuth(azimuth_deg);
  m->scene->GetActiveCamera()->OrthogonalizeViewUp();
  requestRender();
}

void ShaftView::resetClipping() {
  Bounds3d b = m->bounds;
  b.extend(m->boxes->bounds());
  if (b.empty()) {
    m->scene->ResetCameraClippingRange();
    return;
  }
  // The ruler stands a little outside the bounds; include it.
  const double margin = 0.1 * std::max(b.max.x() - b.min.x(), b.max.y() - b.min.y()) + 0.5;
  double bb[6] = {b.min.x() - margin, b.max.x() + margin, b.min.y() - margin,
                  b.max.y() + margin, b.min.z() - margin, b.max.z() + margin};
  m->scene->ResetCameraClippingRange(bb);
}

// ---- rendering -----------------------------------------------------------------------------

void ShaftView::beforeRender() {
  resetClipping();
  {
    // The legend in pixels: a 150 wide frame for the labels and the bar, up to 420 high, in the
    // lower middle of the view's height. VTK draws the gain / loss notes beyond the frame's right
    // edge, so the frame keeps room for the longer of the two words free to the right.
    const int* size = m->scene->GetSize();
    const double w = std::max(1, size[0]), h = std::max(1, size[1]);
    const double lw = std::min(150.0, 0.3 * w), lh = std::min(420.0, 0.62 * h);
    const double margin = m_legend_margin_px * m_window->devicePixelRatio();
    m->legend->SetPosition(std::max(0.0, w - lw - margin) / w, 0.12);
    m->legend->SetPosition2(lw / w, lh / h);
  }
  m->ruler->update(m->scene);
  if (m->slice_label->GetVisibility() != 0) {
    // The depth of the slice is written at the plane's corner that appears rightmost, so that the
    // text runs out over the background rather than across the shaft.
    const Projector proj(m->scene);
    double best = -std::numeric_limits<double>::infinity();
    for (Eigen::Vector3d& c : m->slice_corners) {
      const auto d = proj.toDisplay(c);
      if (d && d->x() > best) {
        best = d->x();
        m->slice_label->SetPosition(c.data());
      }
    }
  }
}

void ShaftView::requestRender() {
  m_window->update();
}

void ShaftView::renderNow() {
  m_window->renderNow();
}

QImage ShaftView::grabImage() {
  return m_window->grabImage();
}

QRect ShaftView::sceneRect() const {
  return m_container->geometry();
}

std::optional<QPointF> ShaftView::projectToScene(const Eigen::Vector3d& p_world) const {
  const Eigen::Vector3d p = p_world - m->offset.value_or(Eigen::Vector3d::Zero());
  const Projector proj(m->scene);
  const auto d = proj.toDisplay(p);
  if (!d) return std::nullopt;
  const qreal dpr = m_window->devicePixelRatio();
  const int* size = m_window->renderWindow()->GetSize();
  return QPointF(d->x() / dpr, (size[1] - d->y()) / dpr);
}

std::optional<QPointF> ShaftView::projectToWidget(const Eigen::Vector3d& p_world) const {
  const auto p = projectToScene(p_world);
  if (!p) return std::nullopt;
  return *p + QPointF(m_container->geometry().topLeft());
}

QWindow* ShaftView::sceneWindow() const {
  return m_window;
}

}  // namespace sw::ui
