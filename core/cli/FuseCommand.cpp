// shaftwatch fuse CAMPAIGN --out VOLUME [--voxel M] [--truncation M] [--max-weight N] ...
#include <cstdio>
#include <stdexcept>

#include "core/campaign/Campaign.h"
#include "core/cli/Args.h"
#include "core/cli/Commands.h"
#include "core/cli/CommonOptions.h"
#include "core/tsd/Fusion.h"
#include "core/tsd/VolumeFile.h"
#include "core/util/Error.h"

namespace sw::cli {

int runFuse(const std::vector<std::string>& args, Progress& progress) {
  const Args a(
      args,
      {{"--out", "VOLUME", "volume file to write (.swvol)"},
       {"--voxel", "M", "voxel size, metres (0.02)"},
       {"--truncation", "M", "truncation distance, metres (3 voxels)"},
       {"--free-space", "M",
        "free space carved in front of surfaces, metres (truncation + 7 voxels)"},
       {"--max-weight", "N", "cap of the running average (32)"},
       {"--projection", "NAME",
        "points campaigns: auto (default: cylindrical for profiles), cube-map or cylindrical"},
       {"--slice-height", "M",
        "cylindrical projection: slice height (voxel size; for profiles, 1.2 times the distance "
        "between frames)"},
       {"--color", "", "also fuse the colour of the points"}},
      1, 1);
  FuseConfig config;
  VolumeConfig& v = config.volume;
  v.voxel_size_m = a.number("--voxel", v.voxel_size_m, 0.001, 1.0);
  v.truncation_m = a.number("--truncation", 3 * v.voxel_size_m, v.voxel_size_m, 10.0);
  v.free_space_m = a.number("--free-space", defaultFreeSpaceBand(v.voxel_size_m, v.truncation_m),
                            v.truncation_m, 10.0);
  v.max_weight = static_cast<int>(a.integer("--max-weight", v.max_weight, 1, 65535));
  v.color = a.flag("--color");
  config.projection = projectionOption(a);
  config.cylindrical.slice_height_m = a.number("--slice-height", 0.0, 0.001, 10.0);
  const std::filesystem::path out = a.required("--out");
  checkOutputFile("--out", out);
  const std::filesystem::path in = a.positional()[0];

  const Campaign campaign = loadCampaign(in);
  if (campaign.frames.empty())
    throw InputError(displayName(in), InputLocation::atKey("frames"), "the campaign has no frames");
  const FuseResult r = fuseCampaign(campaign, config, progress);
  VolumeInfo info;
  info.source =
      campaign.name.empty() ? displayName(in) : campaign.name + " (" + displayName(in) + ")";
  info.created_by = std::string("shaftwatch ") + SHAFTWATCH_VERSION;
  info.extra["frames"] = r.frames;
  info.extra["projection"] =
      campaign.sensor == SensorType::Tiff3D ? "tiff3d-rig" : toString(r.projection);
  saveVolume(out, r.volume, info, progress);

  std::printf("fused %zu frames (%zu measurements) of %s into %s in %.1f s\n", r.frames, r.points,
              displayName(in).c_str(), out.string().c_str(), r.seconds);
  std::printf("  voxel %.3f m, truncation %.3f m, %zu blocks, %.1f MB; %s\n", v.voxel_size_m,
              v.truncation_m, r.volume.blockCount(),
              static_cast<double>(r.volume.memoryBytes()) / 1e6,
              campaign.sensor == SensorType::Tiff3D ? "the Tiff3D rig"
              : r.projection == PointsProjection::Cylindrical
                  ? "cylindrical projection (the frames are profiles)"
                  : "cube-map projection");
  return 0;
}

}  // namespace sw::cli
