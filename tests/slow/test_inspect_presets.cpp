// The whole `inspect` pipeline on every simulator preset, with the defaults and the real
// alignment, scored against the truth by the issue's rules (issue 5, "Done when": precision and
// recall on the changes of 0.3 m and 3 cm or more, kind, centre and displacement errors, and at
// most one false change per 100 m). Minutes each in the Debug build, and deep1000 holds its two
// 4 GB volumes: the slow suite, `scripts/test --slow`. The demo's figures without the alignment
// are in the default suite (tests/core/test_change_detection.cpp).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/change/ChangesFile.h"
#include "core/pipeline/Inspection.h"
#include "core/sim/Presets.h"
#include "core/sim/Simulator.h"
#include "support/ChangeScorer.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

class InspectPreset : public ::testing::TestWithParam<std::string> {};

TEST_P(InspectPreset, MeetsTheIssueFigures) {
  const std::string& preset = GetParam();
  const sim::SimConfig config = sim::presetConfig(preset, 1);
  test::TempDir dir;
  sim::simulate(config, dir / "sim");
  InspectionConfig inspect;
  inspect.reference = dir / "sim" / "reference";
  inspect.current = dir / "sim" / "current";
  inspect.out_dir = dir / "out";
  const InspectionResult result = runInspection(inspect);
  std::printf("%s\n", result.summary.c_str());

  const LoadedChanges changes = loadChanges(result.paths.changes);
  const sim::Truth truth = sim::loadTruth(dir / "sim" / "truth.json");
  const test::ScoreReport score =
      test::scoreChanges(changes.set.changes, truth.changes, test::issueFilter());
  SCOPED_TRACE(test::describe(score));
  EXPECT_TRUE(changes.set.limit.points_checked);
  // At most one false change per 100 m of shaft, on every preset.
  EXPECT_LE(100.0 * static_cast<double>(score.fp) / config.shaft_length_m, 1.0);
  if (truth.changes.empty()) return;  // nochange
  EXPECT_GE(score.precision, 0.95);
  EXPECT_GE(score.recall, 0.9);
  EXPECT_GE(score.kind_accuracy, 0.95);
  EXPECT_LE(score.median_center_error_m, 0.10);
  EXPECT_LE(score.median_displacement_error_m, 0.01);
}

std::string presetName(const ::testing::TestParamInfo<std::string>& p) {
  return p.param;
}

INSTANTIATE_TEST_SUITE_P(Presets, InspectPreset, ::testing::ValuesIn(sim::presetNames()),
                         presetName);

}  // namespace
}  // namespace sw
