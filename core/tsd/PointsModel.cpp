// Point clouds measured from the sensor origin, integrated through a cube map of range images.
#include <algorithm>
#include <array>
#include <cmath>

#include "core/tsd/CubeMap.h"
#include "core/tsd/ProjectiveIntegration.h"
#include "core/tsd/SensorModel.h"

namespace sw {
namespace {

using detail::cubeCoord;
using detail::CubeCoord;
using detail::CubePlane;
using detail::pixelIndex;

// One pixel while the cube map is built.
struct CubeMapPixel {
  Eigen::Vector3f point = Eigen::Vector3f::Zero();   // mean, sensor frame
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // towards the sensor; zero when unknown
  int count = 0;
};

// Pixels per face edge such that a pixel holds about `points_per_pixel` points: the points'
// footprint on the cube, measured on a coarse grid, divided by their number.
int faceResolutionFor(const std::vector<Eigen::Vector3f>& points, double points_per_pixel) {
  constexpr int kCoarse = 32;
  std::vector<std::uint8_t> seen(6 * kCoarse * kCoarse, 0);
  std::size_t valid = 0;
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite()) continue;
    const CubeCoord c = cubeCoord(p, kCoarse);
    if (c.face < 0) continue;
    seen[static_cast<std::size_t>(pixelIndex(c, kCoarse))] = 1;
    ++valid;
  }
  if (valid == 0) return 8;
  const auto occupied = static_cast<double>(std::count(seen.begin(), seen.end(), 1));
  const double cell = 2.0 / kCoarse;  // tangent units
  const double pixel = cell * std::sqrt(occupied * points_per_pixel / static_cast<double>(valid));
  return static_cast<int>(std::clamp(std::ceil(2.0 / pixel), 8.0, 4096.0));
}

}  // namespace

namespace detail {

// The signed distance of a voxel is taken to its pixel's plane (CubeMap.h). Scanner points are
// often sparser than the voxels, and a distance along the ray would then err by the pixel's
// footprint times the slope of the wall (centimetres at grazing incidence); the plane through
// the pixel's mean point with the normal the neighbouring pixels give makes it exact for flat
// patches. Without a normal the plane faces the sensor, which is the distance along the ray.
struct CubeProjector {
  CubeMap map;
  const std::array<std::uint8_t, 3>* rgb;  // per pixel; may be null

  bool measure(const Eigen::Vector3f& p_sensor, float* sd, int* pixel) const {
    const float d = map.signedDistance(p_sensor, pixel);
    if (std::isnan(d)) return false;
    *sd = d;
    return true;
  }
  void classifyRow(const Eigen::Vector3f& first, const Eigen::Vector3f& step, int count,
                   float margin, std::uint8_t* states) const {
    classifyCubeRow(map, first, step, count, margin, states);
  }
  void updateBlock(const BlockInSensor& block_sensor, const VoxelUpdate& update,
                   VoxelBlock& block) const {
    updateCubeBlock(map, block_sensor, update, block);
  }
  const std::uint8_t* color(int pixel) const {
    return rgb == nullptr ? nullptr : rgb[pixel].data();
  }
};

}  // namespace detail

PointsModel::PointsModel(PointCloud points_sensor, float truncation_m)
    : points_(std::move(points_sensor)) {
  // Points are in the sensor frame: make them relative to the sensor origin.
  if (!points_.origin.isZero()) points_.rebase(Eigen::Vector3d::Zero());
  n_ = faceResolutionFor(points_.points, 1.5);
  const std::size_t count = 6 * static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_);
  // Per pixel: the nearest range, then the mean of the points within one truncation of it, so
  // that noise averages out but a far wall never mixes with a near edge.
  std::vector<float> nearest(count, INFINITY);
  std::vector<int> index_of(points_.size(), -1);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const Eigen::Vector3f& p = points_.points[i];
    if (!p.allFinite()) continue;
    const CubeCoord c = cubeCoord(p, n_);
    if (c.face < 0) continue;
    index_of[i] = pixelIndex(c, n_);
    float& r = nearest[static_cast<std::size_t>(index_of[i])];
    r = std::min(r, p.norm());
  }
  std::vector<CubeMapPixel> pixels(count);
  const bool with_color = points_.hasColor();
  if (with_color) rgb_.assign(count, {128, 128, 128});
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (index_of[i] < 0) continue;
    const auto k = static_cast<std::size_t>(index_of[i]);
    const float r = points_.points[i].norm();
    if (r > nearest[k] + truncation_m) continue;
    if (with_color && r == nearest[k]) rgb_[k] = points_.rgb[i];
    pixels[k].point += points_.points[i];
    ++pixels[k].count;
  }
  for (CubeMapPixel& px : pixels) {
    if (px.count == 0) continue;
    px.point /= static_cast<float>(px.count);
    samples_.push_back(px.point);
  }

  // Normals from the neighbours within the face (central differences where both exist), kept
  // only when the neighbours lie on one surface with the pixel and the patch is not seen edge-on.
  auto at = [&](int face, int row, int col) -> const CubeMapPixel* {
    if (row < 0 || col < 0 || row >= n_ || col >= n_) return nullptr;
    const CubeMapPixel& px = pixels[static_cast<std::size_t>((face * n_ + row) * n_ + col)];
    return px.count > 0 ? &px : nullptr;
  };
  for (int face = 0; face < 6; ++face)
    for (int row = 0; row < n_; ++row)
      for (int col = 0; col < n_; ++col) {
        CubeMapPixel& px = pixels[static_cast<std::size_t>((face * n_ + row) * n_ + col)];
        if (px.count == 0) continue;
        const float range = px.point.norm();
        const float reach = 4.0f * range * 2.0f / static_cast<float>(n_) + truncation_m;
        auto difference = [&](const CubeMapPixel* a, const CubeMapPixel* b, Eigen::Vector3f* d) {
          const Eigen::Vector3f pa = a ? a->point : px.point, pb = b ? b->point : px.point;
          if ((a == nullptr && b == nullptr) || (pa - px.point).norm() > reach ||
              (pb - px.point).norm() > reach)
            return false;
          *d = pb - pa;
          return true;
        };
        Eigen::Vector3f du, dv;
        if (!difference(at(face, row, col - 1), at(face, row, col + 1), &du) ||
            !difference(at(face, row - 1, col), at(face, row + 1, col), &dv))
          continue;
        Eigen::Vector3f normal = du.cross(dv);
        if (!(normal.squaredNorm() > 0)) continue;
        normal.normalize();
        const float facing = -normal.dot(px.point) / range;
        if (facing < 0) normal = -normal;
        if (std::abs(facing) < 0.1f) continue;  // edge-on: the plane is unreliable
        px.normal = normal;
      }

  // The planes, each empty pixel taking its first measured neighbour's (row by row, the row
  // above first), colour included.
  planes_.assign(count, {});
  const std::vector<std::array<std::uint8_t, 3>> own_rgb = std::move(rgb_);
  if (with_color) rgb_.assign(count, {128, 128, 128});
  for (int face = 0; face < 6; ++face)
    for (int row = 0; row < n_; ++row)
      for (int col = 0; col < n_; ++col) {
        const auto k = static_cast<std::size_t>((face * n_ + row) * n_ + col);
        std::size_t source = k;
        for (int dr = -1; dr <= 1 && pixels[source].count == 0; ++dr)
          for (int dc = -1; dc <= 1; ++dc) {
            const auto* px = at(face, row + dr, col + dc);
            if (px == nullptr) continue;
            source = static_cast<std::size_t>(px - pixels.data());
            break;
          }
        const CubeMapPixel& px = pixels[source];
        if (px.count == 0) continue;
        CubePlane& plane = planes_[k];
        const Eigen::Vector3f normal =
            px.normal.squaredNorm() > 0 ? px.normal : Eigen::Vector3f(-px.point.normalized());
        plane.nx = normal.x(), plane.ny = normal.y(), plane.nz = normal.z();
        plane.d = normal.dot(px.point);
        if (with_color) rgb_[k] = own_rgb[source];
      }
}

void PointsModel::integrate(TsdVolume& volume, const Pose& T_world_sensor) const {
  const detail::CubeProjector projector{{planes_.data(), n_}, rgb_.empty() ? nullptr : rgb_.data()};
  // Bands follow the pixels' mean points, which are what the voxels are compared with: an
  // outlier that the pixel left out allocates no block.
  detail::integrateProjective(volume, T_world_sensor, projector, samples_, false);
}

RaySet PointsModel::rays(int /*stride*/) const {
  RaySet rays;
  rays.origins_sensor.assign(points_.size(), Eigen::Vector3f::Zero());
  rays.directions_sensor.reserve(points_.size());
  float max_range = 0;
  for (const Eigen::Vector3f& p : points_.points) {
    const float r = p.norm();
    max_range = std::max(max_range, std::isfinite(r) ? r : 0.0f);
    rays.directions_sensor.push_back(r > 0 && std::isfinite(r) ? Eigen::Vector3f(p / r)
                                                               : Eigen::Vector3f::UnitZ());
  }
  rays.max_range_m = max_range * 1.25f + 0.5f;
  return rays;
}

}  // namespace sw
