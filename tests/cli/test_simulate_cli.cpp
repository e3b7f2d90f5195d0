// shaftwatch simulate, end to end through the binary.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/TestSupport.h"

namespace sw::test {
namespace {
namespace fs = std::filesystem;

const std::string kExe = SHAFTWATCH_EXE;

TEST(SimulateCli, DemoWritesBothCampaignsTruthAndASummary) {
  TempDir tmp;
  // The demo shaft with fewer rays per frame, to keep the debug-build test quick.
  writeFile(tmp / "small.json", R"({"points_azimuth_count": 60, "points_elevation_count": 20})");
  const CommandResult r =
      runCommand(kExe + " simulate --preset demo --out " + (tmp / "out").string() + " --config " +
                 (tmp / "small.json").string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  for (const char* f : {"truth.json", "reference/campaign.json", "current/campaign.json",
                        "reference/frames/000000.ply", "current/frames/000048.ply"})
    EXPECT_TRUE(fs::is_regular_file(tmp / "out" / f)) << f;
  EXPECT_FALSE(fs::exists(tmp / "out" / "current/frames/000049.ply"));
  EXPECT_NE(r.out.find("simulated preset demo (seed 1, sensor points)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("25.0 m deep, 9 bunton levels"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("reference: 49 frames"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("current:   49 frames"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("m lateral"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("changes:   5 (3 gains, 2 losses)"), std::string::npos) << r.out;
  // Progress goes to stderr when not --quiet.
  const CommandResult again =
      runCommand(kExe + " simulate --preset demo --out " + (tmp / "out").string() +
                 " --seed 7 --config " + (tmp / "small.json").string());
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("simulating frames"), std::string::npos) << again.err;
  EXPECT_NE(again.out.find("(seed 7,"), std::string::npos);
}

TEST(SimulateCli, UnknownPresetIsAUsageErrorListingThePresets) {
  TempDir tmp;
  const CommandResult r =
      runCommand(kExe + " simulate --preset deep --out " + (tmp / "out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown preset 'deep' (presets: demo, survey122, nochange, deep1000, "
                       "rect60)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(tmp / "out"));
}

TEST(SimulateCli, RefusesADirectoryThatIsNotASimulation) {
  TempDir tmp;
  writeFile(tmp / "data" / "scan.ply", "precious");
  const CommandResult r =
      runCommand(kExe + " simulate --preset demo --out " + (tmp / "data").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find((tmp / "data").string() +
                       " exists and is not a ShaftWatch simulation output; choose another --out"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(readFile(tmp / "data" / "scan.ply"), "precious");
}

TEST(SimulateCli, BadConfigNamesTheFileAndKey) {
  TempDir tmp;
  writeFile(tmp / "c.json", R"({"frame_spacing_m": -1})");
  const CommandResult r =
      runCommand(kExe + " simulate --preset demo --out " + (tmp / "out").string() + " --config " +
                 (tmp / "c.json").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(
      r.err.find((tmp / "c.json").string() + ": frame_spacing_m: must be in [0.01, 20], not -1"),
      std::string::npos)
      << r.err;
  const CommandResult missing = runCommand(kExe + " simulate --out " + (tmp / "out").string());
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("--preset is required"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace sw::test
