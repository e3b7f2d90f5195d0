// shaftwatch align REFERENCE CURRENT --out DIR [--voxel M] [--projection NAME] [--free-tilt]
//                                          [--search M] [--pool M] [--scene VOLUME]
#include <cstdio>
#include <stdexcept>

#include "core/align/AlignmentFile.h"
#include "core/align/CampaignAlignment.h"
#include "core/campaign/Campaign.h"
#include "core/cli/Args.h"
#include "core/cli/Commands.h"
#include "core/cli/CommonOptions.h"
#include "core/tsd/Fusion.h"
#include "core/tsd/VolumeFile.h"
#include "core/util/Error.h"
#include "core/util/FileIO.h"

namespace sw::cli {
namespace {

// The Modelspace: a volume file as it is, or a campaign fused here.
TsdVolume referenceModel(const std::filesystem::path& path, const Args& a, const FuseConfig& fuse,
                         std::string* described, Progress& progress) {
  if (looksLikeVolumeFile(path)) {
    if (a.value("--voxel"))
      throw UsageError("--voxel applies to a reference campaign; " + displayName(path) +
                       " is a volume file with its own voxel size");
    LoadedVolume loaded = loadVolume(path, progress);
    char voxel[32];
    std::snprintf(voxel, sizeof voxel, "%g", loaded.volume.config().voxel_size_m);
    *described = displayName(path) + " (volume, voxel " + voxel + " m)";
    return std::move(loaded.volume);
  }
  const Campaign reference = loadCampaign(path);
  if (reference.frames.empty())
    throw InputError(displayName(path), InputLocation::atKey("frames"),
                     "the campaign has no frames");
  FuseResult fused = fuseCampaign(reference, fuse, progress);
  *described = displayName(path) + " (campaign, " + std::to_string(fused.frames) +
               " frames fused in " + std::to_string(static_cast<int>(fused.seconds + 0.5)) + " s)";
  return std::move(fused.volume);
}

}  // namespace

int runAlign(const std::vector<std::string>& args, Progress& progress) {
  const Args a(
      args,
      {{"--out", "DIR", "directory for campaign.json and alignment.json"},
       {"--voxel", "M", "voxel size for fusing a reference campaign, metres (0.02)"},
       {"--projection", "NAME",
        "points campaigns: auto (default: cylindrical for profiles), cube-map or cylindrical"},
       {"--free-tilt", "", "also correct roll and pitch (default: kept as measured)"},
       {"--search", "M", "extent of the search along and around the axis (0.5; 0: off)"},
       {"--pool", "M",
        "align frames spanning less than M along the shaft with their neighbours within "
        "M/2 (0.5; 0: off)"},
       {"--scene", "VOLUME", "also write the aligned current campaign fused (.swvol)"}},
      2, 2);
  const std::filesystem::path out = a.required("--out");
  const std::filesystem::path reference_path = a.positional()[0];
  const std::filesystem::path current_path = a.positional()[1];
  const auto scene_path = a.value("--scene");
  if (scene_path) {
    // DIR is replaced as a whole when the alignment is done; a scene inside it would go with it.
    const auto inside = std::filesystem::absolute(*scene_path)
                            .lexically_normal()
                            .lexically_relative(std::filesystem::absolute(out).lexically_normal());
    if (!inside.empty() && *inside.begin() != "..")
      throw UsageError("--scene " + *scene_path + " must not be inside --out " + out.string() +
                       ", which is replaced as a whole");
    checkOutputFile("--scene", *scene_path);
  }

  AlignConfig config;
  config.fuse.projection = projectionOption(a);
  config.fuse.volume = voxelOption(a);
  config.frame.hold_tilt = !a.flag("--free-tilt");
  config.frame.search_extent_m = a.number("--search", config.frame.search_extent_m, 0.0, 5.0);
  config.pool_m = a.number("--pool", config.pool_m, 0.0, 10.0);
  config.fuse_scene = scene_path.has_value();

  // Read the current campaign first: a bad one is reported before minutes of fusion.
  const Campaign current = loadCampaign(current_path);
  if (current.frames.empty())
    throw InputError(displayName(current_path), InputLocation::atKey("frames"),
                     "the campaign has no frames");
  StagedDirectory staged(out, "alignment.json", "an alignment output");

  std::string reference_described;
  FuseConfig reference_fuse = config.fuse;
  TsdVolume model =
      referenceModel(reference_path, a, reference_fuse, &reference_described, progress);
  if (model.blockCount() == 0)
    throw InputError(displayName(reference_path), "has no observed surface to align against");
  config.fuse.volume = model.config();  // the Scenespace matches the Modelspace
  config.fuse.origin = model.origin();
  AlignResult r = alignCampaign(model, current, config, progress);
  if (r.summary.without_overlap == r.summary.frames)
    throw std::runtime_error("no frame of " + displayName(current_path) + " overlaps " +
                             displayName(reference_path) +
                             ": every ray missed the reference's surface. Are they the same "
                             "shaft, in the same world coordinates?");

  r.aligned = campaignReferencedFrom(r.aligned, out);
  saveCampaign(r.aligned, staged.path());
  AlignmentSources sources;
  sources.reference = displayName(reference_path);
  sources.current = displayName(current_path);
  sources.created_by = std::string("shaftwatch ") + SHAFTWATCH_VERSION;
  writeTextAtomically(staged.path() / "alignment.json",
                      alignmentToJson(r, config, sources).dump(1) + "\n");
  if (scene_path) {
    VolumeInfo info;
    info.source = "aligned " + displayName(current_path);
    info.created_by = sources.created_by;
    info.extra["frames"] = r.frames.size();
    saveVolume(*scene_path, *r.scene, info, progress);
  }
  staged.commit();

  const AlignmentSummary& s = r.summary;
  std::printf("aligned %zu frames of %s against %s in %.1f s\n", s.frames,
              displayName(current_path).c_str(), reference_described.c_str(), s.seconds);
  std::printf("  drift corrected: largest %.3f m / %.2f deg (frame %zu), final %.3f m / %.2f deg\n",
              s.max_correction_m, s.max_correction_deg, s.max_correction_frame,
              s.final_correction_m, s.final_correction_deg);
  std::printf(
      "  median residual %.1f mm, median inliers %.0f %%; converged %zu of %zu, "
      "degenerate %zu\n",
      s.median_rms_m * 1e3, s.median_inlier_ratio * 100, s.converged, s.frames, s.degenerate);
  if (s.pooled > 0)
    std::printf(
        "  %zu frames span less than %.2f m along the shaft and were aligned together with "
        "their neighbours\n",
        s.pooled, config.pool_m);
  std::printf("  wrote %s and %s\n", (out / "campaign.json").string().c_str(),
              (out / "alignment.json").string().c_str());
  if (s.without_overlap > 0)
    std::fprintf(stderr,
                 "shaftwatch align: %zu of %zu frames do not overlap the reference and keep the "
                 "correction carried forward from the frames before\n",
                 s.without_overlap, s.frames);
  if (s.converged + s.without_overlap < s.frames)
    std::fprintf(stderr,
                 "shaftwatch align: %zu of %zu frames did not settle (the last stage ran out of "
                 "iterations or inliers); see \"converged\" and \"rms_m\" in alignment.json\n",
                 s.frames - s.converged - s.without_overlap, s.frames);
  return 0;
}

}  // namespace sw::cli
