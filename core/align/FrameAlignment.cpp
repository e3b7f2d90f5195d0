#include "core/align/FrameAlignment.h"

#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/util/Statistics.h"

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

// The measured points (sensor frame) of thinned(all, max_points).
std::vector<Eigen::Vector3f> thinnedPoints(const Measurements& all, std::size_t max_points) {
  const Measurements sample = thinned(all, max_points);
  std::vector<Eigen::Vector3f> points(sample.size());
  for (std::size_t i = 0; i < sample.size(); ++i)
    points[i] = sample.point(i);
  return points;
}

// Pairs each measurement whose ray hits the model with the plane there; with window > 0 each
// ray is marched only within `window` of its measured range. `cast` is scratch memory.
std::vector<PlaneMatch> associate(const RaycastIndex& model, const Measurements& m,
                                  const Pose& T_world_sensor, double min_cos_incidence,
                                  double window, RaycastResult& cast) {
  RaycastConfig rc;
  std::vector<float> start, end;
  if (window > 0) {
    const auto w = static_cast<float>(window);
    start.resize(m.size());
    end.resize(m.size());
    for (std::size_t i = 0; i < m.size(); ++i) {
      start[i] = m.range_m[i] - w;
      end[i] = m.range_m[i] + w;
    }
    rc.start_range_m = start;
    rc.end_range_m = end;
  }
  raycast(model, T_world_sensor, m.rays, rc, cast);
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

// Truncated squared distance of each point in the model, in units of the truncation: 0 on the
// surface, 1 in observed free space or rock. NaN where the model has no observation.
void fieldCosts(const TsdVolume& model, const std::vector<Eigen::Vector3f>& points_sensor,
                const Pose& T_world_sensor, std::vector<double>& out) {
  out.resize(points_sensor.size());
  for (std::size_t i = 0; i < points_sensor.size(); ++i) {
    const Eigen::Vector3d x = T_world_sensor * points_sensor[i].cast<double>();
    const Voxel v = model.voxel(model.nearestVoxel(model.toVolume(x)));
    const double d = std::min(std::abs(static_cast<double>(v.tsd())), 1.0);
    out[i] = v.observed() ? d * d : std::numeric_limits<double>::quiet_NaN();
  }
}

// A candidate against a base pose, point by point: the mean cost and how many standard errors
// of the paired differences it lies below the base (positive: the candidate fits better).
struct Comparison {
  double cost = 0;
  double gain_sigmas = 0;
};

// Only points the model observed at the base pose are scored, and a candidate that moves one
// where the model has no observation pays the full cost: near the end of the reference's
// coverage, moving points onto the wall it did observe must not look like a better fit.
Comparison compare(const std::vector<double>& base, const std::vector<double>& candidate) {
  double sum_c = 0, sum_d = 0, sum_dd = 0;
  std::size_t scored = 0;
  for (std::size_t i = 0; i < base.size(); ++i) {
    if (std::isnan(base[i])) continue;
    const double c = std::isnan(candidate[i]) ? 1.0 : candidate[i];
    const double d = base[i] - c;
    sum_c += c;
    sum_d += d;
    sum_dd += d * d;
    ++scored;
  }
  const auto n = static_cast<double>(std::max<std::size_t>(scored, 1));
  const double mean = sum_d / n;
  const double se = std::sqrt(std::max(sum_dd / n - mean * mean, 0.0) / n);
  return {sum_c / n, se > 0 ? mean / se : 0.0};
}

struct SearchOutcome {
  Pose T_world_sensor;
  double shift_m = 0, turn_m = 0;  // how far the chosen candidate moves the points, each way
  // Unit-displacement directions (delta space) searched, and whether the cost shows a minimum
  // along each: a direction without one is not constrained by this frame.
  Vector6d shift = Vector6d::Zero(), turn = Vector6d::Zero();
  bool shift_constrained = true, turn_constrained = true;
};

// Grid search over a shift along and a turn about the least constrained translation of `data`
// (the shaft axis), each step moving the points by the same distance, scored by the points'
// truncated distances in the model. The pose moves only to a candidate that is significantly
// and clearly better than the start; a featureless stretch scores alike everywhere. Then, along
// a direction the search did not move in, the cost at one and two steps either side of the
// chosen pose tells whether the frame constrains it at all.
SearchOutcome searchWeakDirections(const TsdVolume& model, const Measurements& measurements,
                                   const NormalEquations& data, const Lever& lever, const Pose& T,
                                   const FrameAlignConfig& config, double extent_m) {
  SearchOutcome out;
  out.T_world_sensor = T;

  const std::vector<Eigen::Vector3f> points = thinnedPoints(measurements, config.search_points);
  // Wall normals are perpendicular to the shaft axis, so it is the least constrained translation.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(data.H.bottomRightCorner<3, 3>());
  const Eigen::Vector3d axis = eig.eigenvectors().col(0);
  // Each direction scaled so that a unit step moves the sample points by 1 m RMS.
  auto unitDisplacement = [&](const Vector6d& d) {
    double sq = 0;
    for (const Eigen::Vector3f& p : points) {
      const Eigen::Vector3d x = T * p.cast<double>() - lever.pivot;
      sq += (d.head<3>().cross(x) + d.tail<3>()).squaredNorm();
    }
    const double rms = std::sqrt(sq / static_cast<double>(std::max<std::size_t>(points.size(), 1)));
    return rms > 0 ? Vector6d(d / rms) : d;
  };
  out.shift << Eigen::Vector3d::Zero(), axis;
  out.turn << (config.hold_tilt ? config.up_world.normalized() : axis), Eigen::Vector3d::Zero();
  out.shift = unitDisplacement(out.shift);
  out.turn = unitDisplacement(out.turn);

  const double step = 0.8 * model.config().truncation_m;
  const int n = std::max(2, static_cast<int>(std::ceil(extent_m / step)));
  const int side = 2 * n + 1;
  auto poseAt = [&](const Pose& from, double a, double b) {
    return applyIncrement(a * out.shift + b * out.turn, lever.pivot, from);
  };
  // Grid cell k: its shift and turn from the start (how far they move the points, metres).
  auto shiftOf = [&](std::size_t k) { return (static_cast<int>(k) / side - n) * step; };
  auto turnOf = [&](std::size_t k) { return (static_cast<int>(k) % side - n) * step; };
  std::vector<double> base;
  fieldCosts(model, points, T, base);
  std::vector<Comparison> grid(static_cast<std::size_t>(side * side));
  tbb::parallel_for(std::size_t{0}, grid.size(), [&](std::size_t k) {
    std::vector<double> c;
    fieldCosts(model, points, poseAt(T, shiftOf(k), turnOf(k)), c);
    grid[k] = compare(base, c);
  });
  const auto centre = static_cast<std::size_t>(n * side + n);
  // `base_cost` is the start's, compare(base, base).cost.
  auto muchLower = [&](double cost, double base_cost) {
    return cost < (1 - config.search_min_gain) * base_cost;
  };
  auto clearlyBetter = [&](const Comparison& c, double base_cost) {
    return c.gain_sigmas > config.search_significance && muchLower(c.cost, base_cost);
  };
  std::size_t best = centre;
  for (std::size_t k = 0; k < grid.size(); ++k)
    if (clearlyBetter(grid[k], grid[centre].cost) && grid[k].cost < grid[best].cost) best = k;
  if (best == centre) {
    // Axial features (a bunton's faces) are a few percent of the points, so a pose 5 cm better
    // may fall short of the significance on the grid's sample alone: the grid's lowest candidate
    // is judged again on four times as many points.
    const auto lowest = static_cast<std::size_t>(
        std::min_element(grid.begin(), grid.end(),
                         [](const Comparison& x, const Comparison& y) { return x.cost < y.cost; }) -
        grid.begin());
    if (lowest != centre && muchLower(grid[lowest].cost, grid[centre].cost)) {
      const std::vector<Eigen::Vector3f> check =
          thinnedPoints(measurements, 4 * config.search_points);
      std::vector<double> check_base, check_lowest;
      fieldCosts(model, check, T, check_base);
      fieldCosts(model, check, poseAt(T, shiftOf(lowest), turnOf(lowest)), check_lowest);
      if (clearlyBetter(compare(check_base, check_lowest), compare(check_base, check_base).cost))
        best = lowest;
    }
  }
  const double a = shiftOf(best);
  const double b = turnOf(best);
  out.shift_m = a;
  out.turn_m = b;
  out.T_world_sensor = poseAt(T, a, b);

  // Is there a minimum along each direction? Neighbours one and two steps away must fit
  // significantly worse than the chosen pose.
  fieldCosts(model, points, out.T_world_sensor, base);
  auto worseOn = [&](double sign, double da, double db) {
    for (double k : {1.0, 2.0}) {
      std::vector<double> c;
      fieldCosts(model, points, poseAt(out.T_world_sensor, sign * k * da, sign * k * db), c);
      if (-compare(base, c).gain_sigmas > config.search_significance) return true;
    }
    return false;
  };
  // A minimum needs both sides to rise: at the edge of the reference's coverage only one does.
  auto constrained = [&](double da, double db) {
    return worseOn(-1, da, db) && worseOn(1, da, db);
  };
  // A direction along which the search moved to a clearly better candidate is constrained by
  // the frame even when that candidate's neighbours do not confirm a minimum: holding it at the
  // prior would give the gain away (a first frame 12 cm off along the axis stayed there).
  out.shift_constrained = a != 0 || constrained(step, 0);
  out.turn_constrained = b != 0 || constrained(0, step);
  return out;
}

// How far the search looks: as far as the prior says the pose may be wrong (search_prior_sigmas
// of its largest standard deviation, a rotation counted at the points' lever arm), at most the
// configured extent.
double searchExtent(const PosePrior& prior, const Lever& lever, const FrameAlignConfig& config) {
  if (!(config.search_prior_sigmas > 0)) return config.search_extent_m;
  const Eigen::FullPivLU<Matrix6d> lu(prior.information);
  if (!lu.isInvertible()) return config.search_extent_m;
  const Vector6d variance = lu.inverse().diagonal();
  const double rotation = std::sqrt(variance.head<3>().maxCoeff()) * lever.radius_m;
  const double translation = std::sqrt(variance.tail<3>().maxCoeff());
  return std::min(config.search_extent_m,
                  config.search_prior_sigmas * std::max(rotation, translation));
}

// The basis without direction e (delta space), orthonormal.
MotionBasis withoutDirection(const MotionBasis& basis, const Vector6d& e) {
  const Vector6d u = e.normalized();
  const Eigen::MatrixXd projected = (Matrix6d::Identity() - u * u.transpose()) * basis;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(projected, Eigen::ComputeThinU);
  const Eigen::Index keep = (svd.singularValues().array() > 1e-9).count();
  return svd.matrixU().leftCols(keep);
}

// Moves T back to the prior along e (delta space), leaving the other directions.
Pose resetAlong(const Pose& T, const Vector6d& e, const PosePrior& prior,
                const Eigen::Vector3d& pivot) {
  const Vector6d xi = incrementBetween(prior.T_world_sensor, T, pivot);
  return applyIncrement(-(xi.dot(e) / e.squaredNorm()) * e, pivot, T);
}

// T with the rotation it gained over `from` reduced to its turn about `up` (the twist of the
// swing-twist decomposition), the points at `pivot` staying where they are: the roll and pitch of
// `from` are kept exactly, its heading and position are T's.
Pose keepingTiltOf(const Pose& from, const Pose& T, const Eigen::Vector3d& up,
                   const Eigen::Vector3d& pivot) {
  const Eigen::Vector3d u = up.normalized();
  const Eigen::Quaterniond gained(Eigen::Matrix3d(T.linear() * from.linear().transpose()));
  Eigen::Quaterniond twist(gained.w(), 0, 0, 0);
  twist.vec() = gained.vec().dot(u) * u;
  // Only a half turn about a level axis has no twist at all; it keeps `from`'s rotation.
  twist = twist.norm() > 1e-12 ? twist.normalized() : Eigen::Quaterniond::Identity();
  const Eigen::Matrix3d R = twist.toRotationMatrix() * from.linear();
  const Eigen::Matrix3d R_turn = R * T.linear().transpose();  // from T's rotation to the kept one
  Pose out = T;
  out.linear() = R;
  out.translation() = R_turn * (T.translation() - pivot) + pivot;
  return out;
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
  if (!(ray_window_m >= 0)) throw std::invalid_argument("alignment ray window must be >= 0");
  if (hold_tilt && !(up_world.norm() > 0))
    throw std::invalid_argument("alignment holding tilt needs an up direction");
  if (!(max_incidence_deg > 0 && max_incidence_deg <= 90))
    throw std::invalid_argument("alignment max incidence must be in (0, 90] degrees");
}

FrameAlignment alignFrame(const TsdVolume& model, const Measurements& measurements,
                          const PosePrior& prior, const FrameAlignConfig& config) {
  return alignFrame(RaycastIndex(model), measurements, prior, config);
}

FrameAlignment alignFrame(const RaycastIndex& model_index, const Measurements& measurements,
                          const PosePrior& prior, const FrameAlignConfig& config) {
  const TsdVolume& model = model_index.volume();
  config.validate();
  // All six directions are solved for even when the tilt is held, which the result then has
  // (keepingTiltOf): the reference's shear is taken up by a tilt, not by the heading (header).
  // The constraint is reported for the directions the result has.
  MotionBasis basis = fullMotion();
  MotionBasis result_basis = config.hold_tilt ? motionHoldingTilt(config.up_world) : fullMotion();
  const double min_cos = std::cos(config.max_incidence_deg * std::numbers::pi / 180);
  FrameAlignment out;
  out.T_world_sensor = prior.T_world_sensor;
  Pose T = prior.T_world_sensor;
  double previous_width = 0;
  std::vector<PlaneMatch> matches;
  RaycastResult cast;  // reused by every stage
  Lever lever;
  double width = 0, sigma = config.min_noise_m;
  bool search_ran = false;
  for (std::size_t stage_index = 0; stage_index < config.stages.size(); ++stage_index) {
    const AlignStage& stage = config.stages[stage_index];
    const Measurements m = thinned(measurements, stage.max_rays);
    out.rays = m.size();
    // Once the search has run, the pose is centimetres from right: march only near each range.
    matches = associate(model_index, m, T, min_cos, search_ran ? config.ray_window_m : 0.0, cast);
    out.matches = matches.size();
    lever = leverOf(matches, T, 1e-3);
    width = stage.kernel_width_m;
    if (previous_width > width) {
      // Noisier data than the stage expects: widen its kernel, never beyond the last stage's.
      const double s = robustResidualSigma(matches, T, previous_width);
      width = std::clamp(config.kernel_sigmas * s, width, previous_width);
    }
    previous_width = width;
    bool stage_converged = false;
    for (int it = 0; it < config.max_iterations; ++it) {
      const NormalEquations eq = accumulatePointToPlane(matches, T, lever.pivot, width);
      if (eq.inliers < config.min_matches) break;
      sigma = std::max(robustResidualSigma(matches, T, width), config.min_noise_m);
      const Vector6d delta = solveStep(eq, sigma, prior, T, lever.pivot, basis);
      T = applyIncrement(delta, lever.pivot, T);
      ++out.iterations;
      if (delta.head<3>().norm() * lever.radius_m + delta.tail<3>().norm() <
          config.converged_step_m) {
        stage_converged = true;
        break;
      }
    }
    // The coarse stages only bring the pose into the fine stages' reach; they need not settle.
    out.converged = stage_converged;
    if (config.search_extent_m > 0 && stage_index == config.search_after_stage &&
        matches.size() >= config.min_matches) {
      search_ran = true;
      const NormalEquations eq = accumulatePointToPlane(matches, T, lever.pivot, width);
      const SearchOutcome found = searchWeakDirections(model, measurements, eq, lever, T, config,
                                                       searchExtent(prior, lever, config));
      T = found.T_world_sensor;
      out.search_moved_m = std::hypot(found.shift_constrained ? found.shift_m : 0.0,
                                      found.turn_constrained ? found.turn_m : 0.0);
      // Directions the frame does not constrain keep the prior's value, and later stages do not
      // move along them on the noise of the normals.
      if (!found.shift_constrained) {
        out.axis_shift_held = true;
        T = resetAlong(T, found.shift, prior, lever.pivot);
        basis = withoutDirection(basis, found.shift);
        result_basis = withoutDirection(result_basis, found.shift);
      }
      if (!found.turn_constrained) {
        out.axis_turn_held = true;
        T = resetAlong(T, found.turn, prior, lever.pivot);
        basis = withoutDirection(basis, found.turn);
        result_basis = withoutDirection(result_basis, found.turn);
      }
    }
  }
  if (config.hold_tilt) T = keepingTiltOf(prior.T_world_sensor, T, config.up_world, lever.pivot);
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
  const NormalEquations eq = accumulatePointToPlane(matches, T, lever.pivot, width);
  out.constraint = analyseConstraint(eq, sigma, prior, lever.radius_m, result_basis);
  if (inliers < config.min_matches) out.converged = false;
  return out;
}

}  // namespace sw
