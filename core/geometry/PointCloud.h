#pragma once
// A point cloud stored relative to a double-precision origin.
//
// Mine-grid and UTM coordinates reach millions of metres, where a float keeps only decimetres.
// Points are therefore kept as floats relative to `origin` (metres, same frame as the points), so
// a point's full coordinate is origin + point. Within a few kilometres of the origin a float
// keeps better than 0.1 mm. Sensor-frame clouds have origin zero.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace sw {

struct PointCloud {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3f> points;           // relative to origin
  std::vector<float> intensity;                  // empty, or one per point
  std::vector<std::array<std::uint8_t, 3>> rgb;  // empty, or one per point

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool hasIntensity() const { return !intensity.empty(); }
  bool hasColor() const { return !rgb.empty(); }

  Eigen::Vector3d absolute(std::size_t i) const { return origin + points[i].cast<double>(); }

  // Moves the origin without changing any absolute coordinate.
  void rebase(const Eigen::Vector3d& new_origin);
};

// Axis-aligned bounds in absolute coordinates; empty when min > max.
struct Bounds3d {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  bool empty() const { return (min.array() > max.array()).any(); }
  void extend(const Eigen::Vector3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void extend(const Bounds3d& b) {
    if (b.empty()) return;
    extend(b.min);
    extend(b.max);
  }
};

Bounds3d bounds(const PointCloud& cloud);

// Accumulates points given in absolute double coordinates into a PointCloud. The origin is
// fixed by the caller (so two campaigns can share one) or else taken from the first point,
// rounded to whole metres, so nearby data gets a stable, readable origin.
class PointCloudBuilder {
 public:
  PointCloudBuilder() = default;
  explicit PointCloudBuilder(const Eigen::Vector3d& origin) : origin_(origin), fixed_(true) {}

  void reserve(std::size_t n) { cloud_.points.reserve(n); }
  void add(const Eigen::Vector3d& p_absolute);
  void addIntensity(float v) { cloud_.intensity.push_back(v); }
  void addColor(std::array<std::uint8_t, 3> c) { cloud_.rgb.push_back(c); }
  PointCloud finish() &&;

 private:
  PointCloud cloud_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  bool fixed_ = false;
};

}  // namespace sw
