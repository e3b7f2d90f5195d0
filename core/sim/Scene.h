#pragma once
// A simulated shaft: the wall plus the installations, with exact ray casting (the nearest of
// the wall crossing and the solids' entry points wins). The reference and the current scene of a
// simulation differ only by the changes.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/sim/ShaftGeometry.h"
#include "core/sim/Solids.h"

namespace sw::sim {

struct RayHit {
  double t = 0;                                      // metres along the ray
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // outward unit surface normal, world
  Material material = Material::Rock;
  int solid = -1;  // index into solids(), -1 for the wall
};

class Scene {
 public:
  Scene() = default;
  Scene(Wall wall, std::vector<Solid> solids);

  // Nearest surface along origin + t * dir (world, dir need not be unit), t in (0, max_range].
  // The origin must be in free space (see isFree).
  std::optional<RayHit> castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                double max_range) const;
  // True when p (world) is shaft space: inside the wall and outside every solid.
  bool isFree(const Eigen::Vector3d& p) const;

  const Wall& wall() const { return wall_; }
  const std::vector<Solid>& solids() const { return solids_; }

 private:
  // The solids overlapping a height range, each once, in index order.
  void candidates(double z0, double z1, std::vector<std::uint32_t>& out) const;

  Wall wall_;
  std::vector<Solid> solids_;
  // Solids by height: cell k covers [z_base_ + k * kCell, z_base_ + (k + 1) * kCell) and lists
  // (CSR) the solids whose z range overlaps it.
  double z_base_ = 0;
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> cell_solids_;
};

}  // namespace sw::sim
