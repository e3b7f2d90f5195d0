// shaftwatch diff REFERENCE CURRENT --out changes.json [--threshold M] [--registration M]
//                 [--min-area M2] [--voxel M] [--projection NAME]
#include <tbb/parallel_invoke.h>

#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <utility>

#include "core/campaign/Campaign.h"
#include "core/change/ChangeDetection.h"
#include "core/change/ChangesFile.h"
#include "core/change/PointCheck.h"
#include "core/cli/Args.h"
#include "core/cli/ChangeOptions.h"
#include "core/cli/Commands.h"
#include "core/cli/CommonOptions.h"
#include "core/tsd/Fusion.h"
#include "core/tsd/VolumeFile.h"
#include "core/util/Error.h"
#include "core/util/FileIO.h"

namespace sw::cli {
namespace {

// The campaign at `path`, read once for its fusion and its point check; nullopt for a volume
// file.
std::optional<Campaign> campaignAt(const std::filesystem::path& path) {
  if (looksLikeVolumeFile(path)) return std::nullopt;
  Campaign campaign = loadCampaign(path);
  if (campaign.frames.empty())
    throw InputError(displayName(path), InputLocation::atKey("frames"),
                     "the campaign has no frames");
  return campaign;
}

// A volume file as it is, or the campaign read from it fused here (on `origin` when given, so
// that both volumes share one lattice).
TsdVolume volumeOf(const std::filesystem::path& path, const std::optional<Campaign>& campaign,
                   const FuseConfig& fuse, const std::optional<Eigen::Vector3d>& origin,
                   Progress& progress) {
  if (!campaign) return loadVolume(path, progress).volume;
  FuseConfig config = fuse;
  if (origin) config.origin = origin;
  return fuseCampaign(*campaign, config, progress).volume;
}

// Both volumes. Two volume files are read side by side, the current one quietly; a campaign for
// the current is fused on the reference's lattice, so it must wait for the reference.
std::pair<TsdVolume, TsdVolume> volumesOf(const std::filesystem::path& reference_path,
                                          const std::optional<Campaign>& reference_campaign,
                                          const std::filesystem::path& current_path,
                                          const std::optional<Campaign>& current_campaign,
                                          const FuseConfig& fuse, Progress& progress) {
  if (reference_campaign || current_campaign) {
    TsdVolume reference =
        volumeOf(reference_path, reference_campaign, fuse, std::nullopt, progress);
    TsdVolume current =
        volumeOf(current_path, current_campaign, fuse, reference.origin(), progress);
    return {std::move(reference), std::move(current)};
  }
  std::optional<TsdVolume> reference, current;
  // The reference's error first when both files are bad, whichever thread fails first.
  std::exception_ptr reference_error, current_error;
  QuietProgress quiet(progress);
  tbb::parallel_invoke(
      [&] {
        try {
          reference = loadVolume(reference_path, progress).volume;
        } catch (...) {
          reference_error = std::current_exception();
        }
      },
      [&] {
        try {
          current = loadVolume(current_path, quiet).volume;
        } catch (...) {
          current_error = std::current_exception();
        }
      });
  if (reference_error) std::rethrow_exception(reference_error);
  if (current_error) std::rethrow_exception(current_error);
  return {std::move(*reference), std::move(*current)};
}

}  // namespace

int runDiff(const std::vector<std::string>& args, Progress& progress) {
  std::vector<OptionSpec> options = {
      {"--out", "FILE", "where to write changes.json"},
      {"--voxel", "M", "voxel size for fusing campaigns, metres (0.02)"},
      {"--projection", "NAME",
       "points campaigns: auto (default: cylindrical for profiles), cube-map or cylindrical"}};
  appendChangeOptions(options);
  const Args a(args, options, 2, 2);
  const std::filesystem::path out = a.required("--out");
  checkOutputFile("--out", out);
  const std::filesystem::path reference_path = a.positional()[0];
  const std::filesystem::path current_path = a.positional()[1];
  const ChangeConfig change = changeConfigFrom(a);

  FuseConfig fuse;
  fuse.projection = projectionOption(a);
  fuse.volume = voxelOption(a);

  // Both campaigns are read first: a bad one is reported before minutes of fusion.
  const std::optional<Campaign> reference_campaign = campaignAt(reference_path);
  const std::optional<Campaign> current_campaign = campaignAt(current_path);
  const auto [reference, current] =
      volumesOf(reference_path, reference_campaign, current_path, current_campaign, fuse, progress);
  if (reference.blockCount() == 0)
    throw InputError(displayName(reference_path), "has no observed surface to compare");
  if (current.blockCount() == 0)
    throw InputError(displayName(current_path), "has no observed surface to compare");
  if (reference.config().voxel_size_m != current.config().voxel_size_m)
    throw InputError(displayName(current_path),
                     "its voxel size (" + std::to_string(current.config().voxel_size_m) +
                         " m) differs from the reference's (" +
                         std::to_string(reference.config().voxel_size_m) +
                         " m); fuse both at one voxel size");
  ChangeSet set = detectChanges(reference, current, change, progress);
  // Two campaigns (already aligned) can be checked against their own points; two volume files
  // cannot, and the summary says so.
  if (change.point_check && reference_campaign && current_campaign)
    checkChangesAgainstPoints(set, *reference_campaign, *current_campaign,
                              reference.config().voxel_size_m, progress);

  ChangesSources sources;
  sources.reference = displayName(reference_path);
  sources.current = displayName(current_path);
  sources.created_by = std::string("shaftwatch ") + SHAFTWATCH_VERSION + " diff";
  sources.extra_parameters["voxel_size_m"] = reference.config().voxel_size_m;
  sources.extra_parameters["truncation_m"] = reference.config().truncation_m;
  saveChanges(out, changesToJson(set, change, sources));
  printChangeSummary(stdout, set);
  std::printf("  wrote %s\n", out.string().c_str());
  return 0;
}

}  // namespace sw::cli
