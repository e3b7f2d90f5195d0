#include "core/util/JsonReader.h"

#include <cmath>
#include <cstdint>
#include <string>

#include "core/util/Error.h"

namespace sw {
using nlohmann::json;

json parseJson(std::string_view text, const std::string& name) {
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // nlohmann says "[json.exception.parse_error.101] parse error at line 3, column 5: ..."
    std::string what = e.what();
    if (const auto p = what.find("parse error"); p != std::string::npos) what = what.substr(p);
    throw InputError(name, InputLocation::atByte(e.byte), "not valid JSON: " + what);
  } catch (const json::exception& e) {
    // Numbers out of double range are reported as out_of_range, not as parse errors.
    std::string what = e.what();
    if (const auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    throw InputError(name, "not valid JSON: " + what);
  }
}

void JsonReader::fail(const std::string& path, const std::string& problem) const {
  throw InputError(name_, InputLocation::atKey(path), problem);
}

const json& JsonReader::member(const json& obj, const std::string& key,
                               const std::string& path) const {
  const auto it = obj.find(key);
  if (it == obj.end()) fail(path, "missing key \"" + key + "\"");
  return *it;
}

std::string JsonReader::string(const json& v, const std::string& path) const {
  if (!v.is_string()) fail(path, "must be a string, not " + std::string(v.type_name()));
  return v.get<std::string>();
}

std::string JsonReader::optionalString(const json& obj, const std::string& key,
                                       const std::string& prefix) const {
  const auto it = obj.find(key);
  return it == obj.end() || it->is_null() ? std::string() : string(*it, prefix + key);
}

double JsonReader::number(const json& v, const std::string& path) const {
  if (!v.is_number()) fail(path, "must be a number, not " + std::string(v.type_name()));
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(path, "must be finite");
  return x;
}

Eigen::Vector3d JsonReader::vec3(const json& v, const std::string& path) const {
  if (!v.is_array() || v.size() != 3) fail(path, "must be an array of 3 numbers");
  return {number(v[0], path + "[0]"), number(v[1], path + "[1]"), number(v[2], path + "[2]")};
}

Eigen::Matrix3d JsonReader::axes(const json& v, const std::string& path) const {
  if (!v.is_array() || v.size() != 3) fail(path, "must be an array of 3 unit rows");
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    m.row(r) = vec3(v[static_cast<std::size_t>(r)], path + "[" + std::to_string(r) + "]");
  if ((m * m.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-4)
    fail(path, "rows are not orthonormal");
  return m;
}

Pose JsonReader::pose(const json& v, const std::string& path) const {
  if (!v.is_array() || v.size() != 16)
    fail(path, "must be an array of 16 numbers (a 4x4 matrix, row by row)");
  std::array<double, 16> m{};
  for (std::size_t i = 0; i < 16; ++i)
    m[i] = number(v[i], path + "[" + std::to_string(i) + "]");
  std::string why;
  const auto T = poseFromRowMajor(m, &why);
  if (!T) fail(path, why);
  return *T;
}

std::vector<Pose> JsonReader::poses(const json& obj, const std::string& key) const {
  const json& a = member(obj, key, key);
  if (!a.is_array()) fail(key, "must be an array of poses");
  std::vector<Pose> out;
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    out.push_back(pose(a[i], key + "[" + std::to_string(i) + "]"));
  return out;
}

void JsonReader::header(const nlohmann::json& doc, const std::string& format,
                        const std::string& what, int version) const {
  if (!doc.is_object()) fail("", "the top level must be a JSON object");
  if (string(member(doc, "format", "format"), "format") != format)
    fail("format", "is not \"" + format + "\"; this is not " + what);
  const nlohmann::json& v = member(doc, "version", "version");
  if (!v.is_number_integer()) fail("version", "must be an integer");
  const std::string reads = " (this one reads version " + std::to_string(version) + ")";
  if (v.is_number_unsigned() ? v.get<std::uint64_t>() > static_cast<std::uint64_t>(version)
                             : v.get<std::int64_t>() > std::int64_t{version})
    fail("version", "version " + v.dump() + " was written by a newer ShaftWatch" + reads);
  if (v.get<std::int64_t>() < version)
    fail("version", "version " + v.dump() + " is not supported (this reads version " +
                        std::to_string(version) + ")");
}

}  // namespace sw
