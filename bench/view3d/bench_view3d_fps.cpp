// Frame rate of the 3D view (ui/view3d/ShaftView) on a real surface. Needs a display (run under
// `xvfb-run -a -s "-screen 0 1600x1000x24"`), so it is a plain program rather than a Google
// Benchmark.
//
//   bench_view3d_fps REFERENCE.swvol [--current CURRENT.swvol] [--changes changes.json]
//                    [--select ID] [--steps N] [--width W --height H] [--no-full]
//                    [--png-dir DIR] [--coarse N,N,...]
//
// Loads the reference volume, extracts its surface with sw::extractMesh, shows a ShaftView of
// W x H (1280 x 800), turns the camera through 360 degrees in N steps (72) and renders each step
// to completion. It does so with the levels of detail while the camera moves ("interactive":
// the coarse level), at rest ("still": full resolution where the coarse level would show, within
// the still budget), with every triangle ("full", skipped by --no-full), and for an empty view
// (the fixed cost of a frame); --coarse adds interactive runs with other coarse budgets. Prints
// median and 95th percentile frame times and frame rates as JSON on stdout, with the time to
// prepare the levels of detail. With
// --png-dir it also saves pictures of the view in each surface mode, with the changes and a
// selection, for looking at.
//
// TBB (through core's volume headers) before any Qt header: Qt's `emit` macro would break
// tbb::detail::d1::event::emit().
#include "core/change/ChangesFile.h"
#include "core/tsd/Mesh.h"
#include "core/tsd/VolumeFile.h"
#include "core/tsd/VertexDisplacement.h"
// clang-format off
#include <sys/resource.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QPainter>
#include <QPixmap>
#include <QStringList>
#include <QTest>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "ui/view3d/ShaftView.h"
#include "ui/view3d/VtkWindow.h"
// clang-format on

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Run {
  std::string name;
  std::size_t triangles = 0;
  double median_ms = 0, p95_ms = 0;
  double cpu_median_ms = 0;  // CPU time of this process (all threads, llvmpipe's included)
};

// CPU time of the whole process (user + system, all threads), milliseconds. On a loaded machine
// the wall clock of a frame waits for other processes; the CPU time says what the frame costs.
double processCpuMs() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1e3 * (static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec)) +
         1e-3 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Renders `steps` frames, each after turning the camera by 360 / steps degrees; the frame time
// is the wall clock of a complete render and buffer swap.
Run rotate(sw::ui::ShaftView& view, const std::string& name, int steps) {
  std::vector<double> ms, cpu;
  view.renderNow();  // uploads what this configuration draws first
  for (int i = 0; i < steps; ++i) {
    view.orbit(360.0 / steps);
    QElapsedTimer t;
    t.start();
    const double c0 = processCpuMs();
    view.renderNow();
    cpu.push_back(processCpuMs() - c0);
    ms.push_back(static_cast<double>(t.nsecsElapsed()) * 1e-6);
    QCoreApplication::processEvents();
  }
  std::sort(ms.begin(), ms.end());
  std::sort(cpu.begin(), cpu.end());
  Run r;
  r.name = name;
  r.triangles = view.drawnTriangles();
  r.median_ms = ms[ms.size() / 2];
  r.p95_ms = ms[std::min(ms.size() - 1, static_cast<std::size_t>(0.95 * ms.size()))];
  r.cpu_median_ms = cpu[cpu.size() / 2];
  return r;
}

void waitReady(sw::ui::ShaftView& view) {
  while (view.isPreparing())
    QTest::qWait(20);
  QTest::qWait(50);
}

void save(sw::ui::ShaftView& view, const QString& dir, const char* name) {
  if (dir.isEmpty()) return;
  const QString path = dir + QLatin1Char('/') + QLatin1String(name) + QStringLiteral(".png");
  // The whole widget (tool bar included) as a person sees it: the tool bar from QWidget::grab,
  // the 3D area from the view's own read-back.
  QPixmap pixmap = view.grab();
  QPainter painter(&pixmap);
  painter.drawImage(view.sceneRect().topLeft(), view.grabImage());
  painter.end();
  if (!pixmap.save(path)) std::fprintf(stderr, "cannot write %s\n", qPrintable(path));
}

int usage() {
  std::fprintf(stderr,
               "usage: bench_view3d_fps REFERENCE.swvol [--current CURRENT.swvol] "
               "[--changes changes.json] [--select ID] [--steps N] [--width W --height H] "
               "[--no-full] [--png-dir DIR] [--coarse N,N,...]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  sw::ui::setDefaultVtkSurfaceFormat();
  QApplication app(argc, argv);
  QStringList args = QApplication::arguments();
  args.removeFirst();
  QString reference_path, current_path, changes_path, png_dir;
  int steps = 72, width = 1280, height = 800;
  bool full = true;
  int select_id = 0;  // the change to select; 0: the one with the highest score
  std::vector<std::size_t> coarse_budgets;  // extra interactive runs with these coarse budgets
  for (int i = 0; i < args.size(); ++i) {
    const QString a = args[i];
    auto value = [&]() -> QString { return i + 1 < args.size() ? args[++i] : QString(); };
    if (a == QStringLiteral("--current"))
      current_path = value();
    else if (a == QStringLiteral("--changes"))
      changes_path = value();
    else if (a == QStringLiteral("--steps"))
      steps = std::max(4, value().toInt());
    else if (a == QStringLiteral("--width"))
      width = value().toInt();
    else if (a == QStringLiteral("--height"))
      height = value().toInt();
    else if (a == QStringLiteral("--png-dir"))
      png_dir = value();
    else if (a == QStringLiteral("--select"))
      select_id = value().toInt();
    else if (a == QStringLiteral("--no-full"))
      full = false;
    else if (a == QStringLiteral("--coarse"))
      for (const QString& n : value().split(QLatin1Char(',')))
        coarse_budgets.push_back(n.toULongLong());
    else if (a.startsWith(QLatin1Char('-')) || !reference_path.isEmpty())
      return usage();
    else
      reference_path = a;
  }
  if (reference_path.isEmpty() || width < 200 || height < 200) return usage();
  if (!png_dir.isEmpty()) QDir().mkpath(png_dir);

  try {
    auto t0 = std::chrono::steady_clock::now();
    const sw::LoadedVolume ref = sw::loadVolume(reference_path.toStdString());
    const double load_s = secondsSince(t0);
    t0 = std::chrono::steady_clock::now();
    auto mesh = std::make_shared<const sw::TriangleMesh>(sw::extractMesh(ref.volume));
    const double extract_s = secondsSince(t0);

    sw::ui::ShaftView view;
    view.resize(width, height);
    view.show();
    if (!QTest::qWaitForWindowExposed(&view)) throw std::runtime_error("the view was not shown");
    t0 = std::chrono::steady_clock::now();
    view.setReferenceMesh(mesh);
    waitReady(view);
    const double lod_wall_s = secondsSince(t0);
    const sw::ui::ShaftView::MeshStats stats = view.meshStats(false);

    double displacement_s = 0;
    if (!current_path.isEmpty()) {
      const sw::LoadedVolume cur = sw::loadVolume(current_path.toStdString());
      auto cur_mesh = std::make_shared<const sw::TriangleMesh>(sw::extractMesh(cur.volume));
      t0 = std::chrono::steady_clock::now();
      std::vector<float> disp = sw::vertexDisplacement(ref.volume, *cur_mesh);
      displacement_s = secondsSince(t0);
      view.setCurrentMesh(cur_mesh, std::move(disp));
      waitReady(view);
    }
    int selected = 0;
    if (!changes_path.isEmpty()) {
      const sw::LoadedChanges loaded = sw::loadChanges(changes_path.toStdString());
      std::vector<sw::ui::ChangeBox> boxes;
      double best_score = -1;
      for (const sw::DetectedChange& c : loaded.set.changes) {
        boxes.push_back({c.id, c.kind, sw::ReviewStatus::Pending, c.box});
        if (c.score > best_score) {
          best_score = c.score;
          selected = c.id;
        }
      }
      // A few decisions, so that the pictures show every status.
      if (boxes.size() > 2) {
        boxes[0].status = sw::ReviewStatus::Confirmed;
        boxes[boxes.size() - 1].status = sw::ReviewStatus::Rejected;
      }
      if (select_id != 0) selected = select_id;
      view.setChanges(boxes);
      view.selectChange(selected);
    }

    if (!png_dir.isEmpty()) {
      using Mode = sw::ui::ShaftView::SurfaceMode;
      const double slice = -0.5 * (sw::bounds(*mesh).min.z() + sw::bounds(*mesh).max.z());
      view.setSliceDepth(slice);
      view.fitAll();
      QTest::qWait(400);
      save(view, png_dir, "reference_fit_all");
      view.lookDownShaft();
      QTest::qWait(400);
      save(view, png_dir, "reference_look_down");
      if (!current_path.isEmpty()) {
        view.setSurfaceMode(Mode::Current);
        view.fitAll();
        QTest::qWait(400);
        save(view, png_dir, "current_fit_all");
        view.setSurfaceMode(Mode::Displacement);
        QTest::qWait(400);
        save(view, png_dir, "displacement_fit_all");
      }
      if (selected != 0) {
        view.lookAtSelection();
        QTest::qWait(400);
        save(view, png_dir, "selection_displacement");
        view.setSurfaceMode(Mode::Reference);
        QTest::qWait(400);
        save(view, png_dir, "selection_reference");
        if (!current_path.isEmpty()) {
          view.setSurfaceMode(Mode::Current);
          QTest::qWait(400);
          save(view, png_dir, "selection_current");
        }
      }
      view.setSurfaceMode(Mode::Reference);
      view.clearSlice();
    }

    view.fitAll();
    waitReady(view);
    std::vector<Run> runs;
    {
      // The fixed cost of a frame: the same window without a surface.
      sw::ui::ShaftView empty;
      empty.resize(width, height);
      empty.show();
      if (QTest::qWaitForWindowExposed(&empty)) runs.push_back(rotate(empty, "empty", steps));
    }
    for (const std::size_t budget : coarse_budgets) {
      sw::ui::ShaftView::LodOptions o = view.lodOptions();
      o.coarse_triangles = budget;
      view.setLodOptions(o);
      waitReady(view);
      view.fitAll();
      view.setInteracting(true);
      runs.push_back(rotate(view, "interactive_" + std::to_string(budget), steps));
    }
    if (!coarse_budgets.empty()) {
      view.setLodOptions({});
      waitReady(view);
      view.fitAll();
    }
    view.setInteracting(true);
    runs.push_back(rotate(view, "interactive", steps));
    view.setRulerVisible(false);
    runs.push_back(rotate(view, "interactive_without_ruler", steps));
    view.setRulerVisible(true);
    view.setInteracting(false);
    runs.push_back(rotate(view, "still", steps));
    if (full) {
      sw::ui::ShaftView::LodOptions no_lod = view.lodOptions();
      no_lod.enabled = false;
      view.setLodOptions(no_lod);
      waitReady(view);
      view.fitAll();
      runs.push_back(rotate(view, "full", steps));
    }

    const QSize scene = view.sceneRect().size();
    std::printf("{\n  \"volume\": \"%s\",\n", qPrintable(reference_path));
    std::printf("  \"view\": [%d, %d], \"scene\": [%d, %d], \"steps\": %d,\n", width, height,
                scene.width(), scene.height(), steps);
    std::printf("  \"load_s\": %.3f, \"extract_mesh_s\": %.3f,\n", load_s, extract_s);
    std::printf(
        "  \"mesh\": {\"triangles\": %zu, \"vertices\": %zu},\n"
        "  \"lod\": {\"build_s\": %.3f, \"until_shown_s\": %.3f, \"coarse_triangles\": %zu, "
        "\"cluster_m\": %.3f},\n",
        mesh->triangles.size(), mesh->vertices.size(), stats.seconds, lod_wall_s,
        stats.coarse_triangles, stats.cluster_m);
    if (!current_path.isEmpty()) std::printf("  \"displacement_s\": %.3f,\n", displacement_s);
    std::printf("  \"runs\": [\n");
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const Run& r = runs[i];
      std::printf(
          "    {\"name\": \"%s\", \"triangles\": %zu, \"median_ms\": %.1f, \"p95_ms\": %.1f, "
          "\"fps_median\": %.1f, \"fps_p95\": %.1f, \"cpu_median_ms\": %.1f}%s\n",
          r.name.c_str(), r.triangles, r.median_ms, r.p95_ms, 1000.0 / r.median_ms,
          1000.0 / r.p95_ms, r.cpu_median_ms, i + 1 < runs.size() ? "," : "");
    }
    std::printf("  ]\n}\n");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_view3d_fps: %s\n", e.what());
    return 1;
  }
}
