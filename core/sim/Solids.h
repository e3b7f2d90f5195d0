#pragma once
// Analytic solids of the shaft installations (buntons, guide rails, pipe column, fallen
// blocks): oriented boxes and capped cylinders, with exact ray intersection.

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "core/geometry/Pose.h"

namespace sw::sim {

enum class Material : std::uint8_t { Rock, Steel, Rubble };

struct Solid {
  enum class Shape : std::uint8_t { Box, Cylinder };
  Shape shape = Shape::Box;
  Pose T_world_local = Pose::Identity();  // centre; a cylinder's axis is local z
  Pose T_local_world = Pose::Identity();
  // Box: half side lengths. Cylinder: (radius, radius, half length). Metres.
  Eigen::Vector3d half_extent = Eigen::Vector3d::Zero();
  Material material = Material::Steel;
  double z_min = 0, z_max = 0;  // world bounds, metres

  // Entry distance of origin + t * dir (dir unit, world) with t in (0, t_max], and the outward
  // unit normal there (world).
  std::optional<double> intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                  double t_max, Eigen::Vector3d* normal = nullptr) const;
  bool contains(const Eigen::Vector3d& p_world) const;
};

Solid makeBox(const Pose& T_world_box, const Eigen::Vector3d& half_extent, Material material);
// A cylinder from world point a to world point b.
Solid makeCylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                   Material material);
// A box whose local z runs from world point a to world point b (a beam or rail), with the given
// half sizes across; local x is the world x made orthogonal to the beam.
Solid makeBeam(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double half_x, double half_y,
               Material material);

}  // namespace sw::sim
