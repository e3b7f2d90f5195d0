#include "core/report/ReportPatches.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/change/ShaftAxis.h"
#include "core/tsd/VolumeFile.h"

namespace sw {

namespace {

// Wall shown beyond the footprint on each side (metres).
constexpr double kMargin_m = 0.4;

// Bearing `b` (degrees) unwrapped to within 180 degrees of `around`.
double unwrapNear(double b, double around) {
  while (b - around > 180)
    b -= 360;
  while (around - b > 180)
    b += 360;
  return b;
}

void footprint(const DetectedChange& c, const ShaftAxis& axis, ChangePatch& p) {
  const double centre = axis.bearingDeg(c.box.center);
  double b_min = centre, b_max = centre;
  double z_min = c.box.center.z(), z_max = z_min;
  for (int corner = 0; corner < 8; ++corner) {
    Eigen::Vector3d q = c.box.center;
    for (int k = 0; k < 3; ++k)
      q += ((corner >> k) & 1 ? 0.5 : -0.5) * c.box.extent[k] * c.box.axes.row(k).transpose();
    const double b = unwrapNear(axis.bearingDeg(q), centre);
    b_min = std::min(b_min, b);
    b_max = std::max(b_max, b);
    z_min = std::min(z_min, q.z());
    z_max = std::max(z_max, q.z());
  }
  const double shift = b_min < 0 ? 360 : (b_min >= 360 ? -360 : 0);
  p.bearing_min_deg = b_min + shift;
  p.bearing_max_deg = b_max + shift;
  p.z_min = z_min;
  p.z_max = z_max;

  // The window: footprint plus margin, at least kMinViewSide_m, square in metres of wall.
  const double deg_per_m = 180.0 / (std::numbers::pi * std::max(p.radius_m, 0.1));
  const double arc_m = (p.bearing_max_deg - p.bearing_min_deg) / deg_per_m + 2 * kMargin_m;
  const double height_m = (z_max - z_min) + 2 * kMargin_m;
  const double side_m = std::max({arc_m, height_m, kMinViewSide_m});
  const double b_mid = 0.5 * (p.bearing_min_deg + p.bearing_max_deg);
  const double half_deg = std::min(180.0, 0.5 * side_m * deg_per_m);
  p.view_bearing_min_deg = b_mid - half_deg;
  p.view_bearing_max_deg = b_mid + half_deg;
  const double z_mid = 0.5 * (z_min + z_max);
  p.view_z_min = z_mid - 0.5 * side_m;
  p.view_z_max = z_mid + 0.5 * side_m;
}

}  // namespace

PatchWindow patchWindow(const ChangePatch& p) {
  const DisplacementGrid& g = p.grid;
  PatchWindow w;
  if (g.empty()) return w;
  w.col0 = static_cast<int>(std::floor(p.view_bearing_min_deg / g.col_deg));
  w.cols = std::min(
      g.width,
      std::max(1, static_cast<int>(std::ceil(p.view_bearing_max_deg / g.col_deg)) - w.col0));
  w.row0 =
      std::clamp(static_cast<int>(std::floor((g.z_top - p.view_z_max) / g.row_m)), 0, g.height - 1);
  const int row1 = std::clamp(static_cast<int>(std::ceil((g.z_top - p.view_z_min) / g.row_m)),
                              w.row0 + 1, g.height);
  w.rows = row1 - w.row0;
  return w;
}

float windowDisplacement(const ChangePatch& p, const PatchWindow& w, int c, int r) {
  const DisplacementGrid& g = p.grid;
  const int col = (((w.col0 + c) % g.width) + g.width) % g.width;
  const std::size_t i = g.index(col, w.row0 + r);
  return g.coverage[i] == WallCoverage::Compared ? g.displacement_m[i]
                                                 : std::numeric_limits<float>::quiet_NaN();
}

std::vector<double> windowHeights(const ChangePatch& p, const PatchWindow& w) {
  const std::size_t n = static_cast<std::size_t>(w.cols) * static_cast<std::size_t>(w.rows);
  std::vector<double> h(n, std::numeric_limits<double>::quiet_NaN());
  std::size_t missing = 0;
  for (int r = 0; r < w.rows; ++r)
    for (int c = 0; c < w.cols; ++c) {
      const float v = windowDisplacement(p, w, c, r);
      if (std::isfinite(v))
        h[static_cast<std::size_t>(r * w.cols + c)] = v;
      else
        ++missing;
    }
  if (missing == n) return std::vector<double>(n, 0.0);
  // Each pass fills the gaps' cells that touch a known one (8-neighbourhood) with the mean of
  // those, from the previous pass only, so that the fill does not run along the scan direction.
  std::vector<double> next = h;
  while (missing > 0) {
    for (int r = 0; r < w.rows; ++r)
      for (int c = 0; c < w.cols; ++c) {
        const std::size_t i = static_cast<std::size_t>(r * w.cols + c);
        if (std::isfinite(h[i])) continue;
        double sum = 0;
        int known = 0;
        for (int dr = -1; dr <= 1; ++dr)
          for (int dc = -1; dc <= 1; ++dc) {
            const int rr = r + dr, cc = c + dc;
            if (rr < 0 || rr >= w.rows || cc < 0 || cc >= w.cols) continue;
            const double v = h[static_cast<std::size_t>(rr * w.cols + cc)];
            if (std::isfinite(v)) sum += v, ++known;
          }
        if (known > 0) {
          next[i] = sum / known;
          --missing;
        }
      }
    h = next;
  }
  return h;
}

std::vector<ChangePatch> sampleChangePatches(const ReportData& data, const std::vector<int>& ids,
                                             Progress& progress) {
  std::vector<ChangePatch> out;
  if (ids.empty() || data.reference_volume.empty() || data.current_volume.empty()) return out;
  progress.update("report: loading the volumes", 0);
  const TsdVolume reference = loadVolume(data.reference_volume, progress).volume;
  const TsdVolume current = loadVolume(data.current_volume, progress).volume;
  const ShaftAxis axis = estimateShaftAxis(reference, {}, progress);
  const SurfacePointStretches current_wall(current);  // once for every change's window
  for (std::size_t i = 0; i < ids.size(); ++i) {
    progress.checkCancel();
    progress.update("report: sampling the wall around the changes",
                    static_cast<double>(i) / static_cast<double>(ids.size()));
    const auto it = std::find_if(data.findings.begin(), data.findings.end(),
                                 [&](const ReportFinding& f) { return f.change.id == ids[i]; });
    if (it == data.findings.end()) continue;
    ChangePatch p;
    p.change_id = ids[i];
    p.radius_m = axis.typicalRadius();
    footprint(it->change, axis, p);
    // Rows over the window and as much again above and below it, so that a picture taller than
    // the window can show more of the wall around the change.
    const double extra_m = 0.5 * (p.view_z_max - p.view_z_min);
    DevelopedViewConfig config = developedViewConfigFor(data.changes.set.limit);
    config.z_min = p.view_z_min - extra_m;
    config.z_max = p.view_z_max + extra_m;
    try {
      p.grid = sampleDisplacement(reference, current_wall, axis, config);
    } catch (const std::invalid_argument&) {
      continue;  // a change at the very end of a volume: no wall to show there
    }
    p.radius_m = p.grid.radius_m;
    out.push_back(std::move(p));
  }
  progress.update("report: sampling the wall around the changes", 1);
  return out;
}

}  // namespace sw
