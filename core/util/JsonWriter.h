#pragma once
// Small helpers for writing vectors and matrices into JSON documents (truth.json, changes.json),
// the counterpart of JsonReader's vec3. nlohmann writes the shortest decimal that parses back to
// the same double, so values round-trip exactly.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace sw {

inline nlohmann::json jsonVec3(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

// A 3 x 3 matrix as three row arrays (the axes of a box, as rows).
inline nlohmann::json jsonRows(const Eigen::Matrix3d& m) {
  nlohmann::json a = nlohmann::json::array();
  for (int r = 0; r < 3; ++r)
    a.push_back(jsonVec3(m.row(r).transpose()));
  return a;
}

}  // namespace sw
