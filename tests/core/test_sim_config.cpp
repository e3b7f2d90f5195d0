// --config files of the simulator: overrides by key, and clear errors.
#include <gtest/gtest.h>

#include "core/sim/Presets.h"
#include "core/sim/SimConfig.h"
#include "core/util/Error.h"
#include "support/TestSupport.h"

namespace sw::sim {
namespace {

using nlohmann::json;

std::string errorOf(const std::string& text) {
  SimConfig c = presetConfig("demo", 1);
  try {
    applyConfigJson(c, json::parse(text), "cfg.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SimConfig, OverridesFieldsByName) {
  SimConfig c = presetConfig("demo", 1);
  applyConfigJson(c, json::parse(R"({"sensor": "tiff3d", "radius_m": 3.1, "camera_width": 64,
                     "pipe_column": false, "current_lateral_drift_per_m": 0.05,
                     "reference_initial_offset_m": [0.1, 0, 0], "size_m": [6, 4],
                     "changes": [{"type": "spall", "depth_m": 12, "bearing_deg": 10},
                                 {"type": "fallen_block", "level": 2, "side": "west",
                                  "segment": "north", "size_m": [0.3, 0.2, 0.1]}]})"),
                  "cfg.json");
  EXPECT_EQ(c.sensor, SensorKind::Tiff3D);
  EXPECT_EQ(c.radius_m, 3.1);
  EXPECT_EQ(c.camera_width, 64);
  EXPECT_FALSE(c.pipe_column);
  EXPECT_EQ(c.current.lateral_drift_per_m, 0.05);
  EXPECT_EQ(c.reference.initial_offset_m.x(), 0.1);
  EXPECT_EQ(c.size_m.y(), 4.0);
  ASSERT_EQ(c.changes.size(), 2u);
  EXPECT_EQ(c.changes[0].type, ChangeType::Spall);
  EXPECT_EQ(c.changes[0].depth_m, 12.0);
  EXPECT_EQ(c.changes[0].width_m, 0.5);  // default
  EXPECT_EQ(c.changes[1].side, 1);
  EXPECT_EQ(c.changes[1].segment, 2);
  EXPECT_EQ(c.changes[1].block_size_m.z(), 0.1);
  // Untouched keys keep the preset's values.
  EXPECT_EQ(c.shaft_length_m, 25.0);
}

TEST(SimConfig, EffectiveConfigRoundTrips) {
  for (const std::string& preset : presetNames()) {
    const SimConfig c = presetConfig(preset, 3);
    const json j = configToJson(c);
    SimConfig d;  // defaults
    applyConfigJson(d, j, "truth.json");
    EXPECT_EQ(configToJson(d), j) << preset;
  }
}

TEST(SimConfig, ErrorsNameTheFileAndTheKey) {
  EXPECT_EQ(errorOf(R"({"radius": 3})"),
            "cfg.json: radius: unknown key (see docs/simulator.md for the keys)");
  EXPECT_EQ(errorOf(R"({"radius_m": "big"})"), "cfg.json: radius_m: must be a number, not string");
  EXPECT_EQ(errorOf(R"({"radius_m": 50})"), "cfg.json: radius_m: must be in [1, 10], not 50");
  EXPECT_EQ(errorOf(R"({"camera_width": 1.5})"),
            "cfg.json: camera_width: must be an integer, not number 1.5");
  EXPECT_EQ(errorOf(R"({"buntons": 1})"), "cfg.json: buntons: must be true or false, not number");
  EXPECT_EQ(errorOf(R"({"sensor": "lidar"})"),
            "cfg.json: sensor: \"lidar\" is not one of \"points\", \"tiff3d\", \"profiler\"");
  EXPECT_EQ(errorOf(R"({"size_m": [5]})"), "cfg.json: size_m: must be an array of 2 numbers");
  EXPECT_EQ(errorOf(R"({"changes": {}})"), "cfg.json: changes: must be an array of change objects");
  EXPECT_EQ(errorOf(R"({"changes": [{"depth_m": 3}]})"),
            "cfg.json: changes[0]: missing key \"type\"");
  EXPECT_EQ(errorOf(R"({"changes": [{"type": "crack"}]})"),
            "cfg.json: changes[0].type: \"crack\" is not one of \"bulge\", \"spall\", "
            "\"missing_bunton\", \"fallen_block\"");
  EXPECT_EQ(
      errorOf(R"({"changes": [{"type": "bulge"}, {"type": "missing_bunton", "width_m": 1}]})"),
      "cfg.json: changes[1].width_m: unknown key for a change of type \"missing_bunton\" "
      "(see docs/simulator.md for the keys)");
  EXPECT_EQ(errorOf(R"({"changes": [{"type": "missing_bunton", "side": "up"}]})"),
            "cfg.json: changes[0].side: \"up\" is not \"east\" or \"west\"");
  EXPECT_EQ(errorOf(R"([1, 2])"), "cfg.json: the top level must be a JSON object");
}

TEST(SimConfig, FileErrorsNameTheFile) {
  test::TempDir tmp;
  SimConfig c = presetConfig("demo", 1);
  test::writeFile(tmp / "bad.json", "{\"radius_m\": 2.4,\n \"seed\": }");
  try {
    applyConfigFile(c, (tmp / "bad.json").string());
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind((tmp / "bad.json").string() + ": byte ", 0), 0u) << what;
    EXPECT_NE(what.find(": not valid JSON: parse error"), std::string::npos) << what;
  }
  EXPECT_THROW(applyConfigFile(c, (tmp / "missing.json").string()), InputError);
  // A number beyond double range is a JSON error too, not a crash.
  test::writeFile(tmp / "huge.json", "{\"radius_m\": 1e999}");
  try {
    applyConfigFile(c, (tmp / "huge.json").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (tmp / "huge.json").string() + ": not valid JSON: number overflow parsing '1e999'");
  }
}

TEST(SimConfig, UnknownPresetListsThePresets) {
  try {
    presetConfig("deep", 1);
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(),
                 "unknown preset 'deep' (presets: demo, survey122, nochange, deep1000, rect60)");
  }
}

}  // namespace
}  // namespace sw::sim
