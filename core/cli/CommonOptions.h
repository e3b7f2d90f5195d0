#pragma once
// Options that several commands share, parsed one way.
#include "core/cli/Args.h"
#include "core/tsd/Fusion.h"

namespace sw::cli {

// --projection cube-map|cylindrical (default cube-map); UsageError for anything else.
PointsProjection projectionOption(const Args& a);

}  // namespace sw::cli
