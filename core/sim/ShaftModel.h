#pragma once
// Builds the simulated shaft from a SimConfig: the wall (shape, axis, texture), the
// installations (buntons, guide rails, pipe column), and the changes, giving the reference
// scene, the current scene (which differs from it only by the changes) and the true extent of
// every change.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/sim/Scene.h"
#include "core/sim/SimConfig.h"

namespace sw::sim {

// An oriented box: `extent` holds the full side lengths along the unit axes (rows of `axes`).
struct OrientedBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  bool contains(const Eigen::Vector3d& p, double margin = 0) const;
};

struct ChangeTruth {
  ChangeType type = ChangeType::Bulge;
  bool gain = true;  // material added to the shaft space (DESIGN.md); false: a loss
  // Tight box, true world, around everything that differs between the scenes. axes[0] points
  // from the shaft space into the material (outward for wall changes, away from the cage
  // compartment for a bunton segment, down for a fallen block); axes[2] = axes[0] x axes[1].
  OrientedBox box;
  // Largest thickness of the added or removed material along axes[0] (metres).
  double max_displacement_m = 0;
  double depth_m = 0;      // depth of the centre below the collar
  double bearing_deg = 0;  // bearing of the centre from the shaft axis
  std::string description;
};

struct ShaftModel {
  Scene reference;
  Scene current;
  std::vector<ChangeTruth> changes;
  std::vector<double> bunton_depths_m;
};

// The seed of everything geometric: only the --seed, never the noise stream, so presets that
// share a shaft (survey122 and nochange) get the same one.
std::uint64_t geometrySeed(const SimConfig& config);
// The seed of measurement noise and drift.
std::uint64_t measurementSeed(const SimConfig& config);

// Only the axis (cheap), for trajectory generation.
ShaftAxis makeShaftAxis(const SimConfig& config);

// Throws InputError naming `config_name` and the offending key when the configuration does not
// describe a buildable shaft (a change on a bunton level that does not exist, overlapping
// changes, a displacement too large for the corner radius, ...).
ShaftModel buildShaftModel(const SimConfig& config,
                           const std::string& config_name = "configuration");

}  // namespace sw::sim
