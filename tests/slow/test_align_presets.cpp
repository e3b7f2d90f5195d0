// The alignment on every simulator preset, with point and Tiff3D frames (issue 4, "Done when":
// "the same holds on every other preset"). Minutes each in the Debug build: the slow suite,
// run with `scripts/test --slow`. survey122 with point frames is in the default suite
// (tests/core/test_align_campaign.cpp).
#include <gtest/gtest.h>

#include <string>

#include "core/sim/Presets.h"
#include "support/AlignScenes.h"

namespace sw {
namespace {

struct PresetCase {
  std::string preset;
  sim::SensorKind sensor;
};

class AlignPreset : public ::testing::TestWithParam<PresetCase> {};

TEST_P(AlignPreset, PosesMatchTheirTargets) {
  const PresetCase& p = GetParam();
  sim::SimConfig config = sim::presetConfig(p.preset, 1);
  config.sensor = p.sensor;
  const std::string label =
      p.preset + (p.sensor == sim::SensorKind::Tiff3D ? " tiff3d" : " points");
  const test::AlignedScene a = test::simulateAndAlign(config, label);
  EXPECT_LT(a.after.rms_m, 0.02);
  EXPECT_LT(a.after.rms_deg, 0.1);
  EXPECT_LT(a.after.max_m, 0.05);
  EXPECT_EQ(a.result.summary.converged, a.result.summary.frames);
}

std::string caseName(const ::testing::TestParamInfo<PresetCase>& info) {
  return info.param.preset + (info.param.sensor == sim::SensorKind::Tiff3D ? "Tiff3D" : "Points");
}

INSTANTIATE_TEST_SUITE_P(Presets, AlignPreset,
                         ::testing::Values(PresetCase{"nochange", sim::SensorKind::Points},
                                           PresetCase{"rect60", sim::SensorKind::Points},
                                           PresetCase{"deep1000", sim::SensorKind::Points},
                                           PresetCase{"survey122", sim::SensorKind::Tiff3D},
                                           PresetCase{"rect60", sim::SensorKind::Tiff3D},
                                           PresetCase{"nochange", sim::SensorKind::Tiff3D}),
                         caseName);

}  // namespace
}  // namespace sw
