// Sampling of the developed view (DevelopedView.h); the drawing is in DevelopedViewRender.cpp.
#include "core/change/DevelopedView.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/tsd/Mesh.h"
#include "core/tsd/Slice.h"

namespace sw {
namespace {

constexpr std::uint32_t kNoCell = std::numeric_limits<std::uint32_t>::max();
// Beyond this |tsd| the value says "at least the truncation away" rather than how far: the
// reference's wall is then searched for along the normal.
constexpr float kSaturatedTsd = 0.9f;
// A cell without points of its own takes its neighbours' mean when at least this many of its 8
// neighbours were compared: a sampling hole, not a coverage gap.
constexpr int kFillNeighbours = 5;
// Reference voxels within a third of the truncation of its wall mark a cell as seen by it.
constexpr int kNearSurfaceQ = static_cast<int>(Voxel::kScale / 3);

// The displacement of a current wall point: the reference's signed distance there (metres,
// positive in front of the reference wall: gain). `q_ref` in the reference's volume frame, `n`
// the current wall's unit normal into free space. Where the reference's tsd is saturated or
// unknown, its wall is looked for along the normal: its zero crossing from rock to free space
// (rising tsd along +n) nearest to q at q + s n gives -s. Saturated without a crossing within
// max_follow gives +-max_follow; nothing observed gives nullopt.
std::optional<float> referenceDisplacement(const TsdVolume& reference, const Eigen::Vector3f& q_ref,
                                           const Eigen::Vector3f& n, float max_follow) {
  const std::optional<float> t0 = reference.interpolate(q_ref);
  const float trunc = reference.truncation();
  if (t0 && std::abs(*t0) < kSaturatedTsd) return *t0 * trunc;
  // In the reference's free space its wall is behind (-n), in its rock in front (+n).
  const bool search_up = !t0 || *t0 < 0;
  const bool search_down = !t0 || *t0 > 0;
  const float h = 0.5f * reference.voxelSize();
  const int steps = static_cast<int>(std::ceil(max_follow / h));
  std::optional<float> prev_up = t0, prev_down = t0;
  for (int k = 1; k <= steps; ++k) {
    const float s = static_cast<float>(k) * h;
    if (search_up) {
      const std::optional<float> v = reference.interpolate(q_ref + s * n);
      if (prev_up && v && *prev_up <= 0 && *v > 0)
        return -(s - h + h * (-*prev_up) / (*v - *prev_up));
      prev_up = v;
    }
    if (search_down) {
      const std::optional<float> v = reference.interpolate(q_ref - s * n);
      if (prev_down && v && *v <= 0 && *prev_down > 0) return -(-s + h * (-*v) / (*prev_down - *v));
      prev_down = v;
    }
  }
  if (t0) return *t0 > 0 ? max_follow : -max_follow;
  return std::nullopt;
}

DisplacementGrid gridGeometry(const TsdVolume& reference, const TsdVolume& current,
                              const ShaftAxis& axis, const DevelopedViewConfig& config) {
  const double voxel = reference.config().voxel_size_m;
  double z_lo = 0, z_hi = 0;
  if (config.z_min && config.z_max) {
    z_lo = *config.z_min;
    z_hi = *config.z_max;
  } else {
    const auto a = layerZRange(reference), b = layerZRange(current);
    z_lo = std::min(a->z_min, b->z_min) - 0.5 * voxel;
    z_hi = std::max(a->z_max, b->z_max) + 0.5 * voxel;
    if (config.z_min) z_lo = *config.z_min;
    if (config.z_max) z_hi = *config.z_max;
  }
  if (!(z_hi > z_lo))
    throw std::invalid_argument("developed view: z range [" + std::to_string(z_lo) + ", " +
                                std::to_string(z_hi) + "] m is empty");
  DisplacementGrid g;
  g.z_top = z_hi;
  g.row_m = config.depth_step_m > 0 ? config.depth_step_m : voxel;
  const double rows = std::ceil((z_hi - z_lo) / g.row_m - 1e-9);
  if (rows > config.max_height_px) {
    g.height = config.max_height_px;
    g.row_m = (z_hi - z_lo) / g.height;
  } else {
    g.height = std::max(1, static_cast<int>(rows));
  }
  g.radius_m = axis.typicalRadius();
  const double arc = config.arc_step_m > 0 ? config.arc_step_m : voxel;
  const double cols = std::round(2 * std::numbers::pi * g.radius_m / arc);
  g.width = static_cast<int>(std::clamp(cols, 36.0, static_cast<double>(config.max_width_px)));
  g.col_deg = 360.0 / g.width;
  const std::size_t n = static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height);
  g.displacement_m.assign(n, std::numeric_limits<float>::quiet_NaN());
  g.coverage.assign(n, WallCoverage::None);
  return g;
}

// The cell of a point, and its distance from the axis when asked.
std::uint32_t cellOf(const DisplacementGrid& g, const ShaftAxis& axis, const Eigen::Vector3d& p,
                     float* radius = nullptr) {
  const double row = std::floor((g.z_top - p.z()) / g.row_m);
  if (!(row >= 0 && row < g.height)) return kNoCell;
  const ShaftAxis::Polar polar = axis.polar(p);
  if (radius != nullptr) *radius = static_cast<float>(polar.radius_m);
  const int col = std::min(g.width - 1, static_cast<int>(polar.bearing_deg / g.col_deg));
  return static_cast<std::uint32_t>(g.index(col, static_cast<int>(row)));
}

// Cells without points of their own (None, or ReferenceOnly where the current's sampling left a
// hole) surrounded by compared cells take the mean of those.
void fillHoles(DisplacementGrid& g) {
  const std::vector<float> d = g.displacement_m;
  const std::vector<WallCoverage> c = g.coverage;
  for (int row = 0; row < g.height; ++row)
    for (int col = 0; col < g.width; ++col) {
      const std::size_t i = g.index(col, row);
      if (c[i] == WallCoverage::Compared || c[i] == WallCoverage::CurrentOnly) continue;
      int compared = 0;
      double sum = 0;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int r = row + dr;
          if ((dr == 0 && dc == 0) || r < 0 || r >= g.height) continue;
          const int cc = (col + dc + g.width) % g.width;  // bearing wraps at north
          const std::size_t j = g.index(cc, r);
          if (c[j] != WallCoverage::Compared) continue;
          ++compared;
          sum += static_cast<double>(d[j]);
        }
      if (compared < kFillNeighbours) continue;
      g.displacement_m[i] = static_cast<float>(sum / compared);
      g.coverage[i] = WallCoverage::Compared;
      ++g.filled;
    }
}

}  // namespace

DevelopedViewConfig developedViewConfigFor(const DetectionLimit& limit) {
  DevelopedViewConfig config;
  if (limit.min_weight_used > 0)
    config.min_weight = std::min(config.min_weight, limit.min_weight_used);
  return config;
}

void DevelopedViewConfig::validate() const {
  auto bad = [](const std::string& what) {
    throw std::invalid_argument("developed view: " + what);
  };
  if ((z_min && !std::isfinite(*z_min)) || (z_max && !std::isfinite(*z_max)))
    bad("z range must be finite");
  if (z_min && z_max && !(*z_max > *z_min))
    bad("z_max (" + std::to_string(*z_max) + ") must be above z_min (" + std::to_string(*z_min) +
        ")");
  if (!(depth_step_m >= 0) || !(arc_step_m >= 0) || !std::isfinite(depth_step_m) ||
      !std::isfinite(arc_step_m))
    bad("depth_step_m and arc_step_m must be >= 0 (0: the voxel size)");
  if (max_height_px < 16 || max_height_px > 16384)
    bad("max_height_px must be 16 .. 16384, got " + std::to_string(max_height_px));
  if (max_width_px < 36 || max_width_px > 16384)
    bad("max_width_px must be 36 .. 16384, got " + std::to_string(max_width_px));
  if (!(colour_range_m > 0) || !std::isfinite(colour_range_m))
    bad("colour_range_m must be positive, got " + std::to_string(colour_range_m));
  if (!(max_follow_m >= 0) || !std::isfinite(max_follow_m))
    bad("max_follow_m must be >= 0, got " + std::to_string(max_follow_m));
  if (min_weight < 1 || min_weight > 65535)
    bad("min_weight must be 1 .. 65535, got " + std::to_string(min_weight));
  if (min_size_px < 1 || min_size_px > 16384)
    bad("min_size_px must be 1 .. 16384, got " + std::to_string(min_size_px));
  if (stretch_blocks == 0) bad("stretch_blocks must be >= 1");
}

std::optional<std::array<int, 2>> DisplacementGrid::cellAt(double bearing_deg,
                                                           double z_world) const {
  if (empty() || !std::isfinite(bearing_deg)) return std::nullopt;
  const double row = std::floor((z_top - z_world) / row_m);
  if (!(row >= 0 && row < height)) return std::nullopt;
  double b = std::fmod(bearing_deg, 360.0);
  if (b < 0) b += 360.0;
  const int col = std::min(width - 1, static_cast<int>(b / col_deg));
  return std::array<int, 2>{col, static_cast<int>(row)};
}

double DisplacementGrid::comparedFraction() const {
  if (coverage.empty()) return 0;
  const auto n = std::count(coverage.begin(), coverage.end(), WallCoverage::Compared);
  return static_cast<double>(n) / static_cast<double>(coverage.size());
}

DisplacementGrid sampleDisplacement(const TsdVolume& reference, const TsdVolume& current,
                                    const ShaftAxis& axis, const DevelopedViewConfig& config,
                                    Progress& progress) {
  return sampleDisplacement(reference, SurfacePointStretches(current), axis, config, progress);
}

DisplacementGrid sampleDisplacement(const TsdVolume& reference,
                                    const SurfacePointStretches& current_wall,
                                    const ShaftAxis& axis, const DevelopedViewConfig& config,
                                    Progress& progress) {
  const TsdVolume& current = current_wall.volume();
  config.validate();
  if (reference.blockCount() == 0)
    throw std::invalid_argument("developed view: the reference volume is empty");
  if (current.blockCount() == 0)
    throw std::invalid_argument("developed view: the current volume is empty");
  if (reference.config().voxel_size_m != current.config().voxel_size_m)
    throw std::invalid_argument("developed view: voxel sizes differ (reference " +
                                std::to_string(reference.config().voxel_size_m) + " m, current " +
                                std::to_string(current.config().voxel_size_m) + " m)");
  if (axis.empty()) throw std::invalid_argument("developed view: the shaft axis is empty");
  DisplacementGrid g = gridGeometry(reference, current, axis, config);
  const std::size_t cells = g.displacement_m.size();

  // The current's wall points, a stretch of whole rows at a time (a long shaft has tens of
  // millions): each cell gets all of its points within one stretch, in extractSurfacePoints'
  // order, so the cells come out as from all points at once.
  const Eigen::Vector3f cur_to_ref = (current.origin() - reference.origin()).cast<float>();
  const auto max_follow = static_cast<float>(config.max_follow_m);
  const auto band = static_cast<float>(kInnermostBand_m);
  const double margin = current.voxelSize();  // so that a stretch holds its rows' points
  std::vector<float> innermost(cells, std::numeric_limits<float>::infinity());
  std::vector<double> sum(cells, 0);
  std::vector<std::uint32_t> count(cells, 0);
  ProgressCounter counter(progress, "developed view: displacement",
                          static_cast<std::size_t>(g.height));
  // From the bottom row up, each stretch as many whole rows as about stretch_blocks hold.
  for (int row1 = g.height; row1 > 0;) {
    const int row0 = row1 - static_cast<int>(current_wall.stepsAbove(
                                g.z_top - row1 * g.row_m, config.stretch_blocks, g.row_m,
                                static_cast<std::size_t>(row1)));
    const SurfacePoints cur = current_wall.extract(g.z_top - row1 * g.row_m - margin,
                                                   g.z_top - row0 * g.row_m + margin, progress);
    const auto first_cell = static_cast<std::uint32_t>(g.index(0, row0));
    const auto end_cell = static_cast<std::uint32_t>(g.index(0, row1));
    const std::size_t n = cur.points.size();
    std::vector<std::uint32_t> cell(n, kNoCell);
    std::vector<float> radius(n, 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& range) {
      for (std::size_t i = range.begin(); i < range.end(); ++i) {
        if (current.voxel(current.nearestVoxel(cur.points[i])).weight < config.min_weight) continue;
        const Eigen::Vector3d p = cur.origin + cur.points[i].cast<double>();
        const std::uint32_t c = cellOf(g, axis, p, &radius[i]);
        if (c >= first_cell && c < end_cell) cell[i] = c;  // another stretch's row otherwise
      }
    });
    for (std::size_t i = 0; i < n; ++i)
      if (cell[i] != kNoCell) innermost[cell[i]] = std::min(innermost[cell[i]], radius[i]);
    progress.checkCancel();

    // The displacement of the innermost wall's points: the expensive part (trilinear lookups).
    std::vector<float> displacement(n, std::numeric_limits<float>::quiet_NaN());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& range) {
      if (progress.isCancelRequested()) return;
      for (std::size_t i = range.begin(); i < range.end(); ++i) {
        if (cell[i] == kNoCell || radius[i] > innermost[cell[i]] + band) continue;
        if (const auto d = referenceDisplacement(reference, cur.points[i] + cur_to_ref,
                                                 cur.normals[i], max_follow))
          displacement[i] = *d;
      }
    });
    progress.checkCancel();

    for (std::size_t i = 0; i < n; ++i) {
      if (cell[i] == kNoCell) continue;
      if (g.coverage[cell[i]] == WallCoverage::None)
        g.coverage[cell[i]] = WallCoverage::CurrentOnly;
      if (std::isnan(displacement[i])) continue;
      sum[cell[i]] += static_cast<double>(displacement[i]);
      ++count[cell[i]];
    }
    counter.add(static_cast<std::size_t>(row1 - row0));
    row1 = row0;
  }
  for (std::size_t c = 0; c < cells; ++c)
    if (count[c] > 0) {
      g.displacement_m[c] = static_cast<float>(sum[c] / count[c]);
      g.coverage[c] = WallCoverage::Compared;
    }

  // Where the reference saw wall that the current did not: its voxels near the surface. Cheaper
  // than extracting its zero crossings, and a cell only needs one.
  std::vector<std::uint8_t> ref_seen(cells, 0);
  const auto voxel_size = static_cast<double>(reference.voxelSize());
  const double block_m = kBlockSide * voxel_size;
  tbb::parallel_for(std::size_t{0}, reference.blockCount(), [&](std::size_t slot) {
    const BlockIndex b = reference.blockIndex(slot);
    // A block wholly above or below the rows has no voxel in them (a report's window is a few
    // metres of a long shaft).
    const double block_z = reference.origin().z() + block_m * b.z;
    if (block_z - voxel_size > g.z_top || block_z + block_m + voxel_size < g.zBottom()) return;
    const VoxelBlock& block = reference.block(static_cast<std::uint32_t>(slot));
    for (int k = 0; k < kBlockVoxels; ++k) {
      const Voxel& v = block[static_cast<std::size_t>(k)];
      if (v.weight < config.min_weight || std::abs(v.tsd_q) > kNearSurfaceQ) continue;
      const VoxelIndex vi = voxelInBlock(b, k);
      const Eigen::Vector3d p = reference.origin() + voxel_size * Eigen::Vector3d(vi.x, vi.y, vi.z);
      const std::uint32_t c = cellOf(g, axis, p);
      if (c != kNoCell)
        std::atomic_ref<std::uint8_t>(ref_seen[c]).store(1, std::memory_order_relaxed);
    }
  });
  for (std::size_t c = 0; c < cells; ++c)
    if (ref_seen[c] != 0 && g.coverage[c] == WallCoverage::None)
      g.coverage[c] = WallCoverage::ReferenceOnly;
  fillHoles(g);
  return g;
}

}  // namespace sw
