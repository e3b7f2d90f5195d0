#include "core/sim/Presets.h"

#include <cmath>
#include <numbers>

#include "core/util/Error.h"

namespace sw::sim {
namespace {

ChangeSpec wall(ChangeType type, double depth, double bearing, double width, double height,
                double displacement) {
  ChangeSpec c;
  c.type = type;
  c.depth_m = depth;
  c.bearing_deg = bearing;
  c.width_m = width;
  c.height_m = height;
  c.displacement_m = displacement;
  return c;
}

ChangeSpec bunton(ChangeType type, int level, int side, int segment) {
  ChangeSpec c;
  c.type = type;
  c.level = level;
  c.side = side;
  c.segment = segment;
  return c;
}

// Bearing (degrees) at which the north end of the east bunton line meets a circular wall.
double eastBuntonNorthEnd(const SimConfig& c) {
  const double y = std::sqrt(c.radius_m * c.radius_m - c.bunton_offset_m * c.bunton_offset_m);
  return std::atan2(c.bunton_offset_m, y) * 180 / std::numbers::pi;
}

double levelDepth(const SimConfig& c, int level) {
  return c.bunton_first_depth_m + level * c.bunton_spacing_m;
}

SimConfig base(const std::string& name, std::uint64_t seed) {
  SimConfig c;
  c.preset = name;
  c.seed = seed;
  c.reference.date = "2026-03-02";
  c.current.date = "2026-05-04";
  c.reference.heading_deg = 0;
  c.current.heading_deg = 20;
  c.reference.lateral_drift_bearing_deg = 60;
  c.current.lateral_drift_bearing_deg = 135;
  c.current.initial_offset_m = {0.02, -0.015, 0.01};
  c.current.initial_yaw_deg = 0.2;
  return c;
}

SimConfig demo(std::uint64_t seed) {
  SimConfig c = base("demo", seed);
  c.shaft_length_m = 25;
  c.reference.lateral_drift_per_m = 0.004;
  c.reference.yaw_drift_deg_per_m = 0.005;
  c.current.lateral_drift_per_m = 0.03;
  c.current.along_drift_per_m = 0.004;
  c.current.yaw_drift_deg_per_m = 0.04;
  c.changes = {
      wall(ChangeType::Bulge, 8.0, 120, 1.0, 1.0, 0.15),
      wall(ChangeType::Spall, 15.5, 320, 0.6, 0.5, 0.08),
      // Just below the north end of the east bunton at level 3 (14 m), near the detection limit.
      wall(ChangeType::Bulge, levelDepth(c, 3) + 0.45, eastBuntonNorthEnd(c) + 6, 0.3, 0.3, 0.04),
      bunton(ChangeType::MissingBunton, 4, 0, 2),
      bunton(ChangeType::FallenBlock, 1, 0, 0),
  };
  return c;
}

SimConfig survey122(std::uint64_t seed) {
  SimConfig c = base("survey122", seed);
  c.shaft_length_m = 122;
  // About 0.5 m and 0.6 deg for the reference, 5 m and 3.7 deg for the current by the bottom.
  c.reference.lateral_drift_per_m = 0.5 / 121;
  c.reference.along_drift_per_m = 0.001;
  c.reference.yaw_drift_deg_per_m = 0.005;
  c.current.lateral_drift_per_m = 5.0 / 121;
  c.current.along_drift_per_m = 0.004;
  c.current.yaw_drift_deg_per_m = 0.03;
  c.changes = {
      wall(ChangeType::Bulge, 20.0, 45, 1.0, 1.0, 0.15),
      wall(ChangeType::Spall, 33.0, 200, 0.8, 0.6, 0.10),
      wall(ChangeType::Bulge, 47.5, 300, 0.5, 0.5, 0.06),
      bunton(ChangeType::FallenBlock, 14, 0, 0),
      wall(ChangeType::Spall, 66.0, 110, 0.4, 0.4, 0.05),
      wall(ChangeType::Bulge, levelDepth(c, 20) + 0.45, eastBuntonNorthEnd(c) + 6, 0.3, 0.3, 0.035),
      wall(ChangeType::Spall, 97.0, 160, 0.3, 0.3, 0.03),
      bunton(ChangeType::MissingBunton, 27, 1, 1),
  };
  return c;
}

SimConfig nochange(std::uint64_t seed) {
  SimConfig c = survey122(seed);
  c.preset = "nochange";
  c.noise_stream = 1;
  c.changes.clear();
  return c;
}

SimConfig deep1000(std::uint64_t seed) {
  SimConfig c = base("deep1000", seed);
  c.shaft_length_m = 1000;
  c.frame_spacing_m = 1.0;
  c.points_azimuth_count = 200;
  c.points_elevation_count = 60;
  c.points_elevation_max_deg = 60;
  c.meander_amplitude_m = 0.15;
  c.meander_wavelength_m = 60;
  c.reference.lateral_drift_per_m = 0.003;
  c.reference.yaw_drift_deg_per_m = 0.002;
  c.current.lateral_drift_per_m = 0.012;
  c.current.along_drift_per_m = 0.002;
  c.current.yaw_drift_deg_per_m = 0.008;
  c.changes = {
      wall(ChangeType::Bulge, 150.0, 45, 1.0, 1.0, 0.15),
      wall(ChangeType::Spall, 320.0, 200, 0.8, 0.6, 0.10),
      bunton(ChangeType::MissingBunton, 120, 0, 2),
      wall(ChangeType::Bulge, 640.0, 300, 0.5, 0.5, 0.06),
      bunton(ChangeType::FallenBlock, 200, 0, 0),
      wall(ChangeType::Spall, 955.0, 110, 0.4, 0.4, 0.05),
  };
  return c;
}

SimConfig rect60(std::uint64_t seed) {
  SimConfig c = base("rect60", seed);
  c.shape = ShaftShape::Rectangle;
  c.size_m = {5.0, 3.0};
  c.corner_radius_m = 0.5;
  c.shaft_length_m = 60;
  c.bunton_offset_m = 1.3;
  c.pipe_position_m = {2.0, -0.8};
  c.reference.lateral_drift_per_m = 0.004;
  c.current.lateral_drift_per_m = 0.03;
  c.current.along_drift_per_m = 0.003;
  c.current.yaw_drift_deg_per_m = 0.03;
  ChangeSpec block = bunton(ChangeType::FallenBlock, 12, 0, 2);
  block.block_offset_m = -0.15;
  c.changes = {
      wall(ChangeType::Bulge, 12.0, 10, 0.8, 0.8, 0.10),
      wall(ChangeType::Spall, 25.0, 180, 0.5, 0.5, 0.06),
      // In the north-east rounded corner.
      wall(ChangeType::Bulge, 39.0, 59, 0.4, 0.4, 0.05),
      bunton(ChangeType::MissingBunton, 8, 1, 0),
      block,
  };
  return c;
}

}  // namespace

std::vector<std::string> presetNames() {
  return {"demo", "survey122", "nochange", "deep1000", "rect60"};
}

SimConfig presetConfig(const std::string& name, std::uint64_t seed) {
  if (name == "demo") return demo(seed);
  if (name == "survey122") return survey122(seed);
  if (name == "nochange") return nochange(seed);
  if (name == "deep1000") return deep1000(seed);
  if (name == "rect60") return rect60(seed);
  std::string list;
  for (const std::string& n : presetNames())
    list += (list.empty() ? "" : ", ") + n;
  throw UsageError("unknown preset '" + name + "' (presets: " + list + ")");
}

}  // namespace sw::sim
