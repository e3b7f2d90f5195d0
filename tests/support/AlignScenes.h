#pragma once
// Simulated campaign pairs, fused and aligned, with the errors of the aligned poses against the
// truth (current_T_world_sensor_in_ref): shared by the alignment tests of the default and the
// slow suite.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/align/CampaignAlignment.h"
#include "core/sim/SimConfig.h"

namespace sw::test {

struct PoseErrors {
  double rms_m = 0, rms_deg = 0, max_m = 0, max_deg = 0;
  std::size_t worst_frame = 0;
};
PoseErrors poseErrors(const std::vector<Pose>& estimate, const std::vector<Pose>& target);

struct AlignedScene {
  AlignResult result;
  std::vector<Pose> target;  // truth: current_T_world_sensor_in_ref
  PoseErrors before, after;  // of the estimated and the corrected poses against the target
  double align_seconds = 0;
};

// Builds the Modelspace from the simulation directory (reference/, current/, truth.json).
using ModelBuilder = std::function<TsdVolume(const std::filesystem::path& simulation)>;
TsdVolume fuseSimulatedReference(const std::filesystem::path& simulation);

// Simulates `config` into a temporary directory, builds the model (by default: the reference
// fused with the default volume), aligns the current campaign with `align` (its fuse.origin is
// set to the model's) and prints a one-line summary labelled `label`.
AlignedScene simulateAndAlign(const sim::SimConfig& config, const std::string& label,
                              AlignConfig align = {},
                              const ModelBuilder& model = fuseSimulatedReference);

}  // namespace sw::test
