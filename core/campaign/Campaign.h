#pragma once
// A measurement campaign: an ordered list of sensor frames, each with the pose the navigation
// system estimated (DESIGN.md, "Campaign directory").

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/Pose.h"

namespace sw {

enum class SensorType { Points, Tiff3D };

const char* toString(SensorType m);

struct Frame {
  std::string file;  // relative to the campaign directory (or absolute)
  Pose T_world_sensor = Pose::Identity();
  std::optional<double> time;                       // seconds
  nlohmann::json extra = nlohmann::json::object();  // unknown keys, kept on save
};

struct Campaign {
  std::filesystem::path directory;  // where `file` paths are resolved
  std::string name;
  std::string date;
  std::string mine;
  std::string shaft;
  SensorType sensor = SensorType::Points;
  std::vector<Frame> frames;
  // Unknown top-level keys and the unknown keys of "site" and "sensor", kept on save.
  nlohmann::json extra = nlohmann::json::object();
  nlohmann::json site_extra = nlohmann::json::object();
  nlohmann::json sensor_extra = nlohmann::json::object();

  std::filesystem::path framePath(std::size_t i) const;
};

// The working origin of an inspection (metres, world frame): the reference campaign's first
// sensor position rounded to whole metres. Both campaigns of an inspection are expressed
// relative to this one origin, so that mine-grid or UTM coordinates keep millimetres in float
// and the two epochs are never shifted by different amounts (CloudCompare's per-epoch global
// shift invents changes between surveys; docs/formats.md).
Eigen::Vector3d inspectionOrigin(const Campaign& reference);

// T_local_world for an origin: local = world - origin. Compose as
// T_local_sensor = localFromWorld(origin) * T_world_sensor.
Pose localFromWorld(const Eigen::Vector3d& origin);

// Parses campaign.json text. `name` is used in messages; `directory` is stored in the result.
// Throws InputError with the key path of the problem ("frames[3].T_world_sensor").
Campaign parseCampaign(std::string_view json_text, const std::string& name,
                       const std::filesystem::path& directory);

// Reads DIR/campaign.json, or the file itself when `path` names a .json file.
Campaign loadCampaign(const std::filesystem::path& path);

std::string campaignToJson(const Campaign& campaign);

// Writes DIR/campaign.json atomically; creates DIR.
void saveCampaign(const Campaign& campaign, const std::filesystem::path& directory);

}  // namespace sw
