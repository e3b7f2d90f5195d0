// shaftwatch align end to end: the files it writes, the poses in them against the simulator's
// truth, a volume as the reference, and the errors for bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/campaign/Campaign.h"
#include "core/sim/Truth.h"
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

// A 7 m stretch of the demo shaft (13 frames each), made once per test process.
class AlignCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<test::TempDir>();
    test::writeFile(*dir_ / "short.json", R"({"shaft_length_m": 7, "changes": []})");
    const CommandResult sim =
        runCommand(exe() + " simulate --preset demo --quiet --config " +
                   (*dir_ / "short.json").string() + " --out " + (*dir_ / "sim").string());
    ASSERT_EQ(sim.status, 0) << sim.err;
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static fs::path sim(const std::string& name) { return *dir_ / "sim" / name; }
  static fs::path path(const std::string& name) { return *dir_ / name; }

  // Largest distance of an aligned campaign's poses from the truth's targets.
  static double worstPoseError(const fs::path& aligned_dir) {
    const Campaign aligned = loadCampaign(aligned_dir);
    const sim::Truth truth = sim::loadTruth(sim("truth.json"));
    EXPECT_EQ(aligned.frames.size(), truth.current_T_world_sensor_in_ref.size());
    double worst = 0;
    for (std::size_t i = 0; i < aligned.frames.size(); ++i)
      worst = std::max(worst, (aligned.frames[i].T_world_sensor.translation() -
                               truth.current_T_world_sensor_in_ref[i].translation())
                                  .norm());
    return worst;
  }

  static inline std::unique_ptr<test::TempDir> dir_;
};

TEST_F(AlignCli, WritesTheCorrectedCampaignAndItsQuality) {
  const fs::path out = path("aligned");
  const CommandResult r = runCommand(exe() + " align --quiet " + sim("reference").string() + " " +
                                     sim("current").string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "aligned 13 frames")) << r.out;
  EXPECT_TRUE(contains(r.out, "drift corrected: largest")) << r.out;
  EXPECT_TRUE(contains(r.out, "converged 13 of 13")) << r.out;

  // The frames are referenced where they are, not copied.
  EXPECT_FALSE(fs::exists(out / "frames"));
  const Campaign aligned = loadCampaign(out);
  EXPECT_TRUE(fs::exists(aligned.framePath(0))) << aligned.framePath(0);
  EXPECT_EQ(fs::weakly_canonical(aligned.framePath(5)),
            fs::weakly_canonical(sim("current") / "frames" / "000005.ply"));
  const double worst = worstPoseError(out);
  std::printf("worst aligned pose %.1f mm from its target\n", worst * 1e3);
  EXPECT_LT(worst, 0.02);

  const nlohmann::json j = nlohmann::json::parse(test::readFile(out / "alignment.json"));
  EXPECT_EQ(j["format"], "shaftwatch-alignment");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["frames"].size(), 13u);
  EXPECT_EQ(j["summary"]["frames"], 13);
  EXPECT_GT(j["summary"]["max_correction_m"].get<double>(), 0.1);
  for (const auto& f : j["frames"]) {
    EXPECT_TRUE(f["converged"].get<bool>());
    EXPECT_LT(f["rms_m"].get<double>(), 0.015);
    EXPECT_GT(f["inlier_ratio"].get<double>(), 0.8);
    EXPECT_EQ(f["T_fix"].size(), 16u);
  }
  // The navigation's pose is kept beside the corrected one.
  const nlohmann::json c = nlohmann::json::parse(test::readFile(out / "campaign.json"));
  EXPECT_EQ(c["frames"][0]["T_world_sensor_estimated"].size(), 16u);
}

TEST_F(AlignCli, AcceptsAVolumeAsTheReferenceAndWritesTheScene) {
  const CommandResult fuse = runCommand(exe() + " fuse --quiet " + sim("reference").string() +
                                        " --out " + path("ref.swvol").string());
  ASSERT_EQ(fuse.status, 0) << fuse.err;
  const fs::path out = path("aligned-from-volume");
  const CommandResult r = runCommand(exe() + " align --quiet " + path("ref.swvol").string() + " " +
                                     sim("current").string() + " --out " + out.string() +
                                     " --scene " + path("scene.swvol").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "(volume, voxel 0.02")) << r.out;
  EXPECT_LT(worstPoseError(out), 0.02);
  const CommandResult info = runCommand(exe() + " info " + path("scene.swvol").string());
  EXPECT_EQ(info.status, 0) << info.err;
  EXPECT_TRUE(contains(info.out, "aligned")) << info.out;
}

TEST_F(AlignCli, BadInputIsRefusedBeforeAnyWork) {
  // A current campaign that does not exist is named.
  CommandResult r = runCommand(exe() + " align --quiet " + sim("reference").string() + " " +
                               path("nowhere").string() + " --out " + path("x").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "nowhere")) << r.err;
  EXPECT_FALSE(fs::exists(path("x")));

  // A directory of other data is never replaced.
  fs::create_directories(path("precious"));
  test::writeFile(path("precious") / "notes.txt", "keep me");
  r = runCommand(exe() + " align --quiet " + sim("reference").string() + " " +
                 sim("current").string() + " --out " + path("precious").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "is not an alignment output")) << r.err;
  EXPECT_EQ(test::readFile(path("precious") / "notes.txt"), "keep me");

  // --voxel makes no sense with a volume, which has its own.
  r = runCommand(exe() + " fuse --quiet " + sim("reference").string() + " --out " +
                 path("ref2.swvol").string());
  ASSERT_EQ(r.status, 0) << r.err;
  r = runCommand(exe() + " align --quiet " + path("ref2.swvol").string() + " " +
                 sim("current").string() + " --voxel 0.05 --out " + path("y").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "is a volume file with its own voxel size")) << r.err;
  EXPECT_FALSE(fs::exists(path("y")));

  // The scene must not go inside DIR, which is replaced as a whole.
  r = runCommand(exe() + " align --quiet " + sim("reference").string() + " " +
                 sim("current").string() + " --out " + path("w").string() + " --scene " +
                 (path("w") / "scene.swvol").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "must not be inside --out")) << r.err;

  // A reference that is neither a campaign nor a volume.
  test::writeFile(path("junk.swvol"), "not a volume at all");
  r = runCommand(exe() + " align --quiet " + path("junk.swvol").string() + " " +
                 sim("current").string() + " --out " + path("z").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "junk.swvol")) << r.err;
  EXPECT_FALSE(fs::exists(path("z")));
}

// A reference from another place (here: the same frames a kilometre east) shares nothing with
// the current campaign: that is a failure, not an alignment that changed nothing.
TEST_F(AlignCli, NoOverlapAtAllIsAFailure) {
  Campaign elsewhere = loadCampaign(sim("reference"));
  for (std::size_t i = 0; i < elsewhere.frames.size(); ++i) {
    elsewhere.frames[i].file = fs::absolute(elsewhere.framePath(i)).string();
    elsewhere.frames[i].T_world_sensor.translation().x() += 1000;
  }
  saveCampaign(elsewhere, path("elsewhere"));
  const CommandResult r = runCommand(exe() + " align --quiet " + path("elsewhere").string() + " " +
                                     sim("current").string() + " --out " + path("far").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "overlaps")) << r.err;
  EXPECT_FALSE(fs::exists(path("far")));
}

}  // namespace
}  // namespace sw
