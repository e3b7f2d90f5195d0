#include "core/project/InspectionParameters.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>

#include "core/change/ChangesFile.h"
#include "core/tsd/Fusion.h"
#include "core/tsd/TsdVolume.h"

namespace sw {
using nlohmann::json;

namespace {

// Reads the keys of one object, each at most once, with messages naming the key.
class ParameterReader {
 public:
  explicit ParameterReader(const json& parameters) : p_(parameters) {}

  // The value at `key`, or nullptr when absent or null.
  const json* find(const char* key) const {
    const auto it = p_.find(key);
    return it == p_.end() || it->is_null() ? nullptr : &*it;
  }
  bool has(const char* key) const { return find(key) != nullptr; }

  // A finite number in [lo, hi] (open at the ends where `lo_open` / `hi_open`).
  void number(const char* key, double& out, double lo, double hi, bool lo_open = false,
              bool hi_open = false, const char* unit = "") const {
    const json* v = find(key);
    if (v == nullptr) return;
    if (!v->is_number()) throw ParameterError(key, "must be a number, not " + typeName(*v));
    const double x = v->get<double>();
    const bool ok =
        std::isfinite(x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
    if (!ok)
      throw ParameterError(
          key, "must be " + range(lo, hi, lo_open, hi_open) + unit + ", not " + v->dump());
    out = x;
  }

  // threshold_m and registration_m: null (or absent) leaves them unset.
  void optionalNumber(const char* key, std::optional<double>& out, double lo, bool lo_open,
                      double hi) const {
    const auto it = p_.find(key);
    if (it == p_.end()) return;
    if (it->is_null()) {
      out.reset();
      return;
    }
    double x = 0;
    number(key, x, lo, hi, lo_open, false, " m");
    out = x;
  }

  void integer(const char* key, int& out, int lo, int hi) const {
    const json* v = find(key);
    if (v == nullptr) return;
    if (!v->is_number_integer())
      throw ParameterError(
          key, "must be an integer, not " + (v->is_number() ? v->dump() : typeName(*v)));
    // nlohmann keeps a non-negative integer from text as unsigned.
    const bool fits = v->is_number_unsigned()
                          ? v->get<std::uint64_t>() <= static_cast<std::uint64_t>(hi) &&
                                static_cast<std::int64_t>(v->get<std::uint64_t>()) >= lo
                          : v->get<std::int64_t>() >= lo && v->get<std::int64_t>() <= hi;
    if (!fits)
      throw ParameterError(key, "must be an integer in [" + std::to_string(lo) + ", " +
                                    std::to_string(hi) + "], not " + v->dump());
    out = static_cast<int>(v->get<std::int64_t>());
  }

  void boolean(const char* key, bool& out) const {
    const json* v = find(key);
    if (v == nullptr) return;
    if (!v->is_boolean()) throw ParameterError(key, "must be true or false, not " + v->dump());
    out = v->get<bool>();
  }

  void projection(const char* key, PointsProjection& out) const {
    const json* v = find(key);
    if (v == nullptr) return;
    for (const PointsProjection p :
         {PointsProjection::Auto, PointsProjection::CubeMap, PointsProjection::Cylindrical})
      if (v->is_string() && v->get<std::string>() == toString(p)) {
        out = p;
        return;
      }
    throw ParameterError(key, "must be \"auto\", \"cube-map\" or \"cylindrical\", not " +
                                  (v->is_string() ? v->dump() : typeName(*v)));
  }

 private:
  const json& p_;

  static std::string typeName(const json& v) { return v.type_name(); }
  static std::string text(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", x);
    return buf;
  }
  static std::string range(double lo, double hi, bool lo_open, bool hi_open) {
    if (hi == std::numeric_limits<double>::infinity())
      return std::string(lo_open ? "greater than " : "at least ") + text(lo);
    return std::string(lo_open ? "in (" : "in [") + text(lo) + ", " + text(hi) +
           (hi_open ? ")" : "]");
  }
};

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

ParameterError::ParameterError(std::string key, std::string problem)
    : std::invalid_argument(key + ": " + problem),
      key_(std::move(key)),
      problem_(std::move(problem)) {}

json inspectionParameters(const InspectionConfig& config) {
  const VolumeConfig& v = config.align.fuse.volume;
  json p = changeConfigJson(config.change);
  p["voxel_size_m"] = v.voxel_size_m;
  p["truncation_m"] = v.truncation_m;
  p["free_space_m"] = v.free_space_m;
  p["projection"] = toString(config.align.fuse.projection);
  p["hold_tilt"] = config.align.frame.hold_tilt;
  return p;
}

void applyInspectionParameters(const json& parameters, InspectionConfig& config) {
  if (!parameters.is_object())
    throw ParameterError("parameters",
                         std::string("must be an object, not ") + parameters.type_name());
  const ParameterReader r(parameters);
  // Work on copies, so that a refused value leaves `config` as it was.
  ChangeConfig c = config.change;
  VolumeConfig v = config.align.fuse.volume;
  PointsProjection projection = config.align.fuse.projection;
  bool hold_tilt = config.align.frame.hold_tilt;

  // The ranges of ChangeConfig::validate.
  r.optionalNumber("threshold_m", c.threshold_m, 0, true, 1.0);
  r.optionalNumber("registration_m", c.registration_m, 0, false, 1.0);
  r.number("min_threshold_m", c.min_threshold_m, 0, kInf, false, true, " m");
  r.number("min_area_m2", c.min_area_m2, 0, kInf, false, true, " m2");
  r.number("false_rate_per_100m", c.false_rate_per_100m, 0, 100, false, false);
  r.number("min_uncovered_area_m2", c.min_uncovered_area_m2, 0, kInf, false, true, " m2");
  r.number("merge_gap_m", c.merge_gap_m, 0, 5, false, false, " m");
  r.number("join_gap_m", c.join_gap_m, 0, 5, false, false, " m");
  r.number("smoothing_m", c.smoothing_m, 0, 1, false, false, " m");
  r.integer("opening_px", c.opening_px, 0, 5);
  r.integer("closing_px", c.closing_px, 0, 5);
  r.number("max_displacement_m", c.max_displacement_m, 0, 10, true, false, " m");
  r.integer("min_weight", c.min_weight, 1, 65535);
  r.number("min_weight_ratio", c.min_weight_ratio, 0, 1);
  r.number("min_typical_weight", c.min_typical_weight, 0, 1, true, false);
  r.boolean("point_check", c.point_check);

  // The ranges of VolumeConfig::validate; the truncation and the band depend on the voxel.
  r.number("voxel_size_m", v.voxel_size_m, 1e-4, 10, false, false, " m");
  if (r.has("voxel_size_m") && !r.has("truncation_m")) v.truncation_m = 3 * v.voxel_size_m;
  r.number("truncation_m", v.truncation_m, v.voxel_size_m, kInf, false, true,
           " m (one voxel or more)");
  if ((r.has("voxel_size_m") || r.has("truncation_m")) && !r.has("free_space_m"))
    v.free_space_m = defaultFreeSpaceBand(v.voxel_size_m, v.truncation_m);
  r.number("free_space_m", v.free_space_m, v.truncation_m, kInf, false, true,
           " m (the truncation or more)");
  r.projection("projection", projection);
  r.boolean("hold_tilt", hold_tilt);

  // What the keys cannot catch (a default of `config` itself out of range) is still refused.
  try {
    c.validate();
    v.validate();
  } catch (const std::invalid_argument& e) {
    throw ParameterError("parameters", e.what());
  }
  config.change = c;
  config.align.fuse.volume = v;
  config.align.fuse.projection = projection;
  config.align.frame.hold_tilt = hold_tilt;
}

}  // namespace sw
