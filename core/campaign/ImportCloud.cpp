#include "core/campaign/ImportCloud.h"

#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/geometry/CircleFit.h"
#include "core/io/PointCloudIO.h"
#include "core/util/Error.h"
#include "core/util/FileIO.h"

namespace sw {
namespace {

constexpr std::size_t kMaxSlices = 2'000'000;
// A principal axis counts as "the shaft" only if the cloud is clearly elongated along it;
// otherwise (a short piece of a wide shaft) the world vertical is the better guess.
constexpr double kElongation = 4.0;

Eigen::Vector3d overallAxisDown(const PointCloud& cloud) {
  // PCA on a subsample; enough for a direction.
  const std::size_t step = std::max<std::size_t>(1, cloud.size() / 200'000);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; i < cloud.size(); i += step, ++n)
    mean += cloud.points[i].cast<double>();
  mean /= static_cast<double>(n);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < cloud.size(); i += step) {
    const Eigen::Vector3d d = cloud.points[i].cast<double>() - mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d values = eig.eigenvalues();  // ascending
  Eigen::Vector3d axis = eig.eigenvectors().col(2);
  if (!(values(2) > kElongation * values(1))) axis = -Eigen::Vector3d::UnitZ();
  if (axis.z() > 0) axis = -axis;
  return axis.normalized();
}

// An orthonormal frame whose z is `up` and whose x is as close to world x as possible.
Eigen::Matrix3d frameWithZ(const Eigen::Vector3d& up) {
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - up * up.x();
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - up * up.y();
  x.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = up.cross(x);
  R.col(2) = up;
  return R;
}

}  // namespace

ImportCloudResult sliceCloud(const PointCloud& cloud, const ImportCloudConfig& config,
                             Progress& progress) {
  if (!(config.slice_height_m > 0)) throw UsageError("--slice-height must be positive");
  if (cloud.size() < config.min_points_per_slice)
    throw UsageError("the cloud has " + std::to_string(cloud.size()) +
                     " points, too few to place a shaft axis");
  ImportCloudResult result;
  const Eigen::Vector3d down = overallAxisDown(cloud);
  result.axis_down_world = down;
  const Eigen::Matrix3d R_axis = frameWithZ(-down);  // columns: u, v, up

  // Along-axis coordinate of every point, measured downwards.
  double s_min = std::numeric_limits<double>::infinity(), s_max = -s_min;
  std::vector<double> s(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    s[i] = cloud.points[i].cast<double>().dot(down);
    s_min = std::min(s_min, s[i]);
    s_max = std::max(s_max, s[i]);
  }
  result.length_m = s_max - s_min;
  const double slices_d = std::floor(result.length_m / config.slice_height_m) + 1;
  if (slices_d > static_cast<double>(kMaxSlices))
    throw UsageError("--slice-height " + std::to_string(config.slice_height_m) + " m would cut " +
                     std::to_string(result.length_m) + " m into more than " +
                     std::to_string(kMaxSlices) + " slices");
  const auto n_slices = static_cast<std::size_t>(slices_d);

  // Bucket point indices by slice (counting sort: two passes, no per-slice reallocation).
  std::vector<std::size_t> start(n_slices + 1, 0);
  std::vector<std::uint32_t> slice_of(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto k =
        std::min(n_slices - 1, static_cast<std::size_t>((s[i] - s_min) / config.slice_height_m));
    slice_of[i] = static_cast<std::uint32_t>(k);
    ++start[k + 1];
  }
  for (std::size_t k = 0; k < n_slices; ++k)
    start[k + 1] += start[k];
  std::vector<std::size_t> order(cloud.size());
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < cloud.size(); ++i)
      order[fill[slice_of[i]]++] = i;
  }

  // Axis point per slice.
  std::vector<std::optional<Eigen::Vector3d>> centre(n_slices);
  std::vector<double> radius(n_slices, 0.0);
  ProgressCounter fit_progress(progress, "fitting the shaft axis", n_slices);
  tbb::parallel_for(std::size_t{0}, n_slices, [&](std::size_t k) {
    progress.checkCancel();
    const std::size_t count = start[k + 1] - start[k];
    if (count >= config.min_points_per_slice) {
      std::vector<Eigen::Vector2d> pts;
      pts.reserve(count);
      for (std::size_t j = start[k]; j < start[k + 1]; ++j) {
        const Eigen::Vector3d p = R_axis.transpose() * cloud.points[order[j]].cast<double>();
        pts.emplace_back(p.x(), p.y());
      }
      if (const auto c = fitCircleRobust(pts, 4)) {
        const double s_mid = s_min + (static_cast<double>(k) + 0.5) * config.slice_height_m;
        // Axis point: the circle centre in the slice plane, at mid-slice along the axis.
        centre[k] = R_axis * Eigen::Vector3d(c->centre.x(), c->centre.y(), 0.0) + down * s_mid;
        radius[k] = c->radius;
      }
    }
    fit_progress.add();
  });

  // Slices too sparse for a fit keep their points: their axis point is interpolated between the
  // nearest fitted slices (or carried along the axis beyond the last one), so nothing is lost.
  std::vector<std::size_t> fitted;
  for (std::size_t k = 0; k < n_slices; ++k)
    if (centre[k]) fitted.push_back(k);
  if (fitted.empty()) throw UsageError("no slice holds enough points to place a shaft axis");
  std::vector<std::size_t> valid;  // slices that become frames: every slice with points
  std::vector<char> interpolated(n_slices, 0);
  std::size_t next_fit = 0;
  for (std::size_t k = 0; k < n_slices; ++k) {
    while (next_fit < fitted.size() && fitted[next_fit] < k)
      ++next_fit;
    if (start[k + 1] == start[k]) continue;
    valid.push_back(k);
    if (centre[k]) continue;
    const bool has_prev = next_fit > 0, has_next = next_fit < fitted.size();
    const auto shift = [&](std::size_t from) {
      return *centre[from] +
             down * config.slice_height_m * (static_cast<double>(k) - static_cast<double>(from));
    };
    if (has_prev && has_next) {
      const std::size_t a = fitted[next_fit - 1], b = fitted[next_fit];
      const double t = static_cast<double>(k - a) / static_cast<double>(b - a);
      centre[k] = (1 - t) * *centre[a] + t * *centre[b];
    } else {
      centre[k] = shift(has_prev ? fitted[next_fit - 1] : fitted[next_fit]);
    }
    interpolated[k] = 1;
    ++result.interpolated_slices;
  }

  // Local axis direction from the neighbouring axis points (two slices either side), so the
  // sensor frame follows inclination and meander.
  result.slices.resize(valid.size());
  ProgressCounter cut_progress(progress, "cutting slices", valid.size());
  tbb::parallel_for(std::size_t{0}, valid.size(), [&](std::size_t j) {
    progress.checkCancel();
    const std::size_t lo = j >= 2 ? j - 2 : 0, hi = std::min(valid.size() - 1, j + 2);
    Eigen::Vector3d up = -down;
    if (hi > lo) {
      const Eigen::Vector3d d = *centre[valid[lo]] - *centre[valid[hi]];
      if (d.norm() > 1e-6 && d.normalized().dot(-down) > 0.5) up = d.normalized();
    }
    const std::size_t k = valid[j];
    Pose T_rel_sensor = Pose::Identity();  // relative to the cloud origin
    T_rel_sensor.linear() = frameWithZ(up);
    T_rel_sensor.translation() = *centre[k];
    ImportedSlice& slice = result.slices[j];
    slice.radius_m = radius[k];
    slice.axis_interpolated = interpolated[k] != 0;
    slice.T_world_sensor = T_rel_sensor;
    slice.T_world_sensor.translation() += cloud.origin;
    const Pose T_sensor_rel = T_rel_sensor.inverse();
    slice.points_sensor.points.reserve(start[k + 1] - start[k]);
    const bool with_i = cloud.hasIntensity(), with_rgb = cloud.hasColor();
    for (std::size_t m = start[k]; m < start[k + 1]; ++m) {
      const std::size_t i = order[m];
      slice.points_sensor.points.push_back(
          (T_sensor_rel * cloud.points[i].cast<double>()).cast<float>());
      if (with_i) slice.points_sensor.intensity.push_back(cloud.intensity[i]);
      if (with_rgb) slice.points_sensor.rgb.push_back(cloud.rgb[i]);
    }
    cut_progress.add();
  });
  return result;
}

Campaign writeImportedCampaign(const ImportCloudResult& result, const std::string& source_name,
                               const ImportCloudConfig& config,
                               const std::filesystem::path& directory, Progress& progress) {
  StagedDirectory staged(directory, "campaign.json", "a ShaftWatch campaign");
  std::filesystem::create_directories(staged.path() / "frames");
  Campaign c;
  c.name = "imported from " + source_name;
  c.sensor = SensorType::Points;
  c.sensor_extra["import"] = {{"source", source_name},
                              {"slice_height_m", config.slice_height_m},
                              {"interpolated_slices", result.interpolated_slices}};
  c.frames.resize(result.slices.size());
  ProgressCounter counter(progress, "writing frames", result.slices.size());
  tbb::parallel_for(std::size_t{0}, result.slices.size(), [&](std::size_t i) {
    progress.checkCancel();
    char name[32];
    std::snprintf(name, sizeof name, "frames/%06zu.ply", i);
    writePly(staged.path() / name, result.slices[i].points_sensor);
    c.frames[i].file = name;
    c.frames[i].T_world_sensor = result.slices[i].T_world_sensor;
    if (result.slices[i].axis_interpolated)
      c.frames[i].extra["axis_interpolated"] = true;
    else
      c.frames[i].extra["axis_radius_m"] = result.slices[i].radius_m;
    counter.add();
  });
  saveCampaign(c, staged.path());
  staged.commit();
  c.directory = directory;
  return c;
}

}  // namespace sw
