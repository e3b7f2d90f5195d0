#include "core/cli/CommonOptions.h"

#include "core/util/Error.h"

namespace sw::cli {

PointsProjection projectionOption(const Args& a) {
  const auto p = a.value("--projection");
  if (!p || *p == "auto") return PointsProjection::Auto;
  if (*p == "cube-map") return PointsProjection::CubeMap;
  if (*p == "cylindrical") return PointsProjection::Cylindrical;
  throw UsageError("--projection must be auto, cube-map or cylindrical, not " + quotedToken(*p));
}

VolumeConfig voxelOption(const Args& a) {
  VolumeConfig v;
  v.voxel_size_m = a.number("--voxel", v.voxel_size_m, 0.001, 1.0);
  v.truncation_m = 3 * v.voxel_size_m;
  v.free_space_m = defaultFreeSpaceBand(v.voxel_size_m, v.truncation_m);
  return v;
}

}  // namespace sw::cli
