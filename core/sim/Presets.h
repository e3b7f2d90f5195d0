#pragma once
// Named simulation set-ups (docs/simulator.md describes each).
//   demo       25 m circular shaft, 5 changes; quick (the default for scripts/run)
//   survey122  122 m, current drifts about 5 m laterally by the bottom, 8 changes
//   nochange   the shaft of survey122 (same seed-derived geometry), fresh noise and drift, no
//              changes
//   deep1000   1000 m, sparser frames, for scale
//   rect60     60 m rectangular shaft (5 x 3 m, rounded corners), 5 changes

#include <cstdint>
#include <string>
#include <vector>

#include "core/sim/SimConfig.h"

namespace sw::sim {

std::vector<std::string> presetNames();

// Throws UsageError listing the presets when `name` is not one of them.
SimConfig presetConfig(const std::string& name, std::uint64_t seed);

}  // namespace sw::sim
