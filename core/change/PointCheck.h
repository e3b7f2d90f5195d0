#pragma once
// Checks the changes the volumes found against the campaigns' own points.
//
// A TSD volume is a summary of the measurements, and at a depth edge it can be wrong: a cube-map
// pixel that sees a bunton's edge carries that face's plane past it, and the two campaigns'
// frames fall differently there, so their volumes may disagree by a few voxels where both
// campaigns measured the same wall (docs/change-detection.md, "Checked against the points").
// The points themselves do not disagree there. So each change is looked at once more in the raw
// points of both campaigns, in the reference's world (the current's poses as aligned):
//   - every point of one campaign inside the change's box (grown by a voxel) is measured against
//     the other campaign's surface: the distance to the plane of its nearest points, signed
//     towards the sensors that saw them and turned to the change's kind (a gain: the current in
//     front of the reference), or, where the other campaign has no point within a few voxels,
//     that gap;
//   - the upper quartile of these distances, less that of the wall around the box (from 0.1 to
//     0.35 m outside it: the local noise, corners and misfit of the two scans), is how far the
//     change stands out of the points, in both directions (current against reference and back);
//   - a change whose larger stand-out stays below the detection threshold is dismissed: the
//     measurements do not show it. One with too few points inside to tell is kept, unchecked.

#include <cstddef>
#include <string>
#include <vector>

#include "core/campaign/Campaign.h"
#include "core/change/Changes.h"
#include "core/util/Progress.h"

namespace sw {

// What the points show at one change.
struct PointEvidence {
  std::size_t current_points = 0, reference_points = 0;  // inside the change's box
  bool checked = false;                                  // enough points inside to tell
  double standout_m = 0;  // how far the change stands out of the points (checked only)
};

// The evidence for each of `changes` (same order), from every frame of both campaigns (read in
// parallel). `current` must be in the reference's world: the aligned campaign. Throws InputError
// for a frame that cannot be read, Cancelled when cancelled.
std::vector<PointEvidence> measurePointEvidence(const Campaign& reference, const Campaign& current,
                                                const std::vector<DetectedChange>& changes,
                                                double voxel_m,
                                                Progress& progress = NullProgress::instance());

// Measures the evidence for `set`'s changes and moves those the points do not show (stand-out
// below set.limit.threshold_m) to set.dismissed. Both lists are renumbered 1, 2, ... by depth;
// each checked change gets its point_standout_m, and set.limit.points_checked is set.
void checkChangesAgainstPoints(ChangeSet& set, const Campaign& reference, const Campaign& current,
                               double voxel_m, Progress& progress = NullProgress::instance());

// One line for people, without a newline: whether the changes were checked against the points
// and how many the check dismissed.
std::string describePointCheck(const ChangeSet& set);

}  // namespace sw
