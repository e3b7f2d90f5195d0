#include "core/sim/Simulator.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <cstdio>

#include "core/campaign/Campaign.h"
#include "core/io/PointCloudIO.h"
#include "core/io/Tiff3D.h"
#include "core/sim/Random.h"
#include "core/sim/Sensors.h"
#include "core/sim/ShaftModel.h"
#include "core/sim/Truth.h"
#include "core/util/Error.h"
#include "core/util/FileIO.h"

namespace sw::sim {
namespace fs = std::filesystem;

namespace {

std::string frameFile(std::size_t i, SensorKind sensor) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "frames/%06zu.%s", i,
                sensor == SensorKind::Tiff3D ? "tif" : "ply");
  return buf;
}

struct CampaignRun {
  CampaignRole role;
  const Scene* scene;
  const Trajectory* trajectory;
  fs::path dir;
  std::vector<std::size_t> points;  // per frame
};

// Casts and writes one frame; returns the count of valid measurements.
std::size_t writeFrame(const SimConfig& c, const CampaignRun& run, std::size_t i,
                       const MeasurementModel& model) {
  Rng rng(hashSeed(measurementSeed(c), static_cast<std::uint64_t>(run.role), i, 0xF4A3E));
  const Pose& T = run.trajectory->T_world_sensor_true[i];
  const fs::path path = run.dir / frameFile(i, c.sensor);
  if (c.sensor == SensorKind::Tiff3D) {
    const Tiff3DFrame frame = scanRig(*run.scene, T, c, model, rng);
    std::size_t valid = 0;
    for (const Tiff3DCamera& cam : frame.cameras)
      for (float d : cam.depth_m)
        valid += d > 0 ? 1 : 0;
    writeTiff3D(path, frame);
    return valid;
  }
  const std::vector<Eigen::Vector3d> dirs = c.sensor == SensorKind::Profiler
                                                ? profilerRayDirections(c, rng)
                                                : pointsRayDirections(c, rng);
  const PointCloud cloud = scanCloud(*run.scene, T, dirs, model, rng);
  writePly(path, cloud);
  return cloud.size();
}

Campaign describeCampaign(const SimConfig& c, const CampaignRun& run) {
  const bool ref = run.role == CampaignRole::Reference;
  const CampaignParams& p = ref ? c.reference : c.current;
  Campaign campaign;
  campaign.name =
      "Simulated " + c.preset + " shaft, " + (ref ? "reference" : "current") + " survey";
  campaign.date = p.date;
  campaign.mine = "Simulated mine";
  campaign.shaft = c.preset + " (seed " + std::to_string(c.seed) + ")";
  campaign.sensor = c.sensor == SensorKind::Tiff3D ? SensorType::Tiff3D : SensorType::Points;
  campaign.sensor_extra["simulated"] = true;
  if (c.sensor == SensorKind::Profiler) campaign.sensor_extra["profile"] = true;
  for (std::size_t i = 0; i < run.trajectory->size(); ++i) {
    Frame f;
    f.file = frameFile(i, c.sensor);
    f.T_world_sensor = run.trajectory->T_world_sensor_est[i];
    f.time = run.trajectory->time_s[i];
    campaign.frames.push_back(std::move(f));
  }
  return campaign;
}

CampaignSummary summarize(const CampaignRun& run) {
  CampaignSummary s;
  s.frames = run.trajectory->size();
  for (std::size_t n : run.points)
    s.points += n;
  if (s.frames > 0) s.drift_at_bottom = driftAt(*run.trajectory, s.frames - 1);
  return s;
}

}  // namespace

SimulationSummary simulate(const SimConfig& config, const fs::path& out_dir, Progress& progress,
                           const std::string& config_name) {
  // Per-frame buffers grow with these products; keep a frame within a few hundred megabytes.
  constexpr long long kMaxRaysPerFrame = 1LL << 22;
  if (static_cast<long long>(config.points_azimuth_count) * config.points_elevation_count >
      kMaxRaysPerFrame)
    throw InputError(config_name, InputLocation::atKey("points_elevation_count"),
                     "points_azimuth_count x points_elevation_count exceeds 4194304 rays a frame");
  if (static_cast<long long>(config.camera_width) * config.camera_height > kMaxRaysPerFrame)
    throw InputError(config_name, InputLocation::atKey("camera_height"),
                     "camera_width x camera_height exceeds 4194304 pixels a camera");
  const ShaftModel model = buildShaftModel(config, config_name);
  const ShaftAxis axis = makeShaftAxis(config);
  const Trajectory reference = makeTrajectory(config, axis, CampaignRole::Reference);
  const Trajectory current = makeTrajectory(config, axis, CampaignRole::Current);
  if (reference.size() == 0)
    throw InputError(config_name, InputLocation::atKey("start_depth_m"),
                     "is deeper than shaft_length_m: no frames to simulate");

  StagedDirectory staged(out_dir, "truth.json", "a ShaftWatch simulation output");
  const fs::path& tmp = staged.path();
  {
    std::vector<CampaignRun> runs = {
        {CampaignRole::Reference, &model.reference, &reference, tmp / "reference", {}},
        {CampaignRole::Current, &model.current, &current, tmp / "current", {}}};
    std::vector<std::pair<std::size_t, std::size_t>> jobs;  // (run, frame)
    for (std::size_t r = 0; r < runs.size(); ++r) {
      fs::create_directories(runs[r].dir / "frames");
      runs[r].points.assign(runs[r].trajectory->size(), 0);
      for (std::size_t i = 0; i < runs[r].trajectory->size(); ++i)
        jobs.emplace_back(r, i);
    }
    const MeasurementModel measurement = MeasurementModel::fromConfig(config);
    ProgressCounter counter(progress, "simulating frames", jobs.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, jobs.size(), 1),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        for (std::size_t j = range.begin(); j != range.end(); ++j) {
                          progress.checkCancel();
                          const auto [r, i] = jobs[j];
                          runs[r].points[i] = writeFrame(config, runs[r], i, measurement);
                          counter.add();
                        }
                      });
    progress.checkCancel();
    for (const CampaignRun& run : runs)
      saveCampaign(describeCampaign(config, run), run.dir);
    writeTextAtomically(tmp / "truth.json",
                        truthToJson(config, model, reference, current).dump(1) + "\n");

    staged.commit();

    SimulationSummary s;
    s.reference = summarize(runs[0]);
    s.current = summarize(runs[1]);
    s.shaft_length_m = reference.depth_m.back();
    s.changes = model.changes.size();
    for (const ChangeTruth& c : model.changes)
      s.gains += c.gain ? 1 : 0;
    s.bunton_levels = model.bunton_depths_m.size();
    return s;
  }
}

}  // namespace sw::sim
