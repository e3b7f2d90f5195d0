// changes.json (docs/changes-format.md): what the writer writes reads back exactly, the same set
// always gives the same bytes, and every break of the contract is refused naming the key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <functional>
#include <limits>

#include "core/change/ChangesFile.h"
#include "core/util/Error.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

using nlohmann::json;

// Doubles that a printer with too few digits would not bring back: thirds, tiny and huge
// magnitudes, a negative zero.
ChangeSet sampleSet() {
  ChangeSet s;
  s.limit.surface_noise_m = 0.0041 / 3;
  s.limit.bias_m = -0.0007 / 3;
  s.limit.misfit_m = 0.0019 / 3;
  s.limit.registration_m = 1.0 / 7;
  s.limit.registration_source = "given";
  s.limit.lod95_m = 1.96 * (0.0041 / 3 + 1.0 / 7);
  s.limit.threshold_m = 0.0123456789012345;
  s.limit.fixed = false;
  s.limit.samples = 123457;
  s.limit.lateral_shift_max_m = 0.0043;
  s.limit.clusters = 28231;
  s.limit.excess_scale_m3 = 4.7e-5 / 3;
  s.limit.min_excess_volume_m3 = 5.0e-4 / 7;
  s.limit.below_excess = 348;
  s.limit.points_checked = true;
  s.coverage = {412.25 / 3, 1e-17, 2.0 / 3, 0.125};
  s.z_min = -121.87654321;
  s.z_max = -0.1 - 0.2;
  DetectedChange a;
  a.id = 1;
  a.kind = ChangeKind::Loss;
  a.box.center = {1.0 / 3, -2.5e-9, -20.000000000000004};
  a.box.extent = {0.1 + 0.2, 1e12, 0};
  const double c = std::cos(0.3), s3 = std::sin(0.3);
  a.box.axes << c, s3, 0, -s3, c, 0, 0, 0, 1;
  a.max_displacement_m = 0.07;
  a.mean_displacement_m = 0.03000000000000001;
  a.area_m2 = 0.4;
  a.volume_m3 = 0.01;
  a.depth_m = 20.000000000000004;
  a.bearing_deg = 359.99999999999994;
  a.score = 0.93;
  a.excess_volume_m3 = -0.4 * 0.002 / 3;  // below the threshold on average: negative
  a.voxels = 4321;
  a.z_min = -20.5;
  a.z_max = -19.5;
  a.point_standout_m = 0.1 / 7;
  DetectedChange b = a;
  b.id = 2;
  b.kind = ChangeKind::Gain;
  b.box.center = {-0.0, 2.0 / 3, -47.5};
  b.box.axes = Eigen::Matrix3d::Identity();
  b.score = 1;
  b.bearing_deg = 0;
  b.depth_m = -0.5;            // above the collar
  b.point_standout_m.reset();  // not checked: no key
  s.changes = {a, b};
  DetectedChange d = a;  // a change the points did not show
  d.point_standout_m = -0.0025 / 3;
  d.box.center.z() = -33.25;
  s.dismissed = {d};
  UncoveredArea u;
  u.seen_by = "current";
  u.box.center = {0.5, 1.5, -60.25};
  u.box.extent = {0.02, 1.2, 3.0 / 7};
  u.area_m2 = 0.9;
  u.depth_m = 60.25;
  u.bearing_deg = 17.5;
  u.z_min = -61;
  u.z_max = -59.5;
  s.uncovered = {u};
  s.seconds = 12.5;
  return s;
}

ChangeConfig sampleConfig() {
  ChangeConfig c;
  c.threshold_m = 0.1 / 3;
  c.min_area_m2 = 0.05;
  return c;
}

ChangesSources sampleSources() {
  ChangesSources s;
  s.reference = "ref/volume.swv";
  s.current = "cur/volume.swv";
  s.created_by = "shaftwatch 0.1.0 test";
  s.extra_parameters = {{"voxel_m", 0.02}};
  return s;
}

json sampleDoc() {
  return changesToJson(sampleSet(), sampleConfig(), sampleSources());
}

void expectSameBox(const Box3& a, const Box3& b) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.center[i], b.center[i]);
    EXPECT_EQ(a.extent[i], b.extent[i]);
    for (int j = 0; j < 3; ++j)
      EXPECT_EQ(a.axes(i, j), b.axes(i, j));
  }
}

TEST(ChangesFile, RoundTripKeepsEveryFieldExactly) {
  test::TempDir dir;
  const ChangeSet in = sampleSet();
  saveChanges(dir / "changes.json", sampleDoc());
  const LoadedChanges out = loadChanges(dir / "changes.json");

  EXPECT_EQ(out.reference, "ref/volume.swv");
  EXPECT_EQ(out.current, "cur/volume.swv");
  EXPECT_EQ(out.created_by, "shaftwatch 0.1.0 test");
  EXPECT_TRUE(out.has_detection_limit);
  EXPECT_TRUE(out.has_coverage);
  EXPECT_TRUE(out.has_z_range);

  const DetectionLimit& l = out.set.limit;
  EXPECT_EQ(l.surface_noise_m, in.limit.surface_noise_m);
  EXPECT_EQ(l.bias_m, in.limit.bias_m);
  EXPECT_EQ(l.registration_m, in.limit.registration_m);
  EXPECT_EQ(l.misfit_m, in.limit.misfit_m);
  EXPECT_EQ(l.registration_source, "given");
  EXPECT_EQ(l.lod95_m, in.limit.lod95_m);
  EXPECT_EQ(l.threshold_m, in.limit.threshold_m);
  EXPECT_FALSE(l.fixed);
  EXPECT_EQ(l.samples, 123457u);
  EXPECT_EQ(l.lateral_shift_max_m, in.limit.lateral_shift_max_m);
  EXPECT_EQ(l.clusters, 28231u);
  EXPECT_EQ(l.excess_scale_m3, in.limit.excess_scale_m3);
  EXPECT_EQ(l.min_excess_volume_m3, in.limit.min_excess_volume_m3);
  EXPECT_EQ(l.below_excess, 348u);
  EXPECT_EQ(out.set.coverage.compared_m2, in.coverage.compared_m2);
  EXPECT_EQ(out.set.coverage.reference_only_m2, 1e-17);
  EXPECT_EQ(out.set.coverage.current_only_m2, in.coverage.current_only_m2);
  EXPECT_EQ(out.set.coverage.sparse_m2, 0.125);
  EXPECT_EQ(out.set.z_min, in.z_min);
  EXPECT_EQ(out.set.z_max, in.z_max);
  EXPECT_EQ(out.set.seconds, 0);  // not written

  ASSERT_EQ(out.set.changes.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE(i);
    const DetectedChange &a = in.changes[i], &b = out.set.changes[i];
    EXPECT_EQ(b.id, a.id);
    EXPECT_EQ(b.kind, a.kind);
    expectSameBox(a.box, b.box);
    EXPECT_EQ(b.max_displacement_m, a.max_displacement_m);
    EXPECT_EQ(b.mean_displacement_m, a.mean_displacement_m);
    EXPECT_EQ(b.area_m2, a.area_m2);
    EXPECT_EQ(b.volume_m3, a.volume_m3);
    EXPECT_EQ(b.depth_m, a.depth_m);
    EXPECT_EQ(b.bearing_deg, a.bearing_deg);
    EXPECT_EQ(b.score, a.score);
    EXPECT_EQ(b.excess_volume_m3, a.excess_volume_m3);
    EXPECT_EQ(b.voxels, a.voxels);
    EXPECT_EQ(b.z_min, a.z_min);
    EXPECT_EQ(b.z_max, a.z_max);
    EXPECT_EQ(b.point_standout_m, a.point_standout_m);
  }
  EXPECT_TRUE(std::signbit(out.set.changes[1].box.center.x()));  // -0.0 stays -0.0
  EXPECT_TRUE(out.set.limit.points_checked);
  ASSERT_EQ(out.set.dismissed.size(), 1u);
  expectSameBox(out.set.dismissed[0].box, in.dismissed[0].box);
  EXPECT_EQ(out.set.dismissed[0].point_standout_m, in.dismissed[0].point_standout_m);

  ASSERT_EQ(out.set.uncovered.size(), 1u);
  const UncoveredArea &u = out.set.uncovered[0], &v = in.uncovered[0];
  EXPECT_EQ(u.seen_by, "current");
  expectSameBox(u.box, v.box);
  EXPECT_EQ(u.area_m2, v.area_m2);
  EXPECT_EQ(u.depth_m, v.depth_m);
  EXPECT_EQ(u.bearing_deg, v.bearing_deg);
  EXPECT_EQ(u.z_min, v.z_min);
  EXPECT_EQ(u.z_max, v.z_max);

  // Every ChangeConfig field, unset optionals as null, and the caller's extras.
  const json& p = out.parameters;
  EXPECT_EQ(p.at("threshold_m").get<double>(), 0.1 / 3);
  EXPECT_TRUE(p.at("registration_m").is_null());
  const ChangeConfig defaults;
  EXPECT_EQ(p.at("min_threshold_m").get<double>(), defaults.min_threshold_m);
  EXPECT_EQ(p.at("min_area_m2").get<double>(), 0.05);
  EXPECT_EQ(p.at("false_rate_per_100m").get<double>(), defaults.false_rate_per_100m);
  EXPECT_EQ(p.at("min_uncovered_area_m2").get<double>(), defaults.min_uncovered_area_m2);
  EXPECT_EQ(p.at("merge_gap_m").get<double>(), defaults.merge_gap_m);
  EXPECT_EQ(p.at("join_gap_m").get<double>(), defaults.join_gap_m);
  EXPECT_EQ(p.at("smoothing_m").get<double>(), defaults.smoothing_m);
  EXPECT_EQ(p.at("opening_px").get<int>(), defaults.opening_px);
  EXPECT_EQ(p.at("closing_px").get<int>(), defaults.closing_px);
  EXPECT_EQ(p.at("max_displacement_m").get<double>(), defaults.max_displacement_m);
  EXPECT_EQ(p.at("min_weight").get<int>(), defaults.min_weight);
  EXPECT_EQ(p.at("min_weight_ratio").get<double>(), defaults.min_weight_ratio);
  EXPECT_EQ(p.at("min_typical_weight").get<double>(), defaults.min_typical_weight);
  EXPECT_EQ(p.at("point_check").get<bool>(), defaults.point_check);
  EXPECT_EQ(p.at("voxel_m").get<double>(), 0.02);
  EXPECT_EQ(p.size(), 17u);
}

TEST(ChangesFile, SameSetGivesSameBytesAndRewritingIsStable) {
  test::TempDir dir;
  saveChanges(dir / "a.json", sampleDoc());
  saveChanges(dir / "b.json", sampleDoc());
  const std::string a = test::readFile(dir / "a.json");
  EXPECT_EQ(a, test::readFile(dir / "b.json"));
  EXPECT_EQ(a.substr(0, 14), "{\n \"changes\": ");  // one-space indent, keys in order
  EXPECT_EQ(a.back(), '\n');
  EXPECT_FALSE(std::filesystem::exists(dir / ("a.json.tmp-" + std::to_string(::getpid()))));

  // Read back and written again: not a byte moves.
  const LoadedChanges back = parseChanges(a, "a.json");
  EXPECT_EQ(changesText(changesToJson(back.set, sampleConfig(), sampleSources())), a);
}

TEST(ChangesFile, WritesTheKeysDesignMdFixes) {
  const json doc = sampleDoc();
  EXPECT_EQ(doc.at("format"), "shaftwatch-changes");
  EXPECT_EQ(doc.at("version"), 1);
  const json& c = doc.at("changes").at(0);
  for (const char* key :
       {"id", "kind", "center", "extent", "axes", "max_displacement_m", "mean_displacement_m",
        "area_m2", "volume_m3", "depth_m", "bearing_deg", "score", "voxels", "z_min", "z_max"})
    EXPECT_TRUE(c.contains(key)) << key;
  EXPECT_EQ(c.at("kind"), "loss");
  EXPECT_EQ(doc.at("changes").at(1).at("kind"), "gain");
  EXPECT_EQ(c.at("axes").size(), 3u);
  EXPECT_EQ(c.at("axes").at(1).at(0).get<double>(), -std::sin(0.3));  // rows are the axes
  EXPECT_EQ(doc.at("z_range"), json::array({-121.87654321, -0.1 - 0.2}));
  // Nine keys of the contract and the optional lateral_shift_max_m, false-alarm limit, minimum
  // weight and check against the points.
  EXPECT_EQ(doc.at("detection_limit").size(), 18u);
  for (const char* key : {"lateral_shift_max_m", "clusters", "excess_scale_m3",
                          "min_excess_volume_m3", "below_excess", "min_weight_used",
                          "reference_wall_weight", "current_wall_weight", "points_checked"})
    EXPECT_TRUE(doc.at("detection_limit").contains(key)) << key;
  EXPECT_TRUE(c.contains("excess_volume_m3"));
  EXPECT_TRUE(c.contains("point_standout_m"));
  EXPECT_FALSE(doc.at("changes").at(1).contains("point_standout_m"));  // not checked
  EXPECT_EQ(doc.at("dismissed").size(), 1u);
  EXPECT_EQ(doc.at("not_covered").at(0).at("seen_by"), "current");
}

// Files written before sparse_m2 existed read as 0 there.
TEST(ChangesFile, CoverageWithoutSparseAreaReadsAsZero) {
  json doc = sampleDoc();
  doc["coverage"].erase("sparse_m2");
  const LoadedChanges c = parseChanges(doc.dump(), "changes.json");
  EXPECT_TRUE(c.has_coverage);
  EXPECT_EQ(c.set.coverage.sparse_m2, 0);
  EXPECT_EQ(c.set.coverage.current_only_m2, 2.0 / 3);
}

TEST(ChangesFile, ReadsTheDesignExampleWithoutOptionalKeys) {
  const std::string text = R"({"format": "shaftwatch-changes", "version": 1,
 "reference": "path or name", "current": "path or name",
 "parameters": {},
 "changes": [{"id": 1, "kind": "loss", "center": [1, 2, -23.5], "extent": [0.05, 0.6, 0.7],
              "axes": [[1,0,0],[0,1,0],[0,0,1]], "max_displacement_m": 0.07,
              "mean_displacement_m": 0.03, "area_m2": 0.4, "volume_m3": 0.01, "depth_m": 23.5,
              "bearing_deg": 112.0, "score": 0.93, "comment": "unknown keys are ignored"}]})";
  const LoadedChanges c = parseChanges(text, "changes.json");
  EXPECT_FALSE(c.has_detection_limit);
  EXPECT_FALSE(c.has_coverage);
  EXPECT_FALSE(c.has_z_range);
  EXPECT_EQ(c.created_by, "");
  ASSERT_EQ(c.set.changes.size(), 1u);
  const DetectedChange& d = c.set.changes[0];
  EXPECT_EQ(d.kind, ChangeKind::Loss);
  EXPECT_EQ(d.box.center, Eigen::Vector3d(1, 2, -23.5));
  EXPECT_EQ(d.box.extent, Eigen::Vector3d(0.05, 0.6, 0.7));
  EXPECT_EQ(d.bearing_deg, 112.0);
  EXPECT_EQ(d.voxels, 0u);
  EXPECT_EQ(d.z_min, 0);
  EXPECT_EQ(d.z_max, 0);
  EXPECT_TRUE(c.set.uncovered.empty());
}

TEST(ChangesFile, AcceptsAxesWithinTheTolerance) {
  json doc = sampleDoc();
  doc["changes"][1]["axes"] = {{1, 0, 0}, {0, 1, 4e-4}, {0, -4e-4, 1}};
  const LoadedChanges c = parseChanges(doc.dump(), "changes.json");
  EXPECT_EQ(c.set.changes[1].box.axes(1, 2), 4e-4);
}

struct Rejection {
  const char* name;
  std::function<void(json&)> mutate;
  const char* message;  // the whole "FILE: KEY: problem" or a part of it
};

TEST(ChangesFile, RefusesEveryBreakOfTheContractNamingTheKey) {
  const std::vector<Rejection> cases = {
      {"not an object", [](json& d) { d = json::array(); },
       "changes.json: the top level must be a JSON object"},
      {"format missing", [](json& d) { d.erase("format"); },
       "changes.json: format: missing key \"format\""},
      {"wrong format", [](json& d) { d["format"] = "shaftwatch-truth"; },
       "changes.json: format: is not \"shaftwatch-changes\"; this is not a changes file"},
      {"newer version", [](json& d) { d["version"] = 2; },
       "changes.json: version: version 2 was written by a newer ShaftWatch (this one reads "
       "version 1)"},
      {"huge version", [](json& d) { d["version"] = 18446744073709551615u; },
       "version: version 18446744073709551615 was written by a newer ShaftWatch"},
      {"version 0", [](json& d) { d["version"] = 0; },
       "version: version 0 is not supported (this reads version 1)"},
      {"version string", [](json& d) { d["version"] = "1"; }, "version: must be an integer"},
      {"reference missing", [](json& d) { d.erase("reference"); },
       "reference: missing key \"reference\""},
      {"current a number", [](json& d) { d["current"] = 3; },
       "current: must be a string, not number"},
      {"parameters missing", [](json& d) { d.erase("parameters"); },
       "parameters: missing key \"parameters\""},
      {"parameters an array", [](json& d) { d["parameters"] = json::array(); },
       "parameters: must be an object"},
      {"changes missing", [](json& d) { d.erase("changes"); }, "changes: missing key \"changes\""},
      {"changes an object", [](json& d) { d["changes"] = json::object(); },
       "changes: must be an array"},
      {"dismissed an object", [](json& d) { d["dismissed"] = json::object(); },
       "dismissed: must be an array"},
      {"dismissed change without a kind", [](json& d) { d["dismissed"][0].erase("kind"); },
       "dismissed[0].kind: missing key \"kind\""},
      {"point stand-out a string", [](json& d) { d["changes"][0]["point_standout_m"] = "4"; },
       "changes[0].point_standout_m: must be a number"},
      {"points_checked a number", [](json& d) { d["detection_limit"]["points_checked"] = 1; },
       "detection_limit.points_checked: must be true or false"},
      {"change not an object", [](json& d) { d["changes"][1] = 5; },
       "changes[1]: must be an object"},
      {"extent missing", [](json& d) { d["changes"][1].erase("extent"); },
       "changes.json: changes[1].extent: missing key \"extent\""},
      {"extent short",
       [](json& d) {
         d["changes"][1]["extent"] = {1, 2};
       },
       "changes[1].extent: must be an array of 3 numbers"},
      {"extent negative", [](json& d) { d["changes"][1]["extent"][2] = -0.1; },
       "changes[1].extent: must not be negative"},
      {"centre mistyped", [](json& d) { d["changes"][0]["center"][1] = "x"; },
       "changes[0].center[1]: must be a number, not string"},
      {"axes not orthogonal",
       [](json& d) {
         d["changes"][1]["axes"][1] = {0.01, 1, 0};
       },
       "changes[1].axes: rows are not orthonormal (tolerance 1e-3)"},
      {"axis not unit",
       [](json& d) {
         d["changes"][1]["axes"][2] = {0, 0, 1.002};
       },
       "changes[1].axes: rows are not orthonormal (tolerance 1e-3)"},
      {"axes two rows", [](json& d) { d["changes"][1]["axes"].erase(2); },
       "changes[1].axes: must be an array of 3 unit rows"},
      {"kind unknown", [](json& d) { d["changes"][0]["kind"] = "bump"; },
       "changes[0].kind: \"bump\" is not a kind of change (\"gain\" or \"loss\")"},
      {"kind null", [](json& d) { d["changes"][0]["kind"] = nullptr; },
       "changes[0].kind: must be a string, not null"},
      {"id zero", [](json& d) { d["changes"][0]["id"] = 0; },
       "changes[0].id: must be an integer in [1, 2147483647], not 0"},
      {"id fractional", [](json& d) { d["changes"][0]["id"] = 1.5; },
       "changes[0].id: must be an integer in [1, 2147483647], not 1.5"},
      {"id too large", [](json& d) { d["changes"][0]["id"] = 4294967296LL; },
       "changes[0].id: must be an integer in [1, 2147483647], not 4294967296"},
      {"id repeated", [](json& d) { d["changes"][1]["id"] = 1; },
       "changes[1].id: id 1 is used by an earlier change too"},
      {"score above 1", [](json& d) { d["changes"][0]["score"] = 1.5; },
       "changes[0].score: must be in [0, 1]"},
      {"score missing", [](json& d) { d["changes"][0].erase("score"); },
       "changes[0].score: missing key \"score\""},
      {"excess volume a string", [](json& d) { d["changes"][0]["excess_volume_m3"] = "big"; },
       "changes[0].excess_volume_m3: must be a number"},
      {"false-alarm limit negative",
       [](json& d) { d["detection_limit"]["min_excess_volume_m3"] = -1e-4; },
       "detection_limit.min_excess_volume_m3: must not be negative"},
      {"cluster count fractional", [](json& d) { d["detection_limit"]["clusters"] = 2.5; },
       "detection_limit.clusters: must be an integer in [0, 9223372036854775807], not 2.5"},
      {"bearing 360", [](json& d) { d["changes"][0]["bearing_deg"] = 360.0; },
       "changes[0].bearing_deg: must be in [0, 360)"},
      {"displacement negative", [](json& d) { d["changes"][0]["max_displacement_m"] = -0.01; },
       "changes[0].max_displacement_m: must not be negative"},
      {"volume negative", [](json& d) { d["changes"][1]["volume_m3"] = -1; },
       "changes[1].volume_m3: must not be negative"},
      {"depth mistyped", [](json& d) { d["changes"][1]["depth_m"] = json::array(); },
       "changes[1].depth_m: must be a number, not array"},
      {"z_min alone", [](json& d) { d["changes"][0].erase("z_max"); },
       "changes[0].z_min: is given without z_max"},
      {"z_min above z_max", [](json& d) { d["changes"][0]["z_min"] = -19; },
       "changes[0].z_min: is above z_max"},
      {"voxels negative", [](json& d) { d["changes"][0]["voxels"] = -1; },
       "changes[0].voxels: must be an integer in [0, 9223372036854775807], not -1"},
      {"limit an array", [](json& d) { d["detection_limit"] = json::array(); },
       "detection_limit: must be an object"},
      {"limit source unknown", [](json& d) { d["detection_limit"]["registration_source"] = "gps"; },
       "detection_limit.registration_source: \"gps\" is not a registration source "
       "(\"given\" or \"measured\")"},
      {"limit fixed mistyped", [](json& d) { d["detection_limit"]["fixed"] = "yes"; },
       "detection_limit.fixed: must be true or false"},
      {"limit bias mistyped", [](json& d) { d["detection_limit"]["bias_m"] = true; },
       "detection_limit.bias_m: must be a number, not boolean"},
      {"limit misfit negative", [](json& d) { d["detection_limit"]["misfit_m"] = -0.001; },
       "detection_limit.misfit_m: must not be negative"},
      {"limit lod missing", [](json& d) { d["detection_limit"].erase("lod95_m"); },
       "detection_limit.lod95_m: missing key \"lod95_m\""},
      {"limit samples fractional", [](json& d) { d["detection_limit"]["samples"] = 2.5; },
       "detection_limit.samples: must be an integer"},
      {"coverage negative", [](json& d) { d["coverage"]["compared_m2"] = -3; },
       "coverage.compared_m2: must not be negative"},
      {"coverage sparse negative", [](json& d) { d["coverage"]["sparse_m2"] = -0.5; },
       "coverage.sparse_m2: must not be negative"},
      {"z_range short", [](json& d) { d["z_range"] = {1}; },
       "z_range: must be an array of 2 numbers [z_min, z_max]"},
      {"z_range reversed",
       [](json& d) {
         d["z_range"] = {1, 0};
       },
       "z_range: z_min is above z_max"},
      {"not_covered an object", [](json& d) { d["not_covered"] = json::object(); },
       "not_covered: must be an array"},
      {"not_covered seen by both", [](json& d) { d["not_covered"][0]["seen_by"] = "both"; },
       "not_covered[0].seen_by: \"both\" is not a campaign (\"reference\" or \"current\")"},
      {"not_covered without z", [](json& d) { d["not_covered"][0].erase("z_max"); },
       "not_covered[0].z_min: is given without z_max"},
      {"not_covered axes",
       [](json& d) {
         d["not_covered"][0]["axes"][0] = {0, 1, 0};
       },
       "not_covered[0].axes: rows are not orthonormal"},
  };
  for (const Rejection& c : cases) {
    json doc = sampleDoc();
    c.mutate(doc);
    try {
      (void)parseChanges(doc.dump(), "changes.json");
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const InputError& e) {
      EXPECT_TRUE(test::contains(e.what(), c.message)) << c.name << ": " << e.what();
    }
  }
}

TEST(ChangesFile, RefusesTextThatIsNotJsonOrHoldsNumbersNoDoubleHolds) {
  std::string text = changesText(sampleDoc());
  const auto at = text.find("0.93");
  ASSERT_NE(at, std::string::npos);
  std::string huge = text;
  huge.replace(at, 4, "1e400");
  try {
    (void)parseChanges(huge, "changes.json");
    ADD_FAILURE() << "1e400 accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(test::contains(e.what(), "changes.json: not valid JSON")) << e.what();
  }
  try {
    (void)parseChanges(text.substr(0, 100), "cut.json");
    ADD_FAILURE() << "cut file accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(test::contains(e.what(), "cut.json: byte 101: not valid JSON")) << e.what();
  }
}

TEST(ChangesFile, WriterRefusesWhatTheReaderWouldRefuse) {
  const auto refused = [](const ChangeSet& set, const ChangesSources& sources) -> std::string {
    try {
      (void)changesToJson(set, sampleConfig(), sources);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "accepted";
  };
  ChangeSet s = sampleSet();
  s.changes[0].score = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refused(s, sampleSources()), "changesToJson: changes[0].score: must be finite");
  s = sampleSet();
  s.changes[1].box.extent.y() = -1;
  EXPECT_EQ(refused(s, sampleSources()), "changesToJson: changes[1].extent: must not be negative");
  s = sampleSet();
  s.limit.registration_source = "";
  EXPECT_EQ(refused(s, sampleSources()),
            "changesToJson: detection_limit.registration_source: \"\" is not a registration "
            "source (\"given\" or \"measured\")");
  s = sampleSet();
  s.changes[1].id = 0;  // DetectedChange's default: ids start at 1
  EXPECT_EQ(refused(s, sampleSources()),
            "changesToJson: changes[1].id: must be an integer in [1, 2147483647], not 0");

  ChangesSources sources = sampleSources();
  sources.extra_parameters = {{"merge_gap_m", 0.2}};
  EXPECT_EQ(refused(sampleSet(), sources),
            "changesToJson: extra parameter \"merge_gap_m\" repeats a ChangeConfig field");
  sources.extra_parameters = json::array();
  EXPECT_EQ(refused(sampleSet(), sources), "changesToJson: extra_parameters must be a JSON object");
}

TEST(ChangesFile, MissingFileIsAnInputErrorNamingIt) {
  test::TempDir dir;
  try {
    (void)loadChanges(dir / "nothing.json");
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_TRUE(test::contains(e.what(), "nothing.json")) << e.what();
  }
}

}  // namespace
}  // namespace sw
