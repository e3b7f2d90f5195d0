#include "core/geometry/PointCloud.h"

#include <cmath>

namespace sw {

void PointCloud::rebase(const Eigen::Vector3d& new_origin) {
  const Eigen::Vector3d shift = origin - new_origin;
  for (auto& p : points)
    p = (p.cast<double>() + shift).cast<float>();
  origin = new_origin;
}

Bounds3d bounds(const PointCloud& cloud) {
  Bounds3d b;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    b.extend(cloud.absolute(i));
  return b;
}

void PointCloudBuilder::add(const Eigen::Vector3d& p_absolute) {
  if (!fixed_) {
    origin_ = p_absolute.array().round().matrix();
    fixed_ = true;
  }
  cloud_.points.emplace_back((p_absolute - origin_).cast<float>());
}

PointCloud PointCloudBuilder::finish() && {
  cloud_.origin = origin_;
  return std::move(cloud_);
}

}  // namespace sw
