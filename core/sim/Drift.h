#pragma once
// True trajectories and drifting navigation estimates of the two campaigns, and the map from
// the true world into the reference campaign's (drifted) world.
//
// The device moves down the shaft near the axis, with a little sway and attitude wobble. The
// sensor frame has its origin at the sensor, z along the shaft axis pointing up, and +y at the
// device heading. The navigation estimate accumulates, between consecutive frames, positive
// random increments of yaw (counter-clockwise seen from above), of lateral position (in one fixed
// bearing) and of depth (the estimate runs deeper: the shaft looks elongated), each uniform in
// [0, 2 * rate * depth step]; roll and pitch get white zero-mean noise. This is the paper's
// worst case, a twisted and elongated shaft.

#include <vector>

#include "core/geometry/Pose.h"
#include "core/sim/ShaftGeometry.h"
#include "core/sim/SimConfig.h"

namespace sw::sim {

enum class CampaignRole { Reference = 0, Current = 1 };

struct Trajectory {
  std::vector<Pose> T_world_sensor_true;
  std::vector<Pose> T_world_sensor_est;  // what the navigation reports (campaign.json)
  std::vector<double> time_s;
  std::vector<double> depth_m;  // true depth of each frame below the collar
  std::size_t size() const { return T_world_sensor_true.size(); }
};

// Depths of the frames: from start_depth_m to shaft_length_m, every frame_spacing_m (or every
// profiler_spacing_m for the profiler).
std::vector<double> frameDepths(const SimConfig& config);

Trajectory makeTrajectory(const SimConfig& config, const ShaftAxis& axis, CampaignRole role);

struct DriftSummary {
  double lateral_m = 0;  // horizontal distance between estimate and truth
  double along_m = 0;    // estimate deeper than truth (m)
  double yaw_deg = 0;    // yaw of the estimate relative to the truth
};
DriftSummary driftAt(const Trajectory& trajectory, std::size_t frame);

// M_ref(depth) = T_est_ref * inverse(T_true_ref): where a true-world point near that depth shows
// up in a volume fused from the reference campaign's own poses. Between two reference frames it
// is interpolated linearly in translation and by slerp in rotation, by true depth; beyond the
// first and last frame it is held constant.
class ReferenceWarp {
 public:
  explicit ReferenceWarp(const Trajectory& reference);
  Pose at(double depth_m) const;

 private:
  std::vector<double> depth_;
  std::vector<Pose> M_;
};

}  // namespace sw::sim
