#pragma once
// Reading our JSON files (campaign.json, truth.json, simulator configs) with messages that name
// the file and the key path of the problem: "campaign.json: frames[3].T_world_sensor: rotation
// part is not orthonormal".

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/Pose.h"

namespace sw {

// Parses JSON text. Syntax errors (with their byte offset) and numbers no double holds (such as
// 1e400) become InputError naming `name`.
nlohmann::json parseJson(std::string_view text, const std::string& name);

class JsonReader {
 public:
  explicit JsonReader(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const;
  // The top level of a versioned ShaftWatch file: a JSON object whose "format" is `format`
  // (else "this is not a `what`") and whose integer "version" is exactly `version` (newer and
  // older ones are refused, saying which).
  void header(const nlohmann::json& doc, const std::string& format, const std::string& what,
              int version) const;

  const nlohmann::json& member(const nlohmann::json& obj, const std::string& key,
                               const std::string& path) const;
  std::string string(const nlohmann::json& v, const std::string& path) const;
  // "" when the key is absent or null; `prefix` is the path of `obj` with a trailing dot.
  std::string optionalString(const nlohmann::json& obj, const std::string& key,
                             const std::string& prefix) const;
  double number(const nlohmann::json& v, const std::string& path) const;  // finite
  Eigen::Vector3d vec3(const nlohmann::json& v, const std::string& path) const;
  // Three orthonormal unit rows (tolerance 1e-4).
  Eigen::Matrix3d axes(const nlohmann::json& v, const std::string& path) const;
  // 16 numbers, row-major, a rigid transform (poseFromRowMajor).
  Pose pose(const nlohmann::json& v, const std::string& path) const;
  // obj[key] as an array of poses.
  std::vector<Pose> poses(const nlohmann::json& obj, const std::string& key) const;

 private:
  std::string name_;
};

}  // namespace sw
