#pragma once
// Robust point-to-plane Gauss-Newton with a Gaussian prior on the pose: the numerical core of
// the alignment (METHOD.md, "Alignment").
//
// The unknown is a left increment of the pose, T <- exp(delta) * T, with delta = (omega, v): a
// rotation omega (radians, axis times angle, world frame) about a pivot point and a translation v
// (metres, world frame). Rotating about a pivot near the measured points, rather than about the
// world origin, keeps the normal matrix well conditioned when coordinates are mine-grid metres.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/geometry/Pose.h"

namespace sw {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// exp(delta) about `pivot`, applied on the left of T.
Pose applyIncrement(const Vector6d& delta, const Eigen::Vector3d& pivot, const Pose& T);
// The increment that takes `from` to `to` about `pivot`: applyIncrement(d, pivot, from) == to.
Vector6d incrementBetween(const Pose& from, const Pose& to, const Eigen::Vector3d& pivot);

// One measured point and the plane it should lie on.
struct PlaneMatch {
  Eigen::Vector3f p_sensor;  // measured point, sensor frame
  Eigen::Vector3d q_world;   // a point of the plane, world frame
  Eigen::Vector3f n_world;   // unit plane normal, world frame
};

// Sums over the matches with Tukey's biweight: w(r) = (1 - (r/c)^2)^2 for |r| < c, else 0.
struct NormalEquations {
  Matrix6d H = Matrix6d::Zero();  // sum w J^T J (unscaled by the noise)
  Vector6d g = Vector6d::Zero();  // sum w J^T r
  double weighted_sq = 0;         // sum w r^2
  double weight_sum = 0;
  std::size_t inliers = 0;  // matches with |r| < c
};

// Residual of one match at T_world_sensor: n . (T p - q), metres.
double planeResidual(const PlaneMatch& m, const Pose& T_world_sensor);

// Robust standard deviation (1.4826 MAD about zero) of the residuals within `width` at T.
double robustResidualSigma(const std::vector<PlaneMatch>& matches, const Pose& T, double width);

// The centroid of the matched points at T, and their RMS distance from it (at least
// `min_radius_m`): the pivot that keeps the normal matrix well conditioned, and the lever arm at
// which a rotation is compared with a translation.
struct Lever {
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  double radius_m = 1;
};
Lever leverOf(const std::vector<PlaneMatch>& matches, const Pose& T, double min_radius_m);

// Deterministic for any number of threads (fixed chunks, fixed order of the partial sums).
NormalEquations accumulatePointToPlane(const std::vector<PlaneMatch>& matches,
                                       const Pose& T_world_sensor, const Eigen::Vector3d& pivot,
                                       double kernel_width_m);

// A Gaussian prior on the pose: T ~ exp(xi) * T_predicted with xi ~ N(0, information^-1), about
// the same pivot as the data.
struct PosePrior {
  Pose T_world_sensor = Pose::Identity();
  Matrix6d information = Matrix6d::Zero();
};

// The prior's information for independent standard deviations of rotation (radians, each axis)
// and translation (metres, each axis).
Matrix6d isotropicInformation(double sigma_rotation_rad, double sigma_translation_m);

// The increments a solve may make: delta = basis * c. All six (the identity), or fewer.
using MotionBasis = Eigen::Matrix<double, 6, Eigen::Dynamic>;
MotionBasis fullMotion();
// Translation and the rotation about `up_world` only: the roll and pitch a navigation system
// measures against gravity are kept.
MotionBasis motionHoldingTilt(const Eigen::Vector3d& up_world);

// One Gauss-Newton step: minimises sum w r^2 / sigma^2 + xi^T Lambda xi over delta = basis * c,
// linearised at T. `noise_sigma_m` scales the data against the prior.
Vector6d solveStep(const NormalEquations& data, double noise_sigma_m, const PosePrior& prior,
                   const Pose& T_world_sensor, const Eigen::Vector3d& pivot,
                   const MotionBasis& basis);

// How well the data alone fixes each direction of the pose it may move in, compared with the
// prior.
struct Constraint {
  // Eigenvalues of the data's information (H / sigma^2) within the basis, ascending, after
  // expressing rotations as displacements at `lever_m` (so that all are in m^-2 and comparable).
  Eigen::VectorXd eigenvalues;
  Vector6d weakest_direction = Vector6d::Zero();  // unit, (rotation * lever, translation)
  double weakest_sigma_m = 0;                     // standard deviation the data allows along it
  double condition = 0;                           // largest / smallest eigenvalue
  int weak_directions = 0;  // directions in which the prior knows more than the data
};
Constraint analyseConstraint(const NormalEquations& data, double noise_sigma_m,
                             const PosePrior& prior, double lever_m, const MotionBasis& basis);

}  // namespace sw
