// The 3D view (ui/view3d): levels of detail, vertex displacement, and the widget itself under
// Xvfb (VTK needs an X display, TOOLCHAIN.md item 6): a picture that is not blank, the selected
// box on screen after "look at selection", clicks on boxes, the slice plane, the legend and the
// depth ruler. The scene is an analytic shaft: a cylinder of radius 2 m from the collar down to
// 8 m, as a mesh and as a TSD volume.
//
// TBB (through core's volume headers) before any Qt header: Qt's `emit` macro would break
// tbb::detail::d1::event::emit().
#include "core/tsd/Mesh.h"
#include "core/tsd/TsdVolume.h"
#include "core/tsd/VertexDisplacement.h"
#include "ui/view3d/MeshLod.h"
// clang-format off
#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QScreen>
#include <QToolBar>
#include <QSignalSpy>
#include <QWheelEvent>
#include <QWindow>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <set>
#include <vector>

#include "core/change/DevelopedView.h"
#include "ui/settings/PseudoTranslator.h"
#include "ui/view3d/ShaftView.h"
#include "ui/view3d/ViewColours.h"
#include "ui/view3d/VtkWindow.h"
// clang-format on

namespace {

constexpr double kRadius = 2.0;
constexpr double kDepth = 8.0;

// A vertical cylinder of `radius` from z = 0 down to z = -depth, normals towards the axis (the
// free space of a shaft), `step` metres between vertices.
sw::TriangleMesh cylinder(double radius, double depth, double step) {
  sw::TriangleMesh mesh;
  const int n_theta = static_cast<int>(std::ceil(2 * std::numbers::pi * radius / step));
  const int n_z = static_cast<int>(std::ceil(depth / step)) + 1;
  for (int j = 0; j < n_z; ++j)
    for (int i = 0; i < n_theta; ++i) {
      const double t = 2 * std::numbers::pi * i / n_theta;
      const double z = -depth * j / (n_z - 1);
      mesh.vertices.emplace_back(static_cast<float>(radius * std::cos(t)),
                                 static_cast<float>(radius * std::sin(t)), static_cast<float>(z));
      mesh.normals.emplace_back(static_cast<float>(-std::cos(t)), static_cast<float>(-std::sin(t)),
                                0.0f);
    }
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * n_theta + (i % n_theta)); };
  for (int j = 0; j + 1 < n_z; ++j)
    for (int i = 0; i < n_theta; ++i) {
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

// The TSD volume of the same shaft wall (radius kRadius, z from 0 to -kDepth): signed distance
// positive inside the shaft (free space), written wherever it is within the truncation behind and
// the free-space band in front of the wall.
sw::TsdVolume cylinderVolume() {
  sw::VolumeConfig config;
  config.voxel_size_m = 0.04;
  config.truncation_m = 0.12;
  config.free_space_m = 0.4;
  sw::TsdVolume v(config);
  const double h = config.voxel_size_m;
  const int reach = static_cast<int>(std::ceil((kRadius + 0.5) / h / sw::kBlockSide)) + 1;
  const int layers = static_cast<int>(std::ceil(kDepth / h / sw::kBlockSide));
  for (int bz = -layers; bz < 0; ++bz)
    for (int by = -reach; by <= reach; ++by)
      for (int bx = -reach; bx <= reach; ++bx) {
        const sw::BlockIndex b{bx, by, bz};
        sw::VoxelBlock voxels{};
        bool any = false;
        for (int i = 0; i < sw::kBlockVoxels; ++i) {
          const sw::VoxelIndex vi = sw::voxelInBlock(b, i);
          const double sd = kRadius - std::hypot(h * vi.x, h * vi.y);
          if (sd < -config.truncation_m || sd > config.free_space_m) continue;
          const double tsd = std::clamp(sd / config.truncation_m, -1.0, 1.0);
          voxels[static_cast<std::size_t>(i)] = {
              static_cast<std::int16_t>(std::lround(tsd * double{sw::Voxel::kScale})), 8};
          any = true;
        }
        if (any) v.block(v.allocate(b)) = voxels;
      }
  return v;
}

// An oriented box on the wall at a bearing (degrees clockwise from north = +y) and depth.
sw::ui::ChangeBox wallBox(int id, sw::ChangeKind kind, double bearing_deg, double depth_m) {
  sw::ui::ChangeBox c;
  c.id = id;
  c.kind = kind;
  const double b = bearing_deg * std::numbers::pi / 180;
  const Eigen::Vector3d radial(std::sin(b), std::cos(b), 0);
  c.box.center = kRadius * radial + Eigen::Vector3d(0, 0, -depth_m);
  c.box.extent = Eigen::Vector3d(0.3, 0.9, 0.8);  // radial, tangential, vertical (metres)
  c.box.axes.row(0) = radial.transpose();
  c.box.axes.row(1) = Eigen::Vector3d::UnitZ().cross(radial).transpose();
  c.box.axes.row(2) = Eigen::Vector3d::UnitZ().transpose();
  return c;
}

// SHAFTWATCH_TEST_PNG_DIR=dir keeps the pictures the tests judge, to look at them.
void keep(const QImage& image, const char* name) {
  const QString dir = qEnvironmentVariable("SHAFTWATCH_TEST_PNG_DIR");
  if (!dir.isEmpty())
    image.save(dir + QLatin1Char('/') + QLatin1String(name) + QStringLiteral(".png"));
}

int countNear(const QImage& image, const QRect& region, const std::array<std::uint8_t, 3>& rgb,
              int tolerance) {
  int n = 0;
  const QRect r = region.intersected(image.rect());
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x) {
      const QRgb p = image.pixel(x, y);
      if (std::abs(qRed(p) - rgb[0]) <= tolerance && std::abs(qGreen(p) - rgb[1]) <= tolerance &&
          std::abs(qBlue(p) - rgb[2]) <= tolerance)
        ++n;
    }
  return n;
}

// The default locale for one test, restored after it.
class DefaultLocale {
 public:
  explicit DefaultLocale(const QLocale& locale) { QLocale::setDefault(locale); }
  ~DefaultLocale() { QLocale::setDefault(m_before); }
  DefaultLocale(const DefaultLocale&) = delete;
  DefaultLocale& operator=(const DefaultLocale&) = delete;

 private:
  QLocale m_before;
};

QAction* action(const QWidget& w, const char* name) {
  auto* a = w.findChild<QAction*>(QString::fromLatin1(name));
  if (a == nullptr) qFatal("no action %s", name);
  return a;
}

// The tool bar's label ("Surface:").
QString surfaceLabel(const QWidget& w) {
  const auto* bar = w.findChild<QToolBar*>();
  const auto* label = bar == nullptr ? nullptr : bar->findChild<QLabel*>();
  return label == nullptr ? QStringLiteral("(no label)") : label->text();
}

}  // namespace

class TestShaftView : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    m_volume = std::make_unique<sw::TsdVolume>(cylinderVolume());
    m_reference = std::make_shared<const sw::TriangleMesh>(cylinder(kRadius, kDepth, 0.05));
  }

  void displacementIsTheReferenceDistanceAtTheCurrentWall_data() {
    QTest::addColumn<double>("radius");
    QTest::addColumn<double>("expected");
    QTest::newRow("gain 4 cm, inside the band") << kRadius - 0.04 << 0.04;
    QTest::newRow("loss 5 cm, inside the band") << kRadius + 0.05 << -0.05;
    QTest::newRow("gain 30 cm, followed along the normal") << kRadius - 0.30 << 0.30;
  }
  void displacementIsTheReferenceDistanceAtTheCurrentWall() {
    QFETCH(double, radius);
    QFETCH(double, expected);
    // The current wall reaches 1 m above the collar, where the reference saw nothing.
    sw::TriangleMesh current = cylinder(radius, kDepth + 1.0, 0.1);
    for (auto& v : current.vertices)
      v.z() += 1.0f;
    const std::vector<float> d = sw::vertexDisplacement(*m_volume, current);
    QCOMPARE(d.size(), current.vertices.size());
    std::vector<float> inside;
    std::size_t unknown_above = 0, above = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
      const float z = current.vertices[i].z();
      if (z > 0.3f) {
        ++above;
        if (std::isnan(d[i])) ++unknown_above;
      } else if (z < -0.5f && double{z} > -kDepth + 0.5) {
        QVERIFY(!std::isnan(d[i]));
        inside.push_back(d[i]);
      }
    }
    QVERIFY(above > 100);
    QCOMPARE(unknown_above, above);
    std::sort(inside.begin(), inside.end());
    const double median = inside[inside.size() / 2];
    QVERIFY2(std::abs(median - expected) < 0.006,
             qPrintable(QStringLiteral("median %1 m, expected %2 m").arg(median).arg(expected)));
  }

  void lodDecimatesToTheBudgetAndKeepsTheWall() {
    const auto fine = std::make_shared<const sw::TriangleMesh>(
        cylinder(kRadius, kDepth, 0.02));  // ~500k triangles
    sw::ui::MeshLodConfig config;
    config.coarse_triangles = 20'000;
    config.band_height_m = 2.0;
    const auto disp = std::make_shared<const std::vector<float>>(fine->vertices.size(), 0.01f);
    const sw::ui::MeshLod lod = sw::ui::buildMeshLod(fine, disp, config);
    QCOMPARE(lod.fine_triangles, fine->triangles.size());
    QVERIFY2(lod.coarse_triangles > 10'000 && lod.coarse_triangles < 40'000,
             qPrintable(QString::number(lod.coarse_triangles)));
    // Bands of 2 m from the collar down: 0..-2, ..., -6..-8, and the whole mesh in them.
    QCOMPARE(lod.z_top, 2.0);  // the collar (z = 0) lies inside the first band below z_top
    std::size_t fine_sum = 0, coarse_sum = 0;
    for (std::size_t b = 0; b < lod.bandCount(); ++b) {
      fine_sum += lod.fineTriangleCount(b);
      coarse_sum += lod.coarse[b].triangleCount();
      for (std::size_t i = 0; i < lod.coarse[b].vertexCount(); ++i) {
        const float* p = &lod.coarse[b].points[3 * i];
        // Clustered vertices stay on the wall (within a fraction of the cluster size).
        QVERIFY(std::abs(std::hypot(double{p[0]}, double{p[1]}) - kRadius) < 0.5 * lod.cluster_m);
        QCOMPARE(lod.coarse[b].displacement_mm[i], 10.0f);
      }
      if (lod.fineTriangleCount(b) > 0) {
        QVERIFY(std::abs(lod.band_centre_xy[b].x()) < 0.05);
        QVERIFY(std::abs(lod.band_centre_xy[b].y()) < 0.05);
      }
    }
    QCOMPARE(fine_sum, lod.fine_triangles);
    QCOMPARE(coarse_sum, lod.coarse_triangles);

    // The fine bands, made on demand, are the mesh cut by centroid: every triangle once, in the
    // band of its centroid, its corners and the displacement as in the mesh.
    std::multiset<std::array<float, 9>> want, got;
    for (const auto& t : fine->triangles) {
      std::array<float, 9> k{};
      for (int c = 0; c < 3; ++c)
        for (int a = 0; a < 3; ++a)
          k[3 * c + a] = fine->vertices[t[c]][a];
      want.insert(k);
    }
    for (std::size_t b = 0; b < lod.bandCount(); ++b) {
      const sw::ui::MeshPart part = lod.fineBand(b);
      QCOMPARE(part.triangleCount(), lod.fineTriangleCount(b));
      QCOMPARE(part.displacement_mm.size(), part.vertexCount());
      for (const float d : part.displacement_mm)
        QCOMPARE(d, 10.0f);
      for (std::size_t t = 0; t < part.triangleCount(); ++t) {
        std::array<float, 9> k{};
        double z = 0;
        for (int c = 0; c < 3; ++c) {
          const auto v = static_cast<std::size_t>(part.triangles[3 * t + c]);
          for (int a = 0; a < 3; ++a)
            k[3 * c + a] = part.points[3 * v + a];
          z += double{part.points[3 * v + 2]} / 3.0;
        }
        got.insert(k);
        QVERIFY(z <= lod.bandTop(static_cast<int>(b)) + 1e-6);
        QVERIFY(z >= lod.bandBottom(static_cast<int>(b)) - 1e-6);
      }
    }
    QVERIFY(got == want);  // the scene offset is zero here
  }

  void showsTheShaft() {
    sw::ui::ShaftView view;
    showView(view);
    const QImage image = view.grabImage();
    QVERIFY(!image.isNull());
    keep(image, "fit_all");
    QCOMPARE(image.size(), view.sceneWindow()->size() * view.sceneWindow()->devicePixelRatio());
    std::set<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3)
      for (int x = 0; x < image.width(); x += 3)
        colours.insert(image.pixel(x, y));
    QVERIFY2(colours.size() > 100, qPrintable(QString::number(colours.size())));
    // The shaft fills the middle of the view after fit-all: no background there.
    const QPointF centre = *view.projectToScene(Eigen::Vector3d(0, 0, -kDepth / 2));
    const QRgb mid = image.pixel(centre.toPoint());
    QVERIFY(qRed(mid) + qGreen(mid) + qBlue(mid) > 3 * 90);
    QCOMPARE(qAlpha(mid), 255);
    // What the window shows on screen (after a swap) is the same picture.
    view.renderNow();
    const QImage screen = view.sceneWindow()
                              ->screen()
                              ->grabWindow(view.sceneWindow()->winId())
                              .toImage()
                              .convertToFormat(QImage::Format_RGB32);
    QCOMPARE(screen.size(), image.size());
    int differing = 0;
    for (int y = 0; y < image.height(); y += 2)
      for (int x = 0; x < image.width(); x += 2) {
        const QRgb a = image.pixel(x, y), b = screen.pixel(x, y);
        if (std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) +
                std::abs(qBlue(a) - qBlue(b)) >
            12)
          ++differing;
      }
    QVERIFY2(differing < image.width() * image.height() / 4 / 100,
             qPrintable(QString::number(differing)));
    // The depth ruler labels depths in metres, the collar among them.
    const QStringList labels = view.rulerLabels();
    QVERIFY(labels.size() >= 3);
    QVERIFY(labels.contains(QStringLiteral("0 m")));
    for (const QString& l : labels)
      QVERIFY(l.endsWith(QStringLiteral(" m")));
  }

  void framesTheShaftWhenTheMeshComesBeforeTheWindow() {
    sw::ui::ShaftView view;
    view.setReferenceMesh(m_reference);
    QTRY_VERIFY(!view.isPreparing());
    view.resize(1000, 500);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QTRY_VERIFY(view.sceneWindow()->isExposed());
    // Collar and bottom both in view, the shaft filling most of its height.
    const QSize size = view.sceneWindow()->size();
    const QPointF top = *view.projectToScene(Eigen::Vector3d(0, 0, 0));
    const QPointF bottom = *view.projectToScene(Eigen::Vector3d(0, 0, -kDepth));
    QVERIFY(top.y() > 0 && bottom.y() < size.height());
    QVERIFY2(bottom.y() - top.y() > 0.6 * size.height(),
             qPrintable(
                 QStringLiteral("%1 .. %2 of %3").arg(top.y()).arg(bottom.y()).arg(size.height())));
  }

  void selectedBoxIsVisibleAfterLookAtSelection() {
    sw::ui::ShaftView view;
    showView(view);
    view.setChanges(
        {wallBox(1, sw::ChangeKind::Gain, 90, 3), wallBox(2, sw::ChangeKind::Loss, 250, 6)});
    view.selectChange(1);
    view.lookAtSelection();
    const QImage image = view.grabImage();
    keep(image, "look_at_selection");
    const QPointF centre = *view.projectToScene(wallBox(1, sw::ChangeKind::Gain, 90, 3).box.center);
    QVERIFY(QRectF(QPointF(0, 0), QSizeF(view.sceneWindow()->size())).contains(centre));
    const QRect near(centre.toPoint() - QPoint(200, 200), QSize(400, 400));
    const int highlight = countNear(image, near, sw::ui::colours::kSelected, 40);
    QVERIFY2(highlight > 300, qPrintable(QString::number(highlight)));
    // Box 2 is behind the camera or far off; its kind colour is not what fills the view.
    const int loss = countNear(image, image.rect(), sw::kLossRgb, 12);
    QVERIFY2(loss < highlight, qPrintable(QString::number(loss)));
    // Nothing highlighted without a selection.
    view.selectChange(0);
    const int after = countNear(view.grabImage(), near, sw::ui::colours::kSelected, 40);
    QVERIFY2(after < highlight / 10, qPrintable(QString::number(after)));
  }

  void clickOnABoxEmitsItsId() {
    sw::ui::ShaftView view;
    showView(view);
    const auto box = wallBox(7, sw::ChangeKind::Loss, 200, 4);
    view.setChanges({wallBox(3, sw::ChangeKind::Gain, 20, 2), box});
    view.selectChange(7);
    view.lookAtSelection();
    QVERIFY(!view.grabImage().isNull());
    QSignalSpy spy(&view, &sw::ui::ShaftView::changeClicked);
    QWindow* window = view.sceneWindow();
    const QPoint at = view.projectToScene(box.box.center)->toPoint();
    QTest::mouseClick(window, Qt::LeftButton, Qt::NoModifier, at);
    QTRY_COMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(0).toInt(), 7);
    // Empty space: a corner of the view, away from both boxes.
    QTest::mouseClick(window, Qt::LeftButton, Qt::NoModifier, QPoint(4, 4));
    // A drag that starts on the box rotates the camera and selects nothing.
    QTest::mousePress(window, Qt::LeftButton, Qt::NoModifier, at);
    QTest::mouseMove(window, at + QPoint(15, 5));
    QTest::mouseMove(window, at + QPoint(40, 10));
    QTest::mouseRelease(window, Qt::LeftButton, Qt::NoModifier, at + QPoint(40, 10));
    QTest::qWait(50);
    QCOMPARE(spy.count(), 1);
  }

  void draggingDrawsTheCoarseLevelAndRestReturnsToFull() {
    sw::ui::ShaftView view;
    sw::ui::ShaftView::LodOptions options;
    options.coarse_triangles = 5'000;  // the test shaft has ~40k triangles
    options.still_triangles = 1'000'000;
    options.settle_ms = 100;
    view.setLodOptions(options);
    showView(view);
    const sw::ui::ShaftView::MeshStats stats = view.meshStats(false);
    QCOMPARE(stats.fine_triangles, m_reference->triangles.size());
    QVERIFY2(stats.coarse_triangles < 10'000, qPrintable(QString::number(stats.coarse_triangles)));
    // At rest after fit-all every band is close enough to show its full resolution.
    QCOMPARE(view.drawnTriangles(), stats.fine_triangles);
    QSignalSpy frames(&view, &sw::ui::ShaftView::frameRendered);
    QWindow* window = view.sceneWindow();
    const QPoint start(window->width() / 2, window->height() / 2);
    // A click does not move the camera: no switch to the coarse level.
    QTest::mousePress(window, Qt::LeftButton, Qt::NoModifier, start);
    QCOMPARE(view.drawnTriangles(), stats.fine_triangles);
    QTest::mouseRelease(window, Qt::LeftButton, Qt::NoModifier, start);
    QCOMPARE(view.drawnTriangles(), stats.fine_triangles);
    // A wheel step zooms: coarse, then full again once it settled.
    QWheelEvent wheel(QPointF(start), window->mapToGlobal(QPointF(start)), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(window, &wheel);
    QCOMPARE(view.drawnTriangles(), stats.coarse_triangles);
    QTRY_COMPARE(view.drawnTriangles(), stats.fine_triangles);
    QTest::mousePress(window, Qt::LeftButton, Qt::NoModifier, start);
    QTest::mouseMove(window, start + QPoint(30, 0));
    QTest::mouseMove(window, start + QPoint(60, 10));
    QCOMPARE(view.drawnTriangles(), stats.coarse_triangles);
    QTRY_VERIFY(frames.count() > 0);
    QVERIFY(frames.last().at(0).toDouble() > 0);
    QTest::mouseRelease(window, Qt::LeftButton, Qt::NoModifier, start + QPoint(60, 10));
    QTRY_COMPARE(view.drawnTriangles(), stats.fine_triangles);
    // 'r' frames the whole shaft again, as ParaView's reset: the middle of the shaft is back in
    // the middle of the view.
    QTest::keyClick(window, Qt::Key_R);
    const QPointF mid = *view.projectToScene(Eigen::Vector3d(0, 0, -kDepth / 2));
    QVERIFY(std::abs(mid.x() - window->width() / 2.0) < 0.1 * window->width());
    QVERIFY(std::abs(mid.y() - window->height() / 2.0) < 0.1 * window->height());
  }

  void slicePlaneMovesToTheDepth() {
    sw::ui::ShaftView view;
    showView(view);
    QVERIFY(!view.slicePlaneBounds());
    for (const double depth : {2.5, 6.25}) {
      view.setSliceDepth(depth);
      const auto b = view.slicePlaneBounds();
      QVERIFY(b.has_value());
      QCOMPARE((*b)[4], -depth);
      QCOMPARE((*b)[5], -depth);
      // Across the whole shaft.
      QVERIFY((*b)[0] < -kRadius && (*b)[1] > kRadius && (*b)[2] < -kRadius && (*b)[3] > kRadius);
    }
    view.clearSlice();
    QVERIFY(!view.slicePlaneBounds());
  }

  void displacementModeShowsTheLegend() {
    sw::ui::ShaftView view;
    showView(view);
    auto current = std::make_shared<const sw::TriangleMesh>(cylinder(kRadius - 0.03, kDepth, 0.05));
    std::vector<float> disp = sw::vertexDisplacement(*m_volume, *current);
    // A strong loss in one strip, so that both ends of the scale occur.
    for (std::size_t i = 0; i < disp.size(); ++i)
      if (current->vertices[i].x() < -1.5f) disp[i] = -0.08f;
    view.setCurrentMesh(current, disp);
    QTRY_VERIFY(!view.isPreparing());
    QVERIFY(!view.isDisplacementLegendVisible());  // still the reference
    view.setSurfaceMode(sw::ui::ShaftView::SurfaceMode::Displacement);
    // With the other overlays (box labels, slice label) present, as in the app.
    std::vector<sw::ui::ChangeBox> boxes = {wallBox(1, sw::ChangeKind::Gain, 90, 3),
                                            wallBox(2, sw::ChangeKind::Loss, 250, 6),
                                            wallBox(3, sw::ChangeKind::Loss, 30, 7)};
    boxes[0].status = sw::ReviewStatus::Confirmed;
    boxes[2].status = sw::ReviewStatus::Rejected;
    view.setChanges(boxes);
    view.selectChange(2);
    view.setSliceDepth(4);
    QVERIFY(view.isDisplacementLegendVisible());
    const QImage image = view.grabImage();
    keep(image, "displacement");
    // The legend at the right shows the blue (loss) end of the scale, which the gain-coloured wall
    // in the middle does not.
    const QRect legend(image.width() * 3 / 4, 0, image.width() / 4, image.height());
    const auto blue = sw::displacementColorRgb(-0.05f, 0.05);
    const int legend_blue = countNear(image, legend, blue, 10);
    QVERIFY2(legend_blue > 100, qPrintable(QString::number(legend_blue)));
    // The wall is drawn in the gain colour of +3 cm (shaded, so loosely).
    const QPointF mid = *view.projectToScene(Eigen::Vector3d(0, 0, -kDepth / 2));
    const QRgb wall = image.pixel(mid.toPoint());
    QVERIFY2(qRed(wall) > qBlue(wall) + 30, qPrintable(QColor(wall).name()));
    view.setSurfaceMode(sw::ui::ShaftView::SurfaceMode::Current);
    QVERIFY(!view.isDisplacementLegendVisible());
  }

  void aLanguageChangeRetranslatesTheToolBarAndTheScene() {
    sw::ui::ShaftView view;
    showView(view);
    view.setSliceDepth(2.5);
    view.renderNow();
    auto* mode = view.findChild<QComboBox*>(QStringLiteral("surfaceMode"));
    QVERIFY(mode != nullptr);
    QCOMPARE(mode->itemText(2), QStringLiteral("Displacement"));
    QCOMPARE(surfaceLabel(view), QStringLiteral("Surface:"));
    QCOMPARE(view.sliceLabelText(), QStringLiteral("Slice 2.50 m"));
    QCOMPARE(view.displacementLegendTitle(), QStringLiteral("Displacement (mm)"));
    QVERIFY(view.rulerLabels().contains(QStringLiteral("0 m")));

    sw::ui::PseudoTranslator pseudo(
        {QStringLiteral("sw::ui::ShaftView"), QStringLiteral("sw::ui::DepthRuler")});
    QVERIFY(QCoreApplication::installTranslator(&pseudo));
    QTRY_COMPARE(action(view, "fitAllAction")->text(), QStringLiteral("X-Fit all"));
    QCOMPARE(action(view, "fitAllAction")->toolTip(), QStringLiteral("X-Show the whole shaft (R)"));
    QCOMPARE(action(view, "lookDownAction")->text(), QStringLiteral("X-Look down the shaft"));
    QCOMPARE(action(view, "lookDownAction")->toolTip(),
             QStringLiteral("X-View from above the collar along the shaft axis"));
    QCOMPARE(action(view, "lookAtSelectionAction")->text(), QStringLiteral("X-Look at selection"));
    QCOMPARE(action(view, "lookAtSelectionAction")->toolTip(),
             QStringLiteral("X-Frame the selected change from inside the shaft"));
    QCOMPARE(surfaceLabel(view), QStringLiteral("X-Surface:"));
    QCOMPARE(mode->itemText(0), QStringLiteral("X-Reference"));
    QCOMPARE(mode->itemText(1), QStringLiteral("X-Current"));
    QCOMPARE(mode->itemText(2), QStringLiteral("X-Displacement"));
    QCOMPARE(mode->toolTip(), QStringLiteral("X-Which surface the 3D view shows"));
    QCOMPARE(mode->currentIndex(), 0);  // still the reference
    QCOMPARE(view.displacementLegendTitle(), QStringLiteral("X-Displacement (mm)"));
    QCOMPARE(view.sliceLabelText(), QStringLiteral("X-Slice 2.50 m"));
    view.renderNow();  // the ruler lays its labels out before a frame
    const QStringList labels = view.rulerLabels();
    QVERIFY(labels.contains(QStringLiteral("X-0 m")));
    for (const QString& l : labels)
      QVERIFY2(l.startsWith(QStringLiteral("X-")), qPrintable(l));

    QVERIFY(QCoreApplication::removeTranslator(&pseudo));
    QTRY_COMPARE(action(view, "fitAllAction")->text(), QStringLiteral("Fit all"));
    view.renderNow();
    QVERIFY(view.rulerLabels().contains(QStringLiteral("0 m")));
    QCOMPARE(view.sliceLabelText(), QStringLiteral("Slice 2.50 m"));
  }

  void numbersFollowTheLocale() {
    const DefaultLocale german(QLocale(QLocale::German));
    sw::ui::ShaftView view;
    showView(view);
    view.setSliceDepth(2.5);
    QCOMPARE(view.sliceLabelText(), QStringLiteral("Slice 2,50 m"));
    // Close to the wall the ruler steps in tenths of a metre: decimal commas there.
    view.setChanges({wallBox(1, sw::ChangeKind::Gain, 90, 3)});
    view.selectChange(1);
    view.lookAtSelection();
    view.renderNow();
    const QStringList labels = view.rulerLabels();
    QVERIFY(!labels.isEmpty());
    bool any_fraction = false;
    for (const QString& l : labels) {
      QVERIFY2(!l.contains(QLatin1Char('.')), qPrintable(l));
      any_fraction |= l.contains(QLatin1Char(','));
    }
    QVERIFY2(any_fraction, qPrintable(labels.join(u' ')));
  }

 private:
  void showView(sw::ui::ShaftView& view) {
    view.resize(900, 700);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setReferenceMesh(m_reference);
    QTRY_VERIFY(!view.isPreparing());
    QTRY_VERIFY(view.sceneWindow()->isExposed());
  }

  std::unique_ptr<sw::TsdVolume> m_volume;
  std::shared_ptr<const sw::TriangleMesh> m_reference;
};

// The 3D window asks for VTK's OpenGL format itself (vtkSurfaceFormat), so the default format
// the app sets before its QApplication is not needed here.
QTEST_MAIN(TestShaftView)
#include "test_shaft_view.moc"
