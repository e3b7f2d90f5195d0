#include "core/align/PointToPlane.h"

#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/util/Statistics.h"

namespace sw {

Pose applyIncrement(const Vector6d& delta, const Eigen::Vector3d& pivot, const Pose& T) {
  const Eigen::Vector3d omega = delta.head<3>();
  const double angle = omega.norm();
  const Eigen::Matrix3d R = angle > 0 ? Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix()
                                      : Eigen::Matrix3d::Identity();
  Pose D = Pose::Identity();
  D.linear() = R;
  D.translation() = pivot + delta.tail<3>() - R * pivot;
  Pose out = D * T;
  out.makeAffine();
  return out;
}

Vector6d incrementBetween(const Pose& from, const Pose& to, const Eigen::Vector3d& pivot) {
  const Pose D = to * from.inverse();
  const Eigen::AngleAxisd aa(D.linear());
  Vector6d delta;
  delta.head<3>() = aa.angle() * aa.axis();
  delta.tail<3>() = D.translation() - pivot + D.linear() * pivot;
  return delta;
}

double planeResidual(const PlaneMatch& m, const Pose& T_world_sensor) {
  const Eigen::Vector3d x = T_world_sensor * m.p_sensor.cast<double>();
  return m.n_world.cast<double>().dot(x - m.q_world);
}

double robustResidualSigma(const std::vector<PlaneMatch>& matches, const Pose& T, double width) {
  std::vector<double> r;
  r.reserve(matches.size());
  for (const PlaneMatch& m : matches) {
    const double a = std::abs(planeResidual(m, T));
    if (a < width) r.push_back(a);
  }
  return 1.4826 * median(std::move(r));
}

Lever leverOf(const std::vector<PlaneMatch>& matches, const Pose& T, double min_radius_m) {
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
  l.radius_m = std::max(std::sqrt(sq / static_cast<double>(matches.size())), min_radius_m);
  return l;
}

NormalEquations accumulatePointToPlane(const std::vector<PlaneMatch>& matches,
                                       const Pose& T_world_sensor, const Eigen::Vector3d& pivot,
                                       double kernel_width_m) {
  constexpr std::size_t kChunk = 2048;
  const std::size_t chunks = (matches.size() + kChunk - 1) / kChunk;
  std::vector<NormalEquations> partial(chunks);
  const double inv_c2 = 1.0 / (kernel_width_m * kernel_width_m);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t k) {
    NormalEquations& e = partial[k];
    const std::size_t end = std::min(matches.size(), (k + 1) * kChunk);
    for (std::size_t i = k * kChunk; i < end; ++i) {
      const PlaneMatch& m = matches[i];
      const Eigen::Vector3d x = T_world_sensor * m.p_sensor.cast<double>();
      const Eigen::Vector3d n = m.n_world.cast<double>();
      const double r = n.dot(x - m.q_world);
      const double u2 = r * r * inv_c2;
      if (!(u2 < 1.0)) continue;
      const double w = (1 - u2) * (1 - u2);
      Vector6d J;
      J.head<3>() = (x - pivot).cross(n);
      J.tail<3>() = n;
      e.H.noalias() += w * J * J.transpose();
      e.g += w * r * J;
      e.weighted_sq += w * r * r;
      e.weight_sum += w;
      ++e.inliers;
    }
  });
  NormalEquations sum;
  for (const NormalEquations& e : partial) {
    sum.H += e.H;
    sum.g += e.g;
    sum.weighted_sq += e.weighted_sq;
    sum.weight_sum += e.weight_sum;
    sum.inliers += e.inliers;
  }
  return sum;
}

Matrix6d isotropicInformation(double sigma_rotation_rad, double sigma_translation_m) {
  Matrix6d info = Matrix6d::Zero();
  info.diagonal().head<3>().setConstant(1.0 / (sigma_rotation_rad * sigma_rotation_rad));
  info.diagonal().tail<3>().setConstant(1.0 / (sigma_translation_m * sigma_translation_m));
  return info;
}

MotionBasis fullMotion() {
  return Matrix6d::Identity();
}

MotionBasis motionHoldingTilt(const Eigen::Vector3d& up_world) {
  MotionBasis B = MotionBasis::Zero(6, 4);
  B.block<3, 1>(0, 0) = up_world.normalized();
  B.block<3, 3>(3, 1) = Eigen::Matrix3d::Identity();
  return B;
}

Vector6d solveStep(const NormalEquations& data, double noise_sigma_m, const PosePrior& prior,
                   const Pose& T_world_sensor, const Eigen::Vector3d& pivot,
                   const MotionBasis& basis) {
  const double inv_var = 1.0 / (noise_sigma_m * noise_sigma_m);
  const Vector6d xi = incrementBetween(prior.T_world_sensor, T_world_sensor, pivot);
  const Matrix6d A = data.H * inv_var + prior.information;
  const Vector6d b = -(data.g * inv_var + prior.information * xi);
  // A is symmetric positive definite whenever the prior has full rank; LDLT also copes with a
  // semi-definite A (no prior, degenerate data) without producing NaN.
  const Eigen::VectorXd c = (basis.transpose() * A * basis).ldlt().solve(basis.transpose() * b);
  const Vector6d delta = basis * c;
  return delta.allFinite() ? delta : Vector6d::Zero();
}

Constraint analyseConstraint(const NormalEquations& data, double noise_sigma_m,
                             const PosePrior& prior, double lever_m, const MotionBasis& basis) {
  // Normalised coordinates u = D delta, D = diag(lever x3, 1 x3): r = J D^-1 u.
  Vector6d d_inv;
  d_inv << 1 / lever_m, 1 / lever_m, 1 / lever_m, 1, 1, 1;
  const Matrix6d S = d_inv.asDiagonal();
  const Matrix6d H = S * data.H * S / (noise_sigma_m * noise_sigma_m);
  const Matrix6d L = S * prior.information * S;
  // An orthonormal basis of the allowed increments in normalised coordinates.
  const Eigen::HouseholderQR<MotionBasis> qr(S.inverse() * basis);
  const MotionBasis Q = qr.householderQ() * MotionBasis::Identity(6, basis.cols());
  const Eigen::MatrixXd Hq = Q.transpose() * H * Q, Lq = Q.transpose() * L * Q;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Hq);
  Constraint c;
  c.eigenvalues = eig.eigenvalues().cwiseMax(0.0);
  c.weakest_direction = Q * eig.eigenvectors().col(0);
  const auto k = static_cast<Eigen::Index>(basis.cols());
  const double smallest = c.eigenvalues(0), largest = c.eigenvalues(k - 1);
  c.weakest_sigma_m =
      smallest > 0 ? 1 / std::sqrt(smallest) : std::numeric_limits<double>::infinity();
  c.condition = smallest > 0 ? largest / smallest : std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < k; ++j) {
    const Eigen::VectorXd e = eig.eigenvectors().col(j);
    if (c.eigenvalues(j) < e.dot(Lq * e)) ++c.weak_directions;
  }
  return c;
}

}  // namespace sw
