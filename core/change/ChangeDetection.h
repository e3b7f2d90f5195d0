#pragma once
// Change detection between two TSD volumes (paper section VI, METHOD.md "Change detection").
//
// The volumes are compared z-slice by z-slice as images: a voxel takes part where both campaigns
// know it, either as a fused voxel or as free space: beyond the fused band, space the sensor saw
// through (TsdVolume::freeSpace()), and in it, a voxel fused too few times to count that was
// free space every time. The difference of the tsd (current - reference, in metres)
// is thresholded at the detection limit, cleaned by a morphological opening and closing, and the
// changed voxels are connected in 3D across slices. Clusters closer than `merge_gap_m` merge.
// The changed surface points of both volumes give each change its PCA box; the displacement is
// measured from the wall on the free-space side of the change (a gain: the current wall; a loss:
// the reference wall) to the nearest wall of the other campaign (docs/change-detection.md).

#include <optional>
#include <string>

#include "core/change/Changes.h"
#include "core/change/ShaftAxis.h"
#include "core/tsd/TsdVolume.h"
#include "core/util/Progress.h"

namespace sw {

struct ChangeConfig {
  // A fixed threshold on |tsd difference| (metres); unset: the level of detection.
  std::optional<double> threshold_m;
  // Registration error for the level of detection (metres); unset: none known (0), which
  // `inspect` replaces with the alignment's measured frame-to-frame jitter.
  std::optional<double> registration_m;
  // Never threshold below this (metres): the tsd is quantised and interpolated, and a limit
  // below a quarter voxel is not physical.
  double min_threshold_m = 0.005;
  double min_area_m2 = 0.02;  // smaller clusters are splinters and dropped
  // The false-alarm limit: a change must exceed the threshold by enough volume, area x (mean
  // displacement - threshold), that the tail of all the clusters the threshold gave (nearly all
  // of them noise) expects at most this many clusters as large per 100 m of shaft. It adapts to
  // how noisy and how correlated the walls are. 0: no such limit (the splinter area only).
  double false_rate_per_100m = 0.05;
  // Areas seen by one campaign only are reported from this size on (they are not changes).
  double min_uncovered_area_m2 = 0.25;
  double merge_gap_m = 0.2;  // fragments of the threshold closer than this form one cluster
  // Changes of one kind that each passed the filters and lie closer than this are reported as
  // one finding (at most merge_gap_m: no joining).
  double join_gap_m = 0.5;
  // The difference is averaged over the wall within a square window of this side before the
  // threshold (the M3C2 idea: the statistical noise shrinks with the samples averaged).
  double smoothing_m = 0.1;
  int opening_px = 1;               // radius of the morphological opening per slice (0: none)
  int closing_px = 1;               // radius of the closing after it (0: none)
  double max_displacement_m = 0.5;  // how far the other campaign's wall is searched for
  // A voxel is compared only where the campaign that saw it less often saw it at least this
  // fraction as often as the other (else it is left out of the comparison). 0: off, the
  // default. Counts of sightings differ between campaigns with how a rig's views fall, not only
  // at the one-sided fringe this rule was for (docs/change-detection.md, "Balanced observation").
  double min_weight_ratio = 0;
  // ... and only where both together saw it at least this fraction as often as the shaft's walls
  // typically are (in 1/n_ref + 1/n_cur).
  double min_typical_weight = 0.5;
  // Voxels seen fewer times do not count as observed. The limit used is never above the weight
  // that three quarters of a volume's wall voxels reach, so that most of the wall each campaign
  // saw is compared: a campaign fused from one world cloud, or by the cylindrical model, sees
  // each voxel once or twice (DetectionLimit::min_weight_used).
  int min_weight = 4;
  // Check the changes against the campaigns' own points where the campaigns are at hand
  // (`inspect`, and `diff` of two campaigns), dismissing those the points do not show
  // (PointCheck.h).
  bool point_check = true;

  // Throws std::invalid_argument naming the bad parameter.
  void validate() const;
};

// Compares `current` with `reference` (same voxel size; both in the reference campaign's world).
// Throws std::invalid_argument when the voxel sizes differ or a volume is empty, Cancelled when
// cancelled.
ChangeSet detectChanges(const TsdVolume& reference, const TsdVolume& current,
                        const ChangeConfig& config = {},
                        Progress& progress = NullProgress::instance());
// The same with the shaft axis (bearings are measured about it) already estimated from the
// reference; nullptr estimates it here.
ChangeSet detectChanges(const TsdVolume& reference, const TsdVolume& current, const ShaftAxis* axis,
                        const ChangeConfig& config, Progress& progress = NullProgress::instance());

// One line for people on the false-alarm limit `limit` records (DetectionLimit::clusters ...),
// without a newline: what a change had to reach, from how many clusters, and how many it turned
// away.
std::string describeExcessLimit(const DetectionLimit& limit);
// The same for the minimum weight used, e.g. "voxels compared where each campaign saw them 4 or
// more times (three quarters of the walls were seen 7 or more times by the reference, 7 or more
// by the current)"; empty for a file that does not say.
std::string describeMinWeight(const DetectionLimit& limit);

}  // namespace sw
