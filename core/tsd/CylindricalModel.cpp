// The paper's cylindrical sensor model (eq. 1-3) with the corrections of METHOD.md.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/tsd/ProjectiveIntegration.h"
#include "core/tsd/SensorModel.h"

namespace sw {
namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

namespace detail {
struct CylinderProjector {
  const float* rho;
  float z0, inv_h, inv_beam;
  int n_z, n_b;

  // Eq. 1 and 2: the slice from the height along the sensor axis (metres) and the beam from the
  // azimuth (radians), binned as floor((pi + atan2) / width); -1 beyond the first and last
  // slice, which are not extended. The modulo closes the 0/2 pi seam (atan2 = pi is bin 0).
  int bin(const Eigen::Vector3f& p_sensor) const {
    const float fz = (p_sensor.z() - z0) * inv_h;
    if (!(fz >= 0.0f) || fz >= static_cast<float>(n_z)) return -1;
    int b = static_cast<int>((static_cast<float>(kPi) + std::atan2(p_sensor.y(), p_sensor.x())) *
                             inv_beam);
    if (b >= n_b) b -= n_b;
    return static_cast<int>(fz) * n_b + b;
  }

  bool measure(const Eigen::Vector3f& p_sensor, float* sd, int* pixel) const {
    const float r_voxel = std::hypot(p_sensor.x(), p_sensor.y());
    if (!(r_voxel > 1e-4f)) return false;
    const int index = bin(p_sensor);
    if (index < 0) return false;
    const float r_beam = rho[index];
    if (!(r_beam > 0)) return false;
    // Eq. 3, measured horizontally from the sensor axis: c = (0, 0, v_z) in the sensor frame.
    *sd = r_beam - r_voxel;
    *pixel = index;
    return true;
  }
  const std::uint8_t* color(int) const { return nullptr; }
};

}  // namespace detail

CylindricalModel::CylindricalModel(PointCloud points_sensor, const CylindricalConfig& config,
                                   double voxel_size_m, float truncation_m)
    : points_(std::move(points_sensor)), voxel_(voxel_size_m) {
  if (!points_.origin.isZero()) points_.rebase(Eigen::Vector3d::Zero());
  std::vector<float> rho_points;
  double z_min = INFINITY, z_max = -INFINITY;
  for (const Eigen::Vector3f& p : points_.points) {
    if (!p.allFinite()) continue;
    rho_points.push_back(std::hypot(p.x(), p.y()));
    z_min = std::min(z_min, static_cast<double>(p.z()));
    z_max = std::max(z_max, static_cast<double>(p.z()));
  }
  // A ring's slice overlaps its neighbours' by a tenth of the spacing each way (SensorModel.h).
  constexpr double kRingOverlap = 1.2;
  const bool ring = !rho_points.empty() && z_max - z_min < 0.5 * config.frame_spacing_m;
  slice_h_ = config.slice_height_m > 0 ? config.slice_height_m
             : ring ? std::max(kRingOverlap * config.frame_spacing_m, voxel_size_m)
                    : voxel_size_m;
  if (!(slice_h_ > 0)) throw std::invalid_argument("cylindrical model: slice height must be > 0");
  double beam = config.beam_width_rad;
  if (!(beam > 0)) {
    // The voxel size seen at the median horizontal range.
    double median = 1.0;
    if (!rho_points.empty()) {
      auto mid = rho_points.begin() + static_cast<std::ptrdiff_t>(rho_points.size() / 2);
      std::nth_element(rho_points.begin(), mid, rho_points.end());
      median = std::max(static_cast<double>(*mid), voxel_size_m);
    }
    beam = voxel_size_m / median;
  }
  n_b_ = std::clamp(static_cast<int>(std::lround(2 * kPi / beam)), 4, 1 << 16);
  beam_w_ = 2 * kPi / n_b_;  // bins tile the circle exactly
  if (rho_points.empty()) return;
  if (ring && z_max - z_min < slice_h_) {
    // One slice, centred on the ring: it stands for the wall half way to either neighbour.
    n_z_ = 1;
    z0_ = 0.5 * (z_min + z_max) - 0.5 * slice_h_;
  } else {
    z0_ = std::floor(z_min / slice_h_) * slice_h_;
    // One slice more than the span needs, so that the highest point falls inside.
    n_z_ = static_cast<int>(std::floor((z_max - z0_) / slice_h_)) + 1;
  }
  if (static_cast<double>(n_z_) * n_b_ > 2e8)
    throw std::invalid_argument("cylindrical model: too many bins (slice height or beam too fine)");

  const std::size_t bins = static_cast<std::size_t>(n_z_) * static_cast<std::size_t>(n_b_);
  std::vector<float> nearest(bins, INFINITY), sum(bins, 0.0f);
  std::vector<int> count(bins, 0), bin_of(points_.size(), -1);
  const detail::CylinderProjector binning = projector();
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const Eigen::Vector3f& p = points_.points[i];
    if (!p.allFinite() || !(std::hypot(p.x(), p.y()) > 1e-4f)) continue;
    bin_of[i] = binning.bin(p);
    if (bin_of[i] < 0) continue;
    nearest[static_cast<std::size_t>(bin_of[i])] =
        std::min(nearest[static_cast<std::size_t>(bin_of[i])], std::hypot(p.x(), p.y()));
  }
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (bin_of[i] < 0) continue;
    const auto bin = static_cast<std::size_t>(bin_of[i]);
    const float r = std::hypot(points_.points[i].x(), points_.points[i].y());
    if (r > nearest[bin] + truncation_m) continue;
    sum[bin] += r;
    ++count[bin];
  }
  std::vector<float> measured(bins, 0.0f);
  for (std::size_t k = 0; k < bins; ++k)
    if (count[k] > 0) measured[k] = sum[k] / static_cast<float>(count[k]);

  // Fill an empty bin from its true neighbours: slices z-1..z+1 that exist (no wrap along z)
  // and beams b-1..b+1 around the seam, each neighbour once, only from measured bins and only
  // when at least two of them agree within one truncation.
  rho_ = measured;
  for (int iz = 0; iz < n_z_; ++iz) {
    for (int ib = 0; ib < n_b_; ++ib) {
      const std::size_t k = static_cast<std::size_t>(iz) * static_cast<std::size_t>(n_b_) +
                            static_cast<std::size_t>(ib);
      if (measured[k] > 0) continue;
      std::array<std::size_t, 8> seen{};
      int n_seen = 0;
      float lo = INFINITY, hi = 0, total = 0;
      for (int dz = -1; dz <= 1; ++dz) {
        const int z = iz + dz;
        if (z < 0 || z >= n_z_) continue;
        for (int db = -1; db <= 1; ++db) {
          if (dz == 0 && db == 0) continue;
          const int b = (ib + db + n_b_) % n_b_;
          const std::size_t j = static_cast<std::size_t>(z) * static_cast<std::size_t>(n_b_) +
                                static_cast<std::size_t>(b);
          if (j == k || !(measured[j] > 0)) continue;
          if (std::find(seen.begin(), seen.begin() + n_seen, j) != seen.begin() + n_seen) continue;
          seen[static_cast<std::size_t>(n_seen++)] = j;
          lo = std::min(lo, measured[j]);
          hi = std::max(hi, measured[j]);
          total += measured[j];
        }
      }
      if (n_seen >= 2 && hi - lo <= truncation_m) rho_[k] = total / static_cast<float>(n_seen);
    }
  }
}

void CylindricalModel::integrate(TsdVolume& volume, const Pose& T_world_sensor) const {
  if (n_z_ == 0) return;
  if (!(slice_h_ > voxel_)) {
    detail::integrateProjective(volume, T_world_sensor, projector(), points_.points, true);
    return;
  }
  detail::integrateProjective(volume, T_world_sensor, projector(), bandSamples(), true);
}

std::vector<Eigen::Vector3f> CylindricalModel::bandSamples() const {
  // Per point, heights in its own slice: half a voxel inside either end, a block apart between.
  const double step = kBlockSide * voxel_;
  std::vector<Eigen::Vector3f> samples;
  samples.reserve(points_.size() * 2);
  for (const Eigen::Vector3f& p : points_.points) {
    if (!p.allFinite()) continue;
    const int iz = std::clamp(
        static_cast<int>(std::floor((static_cast<double>(p.z()) - z0_) / slice_h_)), 0, n_z_ - 1);
    const double bottom = z0_ + iz * slice_h_ + 0.5 * voxel_;
    const double top = z0_ + (iz + 1) * slice_h_ - 0.5 * voxel_;
    for (double z = bottom; z < top; z += step)
      samples.emplace_back(p.x(), p.y(), static_cast<float>(z));
    samples.emplace_back(p.x(), p.y(), static_cast<float>(top));
  }
  return samples;
}

detail::CylinderProjector CylindricalModel::projector() const {
  return {rho_.data(),
          static_cast<float>(z0_),
          static_cast<float>(1.0 / slice_h_),
          static_cast<float>(1.0 / beam_w_),
          n_z_,
          n_b_};
}

RaySet CylindricalModel::rays(int stride) const {
  stride = std::max(stride, 1);
  RaySet rays;
  float max_rho = 0;
  for (float r : rho_)
    max_rho = std::max(max_rho, r);
  for (int iz = 0; iz < n_z_; iz += stride) {
    const Eigen::Vector3f origin(0, 0, static_cast<float>(z0_ + (iz + 0.5) * slice_h_));
    for (int ib = 0; ib < n_b_; ib += stride) {
      const double phi = -kPi + (ib + 0.5) * beam_w_;
      rays.origins_sensor.push_back(origin);
      rays.directions_sensor.emplace_back(static_cast<float>(std::cos(phi)),
                                          static_cast<float>(std::sin(phi)), 0.0f);
    }
  }
  rays.max_range_m = max_rho * 1.25f + 0.5f;
  return rays;
}

}  // namespace sw
