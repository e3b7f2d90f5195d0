#include "core/align/FrameAlignment.h"

#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sw {
namespace {

// Every stride-th measurement, so that at most `max_rays` remain.
Measurements thinned(const Measurements& all, std::size_t max_rays) {
  if (max_rays == 0 || all.size() <= max_rays) return all;
  const std::size_t stride = (all.size() + max_rays - 1) / max_rays;
  Measurements m;
  m.rays.max_range_m = all.rays.max_range_m;
  for (std::size_t i = 0; i < all.size(); i += stride) {
    m.rays.origins_sensor.push_back(all.rays.origins_sensor[i]);
    m.rays.directions_sensor.push_back(all.rays.directions_sensor[i]);
    m.range_m.push_back(all.range_m[i]);
  }
  return m;
}

// Pairs each measurement whose ray hits the model with the plane there.
std::vector<PlaneMatch> associate(const TsdVolume& model, const Measurements& m,
                                  const Pose& T_world_sensor, double min_cos_incidence) {
  const RaycastResult cast = raycast(model, T_world_sensor, m.rays);
  const Eigen::Matrix3f R = T_world_sensor.linear().cast<float>();
  std::vector<PlaneMatch> matches;
  matches.reserve(cast.hits);
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (!cast.hit[i]) continue;
    const Eigen::Vector3f d_world = R * m.rays.directions_sensor[i];
    const Eigen::Vector3f& n = cast.normals_world[i];
    if (!(std::abs(n.dot(d_world)) >= static_cast<float>(min_cos_incidence))) continue;
    matches.push_back({m.point(i), cast.points_world[i], n});
  }
  return matches;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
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

struct Frame {
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  double lever_m = 1;
};

// Centroid of the matched points in the world, and their RMS distance from it.
Frame frameOf(const std::vector<PlaneMatch>& matches, const Pose& T) {
  Frame f;
  if (matches.empty()) {
    f.pivot = T.translation();
    return f;
  }
  for (const PlaneMatch& m : matches)
    f.pivot += T * m.p_sensor.cast<double>();
  f.pivot /= static_cast<double>(matches.size());
  double sq = 0;
  for (const PlaneMatch& m : matches)
    sq += (T * m.p_sensor.cast<double>() - f.pivot).squaredNorm();
  f.lever_m = std::max(std::sqrt(sq / static_cast<double>(matches.size())), 1e-3);
  return f;
}

// Mean truncated squared distance of the points in the model, in units of the truncation:
// 0 when every point lies on the surface, 1 when none is near an observed one.
double fieldCost(const TsdVolume& model, const std::vector<Eigen::Vector3f>& points_sensor,
                 const Pose& T_world_sensor) {
  double sum = 0;
  for (const Eigen::Vector3f& p : points_sensor) {
    const Voxel v =
        model.voxel(model.nearestVoxel(model.toVolume(T_world_sensor * p.cast<double>())));
    const double d = v.observed() ? std::min(std::abs(static_cast<double>(v.tsd())), 1.0) : 1.0;
    sum += d * d;
  }
  return points_sensor.empty() ? 1.0 : sum / static_cast<double>(points_sensor.size());
}

// Grid search over a shift along and a turn about the least constrained translation of `data`
// (the shaft axis), each step moving the points by the same distance. Returns the best pose, or
// T itself when no candidate is clearly better.
Pose searchWeakDirections(const TsdVolume& model, const Measurements& measurements,
                          const NormalEquations& data, const Frame& frame, const Pose& T,
                          const FrameAlignConfig& config, double* shift_m) {
  *shift_m = 0;
  const Measurements sample = thinned(measurements, config.search_points);
  std::vector<Eigen::Vector3f> points(sample.size());
  for (std::size_t i = 0; i < sample.size(); ++i)
    points[i] = sample.point(i);
  // The least constrained translation is the shaft axis (wall normals are perpendicular to it);
  // the directions searched are a shift along it and a turn about it through the pivot.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(data.H.bottomRightCorner<3, 3>());
  const Eigen::Vector3d axis = eig.eigenvectors().col(0);
  Vector6d shift, turn;
  shift << Eigen::Vector3d::Zero(), axis;
  turn << (config.hold_tilt ? config.up_world.normalized() : axis), Eigen::Vector3d::Zero();
  // Each direction scaled so that a unit step moves the sample points by 1 m RMS.
  auto unitDisplacement = [&](const Vector6d& d) {
    double sq = 0;
    for (const Eigen::Vector3f& p : points) {
      const Eigen::Vector3d x = T * p.cast<double>() - frame.pivot;
      sq += (d.head<3>().cross(x) + d.tail<3>()).squaredNorm();
    }
    const double rms = std::sqrt(sq / static_cast<double>(std::max<std::size_t>(points.size(), 1)));
    return rms > 0 ? Vector6d(d / rms) : d;
  };
  const Vector6d e1 = unitDisplacement(shift);
  const Vector6d e2 = unitDisplacement(turn);
  const double step = 0.8 * model.config().truncation_m;
  const int n = static_cast<int>(std::ceil(config.search_extent_m / step));
  const int side = 2 * n + 1;
  std::vector<double> cost(static_cast<std::size_t>(side * side));
  tbb::parallel_for(0, side * side, [&](int k) {
    const double a = (k / side - n) * step, b = (k % side - n) * step;
    cost[static_cast<std::size_t>(k)] =
        fieldCost(model, points, applyIncrement(a * e1 + b * e2, frame.pivot, T));
  });
  const auto centre = static_cast<std::size_t>(n * side + n);
  std::size_t best = centre;
  for (std::size_t k = 0; k < cost.size(); ++k)
    if (cost[k] < cost[best]) best = k;
  if (!(cost[best] < (1 - config.search_min_gain) * cost[centre])) return T;
  const double a = (static_cast<int>(best) / side - n) * step;
  const double b = (static_cast<int>(best) % side - n) * step;
  *shift_m = std::hypot(a, b);
  return applyIncrement(a * e1 + b * e2, frame.pivot, T);
}

}  // namespace

void FrameAlignConfig::validate() const {
  if (stages.empty()) throw std::invalid_argument("alignment needs at least one stage");
  for (const AlignStage& s : stages)
    if (!(s.kernel_width_m > 0))
      throw std::invalid_argument("every alignment stage needs a kernel width > 0");
  if (max_iterations < 1) throw std::invalid_argument("alignment needs >= 1 iteration per stage");
  if (search_extent_m > 0 && (search_points == 0 || search_after_stage >= stages.size()))
    throw std::invalid_argument("the alignment search needs points and an existing stage");
  if (!(min_noise_m > 0) || !(converged_step_m > 0) || !(kernel_sigmas > 0))
    throw std::invalid_argument("alignment noise floor, step and kernel sigmas must be > 0");
  if (hold_tilt && !(up_world.norm() > 0))
    throw std::invalid_argument("alignment holding tilt needs an up direction");
  if (!(max_incidence_deg > 0 && max_incidence_deg <= 90))
    throw std::invalid_argument("alignment max incidence must be in (0, 90] degrees");
}

FrameAlignment alignFrame(const TsdVolume& model, const Measurements& measurements,
                          const PosePrior& prior, const FrameAlignConfig& config) {
  config.validate();
  const MotionBasis basis = config.hold_tilt ? motionHoldingTilt(config.up_world) : fullMotion();
  const double min_cos = std::cos(config.max_incidence_deg * std::numbers::pi / 180);
  FrameAlignment out;
  out.T_world_sensor = prior.T_world_sensor;
  Pose T = prior.T_world_sensor;
  double previous_width = 0;
  std::vector<PlaneMatch> matches;
  Frame frame;
  double width = 0, sigma = config.min_noise_m;
  bool searched = config.search_extent_m <= 0;
  for (std::size_t stage_index = 0; stage_index < config.stages.size(); ++stage_index) {
    const AlignStage& stage = config.stages[stage_index];
    const Measurements m = thinned(measurements, stage.max_rays);
    out.rays = m.size();
    matches = associate(model, m, T, min_cos);
    out.matches = matches.size();
    frame = frameOf(matches, T);
    width = stage.kernel_width_m;
    if (previous_width > width) {
      // Noisier data than the stage expects: widen its kernel, never beyond the last stage's.
      const double s = robustSigma(matches, T, previous_width);
      width = std::clamp(config.kernel_sigmas * s, width, previous_width);
    }
    previous_width = width;
    bool stage_converged = false;
    for (int it = 0; it < config.max_iterations; ++it) {
      const NormalEquations eq = accumulatePointToPlane(matches, T, frame.pivot, width);
      if (eq.inliers < config.min_matches) break;
      sigma = std::max(robustSigma(matches, T, width), config.min_noise_m);
      const Vector6d delta = solveStep(eq, sigma, prior, T, frame.pivot, basis);
      T = applyIncrement(delta, frame.pivot, T);
      ++out.iterations;
      if (delta.head<3>().norm() * frame.lever_m + delta.tail<3>().norm() <
          config.converged_step_m) {
        stage_converged = true;
        break;
      }
    }
    // The coarse stages only bring the pose into the fine stages' reach; they need not settle.
    out.converged = stage_converged;
    if (!searched && stage_index == config.search_after_stage &&
        matches.size() >= config.min_matches) {
      searched = true;
      const NormalEquations eq = accumulatePointToPlane(matches, T, frame.pivot, width);
      T = searchWeakDirections(model, measurements, eq, frame, T, config, &out.search_shift_m);
    }
  }
  out.T_world_sensor = T;
  out.kernel_width_m = width;

  // Quality at the final pose, against the last stage's planes (after the last update).
  double sq = 0;
  std::size_t inliers = 0;
  for (const PlaneMatch& m : matches) {
    const double r = planeResidual(m, T);
    if (std::abs(r) < width) {
      sq += r * r;
      ++inliers;
    }
  }
  out.inliers = inliers;
  out.inlier_ratio =
      out.rays > 0 ? static_cast<double>(inliers) / static_cast<double>(out.rays) : 0;
  out.rms_m = inliers > 0 ? std::sqrt(sq / static_cast<double>(inliers)) : 0;
  out.noise_sigma_m = sigma;
  const NormalEquations eq = accumulatePointToPlane(matches, T, frame.pivot, width);
  out.constraint = analyseConstraint(eq, sigma, prior, frame.lever_m, basis);
  if (inliers < config.min_matches) out.converged = false;
  return out;
}

}  // namespace sw
