#include "core/sim/Truth.h"

#include <cmath>

#include "core/util/Error.h"
#include "core/util/FileIO.h"
#include "core/util/JsonReader.h"
#include "core/util/JsonWriter.h"

namespace sw::sim {
using nlohmann::json;

namespace {

json poses(const std::vector<Pose>& list) {
  json a = json::array();
  for (const Pose& T : list)
    a.push_back(toRowMajor(T));
  return a;
}

json drift(const Trajectory& t, const CampaignParams& p) {
  const DriftSummary d = driftAt(t, t.size() - 1);
  return {{"lateral_m", d.lateral_m},
          {"along_m", d.along_m},
          {"yaw_deg", d.yaw_deg},
          {"lateral_bearing_deg", p.lateral_drift_bearing_deg},
          {"at_depth_m", t.depth_m.back()}};
}

}  // namespace

json truthToJson(const SimConfig& config, const ShaftModel& model, const Trajectory& reference,
                 const Trajectory& current) {
  const ReferenceWarp warp(reference);
  json j;
  j["format"] = "shaftwatch-truth";
  j["version"] = 1;
  j["generator"] = std::string("ShaftWatch ") + SHAFTWATCH_VERSION + " simulate";
  j["preset"] = config.preset;
  j["seed"] = config.seed;
  j["sensor"] = toString(config.sensor);
  json shaft = {{"shape", toString(config.shape)},
                {"length_m", config.shaft_length_m},
                {"inclination_deg", config.inclination_deg},
                {"inclination_bearing_deg", config.inclination_bearing_deg},
                {"bunton_depths_m", model.bunton_depths_m}};
  if (config.shape == ShaftShape::Circle) {
    shaft["radius_m"] = config.radius_m;
  } else {
    shaft["size_m"] = {config.size_m.x(), config.size_m.y()};
    shaft["corner_radius_m"] = config.corner_radius_m;
  }
  j["shaft"] = std::move(shaft);
  j["ref_frame_model"] =
      "M_ref(depth) = T_world_sensor_estimated * inverse(T_world_sensor_true) of the reference "
      "campaign, interpolated between the two reference frames nearest in true depth (linear in "
      "translation, slerp in rotation) and held constant beyond the first and last frame. "
      "current_T_world_sensor_in_ref[i] = M_ref(depth of current frame i) * "
      "current_T_world_sensor_true[i]; a change's ref_frame uses M_ref at the depth of its "
      "centre.";
  j["reference_T_world_sensor_true"] = poses(reference.T_world_sensor_true);
  j["current_T_world_sensor_true"] = poses(current.T_world_sensor_true);
  std::vector<Pose> in_ref;
  in_ref.reserve(current.size());
  for (std::size_t i = 0; i < current.size(); ++i)
    in_ref.push_back(warp.at(current.depth_m[i]) * current.T_world_sensor_true[i]);
  j["current_T_world_sensor_in_ref"] = poses(in_ref);
  j["drift_at_bottom"] = {{"reference", drift(reference, config.reference)},
                          {"current", drift(current, config.current)}};

  json changes = json::array();
  for (const ChangeTruth& c : model.changes) {
    const Pose M = warp.at(c.depth_m);
    json jc;
    jc["kind"] = c.gain ? "gain" : "loss";
    jc["type"] = toString(c.type);
    jc["center"] = jsonVec3(c.box.center);
    jc["extent"] = jsonVec3(c.box.extent);
    jc["axes"] = jsonRows(c.box.axes);
    jc["max_displacement_m"] = c.max_displacement_m;
    jc["description"] = c.description;
    jc["depth_m"] = c.depth_m;
    jc["bearing_deg"] = c.bearing_deg;
    // Rows are row vectors: a row a maps to (R a^T)^T = a R^T.
    jc["ref_frame"] = {{"center", jsonVec3(M * c.box.center)},
                       {"axes", jsonRows(c.box.axes * M.linear().transpose())}};
    changes.push_back(std::move(jc));
  }
  j["changes"] = std::move(changes);
  j["config"] = configToJson(config);
  return j;
}

Truth parseTruth(std::string_view text, const std::string& name) {
  const JsonReader r(name);
  const json doc = parseJson(text, name);
  if (!doc.is_object()) r.fail("", "the top level must be a JSON object");
  const json& format = r.member(doc, "format", "format");
  if (!format.is_string() || format.get<std::string>() != "shaftwatch-truth")
    r.fail("format", "is not \"shaftwatch-truth\"; this is not a truth file");
  const json& version = r.member(doc, "version", "version");
  if (!version.is_number_integer() || version.get<long long>() != 1)
    r.fail("version", "version " + version.dump() + " is not supported (this reads version 1)");
  Truth t;
  t.reference_T_world_sensor_true = r.poses(doc, "reference_T_world_sensor_true");
  t.current_T_world_sensor_true = r.poses(doc, "current_T_world_sensor_true");
  if (doc.contains("current_T_world_sensor_in_ref")) {
    t.current_T_world_sensor_in_ref = r.poses(doc, "current_T_world_sensor_in_ref");
    if (t.current_T_world_sensor_in_ref.size() != t.current_T_world_sensor_true.size())
      r.fail("current_T_world_sensor_in_ref",
             "has " + std::to_string(t.current_T_world_sensor_in_ref.size()) +
                 " poses, current_T_world_sensor_true has " +
                 std::to_string(t.current_T_world_sensor_true.size()));
  }
  const json& changes = r.member(doc, "changes", "changes");
  if (!changes.is_array()) r.fail("changes", "must be an array");
  for (std::size_t i = 0; i < changes.size(); ++i) {
    const std::string path = "changes[" + std::to_string(i) + "]";
    const json& c = changes[i];
    if (!c.is_object()) r.fail(path, "must be an object");
    TruthChange tc;
    const json& kind = r.member(c, "kind", path + ".kind");
    if (!kind.is_string() || (kind != "gain" && kind != "loss"))
      r.fail(path + ".kind", "must be \"gain\" or \"loss\"");
    tc.kind = kind.get<std::string>();
    if (const auto it = c.find("type"); it != c.end() && it->is_string()) tc.type = *it;
    tc.box.center = r.vec3(r.member(c, "center", path + ".center"), path + ".center");
    tc.box.extent = r.vec3(r.member(c, "extent", path + ".extent"), path + ".extent");
    if ((tc.box.extent.array() < 0).any()) r.fail(path + ".extent", "must not be negative");
    tc.box.axes = r.axes(r.member(c, "axes", path + ".axes"), path + ".axes");
    tc.max_displacement_m =
        r.number(r.member(c, "max_displacement_m", path + ".max_displacement_m"),
                 path + ".max_displacement_m");
    if (const auto it = c.find("description"); it != c.end() && it->is_string())
      tc.description = *it;
    const json& rf = r.member(c, "ref_frame", path + ".ref_frame");
    if (!rf.is_object()) r.fail(path + ".ref_frame", "must be an object");
    tc.ref_box.center =
        r.vec3(r.member(rf, "center", path + ".ref_frame.center"), path + ".ref_frame.center");
    tc.ref_box.axes =
        r.axes(r.member(rf, "axes", path + ".ref_frame.axes"), path + ".ref_frame.axes");
    tc.ref_box.extent = tc.box.extent;
    t.changes.push_back(std::move(tc));
  }
  return t;
}

Truth loadTruth(const std::filesystem::path& path) {
  const MappedFile file(path);
  return parseTruth(file.text(), displayName(path));
}

}  // namespace sw::sim
