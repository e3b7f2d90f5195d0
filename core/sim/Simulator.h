#pragma once
// Runs a whole simulation: builds the shaft, the two trajectories, casts every frame (in
// parallel, one deterministic random stream per frame) and writes
//   DIR/reference/ and DIR/current/  campaign directories (DESIGN.md), frames in the sensor
//                                    frame, T_world_sensor = the drifting navigation estimate
//   DIR/truth.json                   true poses, poses in the reference world, changes
// The output is built in a hidden sibling directory and renamed into place when complete; an
// existing DIR is replaced only when it holds a previous simulation (truth.json) or is empty.

#include <cstddef>
#include <filesystem>

#include "core/sim/Drift.h"
#include "core/sim/SimConfig.h"
#include "core/util/Progress.h"

namespace sw::sim {

struct CampaignSummary {
  std::size_t frames = 0;
  std::size_t points = 0;  // valid points (tiff3d: valid depth pixels)
  DriftSummary drift_at_bottom;
};

struct SimulationSummary {
  CampaignSummary reference, current;
  double shaft_length_m = 0;  // depth of the last frame
  std::size_t changes = 0, gains = 0;
  std::size_t bunton_levels = 0;
};

SimulationSummary simulate(const SimConfig& config, const std::filesystem::path& out_dir,
                           Progress& progress = NullProgress::instance(),
                           const std::string& config_name = "configuration");

}  // namespace sw::sim
