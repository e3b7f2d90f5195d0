// shaftwatch inspect and diff end to end on a short simulated shaft with one known change: the
// files written, the change found against the truth, resuming, and the errors for bad input.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "support/TestSupport.h"

namespace sw {
namespace {
namespace fs = std::filesystem;

using test::CommandResult;
using test::contains;
using test::runCommand;

std::string exe() {
  return SHAFTWATCH_EXE;
}

nlohmann::json readJson(const fs::path& p) {
  return nlohmann::json::parse(test::readFile(p));
}

// 8 m of the demo shaft with one bulge of 0.8 x 0.8 m and 10 cm at 5 m depth, made once.
class InspectCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<test::TempDir>();
    test::writeFile(*dir_ / "short.json", R"({"shaft_length_m": 8, "changes": [
        {"type": "bulge", "depth_m": 5.0, "bearing_deg": 200, "width_m": 0.8,
         "height_m": 0.8, "displacement_m": 0.1}]})");
    const CommandResult made =
        runCommand(exe() + " simulate --preset demo --quiet --config " +
                   (*dir_ / "short.json").string() + " --out " + (*dir_ / "sim").string());
    ASSERT_EQ(made.status, 0) << made.err;
    inspected_ = runCommand(exe() + " inspect --quiet " + sim("reference").string() + " " +
                            sim("current").string() + " --out " + out().string());
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static fs::path sim(const std::string& name) { return *dir_ / "sim" / name; }
  static fs::path path(const std::string& name) { return *dir_ / name; }
  static fs::path out() { return *dir_ / "inspection"; }
  static std::string inspectCommand(const fs::path& to, const std::string& extra = "") {
    return exe() + " inspect --quiet " + sim("reference").string() + " " + sim("current").string() +
           " --out " + to.string() + extra;
  }

  static inline std::unique_ptr<test::TempDir> dir_;
  static inline CommandResult inspected_;
};

TEST_F(InspectCli, WritesEveryOutputAndFindsTheBulge) {
  ASSERT_EQ(inspected_.status, 0) << inspected_.err;
  for (const char* f :
       {"inspect.json", "volumes/reference.swvol", "volumes/current.swvol", "aligned/campaign.json",
        "aligned/alignment.json", "changes.json", "summary.txt"})
    EXPECT_TRUE(fs::exists(out() / f)) << f;
  const nlohmann::json changes = readJson(out() / "changes.json");
  EXPECT_EQ(changes["format"], "shaftwatch-changes");
  ASSERT_GE(changes["changes"].size(), 1u);
  // The bulge, in the reference's world, against the truth's ref_frame box.
  const nlohmann::json truth = readJson(sim("truth.json"))["changes"][0];
  bool found = false;
  for (const nlohmann::json& c : changes["changes"]) {
    Eigen::Vector3d d;
    for (int i = 0; i < 3; ++i)
      d[i] = c["center"][i].get<double>() - truth["ref_frame"]["center"][i].get<double>();
    if (d.norm() > 0.3) continue;
    found = true;
    EXPECT_EQ(c["kind"], "gain");
    EXPECT_NEAR(c["max_displacement_m"].get<double>(), 0.1, 0.015);
    EXPECT_NEAR(c["depth_m"].get<double>(), 5.0, 0.3);
    EXPECT_TRUE(fs::exists(out() / "images" /
                           ("change-" + std::string(c["id"].get<int>() < 10 ? "00" : "0") +
                            std::to_string(c["id"].get<int>()) + "-current.png")));
  }
  EXPECT_TRUE(found) << changes.dump(1);
  const nlohmann::json& limit = changes["detection_limit"];
  EXPECT_GT(limit["threshold_m"].get<double>(), 0.004);
  EXPECT_LT(limit["threshold_m"].get<double>(), 0.03);
  EXPECT_TRUE(contains(test::readFile(out() / "summary.txt"), "detection limit"));
  EXPECT_TRUE(contains(inspected_.out, "change"));
}

TEST_F(InspectCli, ResumesWhatIsDoneAndRedoesWhatChanged) {
  ASSERT_EQ(inspected_.status, 0) << inspected_.err;
  const fs::path copy = path("resumed");
  fs::copy(out(), copy, fs::copy_options::recursive);
  // Nothing changed: every step is kept.
  const CommandResult again = runCommand(inspectCommand(copy));
  ASSERT_EQ(again.status, 0) << again.err;
  for (const char* step : {"reference", "align", "current", "changes"})
    EXPECT_TRUE(contains(again.err, std::string(step) + ": up to date, kept")) << again.err;
  // A new detection parameter redoes only the comparison.
  const CommandResult area = runCommand(inspectCommand(copy, " --min-area 0.3"));
  ASSERT_EQ(area.status, 0) << area.err;
  EXPECT_TRUE(contains(area.err, "current: up to date, kept")) << area.err;
  EXPECT_FALSE(contains(area.err, "changes: up to date")) << area.err;
  EXPECT_EQ(readJson(copy / "changes.json")["parameters"]["min_area_m2"], 0.3);
}

// A folder made by a build whose alignment method was older: the same inputs and parameters,
// but the alignment and everything after it are redone, and the log says why.
TEST_F(InspectCli, RedoesAStepMadeByAnEarlierMethod) {
  ASSERT_EQ(inspected_.status, 0) << inspected_.err;
  const fs::path copy = path("older-method");
  fs::copy(out(), copy, fs::copy_options::recursive);
  nlohmann::json record = readJson(copy / "inspect.json");
  const std::string method = record["steps"]["align"]["method"];
  EXPECT_EQ(method.rfind("alignment ", 0), 0u) << method;
  record["steps"]["align"]["method"] = "alignment 2026-01-01";
  test::writeFile(copy / "inspect.json", record.dump(1));
  const CommandResult r = runCommand(inspectCommand(copy));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "reference: up to date, kept")) << r.err;
  EXPECT_TRUE(contains(
      r.err, "align: redone, made by an earlier method (alignment 2026-01-01; now " + method + ")"))
      << r.err;
  for (const char* step : {"align", "current", "changes"})
    EXPECT_FALSE(contains(r.err, std::string(step) + ": up to date")) << r.err;
  EXPECT_EQ(readJson(copy / "inspect.json")["steps"]["align"]["method"], method);
  EXPECT_EQ(readJson(copy / "changes.json")["changes"],
            readJson(out() / "changes.json")["changes"]);

  // A folder from before methods were recorded has none: every step is redone.
  record["steps"]["reference"].erase("method");
  test::writeFile(copy / "inspect.json", record.dump(1));
  const CommandResult old = runCommand(inspectCommand(copy));
  ASSERT_EQ(old.status, 0) << old.err;
  EXPECT_TRUE(contains(old.err, "reference: redone, made by an earlier method (not recorded"))
      << old.err;
}

// An inspect.json whose entries have the wrong types is a damaged record: its steps are redone,
// the run does not fail.
TEST_F(InspectCli, ADamagedRecordHasItsStepsRedone) {
  ASSERT_EQ(inspected_.status, 0) << inspected_.err;
  const fs::path copy = path("damaged-record");
  fs::copy(out(), copy, fs::copy_options::recursive);
  test::writeFile(copy / "inspect.json", R"({"format": "shaftwatch-inspect", "steps": {
      "reference": {"fingerprint": 7, "method": ["fusion"]}, "align": [1]}})");
  const CommandResult r = runCommand(inspectCommand(copy));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "reference: redone, made by an earlier method (not recorded"))
      << r.err;
  EXPECT_EQ(readJson(copy / "changes.json")["changes"],
            readJson(out() / "changes.json")["changes"]);
  for (const char* text :
       {R"({"format": 5})", R"({"format": "shaftwatch-inspect", "steps": [1]})"}) {
    test::writeFile(copy / "inspect.json", text);
    const CommandResult again = runCommand(inspectCommand(copy));
    EXPECT_EQ(again.status, 0) << text << "\n" << again.err;
  }
}

TEST_F(InspectCli, AFailedRunLeavesNoResultOfOtherInputs) {
  ASSERT_EQ(inspected_.status, 0) << inspected_.err;
  const fs::path copy = path("failed");
  fs::copy(out(), copy, fs::copy_options::recursive);
  // Another current campaign whose frames cannot be read: the run fails in the align step, and
  // the old alignment, current volume and changes must not survive to look like its result.
  fs::copy(sim("current"), path("broken"), fs::copy_options::recursive);
  test::writeFile(path("broken") / "frames" / "000003.ply", "ply\nformat nonsense\n");
  const CommandResult r = runCommand(exe() + " inspect --quiet " + sim("reference").string() + " " +
                                     path("broken").string() + " --out " + copy.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "000003.ply")) << r.err;
  EXPECT_TRUE(fs::exists(copy / "volumes" / "reference.swvol"));  // its inputs did not change
  for (const char* f : {"aligned", "volumes/current.swvol", "changes.json", "summary.txt"})
    EXPECT_FALSE(fs::exists(copy / f)) << f;
}

TEST_F(InspectCli, RefusesADirectoryThatIsNotAnInspection) {
  test::writeFile(path("foreign") / "notes.txt", "mine");
  const CommandResult r = runCommand(inspectCommand(path("foreign")));
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "is not an inspect output")) << r.err;
  EXPECT_EQ(test::readFile(path("foreign") / "notes.txt"), "mine");
}

TEST_F(InspectCli, DiffComparesTheInspectedVolumes) {
  ASSERT_EQ(inspected_.status, 0) << inspected_.err;
  const fs::path changes = path("diff.json");
  const CommandResult r =
      runCommand(exe() + " diff --quiet " + (out() / "volumes" / "reference.swvol").string() + " " +
                 (out() / "volumes" / "current.swvol").string() + " --out " + changes.string());
  ASSERT_EQ(r.status, 0) << r.err;
  // The same volumes and parameters give the same changes as inspect wrote, but two volume
  // files cannot be checked against the campaigns' points, and the file and the summary say so.
  nlohmann::json a = readJson(changes), b = readJson(out() / "changes.json");
  EXPECT_TRUE(b["dismissed"].empty()) << b["dismissed"].dump(1);
  for (nlohmann::json& c : b["changes"]) {
    EXPECT_GE(c["point_standout_m"].get<double>(),
              b["detection_limit"]["threshold_m"].get<double>());
    c.erase("point_standout_m");
  }
  EXPECT_EQ(a["changes"], b["changes"]);
  EXPECT_TRUE(b["detection_limit"]["points_checked"].get<bool>());
  EXPECT_FALSE(a["detection_limit"]["points_checked"].get<bool>());
  EXPECT_TRUE(contains(r.out, "detection limit"));
  EXPECT_TRUE(contains(r.out, "not checked against the campaigns' own points")) << r.out;
}

TEST_F(InspectCli, DiffOfTwoAlignedCampaignsChecksThemAgainstTheirPoints) {
  ASSERT_EQ(inspected_.status, 0) << inspected_.err;
  const std::string campaigns = sim("reference").string() + " " + (out() / "aligned").string();
  const CommandResult r =
      runCommand(exe() + " diff --quiet " + campaigns + " --out " + path("diff-c.json").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json checked = readJson(path("diff-c.json"));
  EXPECT_TRUE(checked["detection_limit"]["points_checked"].get<bool>());
  EXPECT_TRUE(checked["parameters"]["point_check"].get<bool>());
  ASSERT_GE(checked["changes"].size(), 1u);
  EXPECT_TRUE(checked["changes"][0].contains("point_standout_m"));
  EXPECT_TRUE(contains(r.out, "checked against the campaigns' own points")) << r.out;
  const CommandResult off = runCommand(exe() + " diff --quiet --no-point-check " + campaigns +
                                       " --out " + path("diff-u.json").string());
  ASSERT_EQ(off.status, 0) << off.err;
  const nlohmann::json unchecked = readJson(path("diff-u.json"));
  EXPECT_FALSE(unchecked["detection_limit"]["points_checked"].get<bool>());
  EXPECT_FALSE(unchecked["parameters"]["point_check"].get<bool>());
  EXPECT_FALSE(unchecked["changes"][0].contains("point_standout_m"));
}

TEST_F(InspectCli, DiffRefusesVolumesOfDifferentVoxelSizes) {
  ASSERT_EQ(inspected_.status, 0) << inspected_.err;
  const fs::path coarse = path("coarse.swvol");
  const CommandResult fuse = runCommand(exe() + " fuse --quiet --voxel 0.04 " +
                                        sim("current").string() + " --out " + coarse.string());
  ASSERT_EQ(fuse.status, 0) << fuse.err;
  const CommandResult r =
      runCommand(exe() + " diff --quiet " + (out() / "volumes" / "reference.swvol").string() + " " +
                 coarse.string() + " --out " + path("x.json").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "coarse.swvol")) << r.err;
  EXPECT_TRUE(contains(r.err, "differs from the reference's")) << r.err;
  EXPECT_FALSE(fs::exists(path("x.json")));
}

// The two volume files are read side by side; whichever read fails first, a damaged reference
// is reported as the reference, and a damaged current as the current, with nothing written.
TEST_F(InspectCli, DiffNamesTheDamagedVolume) {
  ASSERT_EQ(inspected_.status, 0) << inspected_.err;
  const fs::path good_ref = out() / "volumes" / "reference.swvol";
  const fs::path good_cur = out() / "volumes" / "current.swvol";
  const fs::path bad_ref = path("damaged-reference.swvol"), bad_cur = path("damaged-current.swvol");
  for (const auto& [from, to] : {std::pair{good_ref, bad_ref}, std::pair{good_cur, bad_cur}}) {
    std::string bytes = test::readFile(from);
    bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x5a);
    test::writeFile(to, bytes);
  }
  auto diff = [&](const fs::path& reference, const fs::path& current) {
    return runCommand(exe() + " diff --quiet " + reference.string() + " " + current.string() +
                      " --out " + path("damaged.json").string());
  };
  const CommandResult both = diff(bad_ref, bad_cur);
  EXPECT_EQ(both.status, 2);
  EXPECT_TRUE(contains(both.err, "damaged-reference.swvol")) << both.err;
  EXPECT_TRUE(contains(both.err, "checksum mismatch")) << both.err;
  const CommandResult current_only = diff(good_ref, bad_cur);
  EXPECT_EQ(current_only.status, 2);
  EXPECT_TRUE(contains(current_only.err, "damaged-current.swvol")) << current_only.err;
  EXPECT_FALSE(fs::exists(path("damaged.json")));
}

}  // namespace
}  // namespace sw
