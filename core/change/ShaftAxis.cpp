#include "core/change/ShaftAxis.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/geometry/CircleFit.h"
#include "core/util/Statistics.h"

namespace sw {
namespace {

// More points per bin do not make the fit better, only slower: a 0.5 m bin of a 2.5 m shaft at
// 2 cm holds about 20000 crossings.
constexpr std::size_t kMaxPointsPerBin = 4000;
// A fitted circle whose robust residual spread is below this fraction of its radius is taken as
// the wall's shape. Measured on the simulator: about 1 % on a round wall with 4 cm undulation and
// 2 cm roughness, 15 % on the 5 x 3 m rectangle.
constexpr double kCircleSpread = 0.04;
// Running median over this many bins: one bin pulled by an installation cannot bend the axis.
constexpr int kMedianWindow = 5;

// Element round(q * (n - 1)) in order: unlike sw::percentile (Statistics.h), symmetric in q and
// 1 - q, which the trimmed extent below needs.
double roundedPercentile(std::vector<double> v, double q) {
  const auto k = static_cast<std::ptrdiff_t>(std::llround(q * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[static_cast<std::size_t>(k)];
}

// Trimmed off each end of the extent: outliers beyond the wall (noise, cables through a gap).
constexpr double kExtentTrim = 0.005;

// The middle of the trimmed extent: for a shape symmetric about its centre (a rectangle, an
// ellipse) this is the centre, whatever the point density along the wall.
Eigen::Vector2d extentCentre(const std::vector<Eigen::Vector2d>& pts) {
  std::vector<double> x(pts.size()), y(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    x[i] = pts[i].x();
    y[i] = pts[i].y();
  }
  return {0.5 * (roundedPercentile(x, kExtentTrim) + roundedPercentile(x, 1 - kExtentTrim)),
          0.5 * (roundedPercentile(y, kExtentTrim) + roundedPercentile(y, 1 - kExtentTrim))};
}

ShaftAxis::Sample fitBin(const std::vector<Eigen::Vector2d>& pts, double z,
                         std::size_t min_points) {
  ShaftAxis::Sample s;
  s.z = z;
  s.points = pts.size();
  if (pts.size() < std::max<std::size_t>(min_points, 3)) return s;
  double spread = 0;
  const std::optional<Circle2> circle = fitCircleRobust(pts, 5, &spread);
  if (circle && spread < kCircleSpread * circle->radius) {
    s.centre = circle->centre;
    s.fit = ShaftAxis::Fit::Circle;
  } else {
    s.centre = extentCentre(pts);
    s.fit = ShaftAxis::Fit::Extent;
  }
  std::vector<double> r(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    r[i] = (pts[i] - s.centre).norm();
  s.radius_m = median(r);
  return s;
}

// Bins without a fit take the straight line between the nearest fitted bins (constant beyond the
// ends), then a running median rejects single-bin outliers.
void fillAndSmooth(std::vector<ShaftAxis::Sample>& s) {
  const std::size_t n = s.size();
  std::vector<std::size_t> fitted;
  for (std::size_t i = 0; i < n; ++i)
    if (s[i].fit != ShaftAxis::Fit::Interpolated) fitted.push_back(i);
  if (fitted.empty())
    throw std::invalid_argument(
        "the reference volume holds no wall surface to estimate the shaft axis from");
  std::size_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (s[i].fit != ShaftAxis::Fit::Interpolated) continue;
    while (next < fitted.size() && fitted[next] < i)
      ++next;
    const std::size_t hi = fitted[std::min(next, fitted.size() - 1)];
    const std::size_t lo = fitted[next == 0 ? 0 : next - 1];
    const double t = hi == lo ? 0.0
                              : (static_cast<double>(i) - static_cast<double>(lo)) /
                                    (static_cast<double>(hi) - static_cast<double>(lo));
    const double w = std::clamp(t, 0.0, 1.0);
    s[i].centre = (1 - w) * s[lo].centre + w * s[hi].centre;
    s[i].radius_m = (1 - w) * s[lo].radius_m + w * s[hi].radius_m;
  }
  if (n < static_cast<std::size_t>(kMedianWindow)) return;
  const std::vector<ShaftAxis::Sample> raw = s;
  const int half = kMedianWindow / 2;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> x, y;
    for (int d = -half; d <= half; ++d) {
      const auto j = static_cast<std::ptrdiff_t>(i) + d;
      if (j < 0 || j >= static_cast<std::ptrdiff_t>(n)) continue;
      x.push_back(raw[static_cast<std::size_t>(j)].centre.x());
      y.push_back(raw[static_cast<std::size_t>(j)].centre.y());
    }
    s[i].centre = {median(x), median(y)};
  }
}

}  // namespace

void ShaftAxisConfig::validate() const {
  if (!(bin_m >= 0.05) || !std::isfinite(bin_m))
    throw std::invalid_argument("shaft axis bin height must be at least 0.05 m, got " +
                                std::to_string(bin_m));
  if (!(max_normal_z > 0 && max_normal_z <= 1))
    throw std::invalid_argument("shaft axis max_normal_z must be in (0, 1], got " +
                                std::to_string(max_normal_z));
  if (stretch_blocks == 0) throw std::invalid_argument("shaft axis stretch_blocks must be >= 1");
}

ShaftAxis::ShaftAxis(std::vector<Sample> samples, double bin_m)
    : samples_(std::move(samples)), bin_m_(bin_m) {
  if (samples_.empty()) throw std::invalid_argument("a shaft axis needs at least one sample");
  if (!(bin_m_ > 0) || !std::isfinite(bin_m_))
    throw std::invalid_argument("shaft axis bin height must be positive");
  for (std::size_t i = 1; i < samples_.size(); ++i)
    if (std::abs(samples_[i].z - samples_[i - 1].z - bin_m_) > 1e-6 * bin_m_)
      throw std::invalid_argument("shaft axis samples must be evenly spaced by the bin height");
}

void ShaftAxis::locate(double z_world, std::size_t* i, double* t) const {
  const double q = (z_world - samples_.front().z) / bin_m_;
  const double last = static_cast<double>(samples_.size() - 1);
  if (!(q > 0)) {  // below the lowest bin, or NaN
    *i = 0;
    *t = 0;
  } else if (q >= last) {
    *i = samples_.size() - 1;
    *t = 0;
  } else {
    const double f = std::floor(q);
    *i = static_cast<std::size_t>(f);
    *t = q - f;
  }
}

Eigen::Vector2d ShaftAxis::centreAt(double z_world) const {
  if (samples_.empty()) return Eigen::Vector2d::Zero();
  std::size_t i = 0;
  double t = 0;
  locate(z_world, &i, &t);
  if (t == 0) return samples_[i].centre;
  return (1 - t) * samples_[i].centre + t * samples_[i + 1].centre;
}

double ShaftAxis::radiusAt(double z_world) const {
  if (samples_.empty()) return 0;
  std::size_t i = 0;
  double t = 0;
  locate(z_world, &i, &t);
  if (t == 0) return samples_[i].radius_m;
  return (1 - t) * samples_[i].radius_m + t * samples_[i + 1].radius_m;
}

ShaftAxis::Polar ShaftAxis::polar(const Eigen::Vector3d& p_world) const {
  const Eigen::Vector2d d = p_world.head<2>() - centreAt(p_world.z());
  // atan2(east, north) turns clockwise from north, seen from above (z up).
  double b = std::atan2(d.x(), d.y()) * (180.0 / std::numbers::pi);
  if (b < 0) b += 360.0;
  return {b >= 360.0 ? 0.0 : b, d.norm()};  // -1e-17 + 360 rounds to 360
}

double ShaftAxis::bearingDeg(const Eigen::Vector3d& p_world) const {
  return polar(p_world).bearing_deg;
}

double ShaftAxis::radialDistance(const Eigen::Vector3d& p_world) const {
  return (p_world.head<2>() - centreAt(p_world.z())).norm();
}

double ShaftAxis::typicalRadius() const {
  std::vector<double> r;
  for (const Sample& s : samples_)
    r.push_back(s.radius_m);
  return median(r);
}

double ShaftAxis::zMin() const {
  return samples_.empty() ? 0 : samples_.front().z;
}
double ShaftAxis::zMax() const {
  return samples_.empty() ? 0 : samples_.back().z;
}

namespace {

// Wall points binned by height (relative to the points' origin, like their z): per bin every
// stride-th point, so that a bin keeps at most kMaxPointsPerBin.
class WallBins {
 public:
  WallBins(const ShaftAxisConfig& config, double z_lo, double z_hi)
      : config_(config),
        z_lo_(z_lo),
        count_(static_cast<std::size_t>(std::floor((z_hi - z_lo) / config.bin_m)) + 1),
        pts_(count_.size()) {}

  static bool isWall(const SurfacePoints& wall, std::size_t i, const ShaftAxisConfig& config) {
    return std::abs(static_cast<double>(wall.normals[i].z())) <= config.max_normal_z;
  }
  std::size_t size() const { return count_.size(); }
  std::size_t binOf(const SurfacePoints& wall, std::size_t i) const {
    return std::min(size() - 1,
                    static_cast<std::size_t>((static_cast<double>(wall.points[i].z()) - z_lo_) /
                                             config_.bin_m));
  }
  // Samples the bins [b0, b1) from `wall`, which must hold all of their points.
  void add(const SurfacePoints& wall, std::size_t b0, std::size_t b1) {
    auto mine = [&](std::size_t i, std::size_t* b) {
      if (!isWall(wall, i, config_)) return false;
      *b = binOf(wall, i);
      return *b >= b0 && *b < b1;
    };
    std::size_t b = 0;
    for (std::size_t i = 0; i < wall.points.size(); ++i)
      if (mine(i, &b)) ++count_[b];
    std::vector<std::size_t> seen(b1 - b0, 0), stride(b1 - b0);
    for (std::size_t k = b0; k < b1; ++k) {
      stride[k - b0] =
          std::max<std::size_t>(1, (count_[k] + kMaxPointsPerBin - 1) / kMaxPointsPerBin);
      pts_[k].reserve(count_[k] / stride[k - b0] + 1);
    }
    const Eigen::Vector2d origin_xy = wall.origin.head<2>();
    for (std::size_t i = 0; i < wall.points.size(); ++i)
      if (mine(i, &b) && seen[b - b0]++ % stride[b - b0] == 0)
        pts_[b].push_back(origin_xy + wall.points[i].head<2>().cast<double>());
  }
  // The axis through the bins' centres; `origin_z` places the points' z in the world.
  ShaftAxis fit(double origin_z) const {
    const double lo = origin_z + z_lo_;
    std::vector<ShaftAxis::Sample> samples(size());
    tbb::parallel_for(std::size_t{0}, size(), [&](std::size_t b) {
      samples[b] =
          fitBin(pts_[b], lo + (static_cast<double>(b) + 0.5) * config_.bin_m, config_.min_points);
    });
    fillAndSmooth(samples);
    return ShaftAxis(std::move(samples), config_.bin_m);
  }

 private:
  const ShaftAxisConfig& config_;
  double z_lo_;
  std::vector<std::size_t> count_;
  std::vector<std::vector<Eigen::Vector2d>> pts_;
};

// The lowest and highest z of the wall points (relative to their origin); false without any.
bool wallZRange(const SurfacePoints& wall, const ShaftAxisConfig& config, double* lo, double* hi) {
  bool any = false;
  for (std::size_t i = 0; i < wall.points.size(); ++i) {
    if (!WallBins::isWall(wall, i, config)) continue;
    const auto z = static_cast<double>(wall.points[i].z());
    *lo = any ? std::min(*lo, z) : z;
    *hi = any ? std::max(*hi, z) : z;
    any = true;
  }
  return any;
}

[[noreturn]] void throwNoWall() {
  throw std::invalid_argument(
      "the reference volume holds no wall surface to estimate the shaft axis from");
}

}  // namespace

ShaftAxis estimateShaftAxis(const SurfacePoints& wall, const ShaftAxisConfig& config) {
  config.validate();
  double z_lo = 0, z_hi = 0;
  if (!wallZRange(wall, config, &z_lo, &z_hi)) throwNoWall();
  WallBins bins(config, z_lo, z_hi);
  bins.add(wall, 0, bins.size());
  return bins.fit(wall.origin.z());
}

// The same as from extractSurfacePoints(reference), to the bit, holding one stretch of the
// wall at a time: the bins are fixed by the lowest and highest wall points, found from the
// stretches at either end, then filled a run of whole bins at a time.
ShaftAxis estimateShaftAxis(const TsdVolume& reference, const ShaftAxisConfig& config,
                            Progress& progress) {
  config.validate();
  if (reference.blockCount() == 0)
    throw std::invalid_argument("the reference volume is empty: no shaft axis can be estimated");
  const SurfacePointStretches stretches(reference);
  const std::size_t blocks = config.stretch_blocks;
  const double origin_z = reference.origin().z();
  // A voxel of margin, so that a stretch holds its bins' points.
  const double margin = static_cast<double>(reference.voxelSize());
  double z_lo = 0, z_hi = 0, unused = 0;  // relative to the origin, like the points' z
  bool found = false;
  for (double z = stretches.zMin(); !found && z <= stretches.zMax();) {
    const double h = stretches.heightAbove(z, blocks);
    found = wallZRange(stretches.extract(z, z + h, progress), config, &z_lo, &unused);
    z += h;
  }
  if (!found) throwNoWall();
  found = false;
  for (double z = stretches.zMax(); !found && z >= stretches.zMin();) {
    const double h = stretches.heightBelow(z, blocks);
    found = wallZRange(stretches.extract(z - h, z, progress), config, &unused, &z_hi);
    z -= h;
  }

  WallBins bins(config, z_lo, z_hi);
  ProgressCounter counter(progress, "shaft axis: wall points", bins.size());
  for (std::size_t b0 = 0; b0 < bins.size();) {
    const double lo_world = origin_z + z_lo + static_cast<double>(b0) * config.bin_m;
    const std::size_t b1 =
        b0 + stretches.stepsAbove(lo_world, blocks, config.bin_m, bins.size() - b0);
    const double lo = lo_world - margin;
    const double hi = b1 == bins.size()
                          ? origin_z + z_hi + margin
                          : origin_z + z_lo + static_cast<double>(b1) * config.bin_m + margin;
    bins.add(stretches.extract(lo, hi, progress), b0, b1);
    counter.add(b1 - b0);
    b0 = b1;
  }
  progress.checkCancel();
  return bins.fit(origin_z);
}

}  // namespace sw
