#include "core/campaign/CampaignCheck.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>

#include "core/io/PointCloudIO.h"
#include "core/io/Tiff3D.h"
#include "core/util/Error.h"

namespace sw {
namespace {

// Sensor steps longer than this between consecutive frames are suspicious for a device riding a
// cage; it is a warning, not an error, because frames may legitimately be sparse.
constexpr double kLargeStepM = 20.0;

struct FrameResult {
  FrameSummary summary;
  Bounds3d extent_world;
  std::string error;
};

FrameResult readOne(const Campaign& campaign, std::size_t i) {
  FrameResult r;
  try {
    const PointCloud cloud = readFramePoints(campaign, i);
    const Pose& T_world_sensor = campaign.frames[i].T_world_sensor;
    r.summary.points = cloud.size();
    r.summary.readable = true;
    for (std::size_t k = 0; k < cloud.size(); ++k)
      r.extent_world.extend(T_world_sensor * cloud.absolute(k));
  } catch (const InputError& e) {
    r.error = e.what();
  } catch (const std::exception& e) {
    r.error = displayName(campaign.framePath(i)) + ": " + e.what();
  }
  return r;
}

}  // namespace

bool CampaignSummary::usable() const {
  return std::none_of(problems.begin(), problems.end(),
                      [](const Problem& p) { return p.severity == Problem::Severity::Error; });
}

PointCloud readFramePoints(const Campaign& campaign, std::size_t frame_index) {
  const std::filesystem::path path = campaign.framePath(frame_index);
  if (campaign.sensor == SensorType::Tiff3D) return pointsInRigFrame(readTiff3D(path));
  return readPointCloud(path);
}

CampaignSummary checkCampaign(const Campaign& campaign, Progress& progress) {
  CampaignSummary s;
  const std::size_t n = campaign.frames.size();
  auto problem = [&](Problem::Severity sev, std::string msg) {
    s.problems.push_back({sev, std::move(msg)});
  };
  if (n == 0) problem(Problem::Severity::Error, "the campaign has no frames");

  // Structural checks first: cheap, and they explain later read failures.
  std::map<std::string, std::size_t> first_use;
  for (std::size_t i = 0; i < n; ++i) {
    const Frame& f = campaign.frames[i];
    const auto [it, inserted] = first_use.emplace(f.file, i);
    if (!inserted)
      problem(Problem::Severity::Warning, "frames[" + std::to_string(i) +
                                              "] uses the same file as frames[" +
                                              std::to_string(it->second) + "]: " + f.file);
    if (i > 0) {
      const Frame& prev = campaign.frames[i - 1];
      if (f.time && prev.time && *f.time < *prev.time)
        problem(Problem::Severity::Warning,
                "frames[" + std::to_string(i) + "]: time goes backwards (" +
                    std::to_string(*prev.time) + " s, then " + std::to_string(*f.time) + " s)");
      const double step =
          (f.T_world_sensor.translation() - prev.T_world_sensor.translation()).norm();
      s.trajectory_length_m += step;
      if (step > kLargeStepM)
        problem(Problem::Severity::Warning, "frames[" + std::to_string(i) + "]: the sensor moves " +
                                                std::to_string(step) +
                                                " m from the previous frame");
    }
    s.sensor_positions.extend(f.T_world_sensor.translation());
  }

  std::vector<FrameResult> results(n);
  ProgressCounter counter(progress, "reading frames", n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
    progress.checkCancel();
    results[i] = readOne(campaign, i);
    counter.add();
  });

  std::vector<std::size_t> counts;
  for (std::size_t i = 0; i < n; ++i) {
    FrameResult& r = results[i];
    s.frames.push_back(r.summary);
    if (!r.error.empty()) {
      problem(Problem::Severity::Error, r.error);
      continue;
    }
    if (r.summary.points == 0) {
      problem(Problem::Severity::Warning,
              displayName(campaign.framePath(i)) + ": the frame has no points");
    }
    counts.push_back(r.summary.points);
    s.total_points += r.summary.points;
    s.extent_world.extend(r.extent_world);
  }
  if (!counts.empty()) {
    std::sort(counts.begin(), counts.end());
    s.points_min = counts.front();
    s.points_max = counts.back();
    s.points_median = counts[counts.size() / 2];
  }
  if (n > 0 && s.total_points == 0)
    problem(Problem::Severity::Error, "no frame of the campaign holds any point");
  return s;
}

}  // namespace sw
