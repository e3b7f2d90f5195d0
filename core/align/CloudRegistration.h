#pragma once
// One point cloud registered against another: no volume and no sensor origin, for real scans
// (a survey cloud against a reference cloud, two range scans).
//
// The target gets a normal per point from a PCA of its k nearest neighbours; points whose
// neighbourhood is not flat enough to define a plane (a line of a scan ring, a corner, noise)
// are not used as targets. Each source point is paired with its nearest reliable target point
// (re-associated every iteration) when that is within the kernel width or within the
// neighbourhood the target point's plane was fitted to (so that sparse regions, such as the far
// field of a LiDAR, are not dropped by the fine stages), and the pose is solved by the robust
// point-to-plane Gauss-Newton of PointToPlane.h, with all six degrees of freedom and a weak prior
// on the starting pose. Coarse to fine: the kernel width (the Tukey width of the residuals, and
// the pairing distance) shrinks geometrically over the stages from a start derived from the data
// (a fraction of the source's extent) to a few median point spacings of the target, but never
// below a few robust standard deviations of the residuals (noisy data keeps a wider kernel).
//
// Frames: T_target_source maps absolute source coordinates (origin + point) to absolute target
// coordinates. Internally both clouds stay relative to their own origins, so mine-grid or UTM
// coordinates lose no precision.
#include <cstddef>
#include <memory>

#include "core/align/PointToPlane.h"
#include "core/geometry/PointCloud.h"

namespace sw {

struct CloudRegistrationConfig {
  std::size_t normal_neighbours = 15;  // k of the PCA normals (the point itself included)
  // A target normal is reliable when the neighbourhood's smallest PCA variance is at most this
  // fraction of the middle one (0.25: thinner than half its width). Lines and blobs fail.
  double max_thickness_ratio = 0.25;
  std::size_t stages = 6;     // kernel widths, geometric from start to final
  double start_kernel_m = 0;  // 0: start_kernel_fraction * source bounding-box diagonal
  double start_kernel_fraction = 0.15;
  double final_kernel_m = 0;  // 0: final_kernel_spacings * median target spacing
  double final_kernel_spacings = 4;
  // A stage's kernel is widened to this many robust standard deviations of its residuals (never
  // beyond the previous stage's), for data noisier than its spacing (4.685: Tukey's 95 %).
  double kernel_sigmas = 4.685;
  int max_iterations = 30;  // Gauss-Newton iterations per stage
  // A stage has converged when a step moves the points by less than this (rotation measured at
  // the points' RMS distance from the pivot). 0: 1 % of the median target spacing.
  double converged_step_m = 0;
  // The prior on the starting pose, per axis: very weak by default, so that it only steadies
  // directions the data leaves free. Translation 0: the target's bounding-box diagonal.
  double prior_sigma_rotation_rad = 1.0;
  double prior_sigma_translation_m = 0;
  // The source is thinned to one point per cube of this side (metres) before registering; 0 =
  // all points. For speed on large clouds; it also evens out a scan's density.
  double source_voxel_m = 0;
  std::size_t min_matches = 50;  // fewer inliers than this stop a stage
  void validate() const;         // throws std::invalid_argument
};

struct CloudRegistrationResult {
  Pose T_target_source = Pose::Identity();
  int iterations = 0;             // over all stages
  std::size_t source_points = 0;  // source points used
  std::size_t inliers = 0;        // pairs within the final kernel, at the final pose
  double inlier_ratio = 0;        // inliers / source_points
  double rms_m = 0;               // RMS point-to-plane residual of the inliers, final pose
  double noise_sigma_m = 0;       // robust residual scale used to weigh the data
  double start_kernel_m = 0;      // the kernel widths actually used
  double final_kernel_m = 0;
  double target_spacing_m = 0;       // median nearest-neighbour distance in the target
  std::size_t reliable_normals = 0;  // target points usable as planes
  bool converged = false;            // the last stage ended on a small step, with enough inliers
  Constraint constraint;  // of the data at the final pose (lever: RMS radius of the inliers)
  bool degenerate() const { return constraint.weak_directions > 0; }
};

// The target's normals and search tree, built once and reusable for many sources.
class CloudTarget {
 public:
  CloudTarget(const PointCloud& target, const CloudRegistrationConfig& config = {});
  ~CloudTarget();
  CloudTarget(CloudTarget&&) noexcept;
  CloudTarget& operator=(CloudTarget&&) noexcept;

  std::size_t size() const;
  double spacing() const;  // median nearest-neighbour distance, metres
  std::size_t reliableNormals() const;

  struct Data;
  const Data& data() const { return *data_; }

 private:
  std::unique_ptr<Data> data_;
};

// Registers `source` against `target` starting from T_target_source_initial. With a prepared
// CloudTarget, the normal settings of `config` are those the target was built with. Throws
// std::invalid_argument for an invalid config, or clouds too small to register (fewer finite
// points than the normal neighbourhood, or fewer reliable target normals than min_matches).
CloudRegistrationResult registerClouds(const CloudTarget& target, const PointCloud& source,
                                       const Pose& T_target_source_initial,
                                       const CloudRegistrationConfig& config = {});
CloudRegistrationResult registerClouds(const PointCloud& target, const PointCloud& source,
                                       const Pose& T_target_source_initial,
                                       const CloudRegistrationConfig& config = {});

}  // namespace sw
