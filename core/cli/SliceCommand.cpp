// shaftwatch slice VOLUME --depth D --out PNG [--size PX] [--no-annotations]
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/cli/Args.h"
#include "core/cli/Commands.h"
#include "core/tsd/Slice.h"
#include "core/tsd/VolumeFile.h"
#include "core/util/Error.h"

namespace sw::cli {
namespace {

std::string metres(double v) {
  if (std::abs(v) < 0.005) v = 0;  // no "-0.00"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

int runSlice(const std::vector<std::string>& args, Progress& progress) {
  const Args a(args,
               {{"--depth", "D", "depth below the collar, metres (the nearest voxel layer)"},
                {"--out", "PNG", "image to write"},
                {"--size", "PX", "shorter side of the data at least this many pixels (600)"},
                {"--no-annotations", "", "only the data: no title, scale bar or legend"}},
               1, 1);
  // Depth below the collar is -z (DESIGN.md); above the collar is allowed (negative depth).
  const double depth = a.number("--depth", std::nan(""), -1e6, 1e6);
  if (std::isnan(depth)) throw UsageError("--depth is required");
  const std::filesystem::path out = a.required("--out");
  checkOutputFile("--out", out);
  SliceRenderOptions options;
  options.min_size_px = static_cast<int>(a.integer("--size", options.min_size_px, 16, 8192));
  options.annotate = !a.flag("--no-annotations");
  const std::filesystem::path volume_path = a.positional()[0];

  const LoadedVolume loaded = loadVolume(volume_path, progress);
  progress.update("slicing", 0.0);
  const SliceImage slice = extractSlice(loaded.volume, -depth);
  if (slice.empty()) {
    const std::optional<LayerZRange> range = layerZRange(loaded.volume);
    const std::string where = range ? "its blocks span depths " + metres(-range->z_max) + " .. " +
                                          metres(-range->z_min) + " m below the collar"
                                    : "it has no blocks at all";
    throw std::runtime_error(displayName(volume_path) + " has no blocks at depth " + metres(depth) +
                             " m; " + where);
  }
  const SliceRenderLayout layout = writeSlicePng(out, slice, options);
  progress.update("slicing", 1.0);

  std::printf(
      "slice of %s at depth %s m (z %.3f m): %d x %d voxels of %.3f m, %.1f%% observed, "
      "%d x %d px image -> %s\n",
      displayName(volume_path).c_str(), metres(-slice.z_world).c_str(), slice.z_world, slice.width,
      slice.height, slice.pixel_m, 100.0 * slice.observedFraction(), layout.image_width,
      layout.image_height, displayName(out).c_str());
  return 0;
}

}  // namespace sw::cli
