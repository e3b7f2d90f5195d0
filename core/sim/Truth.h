#pragma once
// truth.json of a simulation (DESIGN.md, "truth.json"): the true poses of both campaigns, where
// a perfect alignment puts each current frame, and the changes with their true boxes, in the
// true world and in the reference campaign's world ("ref_frame").

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/geometry/Pose.h"
#include "core/sim/Drift.h"
#include "core/sim/ShaftModel.h"

namespace sw::sim {

struct TruthChange {
  std::string kind;     // "gain" or "loss"
  std::string type;     // "bulge", "spall", "missing_bunton", "fallen_block" (optional key)
  OrientedBox box;      // true world
  OrientedBox ref_box;  // reference campaign's world (extent as box)
  double max_displacement_m = 0;
  std::string description;
};

struct Truth {
  std::vector<Pose> reference_T_world_sensor_true;
  std::vector<Pose> current_T_world_sensor_true;
  std::vector<Pose> current_T_world_sensor_in_ref;
  std::vector<TruthChange> changes;
};

nlohmann::json truthToJson(const SimConfig& config, const ShaftModel& model,
                           const Trajectory& reference, const Trajectory& current);

// Reads a truth.json; throws InputError naming the file and key on anything malformed.
Truth parseTruth(std::string_view json_text, const std::string& name);
Truth loadTruth(const std::filesystem::path& path);

}  // namespace sw::sim
