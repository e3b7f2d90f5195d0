#include "core/sim/SimConfig.h"

#include <cmath>
#include <functional>
#include <limits>

#include "core/util/Error.h"
#include "core/util/FileIO.h"
#include "core/util/JsonReader.h"

namespace sw::sim {
using nlohmann::json;

const char* toString(SensorKind s) {
  switch (s) {
    case SensorKind::Points:
      return "points";
    case SensorKind::Tiff3D:
      return "tiff3d";
    case SensorKind::Profiler:
      return "profiler";
  }
  return "?";
}

const char* toString(ShaftShape s) {
  return s == ShaftShape::Circle ? "circle" : "rectangle";
}

const char* toString(ChangeType t) {
  switch (t) {
    case ChangeType::Bulge:
      return "bulge";
    case ChangeType::Spall:
      return "spall";
    case ChangeType::MissingBunton:
      return "missing_bunton";
    case ChangeType::FallenBlock:
      return "fallen_block";
  }
  return "?";
}

namespace {

constexpr double kBig = std::numeric_limits<double>::max();

// The shared JsonReader, plus the range checks that configuration values need.
class Reader : public JsonReader {
 public:
  using JsonReader::JsonReader;
  double number(const json& v, const std::string& key, double lo, double hi) const {
    if (!v.is_number()) fail(key, "must be a number, not " + std::string(v.type_name()));
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi)
      fail(key, "must be in [" + format(lo) + ", " + format(hi) + "], not " + v.dump());
    return x;
  }
  int integer(const json& v, const std::string& key, int lo, int hi) const {
    if (!v.is_number_integer())
      fail(key, "must be an integer, not " + std::string(v.type_name()) + " " + v.dump());
    const auto x = v.get<long long>();
    if (x < lo || x > hi)
      fail(key,
           "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], not " + v.dump());
    return static_cast<int>(x);
  }
  bool boolean(const json& v, const std::string& key) const {
    if (!v.is_boolean()) fail(key, "must be true or false, not " + std::string(v.type_name()));
    return v.get<bool>();
  }
  std::string text(const json& v, const std::string& key) const { return string(v, key); }
  template <int N>
  Eigen::Matrix<double, N, 1> vector(const json& v, const std::string& key, double lo,
                                     double hi) const {
    if (!v.is_array() || v.size() != N)
      fail(key, "must be an array of " + std::to_string(N) + " numbers");
    Eigen::Matrix<double, N, 1> out;
    for (int i = 0; i < N; ++i)
      out[i] = number(v[static_cast<std::size_t>(i)], key + "[" + std::to_string(i) + "]", lo, hi);
    return out;
  }

 private:
  static std::string format(double x) {
    if (x >= kBig) return "inf";
    if (x <= -kBig) return "-inf";
    if (std::abs(x) < 1e15 && x == std::floor(x)) return std::to_string(static_cast<long long>(x));
    return json(x).dump();
  }
};

struct Field {
  std::string key;
  std::function<void(SimConfig&, const json&, const Reader&)> set;
  std::function<json(const SimConfig&)> get;
};

using NumberAccess = std::function<double&(SimConfig&)>;

Field numberField(std::string key, NumberAccess access, double lo, double hi) {
  return {
      key,
      [=](SimConfig& c, const json& v, const Reader& r) { access(c) = r.number(v, key, lo, hi); },
      [=](const SimConfig& c) { return json(access(const_cast<SimConfig&>(c))); }};
}

Field integerField(std::string key, std::function<int&(SimConfig&)> access, int lo, int hi) {
  return {
      key,
      [=](SimConfig& c, const json& v, const Reader& r) { access(c) = r.integer(v, key, lo, hi); },
      [=](const SimConfig& c) { return json(access(const_cast<SimConfig&>(c))); }};
}

Field boolField(std::string key, std::function<bool&(SimConfig&)> access) {
  return {key, [=](SimConfig& c, const json& v, const Reader& r) { access(c) = r.boolean(v, key); },
          [=](const SimConfig& c) { return json(access(const_cast<SimConfig&>(c))); }};
}

template <int N>
Field vectorField(std::string key, std::function<Eigen::Matrix<double, N, 1>&(SimConfig&)> access,
                  double lo, double hi) {
  return {key,
          [=](SimConfig& c, const json& v, const Reader& r) {
            access(c) = r.vector<N>(v, key, lo, hi);
          },
          [=](const SimConfig& c) {
            const auto& x = access(const_cast<SimConfig&>(c));
            json a = json::array();
            for (int i = 0; i < N; ++i)
              a.push_back(x[i]);
            return a;
          }};
}

#define SW_ACCESS(expr)        \
  [](SimConfig & c) -> auto& { \
    return c.expr;             \
  }

void addCampaignFields(std::vector<Field>& fields, const std::string& prefix,
                       CampaignParams SimConfig::*member) {
  auto num = [&](const char* name, double CampaignParams::*m, double lo, double hi) {
    fields.push_back(numberField(
        prefix + name, [=](SimConfig& c) -> double& { return (c.*member).*m; }, lo, hi));
  };
  num("heading_deg", &CampaignParams::heading_deg, -360, 360);
  num("lateral_drift_per_m", &CampaignParams::lateral_drift_per_m, 0, 1);
  num("lateral_drift_bearing_deg", &CampaignParams::lateral_drift_bearing_deg, -360, 360);
  num("along_drift_per_m", &CampaignParams::along_drift_per_m, 0, 1);
  num("yaw_drift_deg_per_m", &CampaignParams::yaw_drift_deg_per_m, 0, 1);
  num("roll_pitch_noise_deg", &CampaignParams::roll_pitch_noise_deg, 0, 5);
  num("initial_yaw_deg", &CampaignParams::initial_yaw_deg, -180, 180);
  fields.push_back(vectorField<3>(
      prefix + "initial_offset_m",
      [=](SimConfig& c) -> Eigen::Vector3d& { return (c.*member).initial_offset_m; }, -10, 10));
  const std::string key = prefix + "date";
  fields.push_back(
      {key,
       [=](SimConfig& c, const json& v, const Reader& r) { (c.*member).date = r.text(v, key); },
       [=](const SimConfig& c) { return json((c.*member).date); }});
}

template <typename E>
Field enumField(std::string key, std::function<E&(SimConfig&)> access,
                std::vector<std::pair<std::string, E>> names) {
  return {key,
          [=](SimConfig& c, const json& v, const Reader& r) {
            const std::string s = r.text(v, key);
            std::string all;
            for (const auto& [n, e] : names) {
              if (n == s) {
                access(c) = e;
                return;
              }
              all += (all.empty() ? "\"" : ", \"") + n + "\"";
            }
            r.fail(key, "\"" + s + "\" is not one of " + all);
          },
          [=](const SimConfig& c) {
            for (const auto& [n, e] : names)
              if (e == access(const_cast<SimConfig&>(c))) return json(n);
            return json();
          }};
}

const std::vector<Field>& fields() {
  static const std::vector<Field> table = [] {
    std::vector<Field> f;
    f.push_back(enumField<SensorKind>("sensor", SW_ACCESS(sensor),
                                      {{"points", SensorKind::Points},
                                       {"tiff3d", SensorKind::Tiff3D},
                                       {"profiler", SensorKind::Profiler}}));
    f.push_back(integerField("noise_stream", SW_ACCESS(noise_stream), 0, 1000000));
    f.push_back(enumField<ShaftShape>(
        "shape", SW_ACCESS(shape),
        {{"circle", ShaftShape::Circle}, {"rectangle", ShaftShape::Rectangle}}));
    f.push_back(numberField("radius_m", SW_ACCESS(radius_m), 1.0, 10));
    f.push_back(vectorField<2>("size_m", SW_ACCESS(size_m), 1.5, 20));
    f.push_back(numberField("corner_radius_m", SW_ACCESS(corner_radius_m), 0.3, 10));
    f.push_back(numberField("shaft_length_m", SW_ACCESS(shaft_length_m), 2, 5000));
    f.push_back(numberField("inclination_deg", SW_ACCESS(inclination_deg), 0, 5));
    f.push_back(
        numberField("inclination_bearing_deg", SW_ACCESS(inclination_bearing_deg), -360, 360));
    f.push_back(numberField("meander_amplitude_m", SW_ACCESS(meander_amplitude_m), 0, 2));
    f.push_back(numberField("meander_wavelength_m", SW_ACCESS(meander_wavelength_m), 2, 1000));
    f.push_back(numberField("undulation_amplitude_m", SW_ACCESS(undulation_amplitude_m), 0, 0.2));
    f.push_back(
        numberField("undulation_wavelength_m", SW_ACCESS(undulation_wavelength_m), 0.5, 100));
    f.push_back(numberField("roughness_amplitude_m", SW_ACCESS(roughness_amplitude_m), 0, 0.05));
    f.push_back(numberField("roughness_wavelength_m", SW_ACCESS(roughness_wavelength_m), 0.02, 2));
    f.push_back(boolField("buntons", SW_ACCESS(buntons)));
    f.push_back(numberField("bunton_spacing_m", SW_ACCESS(bunton_spacing_m), 1, 100));
    f.push_back(numberField("bunton_first_depth_m", SW_ACCESS(bunton_first_depth_m), 0.5, 1000));
    f.push_back(numberField("bunton_offset_m", SW_ACCESS(bunton_offset_m), 0.3, 10));
    f.push_back(numberField("bunton_width_m", SW_ACCESS(bunton_width_m), 0.05, 1));
    f.push_back(numberField("bunton_height_m", SW_ACCESS(bunton_height_m), 0.05, 1));
    f.push_back(boolField("guide_rails", SW_ACCESS(guide_rails)));
    f.push_back(boolField("pipe_column", SW_ACCESS(pipe_column)));
    f.push_back(numberField("pipe_radius_m", SW_ACCESS(pipe_radius_m), 0.02, 1));
    f.push_back(vectorField<2>("pipe_position_m", SW_ACCESS(pipe_position_m), -10, 10));
    f.push_back(numberField("flange_spacing_m", SW_ACCESS(flange_spacing_m), 0.5, 100));
    f.push_back(numberField("start_depth_m", SW_ACCESS(start_depth_m), 0.2, 5000));
    f.push_back(numberField("frame_spacing_m", SW_ACCESS(frame_spacing_m), 0.01, 20));
    f.push_back(numberField("profiler_spacing_m", SW_ACCESS(profiler_spacing_m), 0.005, 5));
    f.push_back(numberField("speed_m_s", SW_ACCESS(speed_m_s), 0.01, 20));
    f.push_back(numberField("sway_amplitude_m", SW_ACCESS(sway_amplitude_m), 0, 0.3));
    f.push_back(numberField("sway_wavelength_m", SW_ACCESS(sway_wavelength_m), 0.5, 1000));
    f.push_back(numberField("wobble_deg", SW_ACCESS(wobble_deg), 0, 5));
    f.push_back(numberField("wobble_wavelength_m", SW_ACCESS(wobble_wavelength_m), 0.5, 1000));
    addCampaignFields(f, "reference_", &SimConfig::reference);
    addCampaignFields(f, "current_", &SimConfig::current);
    f.push_back(numberField("range_noise_m", SW_ACCESS(range_noise_m), 0, 0.5));
    f.push_back(numberField("dropout_fraction", SW_ACCESS(dropout_fraction), 0, 0.95));
    f.push_back(numberField("grazing_dropout_cos", SW_ACCESS(grazing_dropout_cos), 0, 0.99));
    f.push_back(numberField("outlier_fraction", SW_ACCESS(outlier_fraction), 0, 0.5));
    f.push_back(numberField("min_range_m", SW_ACCESS(min_range_m), 0, 5));
    f.push_back(numberField("max_range_m", SW_ACCESS(max_range_m), 1, 200));
    f.push_back(integerField("points_azimuth_count", SW_ACCESS(points_azimuth_count), 8, 10000));
    f.push_back(
        integerField("points_elevation_count", SW_ACCESS(points_elevation_count), 1, 10000));
    f.push_back(
        numberField("points_elevation_max_deg", SW_ACCESS(points_elevation_max_deg), 1, 85));
    f.push_back(numberField("ray_jitter", SW_ACCESS(ray_jitter), 0, 0.5));
    f.push_back(integerField("camera_width", SW_ACCESS(camera_width), 8, 4096));
    f.push_back(integerField("camera_height", SW_ACCESS(camera_height), 8, 4096));
    f.push_back(numberField("camera_hfov_deg", SW_ACCESS(camera_hfov_deg), 10, 150));
    f.push_back(numberField("camera_tilt_deg", SW_ACCESS(camera_tilt_deg), -60, 60));
    f.push_back(numberField("rig_radius_m", SW_ACCESS(rig_radius_m), 0, 1));
    f.push_back(integerField("profiler_beams", SW_ACCESS(profiler_beams), 8, 100000));
    return f;
  }();
  return table;
}

#undef SW_ACCESS

// --- changes ---------------------------------------------------------------------------------

const std::vector<std::pair<std::string, ChangeType>>& changeTypes() {
  static const std::vector<std::pair<std::string, ChangeType>> t = {
      {"bulge", ChangeType::Bulge},
      {"spall", ChangeType::Spall},
      {"missing_bunton", ChangeType::MissingBunton},
      {"fallen_block", ChangeType::FallenBlock}};
  return t;
}

bool isWallChange(ChangeType t) {
  return t == ChangeType::Bulge || t == ChangeType::Spall;
}

int parseSide(const json& v, const std::string& key, const Reader& r) {
  const std::string s = r.text(v, key);
  if (s == "east") return 0;
  if (s == "west") return 1;
  r.fail(key, "\"" + s + "\" is not \"east\" or \"west\"");
}

int parseSegment(const json& v, const std::string& key, const Reader& r) {
  const std::string s = r.text(v, key);
  if (s == "south") return 0;
  if (s == "middle") return 1;
  if (s == "north") return 2;
  r.fail(key, "\"" + s + "\" is not \"south\", \"middle\" or \"north\"");
}

ChangeSpec parseChange(const json& obj, const std::string& path, const Reader& r) {
  if (!obj.is_object()) r.fail(path, "must be an object");
  const auto type_it = obj.find("type");
  if (type_it == obj.end()) r.fail(path, "missing key \"type\"");
  const std::string type = r.text(*type_it, path + ".type");
  ChangeSpec c;
  bool known = false;
  std::string all;
  for (const auto& [n, t] : changeTypes()) {
    all += (all.empty() ? "\"" : ", \"") + n + "\"";
    if (n == type) {
      c.type = t;
      known = true;
    }
  }
  if (!known) r.fail(path + ".type", "\"" + type + "\" is not one of " + all);
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string& k = it.key();
    const std::string key = path + "." + k;
    const json& v = it.value();
    if (k == "type") continue;
    if (k == "description") {
      c.description = r.text(v, key);
    } else if (isWallChange(c.type) && k == "bearing_deg") {
      c.bearing_deg = r.number(v, key, -360, 360);
    } else if (isWallChange(c.type) && k == "depth_m") {
      c.depth_m = r.number(v, key, 0, 5000);
    } else if (isWallChange(c.type) && k == "width_m") {
      c.width_m = r.number(v, key, 0.05, 10);
    } else if (isWallChange(c.type) && k == "height_m") {
      c.height_m = r.number(v, key, 0.05, 10);
    } else if (isWallChange(c.type) && k == "displacement_m") {
      c.displacement_m = r.number(v, key, 0.001, 0.5);
    } else if (isWallChange(c.type) && k == "flat_fraction") {
      c.flat_fraction = r.number(v, key, 0, 0.9);
    } else if (!isWallChange(c.type) && k == "level") {
      c.level = r.integer(v, key, 0, 100000);
    } else if (!isWallChange(c.type) && k == "side") {
      c.side = parseSide(v, key, r);
    } else if (!isWallChange(c.type) && k == "segment") {
      c.segment = parseSegment(v, key, r);
    } else if (c.type == ChangeType::FallenBlock && k == "size_m") {
      c.block_size_m = r.vector<3>(v, key, 0.05, 2);
    } else if (c.type == ChangeType::FallenBlock && k == "offset_m") {
      c.block_offset_m = r.number(v, key, -10, 10);
    } else if (c.type == ChangeType::FallenBlock && k == "yaw_deg") {
      c.block_yaw_deg = r.number(v, key, -360, 360);
    } else {
      r.fail(key, "unknown key for a change of type \"" + type +
                      "\" (see docs/simulator.md for the keys)");
    }
  }
  return c;
}

json changeToJson(const ChangeSpec& c) {
  json j;
  j["type"] = toString(c.type);
  if (isWallChange(c.type)) {
    j["bearing_deg"] = c.bearing_deg;
    j["depth_m"] = c.depth_m;
    j["width_m"] = c.width_m;
    j["height_m"] = c.height_m;
    j["displacement_m"] = c.displacement_m;
    j["flat_fraction"] = c.flat_fraction;
  } else {
    static const char* kSegments[] = {"south", "middle", "north"};
    j["level"] = c.level;
    j["side"] = c.side == 0 ? "east" : "west";
    j["segment"] = kSegments[c.segment];
    if (c.type == ChangeType::FallenBlock) {
      j["size_m"] = {c.block_size_m.x(), c.block_size_m.y(), c.block_size_m.z()};
      j["offset_m"] = c.block_offset_m;
      j["yaw_deg"] = c.block_yaw_deg;
    }
  }
  if (!c.description.empty()) j["description"] = c.description;
  return j;
}

}  // namespace

void applyConfigJson(SimConfig& config, const json& overrides, const std::string& file_name) {
  const Reader r(file_name);
  if (!overrides.is_object()) r.fail("", "the top level must be a JSON object");
  for (auto it = overrides.begin(); it != overrides.end(); ++it) {
    const std::string& key = it.key();
    if (key == "changes") {
      if (!it->is_array()) r.fail("changes", "must be an array of change objects");
      std::vector<ChangeSpec> changes;
      for (std::size_t i = 0; i < it->size(); ++i)
        changes.push_back(parseChange((*it)[i], "changes[" + std::to_string(i) + "]", r));
      config.changes = std::move(changes);
      continue;
    }
    bool found = false;
    for (const Field& f : fields()) {
      if (f.key == key) {
        f.set(config, *it, r);
        found = true;
        break;
      }
    }
    if (!found) r.fail(key, "unknown key (see docs/simulator.md for the keys)");
  }
}

void applyConfigFile(SimConfig& config, const std::string& path) {
  const MappedFile file(path);
  const json doc = parseJson(file.text(), displayName(path));
  applyConfigJson(config, doc, displayName(path));
}

json configToJson(const SimConfig& config) {
  json j = json::object();
  for (const Field& f : fields())
    j[f.key] = f.get(config);
  json changes = json::array();
  for (const ChangeSpec& c : config.changes)
    changes.push_back(changeToJson(c));
  j["changes"] = std::move(changes);
  return j;
}

}  // namespace sw::sim
