#include "core/align/CloudRegistration.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/align/CloudKdTree.h"
#include "core/util/Statistics.h"

namespace sw {

struct CloudTarget::Data {
  Eigen::Vector3d origin;               // of the target cloud; all below is relative to it
  CloudKdTree planes;                   // target points with a reliable normal
  std::vector<Eigen::Vector3f> normal;  // unit, one per point of `planes`
  // Per point of `planes`: the radius of the neighbourhood its plane was fitted to, metres.
  // The plane stands for the surface that far, so a source point that close may pair with it
  // even beyond the kernel width: where the target is sparse (far from a LiDAR), pairs would
  // otherwise be lost, and the fine stages would see only the dense near field.
  std::vector<float> patch_radius;
  float max_patch_radius = 0;
  std::size_t size = 0;   // finite target points
  double spacing_m = 0;   // median nearest-neighbour distance
  double diagonal_m = 0;  // of the bounding box
};

namespace {

std::vector<Eigen::Vector3f> finitePoints(const PointCloud& cloud) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(cloud.size());
  for (const Eigen::Vector3f& p : cloud.points)
    if (p.allFinite()) out.push_back(p);
  return out;
}

// One point per cube of side `voxel_m`: the first in input order. The survivors keep their
// order, so the result does not depend on any hashing or threading.
std::vector<Eigen::Vector3f> voxelThinned(std::vector<Eigen::Vector3f> points, double voxel_m) {
  if (!(voxel_m > 0) || points.empty()) return points;
  using Key = std::array<std::int64_t, 3>;
  std::vector<std::pair<Key, std::size_t>> keyed(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    // Clamped so that the integer conversion is defined for any finite float and voxel size.
    const Eigen::Vector3d c =
        (points[i].cast<double>() / voxel_m).array().floor().cwiseMax(-1e15).cwiseMin(1e15);
    keyed[i] = {Key{static_cast<std::int64_t>(c.x()), static_cast<std::int64_t>(c.y()),
                    static_cast<std::int64_t>(c.z())},
                i};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < keyed.size(); ++i)
    if (i == 0 || keyed[i].first != keyed[i - 1].first) kept.push_back(keyed[i].second);
  std::sort(kept.begin(), kept.end());
  std::vector<Eigen::Vector3f> out;
  out.reserve(kept.size());
  for (std::size_t i : kept)
    out.push_back(points[i]);
  return out;
}

double diagonal(const std::vector<Eigen::Vector3f>& points) {
  if (points.empty()) return 0;
  Eigen::Vector3f lo = points.front(), hi = lo;
  for (const Eigen::Vector3f& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return static_cast<double>((hi - lo).norm());
}

// Median distance from a point to its nearest other point, over an even sample. Exact
// duplicates (some scanners repeat points) are skipped, since they say nothing about spacing.
double medianSpacing(const CloudKdTree& tree) {
  constexpr std::size_t kSamples = 5000;
  const std::size_t stride = std::max<std::size_t>(1, tree.size() / kSamples);
  std::vector<double> d((tree.size() + stride - 1) / stride, 0.0);
  tbb::parallel_for(std::size_t{0}, d.size(), [&](std::size_t s) {
    std::vector<CloudNeighbour> nb;
    tree.nearestK(tree.point(s * stride), 8, &nb);
    for (const CloudNeighbour& n : nb)
      if (n.distance_sq > 0) {
        d[s] = std::sqrt(static_cast<double>(n.distance_sq));
        break;
      }
  });
  std::erase(d, 0.0);
  return median(std::move(d));
}

struct LocalPlane {
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // unit
  float radius = 0;                                  // distance to the farthest neighbour
  bool reliable = false;
};

// PCA of a point's k nearest neighbours: the normal is the direction of least variance.
// Reliable when that variance is small against the middle one (a plane, not a line or a blob).
LocalPlane fitPlane(const CloudKdTree& tree, std::size_t i, const CloudRegistrationConfig& config,
                    std::vector<CloudNeighbour>* nb) {
  const Eigen::Vector3f& p = tree.point(i);
  tree.nearestK(p, config.normal_neighbours, nb);
  // Coordinates relative to the point itself keep the sums well scaled.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sq = Eigen::Matrix3d::Zero();
  for (const CloudNeighbour& n : *nb) {
    const Eigen::Vector3d x = (tree.point(n.index) - p).cast<double>();
    mean += x;
    sq.noalias() += x * x.transpose();
  }
  const auto count = static_cast<double>(nb->size());
  mean /= count;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(sq / count - mean * mean.transpose());
  const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
  LocalPlane plane;
  plane.normal = eig.eigenvectors().col(0).cast<float>();
  plane.radius = std::sqrt(nb->back().distance_sq);
  plane.reliable = lambda(1) > 0 && lambda(0) <= config.max_thickness_ratio * lambda(1);
  return plane;
}

std::unique_ptr<CloudTarget::Data> prepareTarget(const PointCloud& target,
                                                 const CloudRegistrationConfig& config) {
  config.validate();
  std::vector<Eigen::Vector3f> points = finitePoints(target);
  if (points.size() <= config.normal_neighbours)
    throw std::invalid_argument("cloud registration: the target has " +
                                std::to_string(points.size()) +
                                " finite points, fewer than the normal neighbourhood needs");
  const CloudKdTree all(points);
  std::vector<LocalPlane> local(points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      std::vector<CloudNeighbour> nb;
                      for (std::size_t i = range.begin(); i < range.end(); ++i)
                        local[i] = fitPlane(all, i, config, &nb);
                    });
  std::vector<Eigen::Vector3f> plane_points, plane_normals;
  std::vector<float> radius;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (local[i].reliable) {
      plane_points.push_back(points[i]);
      plane_normals.push_back(local[i].normal);
      radius.push_back(local[i].radius);
    }
  if (plane_points.size() < config.min_matches)
    throw std::invalid_argument("cloud registration: the target has only " +
                                std::to_string(plane_points.size()) +
                                " points with a reliable normal");
  const float max_radius = *std::max_element(radius.begin(), radius.end());
  auto data = std::make_unique<CloudTarget::Data>(CloudTarget::Data{
      target.origin, CloudKdTree(std::move(plane_points)), std::move(plane_normals),
      std::move(radius), max_radius, points.size(), medianSpacing(all), diagonal(points)});
  if (!(data->spacing_m > 0))
    throw std::invalid_argument("cloud registration: the target's points all coincide");
  return data;
}

// Pairs each source point with its nearest reliable target point, when that is closer than
// `width` or than the radius of the target point's plane. In source order, whatever the number
// of threads.
std::vector<PlaneMatch> associate(const CloudTarget::Data& target,
                                  const std::vector<Eigen::Vector3f>& source, const Pose& T,
                                  double width) {
  const auto gate = static_cast<float>(width);
  const float bound = std::max(gate, target.max_patch_radius);
  std::vector<std::int64_t> nearest(source.size(), -1);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, source.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      CloudNeighbour n;
                      for (std::size_t i = range.begin(); i < range.end(); ++i) {
                        // In double: the two origins may be far apart.
                        const Eigen::Vector3f x = (T * source[i].cast<double>()).cast<float>();
                        if (!target.planes.nearest(x, bound, &n)) continue;
                        const float reach = std::max(gate, target.patch_radius[n.index]);
                        if (n.distance_sq < reach * reach) nearest[i] = n.index;
                      }
                    });
  std::vector<PlaneMatch> matches;
  matches.reserve(source.size());
  for (std::size_t i = 0; i < source.size(); ++i) {
    if (nearest[i] < 0) continue;
    const auto j = static_cast<std::size_t>(nearest[i]);
    matches.push_back({source[i], target.planes.point(j).cast<double>(), target.normal[j]});
  }
  return matches;
}

Pose translation(const Eigen::Vector3d& t) {
  Pose T = Pose::Identity();
  T.translation() = t;
  return T;
}

}  // namespace

void CloudRegistrationConfig::validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("cloud registration: ") + what);
  };
  require(normal_neighbours >= 3 && normal_neighbours <= 100,
          "normal_neighbours must be in [3, 100]");
  require(max_thickness_ratio > 0 && max_thickness_ratio <= 1,
          "max_thickness_ratio must be in (0, 1]");
  require(stages >= 1 && stages <= 50, "stages must be in [1, 50]");
  require(std::isfinite(start_kernel_m) && start_kernel_m >= 0, "start_kernel_m must be >= 0");
  require(start_kernel_m > 0 || (start_kernel_fraction > 0 && std::isfinite(start_kernel_fraction)),
          "start_kernel_fraction must be > 0 when start_kernel_m is 0");
  require(std::isfinite(final_kernel_m) && final_kernel_m >= 0, "final_kernel_m must be >= 0");
  require(final_kernel_m > 0 || (final_kernel_spacings > 0 && std::isfinite(final_kernel_spacings)),
          "final_kernel_spacings must be > 0 when final_kernel_m is 0");
  require(max_iterations >= 1, "max_iterations must be >= 1");
  require(std::isfinite(converged_step_m) && converged_step_m >= 0,
          "converged_step_m must be >= 0");
  require(prior_sigma_rotation_rad > 0 && std::isfinite(prior_sigma_rotation_rad),
          "prior_sigma_rotation_rad must be > 0");
  require(std::isfinite(prior_sigma_translation_m) && prior_sigma_translation_m >= 0,
          "prior_sigma_translation_m must be >= 0");
  require(std::isfinite(source_voxel_m) && source_voxel_m >= 0, "source_voxel_m must be >= 0");
  require(kernel_sigmas > 0 && std::isfinite(kernel_sigmas), "kernel_sigmas must be > 0");
  require(min_matches >= 6, "min_matches must be >= 6 (six unknowns)");
}

CloudTarget::CloudTarget(const PointCloud& target, const CloudRegistrationConfig& config)
    : data_(prepareTarget(target, config)) {}
CloudTarget::~CloudTarget() = default;
CloudTarget::CloudTarget(CloudTarget&&) noexcept = default;
CloudTarget& CloudTarget::operator=(CloudTarget&&) noexcept = default;
std::size_t CloudTarget::size() const {
  return data_->size;
}
double CloudTarget::spacing() const {
  return data_->spacing_m;
}
std::size_t CloudTarget::reliableNormals() const {
  return data_->planes.size();
}

CloudRegistrationResult registerClouds(const CloudTarget& target, const PointCloud& source,
                                       const Pose& T_target_source_initial,
                                       const CloudRegistrationConfig& config) {
  config.validate();
  const CloudTarget::Data& tgt = target.data();
  const std::vector<Eigen::Vector3f> points =
      voxelThinned(finitePoints(source), config.source_voxel_m);
  if (points.size() < config.min_matches)
    throw std::invalid_argument("cloud registration: the source has " +
                                std::to_string(points.size()) + " finite points, fewer than " +
                                std::to_string(config.min_matches) + " (min_matches)");
  CloudRegistrationResult out;
  out.source_points = points.size();
  out.target_spacing_m = tgt.spacing_m;
  out.reliable_normals = tgt.planes.size();

  // The pose between the two clouds' stored (origin-relative) coordinates.
  Pose T = translation(-tgt.origin) * T_target_source_initial * translation(source.origin);
  PosePrior prior;
  prior.T_world_sensor = T;
  prior.information = isotropicInformation(
      config.prior_sigma_rotation_rad,
      config.prior_sigma_translation_m > 0 ? config.prior_sigma_translation_m : tgt.diagonal_m);

  const double nominal_final_width = config.final_kernel_m > 0
                                         ? config.final_kernel_m
                                         : config.final_kernel_spacings * tgt.spacing_m;
  const double start_width =
      std::max(nominal_final_width, config.start_kernel_m > 0
                                        ? config.start_kernel_m
                                        : config.start_kernel_fraction * diagonal(points));
  const double step_m =
      config.converged_step_m > 0 ? config.converged_step_m : 0.01 * tgt.spacing_m;
  // The data's weight against the prior is capped as if residuals were never below this.
  const double noise_floor_m = 0.05 * tgt.spacing_m;
  out.start_kernel_m = start_width;

  double sigma = noise_floor_m, width = start_width;
  for (std::size_t stage = 0; stage < config.stages; ++stage) {
    const double f =
        config.stages > 1 ? static_cast<double>(stage) / static_cast<double>(config.stages - 1) : 1;
    const double previous_width = width;
    width = start_width * std::pow(nominal_final_width / start_width, f);
    if (previous_width > width) {
      // Noisier data than the spacing suggests: a Tukey width below kernel_sigmas robust
      // standard deviations would cut into the residuals' own spread and bias the pose.
      const double s =
          robustResidualSigma(associate(tgt, points, T, previous_width), T, previous_width);
      width = std::clamp(config.kernel_sigmas * s, width, previous_width);
    }
    bool stage_converged = false;
    for (int it = 0; it < config.max_iterations; ++it) {
      const std::vector<PlaneMatch> matches = associate(tgt, points, T, width);
      const Lever lever = leverOf(matches, T, 1e-6);
      const NormalEquations eq = accumulatePointToPlane(matches, T, lever.pivot, width);
      if (eq.inliers < config.min_matches) break;
      sigma = std::max(robustResidualSigma(matches, T, width), noise_floor_m);
      const Vector6d delta = solveStep(eq, sigma, prior, T, lever.pivot, fullMotion());
      T = applyIncrement(delta, lever.pivot, T);
      ++out.iterations;
      if (delta.head<3>().norm() * lever.radius_m + delta.tail<3>().norm() < step_m) {
        stage_converged = true;
        break;
      }
    }
    out.converged = stage_converged;
  }

  // Quality at the final pose (after the last update), against fresh pairs.
  const double final_width = width;
  out.final_kernel_m = final_width;
  const std::vector<PlaneMatch> matches = associate(tgt, points, T, final_width);
  const Lever lever = leverOf(matches, T, 1e-6);
  double sq = 0;
  for (const PlaneMatch& m : matches) {
    const double r = planeResidual(m, T);
    if (std::abs(r) < final_width) {
      sq += r * r;
      ++out.inliers;
    }
  }
  out.inlier_ratio = static_cast<double>(out.inliers) / static_cast<double>(points.size());
  out.rms_m = out.inliers > 0 ? std::sqrt(sq / static_cast<double>(out.inliers)) : 0;
  out.noise_sigma_m = sigma;
  const NormalEquations eq = accumulatePointToPlane(matches, T, lever.pivot, final_width);
  out.constraint = analyseConstraint(eq, sigma, prior, lever.radius_m, fullMotion());
  if (out.inliers < config.min_matches) out.converged = false;
  out.T_target_source = translation(tgt.origin) * T * translation(-source.origin);
  out.T_target_source.makeAffine();
  return out;
}

CloudRegistrationResult registerClouds(const PointCloud& target, const PointCloud& source,
                                       const Pose& T_target_source_initial,
                                       const CloudRegistrationConfig& config) {
  return registerClouds(CloudTarget(target, config), source, T_target_source_initial, config);
}

}  // namespace sw
