// shaftwatch simulate --preset NAME --out DIR [--seed N] [--config FILE]
#include <chrono>
#include <climits>
#include <cstdio>

#include "core/cli/Args.h"
#include "core/cli/Commands.h"
#include "core/sim/Presets.h"
#include "core/sim/Simulator.h"
#include "core/util/Error.h"

namespace sw::cli {
namespace {

std::string withThousands(std::size_t n) {
  std::string s = std::to_string(n), out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0 && (s.size() - i) % 3 == 0) out += ',';
    out += s[i];
  }
  return out;
}

void printCampaign(const char* label, const sim::CampaignSummary& c) {
  std::printf(
      "  %-10s %zu frames, %s points; drift at the bottom %.2f m lateral, %.2f m along "
      "the axis, %.2f deg yaw\n",
      label, c.frames, withThousands(c.points).c_str(), c.drift_at_bottom.lateral_m,
      c.drift_at_bottom.along_m, c.drift_at_bottom.yaw_deg);
}

}  // namespace

int runSimulate(const std::vector<std::string>& args, Progress& progress) {
  const Args a(args,
               {{"--preset", "NAME", "demo, survey122, nochange, deep1000 or rect60"},
                {"--out", "DIR", "output directory (reference/, current/, truth.json)"},
                {"--seed", "N", "random seed (default 1)"},
                {"--config", "FILE", "JSON object overriding configuration keys"}},
               0, 0);
  const std::string preset = a.required("--preset");
  const std::string out = a.required("--out");
  const long seed = a.integer("--seed", 1, 0, LONG_MAX);
  sim::SimConfig config = sim::presetConfig(preset, static_cast<std::uint64_t>(seed));
  std::string config_name = "preset " + preset;
  if (const auto file = a.value("--config")) {
    sim::applyConfigFile(config, *file);
    config_name = displayName(*file);
  }

  const auto start = std::chrono::steady_clock::now();
  const sim::SimulationSummary s = sim::simulate(config, out, progress, config_name);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("simulated preset %s (seed %ld, sensor %s) into %s in %.1f s\n", preset.c_str(), seed,
              sim::toString(config.sensor), out.c_str(), seconds);
  char shape[64];
  if (config.shape == sim::ShaftShape::Circle)
    std::snprintf(shape, sizeof shape, "circular, radius %.2f m", config.radius_m);
  else
    std::snprintf(shape, sizeof shape, "rectangular, %.2f x %.2f m", config.size_m.x(),
                  config.size_m.y());
  std::printf("  shaft:     %s, %.1f m deep, %zu bunton levels\n", shape, s.shaft_length_m,
              s.bunton_levels);
  printCampaign("reference:", s.reference);
  printCampaign("current:", s.current);
  std::printf("  changes:   %zu (%zu gains, %zu losses), listed in truth.json\n", s.changes,
              s.gains, s.changes - s.gains);
  return 0;
}

}  // namespace sw::cli
