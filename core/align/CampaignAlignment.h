#pragma once
// A current campaign aligned frame by frame against the reference's Modelspace (the paper's
// section V; METHOD.md, "Alignment").
//
// Frames are aligned in campaign order. Each starts from the correction of the frame before
// (drift accumulates, so the last correction is the best guess for the next), and the
// correction is
//
//   T_world_sensor_corrected = T_fix * T_world_sensor_estimated          (DESIGN.md)
//
// The motion prior treats T_fix as a random walk along the campaign: between two frames it
// changes by a few centimetres and tenths of a degree, plus a rate per metre travelled. Where a
// frame's data does not constrain a direction (the axis of a featureless stretch), the
// correction keeps the value the prior carries forward, and the frame is flagged degenerate.
//
// A frame whose points span less than `pool_m` along its sensor's z axis (the ring of a profiler,
// which turns about that axis) cannot tell on its own where along the shaft it is, nor, on a round
// wall, its heading. Such a frame is aligned together with the frames within pool_m / 2 of travel
// either side of it, placed relative to it by the navigation's poses: over a few decimetres the
// navigation's drift is far smaller than what the rings together constrain. The pooled rays are
// thinned to as many as 8 frames have. Each frame still gets its own correction.
#include <cstddef>
#include <optional>
#include <vector>

#include "core/align/FrameAlignment.h"
#include "core/campaign/Campaign.h"
#include "core/tsd/Fusion.h"
#include "core/tsd/TsdVolume.h"
#include "core/util/Progress.h"

namespace sw {

struct MotionPrior {
  // Standard deviations of the change of T_fix from one frame to the next (each axis).
  double translation_m = 0.02;
  double translation_per_m = 0.05;  // per metre the sensor travelled between the frames
  double rotation_deg = 0.2;
  double rotation_deg_per_m = 0.5;
  // The first frame: how far the navigation may be from the reference's world.
  double initial_translation_m = 1.0;
  double initial_rotation_deg = 10.0;
  void validate() const;  // throws std::invalid_argument
};

struct AlignConfig {
  FrameAlignConfig frame;
  MotionPrior prior;
  // How the current frames are read and turned into sensor models (their projection), and the
  // Scenespace volume when `fuse_scene` is set. fuse.origin defaults to the model's origin.
  FuseConfig fuse;
  bool fuse_scene = false;  // also fuse the corrected frames into AlignResult::scene
  // Frames spanning less than this along their sensor's z axis are aligned with their neighbours
  // within half of it of travel either way (above). 0: every frame alone.
  double pool_m = 0.5;
  void validate() const;  // throws std::invalid_argument (also for frame and prior)
};

struct FrameCorrection {
  std::size_t index = 0;
  Pose T_world_sensor_estimated = Pose::Identity();  // the navigation's pose
  Pose T_world_sensor_corrected = Pose::Identity();
  Pose T_fix = Pose::Identity();  // T_world_sensor_corrected * T_world_sensor_estimated^-1
  double correction_m = 0;        // how far the correction moves the sensor
  double correction_deg = 0;      // rotation of T_fix
  // How far this frame's correction differs from the previous frame's (the prior's mean).
  double step_m = 0, step_deg = 0;
  double travel_m = 0;  // distance from the previous frame's estimated position
  // The frame's measured points along its sensor's z axis, 5th to 95th percentile, and how many
  // frames' measurements it was aligned with (itself included; more than 1 for a thin frame).
  double extent_m = 0;
  std::size_t pooled_frames = 1;
  FrameAlignment alignment;
};

struct AlignmentSummary {
  std::size_t frames = 0, converged = 0, degenerate = 0;
  std::size_t without_overlap = 0;  // frames that never had enough matches: the prior's pose
  std::size_t pooled = 0;           // frames aligned together with their neighbours
  double max_correction_m = 0, max_correction_deg = 0;
  std::size_t max_correction_frame = 0;
  double final_correction_m = 0, final_correction_deg = 0;
  double median_rms_m = 0, median_inlier_ratio = 0;
  double seconds = 0;
};

struct AlignResult {
  Campaign aligned;  // the current campaign with corrected poses
  PointsProjection projection = PointsProjection::CubeMap;  // the frames' (never Auto)
  std::vector<FrameCorrection> frames;
  AlignmentSummary summary;
  std::optional<TsdVolume> scene;  // with AlignConfig::fuse_scene
};

// Throws InputError naming a frame file that cannot be read, Cancelled when cancelled.
AlignResult alignCampaign(const TsdVolume& model, const Campaign& current,
                          const AlignConfig& config = {},
                          Progress& progress = NullProgress::instance());

}  // namespace sw
