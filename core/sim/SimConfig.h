#pragma once
// Everything a simulation depends on. A preset fills it (Presets.h), a --config JSON file
// overrides fields by name (docs/simulator.md lists every key with its unit and default), and
// the effective configuration is written into truth.json so a run can be repeated.

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sw::sim {

enum class SensorKind { Points, Tiff3D, Profiler };
enum class ShaftShape { Circle, Rectangle };
enum class ChangeType { Bulge, Spall, MissingBunton, FallenBlock };

const char* toString(SensorKind s);
const char* toString(ShaftShape s);
const char* toString(ChangeType t);

// One change of the current campaign's geometry. Wall changes use bearing/depth/size/
// displacement; bunton changes use level/side/segment (and the block fields).
struct ChangeSpec {
  ChangeType type = ChangeType::Bulge;
  double bearing_deg = 0;        // centre of a wall change, clockwise from north
  double depth_m = 10;           // centre of a wall change, metres below the collar
  double width_m = 0.5;          // footprint along the wall (arc length)
  double height_m = 0.5;         // footprint along the shaft
  double displacement_m = 0.05;  // depth of the bulge or spall (> 0)
  double flat_fraction = 0.5;    // part of the footprint radius at full displacement
  int level = 0;                 // bunton level, 0 = the shallowest
  int side = 0;                  // 0 = east bunton (+x), 1 = west bunton (-x)
  int segment = 1;               // 0 = south end, 1 = middle, 2 = north end
  Eigen::Vector3d block_size_m{0.45, 0.3, 0.2};  // fallen block: length, width, height
  double block_offset_m = 0;  // fallen block: along the bunton from the segment centre
  double block_yaw_deg = 25;  // fallen block: rotation about the vertical
  std::string description;    // free text; generated when empty
};

// Per campaign: how the device is carried and how its navigation drifts. Increments are drawn
// per frame, uniformly in [0, 2 * rate * frame_depth_step], so the drift at the bottom is about
// rate * length (the paper's worst case: positive yaw and translation increments only).
struct CampaignParams {
  double heading_deg = 0;                 // device heading (sensor +y), clockwise from north
  double lateral_drift_per_m = 0.004;     // metres of lateral drift per metre of depth
  double lateral_drift_bearing_deg = 60;  // the fixed direction of the lateral drift
  double along_drift_per_m = 0.001;       // elongation: estimated depth gained per metre
  double yaw_drift_deg_per_m = 0.005;     // degrees of yaw drift per metre of depth
  double roll_pitch_noise_deg = 0.01;     // white (not accumulating) attitude noise, sigma
  Eigen::Vector3d initial_offset_m = Eigen::Vector3d::Zero();  // error of the first pose
  double initial_yaw_deg = 0;
  std::string date;  // campaign.json "date"
};

struct SimConfig {
  std::string preset = "custom";
  std::uint64_t seed = 1;
  int noise_stream = 0;  // selects fresh measurement noise and drift over the same shaft
  SensorKind sensor = SensorKind::Points;

  // Shaft.
  ShaftShape shape = ShaftShape::Circle;
  double radius_m = 2.5;
  Eigen::Vector2d size_m{5.0, 3.0};  // rectangle: full sizes along x (east) and y (north)
  double corner_radius_m = 0.5;
  double shaft_length_m = 25;  // depth of the last frame
  double inclination_deg = 0.3;
  double inclination_bearing_deg = 70;
  double meander_amplitude_m = 0.08;
  double meander_wavelength_m = 30;
  double undulation_amplitude_m = 0.04;
  double undulation_wavelength_m = 4.0;
  double roughness_amplitude_m = 0.02;
  double roughness_wavelength_m = 0.15;

  // Installations.
  bool buntons = true;
  double bunton_spacing_m = 4.0;
  double bunton_first_depth_m = 2.0;
  double bunton_offset_m = 1.25;  // |x| of the two bunton lines in the shaft-local frame
  double bunton_width_m = 0.15;
  double bunton_height_m = 0.25;
  bool guide_rails = true;
  bool pipe_column = true;
  double pipe_radius_m = 0.15;
  Eigen::Vector2d pipe_position_m{-1.75, -0.9};  // shaft-local x, y
  double flange_spacing_m = 6.0;

  // Trajectory.
  double start_depth_m = 1.0;
  double frame_spacing_m = 0.5;
  double profiler_spacing_m = 0.03;
  double speed_m_s = 0.5;
  double sway_amplitude_m = 0.03;
  double sway_wavelength_m = 10;
  double wobble_deg = 0.3;
  double wobble_wavelength_m = 6;
  CampaignParams reference;
  CampaignParams current;

  // Measurement model.
  double range_noise_m = 0.005;
  double dropout_fraction = 0.02;
  double grazing_dropout_cos = 0.2;
  double outlier_fraction = 0.001;
  double min_range_m = 0.3;
  double max_range_m = 12;

  // Sensors.
  int points_azimuth_count = 250;
  int points_elevation_count = 80;
  double points_elevation_max_deg = 55;
  double ray_jitter = 0.25;  // per-ray direction jitter, in units of the ray spacing
  int camera_width = 160;
  int camera_height = 120;
  double camera_hfov_deg = 68;
  double camera_tilt_deg = 10;
  double rig_radius_m = 0.15;
  int profiler_beams = 1440;

  std::vector<ChangeSpec> changes;
};

// Overrides fields of `config` from a JSON object; unknown keys, wrong types and values out of
// range throw InputError naming `file_name` and the key ("changes[2].width_m").
void applyConfigJson(SimConfig& config, const nlohmann::json& overrides,
                     const std::string& file_name);
// Reads FILE and applies it.
void applyConfigFile(SimConfig& config, const std::string& path);
// The effective configuration (without preset and seed), in the keys applyConfigJson reads, so
// it can be fed back as a --config file.
nlohmann::json configToJson(const SimConfig& config);

}  // namespace sw::sim
