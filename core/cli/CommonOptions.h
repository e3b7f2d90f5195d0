#pragma once
// Options that several commands share, parsed one way.
#include "core/cli/Args.h"
#include "core/tsd/Fusion.h"

namespace sw::cli {

// --projection auto|cube-map|cylindrical (default auto: cylindrical for profiles, else the cube
// map; choosePointsProjection); UsageError for anything else.
PointsProjection projectionOption(const Args& a);

// --voxel M (default 0.02): the volume for fusing campaigns in align, diff and inspect, with the
// default truncation (3 voxels) and free-space band (defaultFreeSpaceBand).
VolumeConfig voxelOption(const Args& a);

}  // namespace sw::cli
