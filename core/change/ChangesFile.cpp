#include "core/change/ChangesFile.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>

#include "core/util/Error.h"
#include "core/util/FileIO.h"
#include "core/util/JsonReader.h"
#include "core/util/JsonWriter.h"

namespace sw {
using nlohmann::json;

namespace {

constexpr const char* kFormat = "shaftwatch-changes";
constexpr int kVersion = 1;
// Axes written by a PCA are orthonormal to 1e-15; other writers may print fewer digits.
constexpr double kAxesTolerance = 1e-3;

json optionalNumber(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}

json parameters(const ChangeConfig& c, const json& extra) {
  json p = changeConfigJson(c);
  if (extra.is_null()) return p;
  if (!extra.is_object())
    throw std::invalid_argument("changesToJson: extra_parameters must be a JSON object");
  for (auto it = extra.begin(); it != extra.end(); ++it) {
    if (p.contains(it.key()))
      throw std::invalid_argument("changesToJson: extra parameter \"" + it.key() +
                                  "\" repeats a ChangeConfig field");
    p[it.key()] = it.value();
  }
  return p;
}

void putBox(json& j, const Box3& b) {
  j["center"] = jsonVec3(b.center);
  j["extent"] = jsonVec3(b.extent);
  j["axes"] = jsonRows(b.axes);
}

json changeJson(const DetectedChange& c) {
  json j = {{"id", c.id},
            {"kind", toString(c.kind)},
            {"max_displacement_m", c.max_displacement_m},
            {"mean_displacement_m", c.mean_displacement_m},
            {"area_m2", c.area_m2},
            {"volume_m3", c.volume_m3},
            {"excess_volume_m3", c.excess_volume_m3},
            {"depth_m", c.depth_m},
            {"bearing_deg", c.bearing_deg},
            {"score", c.score},
            {"voxels", c.voxels},
            {"z_min", c.z_min},
            {"z_max", c.z_max}};
  if (c.point_standout_m) j["point_standout_m"] = *c.point_standout_m;
  putBox(j, c.box);
  return j;
}

json uncoveredJson(const UncoveredArea& a) {
  json j = {{"seen_by", a.seen_by},         {"area_m2", a.area_m2}, {"depth_m", a.depth_m},
            {"bearing_deg", a.bearing_deg}, {"z_min", a.z_min},     {"z_max", a.z_max}};
  putBox(j, a.box);
  return j;
}

// The reader's checks beyond JsonReader's: ranges, enumerations, and keys that come in pairs.
// Keys are addressed by `prefix` (the path of the enclosing object with a trailing dot, "" at
// the top) and the key.
class ChangesReader {
 public:
  explicit ChangesReader(const std::string& name) : r_(name) {}

  LoadedChanges read(const json& doc) const {
    r_.header(doc, kFormat, "a changes file", kVersion);

    LoadedChanges out;
    out.reference = r_.string(r_.member(doc, "reference", "reference"), "reference");
    out.current = r_.string(r_.member(doc, "current", "current"), "current");
    out.created_by = r_.optionalString(doc, "created_by", "");
    out.parameters = r_.member(doc, "parameters", "parameters");
    if (!out.parameters.is_object()) r_.fail("parameters", "must be an object");

    ChangeSet& set = out.set;
    if (const json* limit = optionalObject(doc, "detection_limit", "")) {
      set.limit = detectionLimit(*limit, "detection_limit.");
      out.has_detection_limit = true;
    }
    if (const json* cov = optionalObject(doc, "coverage", "")) {
      set.coverage.compared_m2 = nonNegative(*cov, "compared_m2", "coverage.");
      set.coverage.reference_only_m2 = nonNegative(*cov, "reference_only_m2", "coverage.");
      set.coverage.current_only_m2 = nonNegative(*cov, "current_only_m2", "coverage.");
      if (cov->contains("sparse_m2"))
        set.coverage.sparse_m2 = nonNegative(*cov, "sparse_m2", "coverage.");
      out.has_coverage = true;
    }
    if (const auto it = doc.find("z_range"); it != doc.end() && !it->is_null()) {
      if (!it->is_array() || it->size() != 2)
        r_.fail("z_range", "must be an array of 2 numbers [z_min, z_max]");
      set.z_min = r_.number((*it)[0], "z_range[0]");
      set.z_max = r_.number((*it)[1], "z_range[1]");
      if (set.z_min > set.z_max) r_.fail("z_range", "z_min is above z_max");
      out.has_z_range = true;
    }

    const json& changes = r_.member(doc, "changes", "changes");
    if (!changes.is_array()) r_.fail("changes", "must be an array");
    set.changes.reserve(changes.size());
    std::set<int> ids;
    for (std::size_t i = 0; i < changes.size(); ++i) {
      const std::string path = "changes[" + std::to_string(i) + "]";
      set.changes.push_back(change(changes[i], path));
      if (!ids.insert(set.changes.back().id).second)
        r_.fail(path + ".id", "id " + std::to_string(set.changes.back().id) +
                                  " is used by an earlier change too");
    }
    // Optional (written since 2026-12-24): the changes the campaigns' points did not show.
    if (const auto it = doc.find("dismissed"); it != doc.end() && !it->is_null()) {
      if (!it->is_array()) r_.fail("dismissed", "must be an array");
      set.dismissed.reserve(it->size());
      for (std::size_t i = 0; i < it->size(); ++i)
        set.dismissed.push_back(change((*it)[i], "dismissed[" + std::to_string(i) + "]"));
    }
    if (const auto it = doc.find("not_covered"); it != doc.end() && !it->is_null()) {
      if (!it->is_array()) r_.fail("not_covered", "must be an array");
      set.uncovered.reserve(it->size());
      for (std::size_t i = 0; i < it->size(); ++i)
        set.uncovered.push_back(uncovered((*it)[i], "not_covered[" + std::to_string(i) + "]"));
    }
    return out;
  }

 private:
  JsonReader r_;

  const json* optionalObject(const json& obj, const std::string& key,
                             const std::string& prefix) const {
    const auto it = obj.find(key);
    if (it == obj.end() || it->is_null()) return nullptr;
    if (!it->is_object()) r_.fail(prefix + key, "must be an object");
    return &*it;
  }

  double number(const json& obj, const std::string& key, const std::string& prefix) const {
    return r_.number(r_.member(obj, key, prefix + key), prefix + key);
  }

  double nonNegative(const json& obj, const std::string& key, const std::string& prefix) const {
    const double v = number(obj, key, prefix);
    if (v < 0) r_.fail(prefix + key, "must not be negative");
    return v;
  }

  std::int64_t integer(const json& v, const std::string& path, std::int64_t lo,
                       std::int64_t hi) const {
    const std::string range =
        "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!v.is_number_integer())
      r_.fail(path, "must be " + range + ", not " + (v.is_number() ? v.dump() : v.type_name()));
    // nlohmann keeps a non-negative integer from text as unsigned, one from code as signed.
    const bool fits =
        v.is_number_unsigned()
            ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi) &&
                  (lo <= 0 || v.get<std::uint64_t>() >= static_cast<std::uint64_t>(lo))
            : v.get<std::int64_t>() >= lo && v.get<std::int64_t>() <= hi;
    if (!fits) r_.fail(path, "must be " + range + ", not " + v.dump());
    return v.get<std::int64_t>();
  }

  std::string oneOf(const json& obj, const std::string& key, const std::string& prefix,
                    std::initializer_list<const char*> allowed, const std::string& what) const {
    const std::string v = r_.string(r_.member(obj, key, prefix + key), prefix + key);
    std::string list;
    for (const char* a : allowed) {
      if (v == a) return v;
      list += std::string(list.empty() ? "" : " or ") + "\"" + a + "\"";
    }
    r_.fail(prefix + key, quotedToken(v) + " is not " + what + " (" + list + ")");
  }

  Eigen::Matrix3d axes(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 3) r_.fail(path, "must be an array of 3 unit rows");
    Eigen::Matrix3d m;
    for (int row = 0; row < 3; ++row)
      m.row(row) =
          r_.vec3(v[static_cast<std::size_t>(row)], path + "[" + std::to_string(row) + "]");
    if ((m * m.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > kAxesTolerance)
      r_.fail(path, "rows are not orthonormal (tolerance 1e-3)");
    return m;
  }

  Box3 box(const json& obj, const std::string& prefix) const {
    Box3 b;
    b.center = r_.vec3(r_.member(obj, "center", prefix + "center"), prefix + "center");
    b.extent = r_.vec3(r_.member(obj, "extent", prefix + "extent"), prefix + "extent");
    if ((b.extent.array() < 0).any()) r_.fail(prefix + "extent", "must not be negative");
    b.axes = axes(r_.member(obj, "axes", prefix + "axes"), prefix + "axes");
    return b;
  }

  double bearing(const json& obj, const std::string& prefix) const {
    const double b = number(obj, "bearing_deg", prefix);
    if (!(b >= 0 && b < 360)) r_.fail(prefix + "bearing_deg", "must be in [0, 360)");
    return b;
  }

  // z_min and z_max, both or neither when `required` is false.
  void zPair(const json& obj, const std::string& prefix, bool required, double& z_min,
             double& z_max) const {
    const bool has_min = obj.contains("z_min"), has_max = obj.contains("z_max");
    if (!required && !has_min && !has_max) return;
    if (has_min != has_max)
      r_.fail(prefix + (has_min ? "z_min" : "z_max"),
              std::string("is given without ") + (has_min ? "z_max" : "z_min"));
    z_min = number(obj, "z_min", prefix);
    z_max = number(obj, "z_max", prefix);
    if (z_min > z_max) r_.fail(prefix + "z_min", "is above z_max");
  }

  DetectionLimit detectionLimit(const json& j, const std::string& prefix) const {
    DetectionLimit d;
    d.surface_noise_m = nonNegative(j, "surface_noise_m", prefix);
    d.bias_m = number(j, "bias_m", prefix);
    d.misfit_m = nonNegative(j, "misfit_m", prefix);
    d.registration_m = nonNegative(j, "registration_m", prefix);
    d.registration_source =
        oneOf(j, "registration_source", prefix, {"given", "measured"}, "a registration source");
    d.lod95_m = nonNegative(j, "lod95_m", prefix);
    d.threshold_m = nonNegative(j, "threshold_m", prefix);
    const json& fixed = r_.member(j, "fixed", prefix + "fixed");
    if (!fixed.is_boolean()) r_.fail(prefix + "fixed", "must be true or false");
    d.fixed = fixed.get<bool>();
    auto count = [&](const char* key) {
      return static_cast<std::size_t>(integer(r_.member(j, key, prefix + key), prefix + key, 0,
                                              std::numeric_limits<std::int64_t>::max()));
    };
    d.samples = count("samples");
    // Optional (written since 2026-12): absent in older files.
    if (j.contains("lateral_shift_max_m"))
      d.lateral_shift_max_m = nonNegative(j, "lateral_shift_max_m", prefix);
    // Optional (written since 2026-12-23): the false-alarm limit from the clusters' tail.
    if (j.contains("clusters")) d.clusters = count("clusters");
    if (j.contains("excess_scale_m3"))
      d.excess_scale_m3 = nonNegative(j, "excess_scale_m3", prefix);
    if (j.contains("min_excess_volume_m3"))
      d.min_excess_volume_m3 = nonNegative(j, "min_excess_volume_m3", prefix);
    // Optional (written since 2026-12-24): the minimum weight used and the wall weights.
    auto weight = [&](const char* key) {
      return static_cast<int>(integer(r_.member(j, key, prefix + key), prefix + key, 0, 65535));
    };
    if (j.contains("min_weight_used")) d.min_weight_used = weight("min_weight_used");
    if (j.contains("reference_wall_weight"))
      d.reference_wall_weight = weight("reference_wall_weight");
    if (j.contains("current_wall_weight")) d.current_wall_weight = weight("current_wall_weight");
    if (j.contains("below_excess")) d.below_excess = count("below_excess");
    // Optional (written since 2026-12-24): the changes were checked against the points.
    if (const auto it = j.find("points_checked"); it != j.end()) {
      if (!it->is_boolean()) r_.fail(prefix + "points_checked", "must be true or false");
      d.points_checked = it->get<bool>();
    }
    return d;
  }

  DetectedChange change(const json& c, const std::string& path) const {
    if (!c.is_object()) r_.fail(path, "must be an object");
    const std::string p = path + ".";
    DetectedChange d;
    d.id = static_cast<int>(
        integer(r_.member(c, "id", p + "id"), p + "id", 1, std::numeric_limits<int>::max()));
    d.kind = oneOf(c, "kind", p, {"gain", "loss"}, "a kind of change") == "gain" ? ChangeKind::Gain
                                                                                 : ChangeKind::Loss;
    d.box = box(c, p);
    d.max_displacement_m = nonNegative(c, "max_displacement_m", p);
    d.mean_displacement_m = nonNegative(c, "mean_displacement_m", p);
    d.area_m2 = nonNegative(c, "area_m2", p);
    d.volume_m3 = nonNegative(c, "volume_m3", p);
    d.depth_m = number(c, "depth_m", p);
    d.bearing_deg = bearing(c, p);
    d.score = number(c, "score", p);
    if (!(d.score >= 0 && d.score <= 1)) r_.fail(p + "score", "must be in [0, 1]");
    // Optional (written since 2026-12-23).
    if (c.contains("excess_volume_m3")) d.excess_volume_m3 = number(c, "excess_volume_m3", p);
    if (const auto it = c.find("voxels"); it != c.end())
      d.voxels = static_cast<std::size_t>(
          integer(*it, p + "voxels", 0, std::numeric_limits<std::int64_t>::max()));
    if (c.contains("point_standout_m")) d.point_standout_m = number(c, "point_standout_m", p);
    zPair(c, p, false, d.z_min, d.z_max);
    return d;
  }

  UncoveredArea uncovered(const json& a, const std::string& path) const {
    if (!a.is_object()) r_.fail(path, "must be an object");
    const std::string p = path + ".";
    UncoveredArea u;
    u.seen_by = oneOf(a, "seen_by", p, {"reference", "current"}, "a campaign");
    u.box = box(a, p);
    u.area_m2 = nonNegative(a, "area_m2", p);
    u.depth_m = number(a, "depth_m", p);
    u.bearing_deg = bearing(a, p);
    zPair(a, p, true, u.z_min, u.z_max);
    return u;
  }
};

}  // namespace

json changeConfigJson(const ChangeConfig& c) {
  return {{"threshold_m", optionalNumber(c.threshold_m)},
          {"registration_m", optionalNumber(c.registration_m)},
          {"min_threshold_m", c.min_threshold_m},
          {"min_area_m2", c.min_area_m2},
          {"false_rate_per_100m", c.false_rate_per_100m},
          {"min_uncovered_area_m2", c.min_uncovered_area_m2},
          {"merge_gap_m", c.merge_gap_m},
          {"join_gap_m", c.join_gap_m},
          {"smoothing_m", c.smoothing_m},
          {"opening_px", c.opening_px},
          {"closing_px", c.closing_px},
          {"max_displacement_m", c.max_displacement_m},
          {"min_weight", c.min_weight},
          {"min_weight_ratio", c.min_weight_ratio},
          {"min_typical_weight", c.min_typical_weight},
          {"point_check", c.point_check}};
}

json changesToJson(const ChangeSet& set, const ChangeConfig& config,
                   const ChangesSources& sources) {
  json changes = json::array();
  for (const DetectedChange& c : set.changes)
    changes.push_back(changeJson(c));
  json uncovered = json::array();
  for (const UncoveredArea& a : set.uncovered)
    uncovered.push_back(uncoveredJson(a));
  json dismissed = json::array();
  for (const DetectedChange& c : set.dismissed)
    dismissed.push_back(changeJson(c));
  const DetectionLimit& l = set.limit;
  const CoverageSummary& cov = set.coverage;
  json doc = {{"format", kFormat},
              {"version", kVersion},
              {"created_by", sources.created_by},
              {"reference", sources.reference},
              {"current", sources.current},
              {"parameters", parameters(config, sources.extra_parameters)},
              {"detection_limit",
               {{"surface_noise_m", l.surface_noise_m},
                {"bias_m", l.bias_m},
                {"misfit_m", l.misfit_m},
                {"registration_m", l.registration_m},
                {"registration_source", l.registration_source},
                {"lod95_m", l.lod95_m},
                {"threshold_m", l.threshold_m},
                {"fixed", l.fixed},
                {"samples", l.samples},
                {"lateral_shift_max_m", l.lateral_shift_max_m},
                {"clusters", l.clusters},
                {"excess_scale_m3", l.excess_scale_m3},
                {"min_excess_volume_m3", l.min_excess_volume_m3},
                {"below_excess", l.below_excess},
                {"min_weight_used", l.min_weight_used},
                {"reference_wall_weight", l.reference_wall_weight},
                {"current_wall_weight", l.current_wall_weight},
                {"points_checked", l.points_checked}}},
              {"coverage",
               {{"compared_m2", cov.compared_m2},
                {"reference_only_m2", cov.reference_only_m2},
                {"current_only_m2", cov.current_only_m2},
                {"sparse_m2", cov.sparse_m2}}},
              {"z_range", {set.z_min, set.z_max}},
              {"changes", std::move(changes)},
              {"dismissed", std::move(dismissed)},
              {"not_covered", std::move(uncovered)}};
  // What is written must read back: a detector bug (a NaN, a score above 1) fails here, naming
  // the key, instead of in whichever program opens the file later.
  try {
    (void)ChangesReader("changes.json").read(doc);
  } catch (const InputError& e) {
    throw std::invalid_argument("changesToJson: " + e.where().describe() + ": " + e.problem());
  }
  return doc;
}

std::string changesText(const json& doc) {
  // Invalid UTF-8 in a path name is replaced rather than refused: the names are for people.
  return doc.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

void saveChanges(const std::filesystem::path& path, const json& doc) {
  writeTextAtomically(path, changesText(doc));
}

LoadedChanges parseChanges(std::string_view json_text, const std::string& name) {
  return ChangesReader(name).read(parseJson(json_text, name));
}

LoadedChanges loadChanges(const std::filesystem::path& path) {
  const MappedFile file(path);
  return parseChanges(file.text(), displayName(path));
}

}  // namespace sw
