#include "core/sim/Solids.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sw::sim {
namespace {

void setBounds(Solid& s) {
  // World z extent of the local box [-h, h]^3 (for a cylinder, its bounding box).
  const Eigen::Matrix3d R = s.T_world_local.linear();
  const double reach = std::abs(R(2, 0)) * s.half_extent.x() +
                       std::abs(R(2, 1)) * s.half_extent.y() +
                       std::abs(R(2, 2)) * s.half_extent.z();
  s.z_min = s.T_world_local.translation().z() - reach;
  s.z_max = s.T_world_local.translation().z() + reach;
  s.T_local_world = s.T_world_local.inverse();
}

Pose frameAlong(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d z = (b - a).normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z.x() * z;
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - z.y() * z;
  x.normalize();
  Pose T = Pose::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = 0.5 * (a + b);
  return T;
}

}  // namespace

Solid makeBox(const Pose& T_world_box, const Eigen::Vector3d& half_extent, Material material) {
  Solid s;
  s.shape = Solid::Shape::Box;
  s.T_world_local = T_world_box;
  s.half_extent = half_extent;
  s.material = material;
  setBounds(s);
  return s;
}

Solid makeCylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                   Material material) {
  Solid s;
  s.shape = Solid::Shape::Cylinder;
  s.T_world_local = frameAlong(a, b);
  s.half_extent = {radius, radius, 0.5 * (b - a).norm()};
  s.material = material;
  setBounds(s);
  return s;
}

Solid makeBeam(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double half_x, double half_y,
               Material material) {
  return makeBox(frameAlong(a, b), {half_x, half_y, 0.5 * (b - a).norm()}, material);
}

bool Solid::contains(const Eigen::Vector3d& p_world) const {
  const Eigen::Vector3d p = T_local_world * p_world;
  if (shape == Shape::Box) return (p.cwiseAbs().array() <= half_extent.array()).all();
  return std::abs(p.z()) <= half_extent.z() && p.head<2>().norm() <= half_extent.x();
}

std::optional<double> Solid::intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                       double t_max, Eigen::Vector3d* normal) const {
  const Eigen::Vector3d o = T_local_world * origin;
  const Eigen::Vector3d d = T_local_world.linear() * dir;
  const Eigen::Vector3d& h = half_extent;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d n_local = Eigen::Vector3d::Zero();
  double t_hit = kInf;

  if (shape == Shape::Box) {
    // Slabs: the entry distance is the largest of the per-axis entry distances.
    double t_near = -kInf, t_far = kInf;
    int axis = -1;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(d[i]) < 1e-15) {
        if (std::abs(o[i]) > h[i]) return std::nullopt;
        continue;
      }
      double t1 = (-h[i] - o[i]) / d[i], t2 = (h[i] - o[i]) / d[i];
      if (t1 > t2) std::swap(t1, t2);
      if (t1 > t_near) {
        t_near = t1;
        axis = i;
      }
      t_far = std::min(t_far, t2);
      if (t_near > t_far) return std::nullopt;
    }
    if (axis < 0 || t_near <= 0 || t_near > t_max) return std::nullopt;
    t_hit = t_near;
    n_local[axis] = d[axis] > 0 ? -1.0 : 1.0;
  } else {
    const double r = h.x(), hz = h.z();
    // Side: (o + t d).xy on the circle of radius r, within |z| <= hz.
    const double a = d.x() * d.x() + d.y() * d.y();
    if (a > 1e-15) {
      const double b = o.x() * d.x() + o.y() * d.y();
      const double c = o.x() * o.x() + o.y() * o.y() - r * r;
      const double disc = b * b - a * c;
      if (disc >= 0) {
        const double t = (-b - std::sqrt(disc)) / a;
        if (t > 0 && std::abs(o.z() + t * d.z()) <= hz) {
          t_hit = t;
          const Eigen::Vector3d p = o + t * d;
          n_local = Eigen::Vector3d(p.x(), p.y(), 0).normalized();
        }
      }
    }
    // Caps.
    if (std::abs(d.z()) > 1e-15) {
      for (const double cap : {-hz, hz}) {
        const double t = (cap - o.z()) / d.z();
        if (t <= 0 || t >= t_hit) continue;
        const Eigen::Vector3d p = o + t * d;
        if (p.x() * p.x() + p.y() * p.y() <= r * r) {
          t_hit = t;
          n_local = Eigen::Vector3d(0, 0, cap > 0 ? 1.0 : -1.0);
        }
      }
    }
    if (!(t_hit <= t_max)) return std::nullopt;
  }
  if (normal != nullptr) *normal = T_world_local.linear() * n_local;
  return t_hit;
}

}  // namespace sw::sim
