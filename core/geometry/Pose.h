#pragma once
// Rigid poses. `T_a_b` maps coordinates in frame b to frame a (DESIGN.md). In JSON a pose is 16
// numbers, the 4x4 matrix row by row.

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>

namespace sw {

using Pose = Eigen::Isometry3d;

std::array<double, 16> toRowMajor(const Pose& T);

// Builds a pose from 16 row-major numbers. Returns nullopt with `why` set when the numbers are
// not finite, the last row is not (0 0 0 1), or the rotation part is not orthonormal with
// determinant +1 (tolerance 2e-3 on RᵀR - I: six printed digits, and real trackers, whose
// poses deviate by up to ~2e-4 (7-Scenes), must pass). The rotation is
// re-orthonormalised so that small rounding does not accumulate.
std::optional<Pose> poseFromRowMajor(const std::array<double, 16>& m, std::string* why);

// Rotation angle of a pose, radians in [0, pi].
double rotationAngle(const Pose& T);

// Euler angles as roll (x), pitch (y), yaw (z) in the z-y-x convention, radians.
Pose poseFromXyzRpy(const Eigen::Vector3d& t, double roll, double pitch, double yaw);

}  // namespace sw
