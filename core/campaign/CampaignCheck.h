#pragma once
// Reads every frame of a campaign and describes it: what `shaftwatch info` prints and what the
// GUI shows before anything is fused. Problems are collected, not thrown, so an inspector sees
// all of them at once.

#include <cstddef>
#include <string>
#include <vector>

#include "core/campaign/Campaign.h"
#include "core/geometry/PointCloud.h"
#include "core/util/Progress.h"

namespace sw {

struct Problem {
  enum class Severity { Warning, Error };  // an Error makes the input unusable
  Severity severity = Severity::Error;
  std::string message;  // names the file and what is wrong
};

struct FrameSummary {
  std::size_t points = 0;
  bool readable = false;
};

struct CampaignSummary {
  std::vector<FrameSummary> frames;
  std::size_t total_points = 0;
  std::size_t points_min = 0, points_median = 0, points_max = 0;  // over readable frames
  Bounds3d extent_world;      // of all points, world frame (metres)
  Bounds3d sensor_positions;  // of the sensor origins, world frame
  double trajectory_length_m = 0;
  std::vector<Problem> problems;

  bool usable() const;
  // Depth below the collar is -z (DESIGN.md).
  double depthMin() const { return -extent_world.max.z(); }
  double depthMax() const { return -extent_world.min.z(); }
};

// Reads the points of one frame in the sensor (rig) frame: a point cloud for `points`, the
// eight depth images merged for `tiff3d`. Throws InputError for a bad file.
PointCloud readFramePoints(const Campaign& campaign, std::size_t frame_index);

CampaignSummary checkCampaign(const Campaign& campaign, Progress& progress);

}  // namespace sw
