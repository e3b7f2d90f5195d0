#include "core/geometry/Pose.h"

#include <cmath>

namespace sw {

std::array<double, 16> toRowMajor(const Pose& T) {
  std::array<double, 16> m{};
  const Eigen::Matrix4d M = T.matrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      m[static_cast<std::size_t>(4 * r + c)] = M(r, c);
  return m;
}

std::optional<Pose> poseFromRowMajor(const std::array<double, 16>& m, std::string* why) {
  auto fail = [&](const char* reason) -> std::optional<Pose> {
    if (why != nullptr) *why = reason;
    return std::nullopt;
  };
  for (double v : m)
    if (!std::isfinite(v)) return fail("contains a non-finite number");
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      M(r, c) = m[static_cast<std::size_t>(4 * r + c)];
  if (std::abs(M(3, 0)) > 1e-9 || std::abs(M(3, 1)) > 1e-9 || std::abs(M(3, 2)) > 1e-9 ||
      std::abs(M(3, 3) - 1.0) > 1e-9)
    return fail("last row is not 0 0 0 1");
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 2e-3)
    return fail("rotation part is not orthonormal");
  if (R.determinant() < 0) return fail("rotation part is a reflection (determinant -1)");
  Pose T = Pose::Identity();
  T.linear() = Eigen::Quaterniond(R).normalized().toRotationMatrix();
  T.translation() = M.topRightCorner<3, 1>();
  return T;
}

double rotationAngle(const Pose& T) {
  return Eigen::AngleAxisd(T.rotation()).angle();
}

Pose poseFromXyzRpy(const Eigen::Vector3d& t, double roll, double pitch, double yaw) {
  Pose T = Pose::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = t;
  return T;
}

}  // namespace sw
