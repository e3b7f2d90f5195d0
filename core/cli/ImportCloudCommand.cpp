// shaftwatch import-cloud CLOUD --out DIR [--slice-height M]
#include <cmath>
#include <cstdio>

#include "core/campaign/ImportCloud.h"
#include "core/cli/Args.h"
#include "core/cli/Commands.h"
#include "core/io/PointCloudIO.h"
#include "core/util/Error.h"

namespace sw::cli {

int runImportCloud(const std::vector<std::string>& args, Progress& progress) {
  const Args a(args,
               {{"--out", "DIR", "campaign directory to write"},
                {"--slice-height", "M", "slice height along the shaft axis, metres (0.5)"},
                {"--min-points", "N", "sparser slices get an interpolated axis point (50)"}},
               1, 1);
  ImportCloudConfig config;
  config.slice_height_m = a.number("--slice-height", config.slice_height_m, 0.01, 100.0);
  config.min_points_per_slice = static_cast<std::size_t>(
      a.integer("--min-points", static_cast<long>(config.min_points_per_slice), 3, 100'000'000));
  const std::filesystem::path out = a.required("--out");
  const std::filesystem::path cloud_path = a.positional()[0];

  progress.update("reading cloud", 0.0);
  const PointCloud cloud = readPointCloud(cloud_path);
  progress.update("reading cloud", 1.0);
  const ImportCloudResult result = sliceCloud(cloud, config, progress);
  writeImportedCampaign(result, cloud_path.filename().string(), config, out, progress);

  const double tilt_deg =
      std::acos(std::clamp(-result.axis_down_world.z(), -1.0, 1.0)) * 180.0 / M_PI;
  std::printf("imported %zu points from %s into %s\n", cloud.size(), cloud_path.string().c_str(),
              out.string().c_str());
  std::printf(
      "  %zu slices of %.3f m along %.2f m of shaft axis (inclined %.2f deg from vertical)\n",
      result.slices.size(), config.slice_height_m, result.length_m, tilt_deg);
  if (result.interpolated_slices > 0)
    std::printf(
        "  note: %zu slice(s) had fewer than %zu points; their axis point is interpolated\n",
        result.interpolated_slices, config.min_points_per_slice);
  return 0;
}

}  // namespace sw::cli
