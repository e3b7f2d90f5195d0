// The inspection pipeline in process (core/pipeline): the steps and what they report, resuming,
// cancelling between steps, and loading the results the way the desktop app does.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>

#include "core/pipeline/Inspection.h"
#include "core/pipeline/InspectionData.h"
#include "core/sim/Presets.h"
#include "core/sim/Simulator.h"
#include "core/util/Error.h"
#include "core/util/Statistics.h"
#include "support/TestSupport.h"

namespace sw {
namespace {
namespace fs = std::filesystem;

// 8 m of the demo shaft with one 0.8 x 0.8 m bulge of 10 cm at 5 m depth, bearing 200 deg.
class InspectionPipeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<test::TempDir>();
    sim::SimConfig c = sim::presetConfig("demo", 1);
    c.shaft_length_m = 8;
    sim::ChangeSpec bulge;
    bulge.depth_m = 5;
    bulge.bearing_deg = 200;
    bulge.width_m = bulge.height_m = 0.8;
    bulge.displacement_m = 0.1;
    c.changes = {bulge};
    sim::simulate(c, *dir_ / "sim");
  }
  static void TearDownTestSuite() { dir_.reset(); }

  static InspectionConfig config(const std::string& out) {
    InspectionConfig c;
    c.reference = *dir_ / "sim" / "reference";
    c.current = *dir_ / "sim" / "current";
    c.out_dir = *dir_ / out;
    return c;
  }

  static inline std::unique_ptr<test::TempDir> dir_;
};

// Cancels once the named stage reports progress.
class CancelAtStage final : public Progress {
 public:
  explicit CancelAtStage(std::string stage) : stage_(std::move(stage)) {}
  void update(std::string_view stage, double) override {
    if (stage.find(stage_) != std::string_view::npos) cancel_ = true;
  }
  bool isCancelRequested() const override { return cancel_; }

 private:
  std::string stage_;
  std::atomic<bool> cancel_{false};
};

TEST_F(InspectionPipeline, RunsEveryStepThenKeepsThemAndLoadsTheResults) {
  const InspectionResult first = runInspection(config("run"));
  ASSERT_EQ(first.steps.size(), 4u);
  for (const InspectionStep& s : first.steps) EXPECT_FALSE(s.kept) << s.name;
  EXPECT_NE(first.summary.find("change"), std::string::npos);

  const InspectionResult again = runInspection(config("run"));
  for (const InspectionStep& s : again.steps) EXPECT_TRUE(s.kept) << s.name;
  EXPECT_EQ(again.summary, first.summary);

  const InspectionData data = loadInspectionData(first.paths.out_dir);
  ASSERT_TRUE(data.complete());
  ASSERT_TRUE(data.reference_mesh && data.current_mesh);
  EXPECT_GT(data.reference_mesh->triangles.size(), 10000u);
  ASSERT_EQ(data.current_displacement_m.size(), data.current_mesh->vertices.size());
  ASSERT_TRUE(data.axis.has_value());
  EXPECT_FALSE(data.developed.empty());

  // The bulge, 10 cm towards the axis at 5 m depth and 200 deg, shows as a gain on the current
  // mesh (saturated at the truncation, 6 cm); the rest of the wall agrees within millimetres.
  std::vector<double> in_bulge, elsewhere;
  const Eigen::Vector2d centre = data.axis->centreAt(-5.0);
  for (std::size_t i = 0; i < data.current_mesh->vertices.size(); ++i) {
    const float d = data.current_displacement_m[i];
    if (!std::isfinite(d)) continue;
    const Eigen::Vector3d p = data.current_mesh->absolute(i);
    const Eigen::Vector2d radial = p.head<2>() - centre;
    const double bearing = std::fmod(std::atan2(radial.x(), radial.y()) * 180 / M_PI + 360, 360);
    if (std::abs(p.z() + 5) < 0.15 && std::abs(bearing - 200) < 3 && radial.norm() > 2.0)
      in_bulge.push_back(d);
    else if (std::abs(p.z() + 5) > 1.5 && radial.norm() > 2.3)
      elsewhere.push_back(std::abs(d));
  }
  ASSERT_GT(in_bulge.size(), 20u);
  EXPECT_GT(median(in_bulge), 0.05);
  ASSERT_GT(elsewhere.size(), 10000u);
  EXPECT_LT(median(elsewhere), 0.004);
  ASSERT_TRUE(data.changes.has_value());
  ASSERT_FALSE(data.changes->set.changes.empty());
}

TEST_F(InspectionPipeline, ACancelledRunKeepsTheFinishedStepsAndLeavesNoChanges) {
  CancelAtStage cancel("align");
  EXPECT_THROW(runInspection(config("cancelled"), cancel), Cancelled);
  const InspectionPaths paths(*dir_ / "cancelled");
  EXPECT_TRUE(isInspectionDirectory(paths.out_dir));
  EXPECT_TRUE(fs::exists(paths.reference_volume));
  EXPECT_FALSE(fs::exists(paths.changes));
  EXPECT_FALSE(fs::exists(paths.current_volume));

  // What is loadable is loaded; the rest is absent, not made up.
  const InspectionData partial = loadInspectionData(paths.out_dir);
  EXPECT_TRUE(partial.reference);
  EXPECT_FALSE(partial.current);
  EXPECT_FALSE(partial.changes.has_value());
  EXPECT_FALSE(partial.complete());

  const InspectionResult resumed = runInspection(config("cancelled"));
  ASSERT_EQ(resumed.steps.size(), 4u);
  EXPECT_TRUE(resumed.steps[0].kept);
  EXPECT_FALSE(resumed.steps[1].kept);
  EXPECT_TRUE(fs::exists(paths.changes));
}

TEST_F(InspectionPipeline, LoadingSomethingElseSaysWhatIsMissing) {
  test::TempDir empty;
  try {
    loadInspectionData(empty.path());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is not an inspection (it has no inspect.json)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sw
