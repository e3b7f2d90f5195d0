#include "support/ChangeScenes.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "core/campaign/Campaign.h"
#include "core/change/PointCheck.h"
#include "core/sim/Simulator.h"
#include "core/tsd/VolumeFile.h"
#include "support/TestSupport.h"

namespace sw::test {

ComparedScene simulateAndCompare(
    const sim::SimConfig& config, const std::string& label, const ChangeConfig& change,
    const FuseConfig& fuse, std::size_t current_frames,
    const std::function<void(std::size_t, Eigen::Isometry3d&)>& pose_error) {
  TempDir dir;
  sim::simulate(config, dir.path());
  ComparedScene out;
  out.truth = sim::loadTruth(dir / "truth.json");
  const auto start = std::chrono::steady_clock::now();
  const TsdVolume reference = fuseCampaign(loadCampaign(dir / "reference"), fuse).volume;
  Campaign current = loadCampaign(dir / "current");
  for (std::size_t i = 0; i < current.frames.size(); ++i)
    current.frames[i].T_world_sensor = out.truth.current_T_world_sensor_in_ref.at(i);
  if (pose_error)
    for (std::size_t i = 0; i < current.frames.size(); ++i)
      pose_error(i, current.frames[i].T_world_sensor);
  if (current_frames > 0 && current_frames < current.frames.size())
    current.frames.resize(current_frames);
  FuseConfig on_reference = fuse;
  on_reference.origin = reference.origin();
  const TsdVolume aligned = fuseCampaign(current, on_reference).volume;
  out.fuse_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // For looking at a scene by hand: SHAFTWATCH_KEEP_VOLUMES=DIR keeps both volumes there.
  if (const char* keep = std::getenv("SHAFTWATCH_KEEP_VOLUMES")) {
    saveVolume(std::filesystem::path(keep) / (config.preset + "-reference.swvol"), reference);
    saveVolume(std::filesystem::path(keep) / (config.preset + "-current.swvol"), aligned);
  }
  out.changes = detectChanges(reference, aligned, change);
  // As `inspect` does: the campaigns are at hand.
  if (change.point_check)
    checkChangesAgainstPoints(out.changes, loadCampaign(dir / "reference"), current,
                              reference.config().voxel_size_m);
  const DetectionLimit& l = out.changes.limit;
  std::printf(
      "%s: fused in %.1f s, compared in %.1f s; noise %.1f mm, LoD %.1f mm, threshold "
      "%.1f mm; %zu changes, %zu uncovered areas\n",
      label.c_str(), out.fuse_seconds, out.changes.seconds, l.surface_noise_m * 1e3,
      l.lod95_m * 1e3, l.threshold_m * 1e3, out.changes.changes.size(),
      out.changes.uncovered.size());
  std::printf("  %s\n", describeExcessLimit(l).c_str());
  for (const DetectedChange& c : out.changes.changes)
    std::printf(
        "  #%d %s at (%.2f %.2f %.2f) depth %.2f bearing %.0f: extent %.2f %.2f %.2f, "
        "max %.1f mm mean %.1f mm, area %.3f m2, excess %.2f L, score %.2f, %zu voxels\n",
        c.id, toString(c.kind), c.box.center.x(), c.box.center.y(), c.box.center.z(), c.depth_m,
        c.bearing_deg, c.box.extent.x(), c.box.extent.y(), c.box.extent.z(),
        c.max_displacement_m * 1e3, c.mean_displacement_m * 1e3, c.area_m2,
        c.excess_volume_m3 * 1e3, c.score, c.voxels);
  for (const DetectedChange& c : out.changes.dismissed)
    std::printf(
        "  dismissed %s at (%.2f %.2f %.2f) depth %.2f: max %.1f mm, %.1f mm out of the "
        "points\n",
        toString(c.kind), c.box.center.x(), c.box.center.y(), c.box.center.z(), c.depth_m,
        c.max_displacement_m * 1e3, c.point_standout_m.value_or(0) * 1e3);
  for (const sim::TruthChange& t : out.truth.changes)
    std::printf("  truth %s %s at (%.2f %.2f %.2f): extent %.2f %.2f %.2f, %.1f mm\n",
                t.kind.c_str(), t.type.c_str(), t.ref_box.center.x(), t.ref_box.center.y(),
                t.ref_box.center.z(), t.ref_box.extent.x(), t.ref_box.extent.y(),
                t.ref_box.extent.z(), t.max_displacement_m * 1e3);
  return out;
}

}  // namespace sw::test
