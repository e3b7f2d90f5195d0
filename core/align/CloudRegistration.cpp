#include "core/align/CloudRegistration.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/align/CloudKdTree.h"

namespace sw {

struct CloudTarget::Data {
  Eigen::Vector3d origin;               // of the target cloud; all below is relative to it
  CloudKdTree planes;                   // target points with a reliable normal
  std::vector<Eigen::Vector3f> normal;  // unit, one per point of `planes`
  std::size_t size = 0;                 // finite target points
  double spacing_m = 0;                 // median nearest-neighbour distance
  double diagonal_m = 0;                // of the bounding box
};

namespace {

std::vector<Eigen::Vector3f> finitePoints(const PointCloud& cloud, std::size_t max_points) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(cloud.size());
  for (const Eigen::Vector3f& p : cloud.points)
    if (p.allFinite()) out.push_back(p);
  if (max_points > 0 && out.size() > max_points) {
    // Every stride-th point: even over the cloud and the same on every run.
    const std::size_t stride = (out.size() + max_points - 1) / max_points;
    std::size_t j = 0;
    for (std::size_t i = 0; i < out.size(); i += stride)
      out[j++] = out[i];
    out.resize(j);
  }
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

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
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

// PCA of each point's k nearest neighbours: the normal is the direction of least variance.
// Reliable when that variance is small against the middle one (a plane, not a line or a blob).
void estimateNormals(const CloudKdTree& tree, const CloudRegistrationConfig& config,
                     std::vector<Eigen::Vector3f>* normal, std::vector<std::uint8_t>* reliable) {
  normal->assign(tree.size(), Eigen::Vector3f::Zero());
  reliable->assign(tree.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tree.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      std::vector<CloudNeighbour> nb;
                      for (std::size_t i = range.begin(); i < range.end(); ++i) {
                        const Eigen::Vector3f& p = tree.point(i);
                        tree.nearestK(p, config.normal_neighbours, &nb);
                        // Coordinates relative to the point itself keep the sums well scaled.
                        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
                        Eigen::Matrix3d sq = Eigen::Matrix3d::Zero();
                        for (const CloudNeighbour& n : nb) {
                          const Eigen::Vector3d x = (tree.point(n.index) - p).cast<double>();
                          mean += x;
                          sq.noalias() += x * x.transpose();
                        }
                        const auto count = static_cast<double>(nb.size());
                        mean /= count;
                        const Eigen::Matrix3d cov = sq / count - mean * mean.transpose();
                        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
                        const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
                        (*normal)[i] = eig.eigenvectors().col(0).cast<float>();
                        (*reliable)[i] =
                            lambda(1) > 0 && lambda(0) <= config.max_thickness_ratio * lambda(1);
                      }
                    });
}

std::unique_ptr<CloudTarget::Data> prepareTarget(const PointCloud& target,
                                                 const CloudRegistrationConfig& config) {
  config.validate();
  std::vector<Eigen::Vector3f> points = finitePoints(target, 0);
  if (points.size() <= config.normal_neighbours)
    throw std::invalid_argument("cloud registration: the target has " +
                                std::to_string(points.size()) +
                                " finite points, fewer than the normal neighbourhood needs");
  const CloudKdTree all(points);
  std::vector<Eigen::Vector3f> normal;
  std::vector<std::uint8_t> reliable;
  estimateNormals(all, config, &normal, &reliable);
  std::vector<Eigen::Vector3f> plane_points, plane_normals;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (reliable[i]) {
      plane_points.push_back(points[i]);
      plane_normals.push_back(normal[i]);
    }
  if (plane_points.size() < config.min_matches)
    throw std::invalid_argument("cloud registration: the target has only " +
                                std::to_string(plane_points.size()) +
                                " points with a reliable normal");
  auto data = std::make_unique<CloudTarget::Data>(CloudTarget::Data{
      target.origin, CloudKdTree(std::move(plane_points)), std::move(plane_normals), points.size(),
      medianSpacing(all), diagonal(points)});
  if (!(data->spacing_m > 0))
    throw std::invalid_argument("cloud registration: the target's points all coincide");
  return data;
}

// Pairs each source point with its nearest reliable target point closer than `width`, in
// source order, whatever the number of threads.
std::vector<PlaneMatch> associate(const CloudTarget::Data& target,
                                  const std::vector<Eigen::Vector3f>& source, const Pose& T,
                                  double width) {
  std::vector<std::int64_t> nearest(source.size(), -1);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, source.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      CloudNeighbour n;
                      for (std::size_t i = range.begin(); i < range.end(); ++i)
                        // In double: the two origins may be far apart.
                        if (target.planes.nearest((T * source[i].cast<double>()).cast<float>(),
                                                  static_cast<float>(width), &n))
                          nearest[i] = n.index;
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

// Robust standard deviation (1.4826 MAD about zero) of the residuals within `width`.
double robustSigma(const std::vector<PlaneMatch>& matches, const Pose& T, double width) {
  std::vector<double> r;
  r.reserve(matches.size());
  for (const PlaneMatch& m : matches) {
    const double a = std::abs(planeResidual(m, T));
    if (a < width) r.push_back(a);
  }
  return 1.4826 * median(std::move(r));
}

struct Lever {
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  double radius_m = 1;
};

// Centroid of the matched source points in the target, and their RMS distance from it.
Lever leverOf(const std::vector<PlaneMatch>& matches, const Pose& T) {
  Lever l;
  if (matches.empty()) {
    l.pivot = T.translation();
    return l;
  }
  for (const PlaneMatch& m : matches)
    l.pivot += T * m.p_sensor.cast<double>();
  l.pivot /= static_cast<double>(matches.size());
  double sq = 0;
  for (const PlaneMatch& m : matches)
    sq += (T * m.p_sensor.cast<double>() - l.pivot).squaredNorm();
  l.radius_m = std::max(std::sqrt(sq / static_cast<double>(matches.size())), 1e-6);
  return l;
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
  const std::vector<Eigen::Vector3f> points = finitePoints(source, config.max_source_points);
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

  const double final_width = config.final_kernel_m > 0
                                 ? config.final_kernel_m
                                 : config.final_kernel_spacings * tgt.spacing_m;
  const double start_width = std::max(
      final_width, config.start_kernel_m > 0 ? config.start_kernel_m
                                             : config.start_kernel_fraction * diagonal(points));
  const double step_m =
      config.converged_step_m > 0 ? config.converged_step_m : 0.01 * tgt.spacing_m;
  // The data's weight against the prior is capped as if residuals were never below this.
  const double noise_floor_m = 0.05 * tgt.spacing_m;
  out.start_kernel_m = start_width;
  out.final_kernel_m = final_width;

  double sigma = noise_floor_m;
  for (std::size_t stage = 0; stage < config.stages; ++stage) {
    const double f =
        config.stages > 1 ? static_cast<double>(stage) / static_cast<double>(config.stages - 1) : 1;
    const double width = start_width * std::pow(final_width / start_width, f);
    bool stage_converged = false;
    for (int it = 0; it < config.max_iterations; ++it) {
      const std::vector<PlaneMatch> matches = associate(tgt, points, T, width);
      const Lever lever = leverOf(matches, T);
      const NormalEquations eq = accumulatePointToPlane(matches, T, lever.pivot, width);
      if (eq.inliers < config.min_matches) break;
      sigma = std::max(robustSigma(matches, T, width), noise_floor_m);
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
  const std::vector<PlaneMatch> matches = associate(tgt, points, T, final_width);
  const Lever lever = leverOf(matches, T);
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
