// fuse, info, mesh and slice end to end through the shaftwatch binary, on a short simulated
// shaft: exit statuses, summaries, the files written, and the errors for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "core/io/PointCloudIO.h"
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

std::size_t lineCount(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

// The files directly in a directory, for "nothing else was left behind".
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// One simulated campaign and its fused volume, made once per test process (ctest runs each test
// in its own, about 2 s each in the Debug build): the demo shaft (circle of radius 2.5 m) cut to
// 4 m, which gives 7 reference frames from 1 to 4 m deep, with a quarter of its rays; its
// changes lie deeper and are dropped.
class VolumeCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<test::TempDir>();
    test::writeFile(*dir_ / "short.json", R"({"shaft_length_m": 4, "changes": [],
                      "points_azimuth_count": 125, "points_elevation_count": 40})");
    const CommandResult sim =
        runCommand(exe() + " simulate --preset demo --quiet --config " +
                   (*dir_ / "short.json").string() + " --out " + (*dir_ / "sim").string());
    ASSERT_EQ(sim.status, 0) << sim.err;
    ASSERT_TRUE(contains(sim.out, "reference: 7 frames")) << sim.out;
    fuse_ =
        runCommand(exe() + " fuse --quiet " + campaign().string() + " --out " + volume().string());
  }
  static void TearDownTestSuite() { dir_.reset(); }

  static fs::path campaign() { return *dir_ / "sim" / "reference"; }
  static fs::path volume() { return *dir_ / "v.swvol"; }
  // A fresh directory per test for its own outputs.
  test::TempDir out_;

  static std::unique_ptr<test::TempDir> dir_;
  static CommandResult fuse_;
};

std::unique_ptr<test::TempDir> VolumeCli::dir_;
CommandResult VolumeCli::fuse_;

TEST_F(VolumeCli, FusePrintsASummaryAndWritesTheVolume) {
  ASSERT_EQ(fuse_.status, 0) << fuse_.err;
  EXPECT_EQ(fuse_.err, "");  // --quiet
  EXPECT_EQ(lineCount(fuse_.out), 2u) << fuse_.out;
  EXPECT_TRUE(
      std::regex_search(fuse_.out, std::regex("^fused 7 frames \\([0-9]+ measurements\\) of .*"
                                              "reference into " +
                                              volume().string() + " in [0-9.]+ s\n")))
      << fuse_.out;
  EXPECT_TRUE(std::regex_search(
      fuse_.out, std::regex("\n  voxel 0\\.020 m, truncation 0\\.060 m, [0-9]+ blocks, [0-9.]+ MB; "
                            "cube-map projection\n")))
      << fuse_.out;
  EXPECT_TRUE(fs::is_regular_file(volume()));
  // Nothing but the volume next to it (no temporary file left by the atomic write).
  EXPECT_EQ(entries(dir_->path()), (std::vector<std::string>{"short.json", "sim", "v.swvol"}));
}

// A profiler's rings are fused with the cylindrical projection unless told otherwise, and the
// summary says which projection was used.
TEST(FuseCli, ProfilerRingsAreFusedAsProfiles) {
  test::TempDir dir;
  test::writeFile(dir / "short.json", R"({"shaft_length_m": 2, "changes": [],
                    "sensor": "profiler"})");
  const CommandResult sim =
      runCommand(exe() + " simulate --preset demo --quiet --config " +
                 (dir / "short.json").string() + " --out " + (dir / "sim").string());
  ASSERT_EQ(sim.status, 0) << sim.err;
  const std::string campaign = (dir / "sim" / "reference").string();
  CommandResult r =
      runCommand(exe() + " fuse --quiet " + campaign + " --out " + (dir / "a.swvol").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "; cylindrical projection (the frames are profiles)\n")) << r.out;
  r = runCommand(exe() + " fuse --quiet " + campaign + " --projection cube-map --out " +
                 (dir / "b.swvol").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "; cube-map projection\n")) << r.out;
  r = runCommand(exe() + " fuse --quiet " + campaign + " --projection fisheye --out " +
                 (dir / "c.swvol").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(
      contains(r.err, "--projection must be auto, cube-map or cylindrical, not \"fisheye\""))
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "c.swvol"));
}

TEST_F(VolumeCli, InfoDescribesTheFusedVolume) {
  ASSERT_EQ(fuse_.status, 0) << fuse_.err;
  const CommandResult r = runCommand(exe() + " info --quiet " + volume().string());
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "volume " + volume().string() + "\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "  voxel size         0.02 m\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "  truncation         0.06 m (3.0 voxels)\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "  colour             no\n")) << r.out;
  EXPECT_TRUE(contains(r.out, "  source             ")) << r.out;
  EXPECT_TRUE(contains(r.out, "reference")) << r.out;
  EXPECT_TRUE(contains(r.out, "  usable\n")) << r.out;
  // The frames run from 1 to 4 m deep and see the wall a few metres up and down from there.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      r.out, m, std::regex("  depth              (-?[0-9.]+) \\.\\. ([0-9.]+) m below the collar")))
      << r.out;
  EXPECT_LT(std::stod(m[1]), 1.0) << r.out;
  EXPECT_GT(std::stod(m[2]), 4.0) << r.out;
}

TEST_F(VolumeCli, MeshWritesAPlyThatReadsBack) {
  ASSERT_EQ(fuse_.status, 0) << fuse_.err;
  const fs::path ply = out_ / "m.ply";
  const CommandResult r =
      runCommand(exe() + " mesh --quiet " + volume().string() + " --out " + ply.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(contains(r.out, "meshed " + volume().string() + " into " + ply.string() + "\n"))
      << r.out;
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(r.out, m, std::regex("\n  ([0-9]+) triangles, ([0-9]+) vertices, surface")))
      << r.out;
  const std::size_t triangles = std::stoul(m[1]), vertices = std::stoul(m[2]);

  const PointCloud cloud = readPointCloud(ply);
  EXPECT_EQ(cloud.size(), vertices);
  // A closed-ish wall of 2 cm voxels: each vertex is shared by about two triangles.
  EXPECT_GT(vertices, 20000u);
  EXPECT_GT(triangles, vertices);
  EXPECT_LT(triangles, 3 * vertices);
  // The wall is a circle of radius 2.5 m about the z axis (meander 8 cm, undulation 4 cm,
  // roughness 2 cm), seen from 1 to 4 m deep up to about 4 m above and below; the buntons and
  // the pipe are inside it. Measured: 509205 vertices, median radius 2.48 m, 99 % within 2.60 m,
  // 99.9 % within 2.67 m, surface 137 m^2 (the wall alone about 2 pi 2.5 m x 7.8 m = 123 m^2);
  // the few vertices beyond are small surfaces that the simulated outliers leave behind the wall.
  std::vector<double> radius_m;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    radius_m.push_back(cloud.absolute(i).head<2>().norm());
  std::sort(radius_m.begin(), radius_m.end());
  EXPECT_GT(radius_m[radius_m.size() / 2], 2.40);
  EXPECT_LT(radius_m[radius_m.size() / 2], 2.58);
  EXPECT_LT(radius_m[radius_m.size() * 99 / 100], 2.70);
  const Bounds3d b = bounds(cloud);
  EXPECT_GT(b.max.z(), -1.0);
  EXPECT_LT(b.min.z(), -5.0);
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("surface area ([0-9.]+) m\\^2\n"))) << r.out;
  EXPECT_GT(std::stod(m[1]), 110.0);
  EXPECT_LT(std::stod(m[1]), 150.0);

  // --relative: float coordinates and a "comment origin" line, which readPointCloud adds back.
  const fs::path relative_ply = out_ / "relative.ply";
  const CommandResult rel = runCommand(exe() + " mesh --quiet --relative " + volume().string() +
                                       " --out " + relative_ply.string());
  ASSERT_EQ(rel.status, 0) << rel.err;
  EXPECT_TRUE(contains(rel.out, "; relative float coordinates\n")) << rel.out;
  EXPECT_TRUE(contains(test::readFile(relative_ply).substr(0, 400), "\ncomment origin "));
  const PointCloud relative = readPointCloud(relative_ply);
  ASSERT_EQ(relative.size(), cloud.size());
  double worst_m = 0;
  for (std::size_t i = 0; i < cloud.size(); i += 97)
    worst_m = std::max(worst_m, (relative.absolute(i) - cloud.absolute(i)).norm());
  EXPECT_LT(worst_m, 1e-5);
}

// Big-endian u32 at `at` of a byte string.
std::uint32_t be32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i)
    v = (v << 8) | static_cast<std::uint8_t>(s[at + i]);
  return v;
}

TEST_F(VolumeCli, SliceWritesAPngOfTheReportedSize) {
  ASSERT_EQ(fuse_.status, 0) << fuse_.err;
  const fs::path png = out_ / "s.png";
  const CommandResult r = runCommand(exe() + " slice --quiet " + volume().string() +
                                     " --depth 3 --out " + png.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      r.out, m,
      std::regex("^slice of .*v\\.swvol at depth 3\\.00 m \\(z -3\\.000 m\\): ([0-9]+) x ([0-9]+) "
                 "voxels of 0\\.020 m, ([0-9.]+)% observed, ([0-9]+) x ([0-9]+) px image -> "
                 ".*s\\.png\n$")))
      << r.out;
  // The 5 m circle at 2 cm: about 250 voxels across plus the block margin.
  const int voxels_x = std::stoi(m[1]), voxels_y = std::stoi(m[2]);
  EXPECT_GT(voxels_x, 240);
  EXPECT_LT(voxels_x, 300);
  EXPECT_GT(voxels_y, 240);
  EXPECT_LT(voxels_y, 300);
  EXPECT_GT(std::stod(m[3]), 1.0);
  const std::uint32_t width = static_cast<std::uint32_t>(std::stoul(m[4]));
  const std::uint32_t height = static_cast<std::uint32_t>(std::stoul(m[5]));

  // The PNG signature, then the IHDR chunk: length 13, type, width, height, bit depth 8.
  const std::string bytes = test::readFile(png);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(be32(bytes, 8), 13u);
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(be32(bytes, 16), width);
  EXPECT_EQ(be32(bytes, 20), height);
  EXPECT_GE(std::min(width, height), 600u);  // --size default: shorter side of the data
  EXPECT_EQ(bytes[24], 8);
  EXPECT_EQ(bytes.substr(bytes.size() - 8, 4), "IEND");
}

TEST_F(VolumeCli, SliceOutsideTheVolumeNamesItsDepthRange) {
  ASSERT_EQ(fuse_.status, 0) << fuse_.err;
  const fs::path png = out_ / "s.png";
  const CommandResult r = runCommand(exe() + " slice --quiet " + volume().string() +
                                     " --depth 100 --out " + png.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(lineCount(r.err), 1u) << r.err;
  EXPECT_TRUE(std::regex_search(
      r.err, std::regex("v\\.swvol has no blocks at depth 100\\.00 m; its blocks span depths "
                        "-?[0-9.]+ \\.\\. [0-9.]+ m below the collar\n")))
      << r.err;
  EXPECT_FALSE(fs::exists(png));
}

TEST_F(VolumeCli, FuseOfAMissingCampaignNamesThePath) {
  const fs::path missing = out_ / "no-such-campaign";
  const CommandResult r =
      runCommand(exe() + " fuse " + missing.string() + " --out " + (out_ / "v.swvol").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lineCount(r.err), 1u) << r.err;
  EXPECT_TRUE(contains(r.err, "shaftwatch fuse: error: " + missing.string())) << r.err;
  EXPECT_TRUE(contains(r.err, "no such file or directory")) << r.err;
  EXPECT_FALSE(fs::exists(out_ / "v.swvol"));
}

TEST_F(VolumeCli, FuseRefusesAZeroVoxel) {
  const CommandResult r = runCommand(exe() + " fuse " + campaign().string() + " --voxel 0 --out " +
                                     (out_ / "v.swvol").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "--voxel: 0 is outside [0.001, 1]")) << r.err;
  EXPECT_TRUE(contains(r.err, "usage: shaftwatch fuse CAMPAIGN --out VOLUME")) << r.err;
  EXPECT_TRUE(entries(out_.path()).empty());
}

// The output is only opened after the whole campaign has been fused (see the report for the
// request to check --out first); then the error names the file and nothing is left behind.
TEST_F(VolumeCli, FuseIntoAMissingDirectoryFailsClearly) {
  const fs::path out = out_ / "no-such-dir" / "v.swvol";
  const CommandResult r =
      runCommand(exe() + " fuse --quiet " + campaign().string() + " --out " + out.string());
  // Refused before any fusion work, as a usage error.
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(
      contains(r.err, "--out: directory " + (out_ / "no-such-dir").string() + " does not exist"))
      << r.err;
  EXPECT_TRUE(entries(out_.path()).empty());
}

TEST_F(VolumeCli, FuseOntoADirectoryLeavesItAlone) {
  fs::create_directory(out_ / "dir");
  const CommandResult r = runCommand(exe() + " fuse --quiet " + campaign().string() + " --out " +
                                     (out_ / "dir").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "--out: " + (out_ / "dir").string() + " is a directory")) << r.err;
  EXPECT_TRUE(fs::is_directory(out_ / "dir"));
  EXPECT_TRUE(fs::is_empty(out_ / "dir"));
  EXPECT_EQ(entries(out_.path()), std::vector<std::string>{"dir"});
}

// A frame that cannot be read fails the fusion naming it, and an existing volume at --out is
// neither replaced nor joined by a partial file.
TEST_F(VolumeCli, AFailedFuseLeavesNoPartialVolume) {
  ASSERT_EQ(fuse_.status, 0) << fuse_.err;
  const fs::path bad = out_ / "bad";
  fs::copy(campaign(), bad, fs::copy_options::recursive);
  std::string frame = test::readFile(bad / "frames" / "000003.ply");
  frame.resize(frame.size() / 2);
  test::writeFile(bad / "frames" / "000003.ply", frame);
  const CommandResult r =
      runCommand(exe() + " fuse --quiet " + bad.string() + " --out " + (out_ / "v.swvol").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lineCount(r.err), 1u) << r.err;
  EXPECT_TRUE(contains(r.err, "frames/000003.ply")) << r.err;
  EXPECT_EQ(entries(out_.path()), std::vector<std::string>{"bad"});

  test::writeFile(out_ / "old.swvol", "an older volume");
  const CommandResult again = runCommand(exe() + " fuse --quiet " + bad.string() + " --out " +
                                         (out_ / "old.swvol").string());
  EXPECT_EQ(again.status, 2);
  EXPECT_EQ(test::readFile(out_ / "old.swvol"), "an older volume");
  EXPECT_EQ(entries(out_.path()), (std::vector<std::string>{"bad", "old.swvol"}));
}

// A truncated volume is refused by mesh and slice alike in one line naming the file.
TEST_F(VolumeCli, MeshAndSliceRefuseATruncatedVolume) {
  ASSERT_EQ(fuse_.status, 0) << fuse_.err;
  const fs::path cut = out_ / "cut.swvol";
  std::string bytes = test::readFile(volume());
  bytes.resize(bytes.size() - 3000);
  test::writeFile(cut, bytes);
  for (const std::string command : {"mesh", "slice"}) {
    const std::string extra = command == "slice" ? " --depth 3" : "";
    const fs::path output = out_ / (command == "mesh" ? "m.ply" : "s.png");
    const CommandResult r = runCommand(exe() + " " + command + " --quiet " + cut.string() + extra +
                                       " --out " + output.string());
    EXPECT_EQ(r.status, 2) << command;
    EXPECT_EQ(r.out, "") << command;
    EXPECT_EQ(lineCount(r.err), 1u) << r.err;
    EXPECT_TRUE(contains(r.err, "shaftwatch " + command + ": error: " + cut.string() + ": "))
        << r.err;
    EXPECT_TRUE(contains(r.err, "truncated: expected ")) << r.err;
    EXPECT_FALSE(fs::exists(output)) << command;
  }
}

}  // namespace
}  // namespace sw
