// shaftwatch report end to end, with no display: bad input names the file and exits 2, a folder
// report writes the PDF and both exports, prints the fingerprint, and a second run gives the same
// findings bytes. The inspection folder is a changes.json written through the core API (fast);
// tests/ui/test_report.cpp covers the PDF's content on a real inspection.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "core/change/ChangesFile.h"
#include "support/TestSupport.h"

namespace sw {
namespace {
namespace fs = std::filesystem;

using test::CommandResult;
using test::contains;
using test::runCommand;

// No DISPLAY and no QT_QPA_PLATFORM: the command must choose the offscreen platform itself.
CommandResult report(const std::string& args) {
  return runCommand("env -u DISPLAY -u QT_QPA_PLATFORM " + std::string(SHAFTWATCH_EXE) +
                    " report --quiet " + args);
}

// True when this build has the report (a build with the GUI); otherwise it says it needs one.
bool reportAvailable() {
  const CommandResult r = report("/nonexistent --out /tmp/x.pdf");
  return !contains(r.err, "not available in this build");
}

// An inspection folder holding only a changes.json with two changes.
void writeInspection(const fs::path& dir) {
  fs::create_directories(dir);
  ChangeSet set;
  set.limit.threshold_m = set.limit.lod95_m = 0.008;
  set.limit.surface_noise_m = 0.0025;
  set.limit.registration_source = "measured";
  for (int id = 1; id <= 2; ++id) {
    DetectedChange c;
    c.id = id;
    c.kind = id == 1 ? ChangeKind::Gain : ChangeKind::Loss;
    c.box.center = {1.0, -2.0, -3.25 * id};
    c.box.extent = {0.5, 0.3, 0.05};
    c.depth_m = 3.25 * id;
    c.bearing_deg = 100.0 * id;
    c.max_displacement_m = 0.05;
    c.mean_displacement_m = 0.03;
    c.area_m2 = 0.15;
    c.volume_m3 = 0.004;
    c.score = 0.9;
    c.voxels = 100;
    c.z_min = c.box.center.z() - 0.2;
    c.z_max = c.box.center.z() + 0.2;
    set.changes.push_back(c);
  }
  ChangesSources sources;
  sources.reference = "reference";
  sources.current = "current";
  sources.created_by = "test";
  saveChanges(dir / "changes.json", changesToJson(set, ChangeConfig{}, sources));
}

TEST(ReportCli, AMissingProjectIsBadInputNamingIt) {
  if (!reportAvailable()) GTEST_SKIP() << "built without the GUI";
  test::TempDir tmp;
  const CommandResult r = report("/nonexistent/site.swproj --out " + (tmp / "r.pdf").string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "/nonexistent/site.swproj")) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "r.pdf"));
}

TEST(ReportCli, AFolderThatIsNoInspectionIsBadInput) {
  if (!reportAvailable()) GTEST_SKIP() << "built without the GUI";
  test::TempDir tmp;
  fs::create_directories(tmp / "empty");
  const CommandResult r = report((tmp / "empty").string() + " --out " + (tmp / "r.pdf").string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "empty")) << r.err;
  EXPECT_TRUE(contains(r.err, "inspect output folder")) << r.err;
}

TEST(ReportCli, ACorruptProjectIsBadInputNamingIt) {
  if (!reportAvailable()) GTEST_SKIP() << "built without the GUI";
  test::TempDir tmp;
  test::writeFile(tmp / "broken.swproj", "{\"format\": \"shaftwatch-project\", \"vers");
  const CommandResult r =
      report((tmp / "broken.swproj").string() + " --out " + (tmp / "r.pdf").string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "broken.swproj")) << r.err;
}

TEST(ReportCli, WithoutOutIsAUsageError) {
  if (!reportAvailable()) GTEST_SKIP() << "built without the GUI";
  const CommandResult r = report("somewhere");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--out")) << r.err;
  EXPECT_TRUE(contains(r.err, "usage: shaftwatch report")) << r.err;
}

TEST(ReportCli, AFolderReportWithNoDisplayAndReproducibleExports) {
  if (!reportAvailable()) GTEST_SKIP() << "built without the GUI";
  test::TempDir tmp;
  writeInspection(tmp / "inspection");
  std::string fingerprint[2], json[2];
  for (int run = 0; run < 2; ++run) {
    const std::string n = std::to_string(run);
    const CommandResult r =
        report((tmp / "inspection").string() + " --out " + (tmp / ("r" + n + ".pdf")).string() +
               " --csv " + (tmp / ("f" + n + ".csv")).string() + " --json " +
               (tmp / ("f" + n + ".json")).string());
    ASSERT_EQ(r.status, 0) << r.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, std::regex("fingerprint: ([0-9a-f]{64})\n"))) << r.out;
    fingerprint[run] = m[1];
    EXPECT_TRUE(contains(r.out, "2 (0 confirmed, 0 rejected, 2 pending)")) << r.out;
    EXPECT_TRUE(contains(test::readFile(tmp / ("r" + n + ".pdf")), "%PDF-"));
    json[run] = test::readFile(tmp / ("f" + n + ".json"));
    const std::string csv = test::readFile(tmp / ("f" + n + ".csv"));
    EXPECT_TRUE(contains(csv, "\r\n1,3.250,100.00,gain,pending,none,0.500,0.300,0.1500,")) << csv;
    EXPECT_TRUE(contains(csv, "\r\n2,6.500,200.00,loss,pending,none,")) << csv;
  }
  EXPECT_EQ(fingerprint[0], fingerprint[1]);
  EXPECT_EQ(json[0], json[1]);
  EXPECT_TRUE(contains(json[0], "\"fingerprint\": \"" + fingerprint[0] + "\"")) << json[0];
  EXPECT_TRUE(contains(json[0], "\"decisions_recorded\": false")) << json[0];
}

TEST(ReportCli, AnUnknownLanguageIsAUsageError) {
  if (!reportAvailable()) GTEST_SKIP() << "built without the GUI";
  test::TempDir tmp;
  writeInspection(tmp / "inspection");
  const CommandResult r = report((tmp / "inspection").string() + " --out " +
                                 (tmp / "r.pdf").string() + " --language xx");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--language")) << r.err;
  EXPECT_TRUE(contains(r.err, "\"xx\"")) << r.err;
  EXPECT_TRUE(contains(r.err, "de")) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "r.pdf"));
}

// The same report in English and German: the texts change, the figures and the fingerprint do
// not (it is made from the data, not from the words).
TEST(ReportCli, TheReportInGermanHasTheSameFingerprint) {
  if (!reportAvailable()) GTEST_SKIP() << "built without the GUI";
  test::TempDir tmp;
  writeInspection(tmp / "inspection");
  std::string fingerprint[2], text[2];
  const char* languages[2] = {"en", "de"};
  for (int k = 0; k < 2; ++k) {
    const fs::path pdf = tmp / (std::string("r_") + languages[k] + ".pdf");
    const CommandResult r = report((tmp / "inspection").string() + " --out " + pdf.string() +
                                   " --language " + languages[k]);
    ASSERT_EQ(r.status, 0) << r.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, std::regex("fingerprint: ([0-9a-f]{64})\n"))) << r.out;
    fingerprint[k] = m[1];
    const CommandResult t = runCommand("pdftotext -layout " + pdf.string() + " -");
    ASSERT_EQ(t.status, 0) << t.err;
    text[k] = t.out;
  }
  EXPECT_EQ(fingerprint[0], fingerprint[1]);
  EXPECT_TRUE(contains(text[0], "Detection limit")) << text[0];
  EXPECT_TRUE(contains(text[0], "Page 1 of")) << text[0];
  EXPECT_TRUE(contains(text[1], "Nachweisgrenze")) << text[1];
  EXPECT_TRUE(contains(text[1], "Seite 1 von")) << text[1];
  EXPECT_FALSE(contains(text[1], "Detection limit")) << text[1];
  EXPECT_FALSE(contains(text[1], "Page 1 of")) << text[1];
  // The figures are the same: the depth of the first change, with its decimal point.
  EXPECT_TRUE(contains(text[0], "3.25")) << text[0];
  EXPECT_TRUE(contains(text[1], "3.25")) << text[1];
}

}  // namespace
}  // namespace sw
