#include "core/campaign/Campaign.h"

#include <cmath>

#include "core/util/Error.h"
#include "core/util/FileIO.h"
#include "core/util/JsonReader.h"

namespace sw {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json withoutKeys(const json& obj, std::initializer_list<const char*> keys) {
  json rest = json::object();
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool known = false;
    for (const char* k : keys)
      known = known || it.key() == k;
    if (!known) rest[it.key()] = it.value();
  }
  return rest;
}

}  // namespace

const char* toString(SensorType m) {
  return m == SensorType::Points ? "points" : "tiff3d";
}

Eigen::Vector3d inspectionOrigin(const Campaign& reference) {
  if (reference.frames.empty()) return Eigen::Vector3d::Zero();
  return reference.frames.front().T_world_sensor.translation().array().round().matrix();
}

Pose localFromWorld(const Eigen::Vector3d& origin) {
  Pose T = Pose::Identity();
  T.translation() = -origin;
  return T;
}

fs::path Campaign::framePath(std::size_t i) const {
  const fs::path f = frames.at(i).file;
  return f.is_absolute() ? f : directory / f;
}

Campaign parseCampaign(std::string_view json_text, const std::string& name,
                       const fs::path& directory) {
  const JsonReader r(name);
  const json doc = parseJson(json_text, name);
  if (!doc.is_object()) r.fail("", "the top level must be a JSON object");
  if (r.string(r.member(doc, "format", "format"), "format") != "shaftwatch-campaign")
    r.fail("format", "is not \"shaftwatch-campaign\"; this is not a campaign file");
  const json& version = r.member(doc, "version", "version");
  if (!version.is_number_integer()) r.fail("version", "must be an integer");
  if (version.get<long long>() != 1)
    r.fail("version",
           "version " + version.dump() + " is not supported (this ShaftWatch reads version 1)");

  Campaign c;
  c.directory = directory;
  c.name = r.optionalString(doc, "name", "");
  c.date = r.optionalString(doc, "date", "");
  if (const auto site = doc.find("site"); site != doc.end() && !site->is_null()) {
    if (!site->is_object()) r.fail("site", "must be an object");
    c.mine = r.optionalString(*site, "mine", "site.");
    c.shaft = r.optionalString(*site, "shaft", "site.");
    c.site_extra = withoutKeys(*site, {"mine", "shaft"});
  }
  const json& sensor = r.member(doc, "sensor", "sensor");
  if (!sensor.is_object()) r.fail("sensor", "must be an object");
  const std::string model = r.string(r.member(sensor, "model", "sensor.model"), "sensor.model");
  if (model == "points") {
    c.sensor = SensorType::Points;
  } else if (model == "tiff3d") {
    c.sensor = SensorType::Tiff3D;
  } else {
    r.fail("sensor.model", "\"" + model + "\" is not a sensor model (\"points\" or \"tiff3d\")");
  }
  c.sensor_extra = withoutKeys(sensor, {"model"});

  const json& frames = r.member(doc, "frames", "frames");
  if (!frames.is_array()) r.fail("frames", "must be an array");
  c.frames.reserve(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::string path = "frames[" + std::to_string(i) + "]";
    const json& f = frames[i];
    if (!f.is_object()) r.fail(path, "must be an object");
    Frame frame;
    frame.file = r.string(r.member(f, "file", path + ".file"), path + ".file");
    if (frame.file.empty()) r.fail(path + ".file", "is empty");
    frame.T_world_sensor =
        r.pose(r.member(f, "T_world_sensor", path + ".T_world_sensor"), path + ".T_world_sensor");
    if (const auto t = f.find("time"); t != f.end() && !t->is_null())
      frame.time = r.number(*t, path + ".time");
    frame.extra = withoutKeys(f, {"file", "T_world_sensor", "time"});
    c.frames.push_back(std::move(frame));
  }
  c.extra = withoutKeys(doc, {"format", "version", "name", "date", "site", "sensor", "frames"});
  return c;
}

Campaign loadCampaign(const fs::path& path) {
  const fs::path file = fs::is_directory(path) ? path / "campaign.json" : path;
  if (!fs::exists(file)) {
    throw InputError(displayName(path), fs::is_directory(path)
                                            ? "no campaign.json in this directory"
                                            : "no such file or directory");
  }
  const MappedFile bytes(file);
  return parseCampaign(bytes.text(), displayName(file), file.parent_path());
}

std::string campaignToJson(const Campaign& c) {
  json doc = c.extra;
  doc["format"] = "shaftwatch-campaign";
  doc["version"] = 1;
  if (!c.name.empty()) doc["name"] = c.name;
  if (!c.date.empty()) doc["date"] = c.date;
  if (!c.mine.empty() || !c.shaft.empty() || !c.site_extra.empty()) {
    json site = c.site_extra;
    if (!c.mine.empty()) site["mine"] = c.mine;
    if (!c.shaft.empty()) site["shaft"] = c.shaft;
    doc["site"] = site;
  }
  json sensor = c.sensor_extra;
  sensor["model"] = toString(c.sensor);
  doc["sensor"] = sensor;
  json frames = json::array();
  for (const Frame& f : c.frames) {
    json jf = f.extra;
    jf["file"] = f.file;
    jf["T_world_sensor"] = toRowMajor(f.T_world_sensor);
    if (f.time) jf["time"] = *f.time;
    frames.push_back(std::move(jf));
  }
  doc["frames"] = std::move(frames);
  return doc.dump(1) + "\n";
}

void saveCampaign(const Campaign& campaign, const fs::path& directory) {
  fs::create_directories(directory);
  writeTextAtomically(directory / "campaign.json", campaignToJson(campaign));
}

}  // namespace sw
