#pragma once
// Options that several commands share, parsed one way.
#include "core/cli/Args.h"
#include "core/tsd/Fusion.h"

namespace sw::cli {

// --projection cube-map|cylindrical (default cube-map); UsageError for anything else.
PointsProjection projectionOption(const Args& a);

// --voxel M (default 0.02): the volume for fusing campaigns in align, diff and inspect, with the
// default truncation (3 voxels) and free-space band (defaultFreeSpaceBand).
VolumeConfig voxelOption(const Args& a);

}  // namespace sw::cli
