#pragma once
// One frame registered against the Modelspace (the paper's section V, METHOD.md).
//
// Coarse to fine: each stage raycasts the model from the current pose estimate along the
// frame's own measurement rays, pairs every measurement with the surface its ray hits
// (projective association, free with the raycast), and runs robust point-to-plane Gauss-Newton
// against those planes. The stages shrink the kernel width (the distance beyond which a match is
// ignored) from decimetres to centimetres and raise the number of rays, so that errors of half a
// metre are recovered and the last stage is as precise as the data allows. A Gaussian prior on
// the pose (the motion prior of the campaign) keeps directions the data does not constrain,
// such as the axis of a featureless shaft, where the prior puts them.
#include <cstddef>
#include <vector>

#include "core/align/PointToPlane.h"
#include "core/tsd/Raycast.h"
#include "core/tsd/SensorModel.h"
#include "core/tsd/TsdVolume.h"

namespace sw {

struct AlignStage {
  double kernel_width_m = 0;  // Tukey width: matches farther than this are ignored
  std::size_t max_rays = 0;   // measurements used (evenly thinned); 0 = all
};

struct FrameAlignConfig {
  std::vector<AlignStage> stages = {
      {0.50, 2000}, {0.25, 3000}, {0.12, 6000}, {0.06, 12000}, {0.03, 0}};
  // Keep the frame's roll and pitch and correct only position and heading. Navigation systems
  // measure tilt against gravity, so it does not drift, while position and heading do (METHOD.md).
  // A reference fused from drifting poses is sheared: its walls lean by the drift rate (0.2
  // degrees for 4 mm per metre), and a frame free to tilt would lean with them. So all six
  // directions are solved for, and the result keeps the heading and position found and the
  // prior's tilt. Solving with the tilt fixed instead would make the heading take up the shear
  // wherever the shaft's axis is not plumb (half a degree at a tilt of 9 degrees).
  bool hold_tilt = true;
  Eigen::Vector3d up_world = Eigen::Vector3d::UnitZ();
  int max_iterations = 12;  // Gauss-Newton iterations per stage
  // A stage has converged when a step moves the points by less than this (rotation measured at
  // the points' distance from the pivot).
  double converged_step_m = 5e-5;
  // Noise floor, metres: the data's weight against the prior is capped as if the residuals
  // were never smaller than this.
  double min_noise_m = 0.001;
  // A stage's kernel is widened to this many robust standard deviations of its residuals,
  // so that noisier data than the default stages expect is not cut off (4.685: Tukey's 95 %).
  double kernel_sigmas = 4.685;
  // Stages after the search march each ray only within this distance either side of its
  // measured range: by then the pose is centimetres from right, and the window skips the empty
  // shaft the rays would otherwise cross step by step. 0: march every ray from the sensor.
  double ray_window_m = 0.3;
  // Rays meeting the model surface more obliquely than this are not used.
  double max_incidence_deg = 80;
  // After stage `search_after_stage`, the two directions the data constrains least (along and
  // around the axis, in a shaft) are searched exhaustively on a grid, up to this displacement of
  // the points either way, in steps of 0.8 truncation distances, scoring the truncated distance of
  // the points in the model. Point-to-plane alone slides only slowly along such directions and
  // stops at features a few centimetres off. 0 disables the search.
  double search_extent_m = 0.5;
  // ... but no farther than this many of the prior's standard deviations (a frame whose prior
  // says it is within 4.5 cm is searched over +-13.5 cm). 0: always the full extent.
  double search_prior_sigmas = 3;
  std::size_t search_after_stage = 1;
  std::size_t search_points = 1500;
  // The search moves the pose only to a candidate whose cost is lower than the starting pose's by
  // this fraction and by this many standard errors of the point-by-point differences (on
  // search_points, or for the grid's lowest candidate when none passed, on four times as many).
  // A direction the search did not move along, and along which no neighbour of the chosen pose
  // scores that much worse, is not constrained by the frame: it is held at the prior's value for
  // the remaining stages.
  double search_min_gain = 0.1;
  double search_significance = 5;
  // Fewer matches than this in a stage leave the pose where the prior puts it.
  std::size_t min_matches = 100;
  void validate() const;  // throws std::invalid_argument
};

struct FrameAlignment {
  Pose T_world_sensor = Pose::Identity();  // the aligned pose
  std::size_t rays = 0;                    // measurement rays cast in the last stage
  std::size_t matches = 0;                 // of those, rays that hit the model
  std::size_t inliers = 0;                 // matches within the last kernel width
  double inlier_ratio = 0;                 // inliers / rays
  double rms_m = 0;                        // RMS residual of the inliers, after the last step
  double noise_sigma_m = 0;                // robust residual scale used to weigh the data
  double kernel_width_m = 0;               // last stage's kernel width
  int iterations = 0;                      // over all stages; 0: no overlap, the prior's pose
  bool converged = false;        // the last stage ended on a small step, with enough inliers
  Constraint constraint;         // at the aligned pose, last stage
  double search_moved_m = 0;     // how far the search moved the points, in directions not held
  bool axis_shift_held = false;  // the search neither moved nor found a minimum along the axis
  bool axis_turn_held = false;   // ... nor about it
  bool degenerate() const {
    return axis_shift_held || axis_turn_held || constraint.weak_directions > 0;
  }
};

// Aligns the measurements (sensor frame) against the model volume. `prior` holds the
// starting pose (its T_world_sensor) and how far it may be trusted.
FrameAlignment alignFrame(const TsdVolume& model, const Measurements& measurements,
                          const PosePrior& prior, const FrameAlignConfig& config = {});
// The same through a raycast index of the model, which a caller aligning many frames against one
// model builds once (the same result).
FrameAlignment alignFrame(const RaycastIndex& model, const Measurements& measurements,
                          const PosePrior& prior, const FrameAlignConfig& config = {});

}  // namespace sw
