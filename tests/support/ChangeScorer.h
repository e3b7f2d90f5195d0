#pragma once
// Scores detected changes against the simulator's truth (issue 5, "Done when"), in the reference
// campaign's world: detections are compared with each truth change's `ref_box`.
//
// Matching. A detection and a truth change are a candidate pair when the detection's centre lies
// in the truth box inflated by `match_margin_m` on every side, or the truth centre lies in the
// detection's box inflated the same way (boundaries count as inside). Pairs are taken greedily,
// one to one: first all candidates whose truth change is required, then those whose truth change
// is optional, each group in order of increasing centre distance (ties by detection index, then
// truth index). So a detection near both a required and an optional change is credited to the
// required one.
//
// Required and optional. A truth change is required when it passes the filter, else optional.
// A detection matched to a required change is a true positive; one matched to an optional change
// counts neither way; an unmatched detection is a false positive (also a second detection inside
// an already matched change: matching is one to one). An unmatched required change is a false
// negative; an unmatched optional one is nothing.
//
// Size of a truth change (how the simulator builds its boxes, core/sim/ShaftModel.cpp): axes[0]
// is the direction of the displacement and extent[0] its thickness (plus the wall's curvature
// over the footprint), so the other two extents span the area the change covers: width and
// height on the wall for a bulge or spall, length and height of a missing bunton segment, length
// and width of a fallen block. The footprint is the smaller of the two largest extents (which
// are those two for every change the simulator makes), the depth is max_displacement_m. With
// the issue's filter, every wall change and fallen block of the presets is required and a
// missing bunton segment is optional (footprint 0.25 m, the bunton's height).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "core/change/Changes.h"
#include "core/sim/Truth.h"

namespace sw::test {

struct ChangeFilter {
  double min_footprint_m = 0;  // the smaller of the two largest box extents
  double min_depth_m = 0;      // max_displacement_m
  // The truth box of a wall change is fitted along the wall's normal at its centre, which the
  // wall texture tilts by a few degrees, and its width is a chord: a nominal 0.3 m wide change
  // measures 0.2977 to 0.3016 m on the presets (seeds 1 to 4). It must still count as 0.3 m.
  double footprint_slack_m = 0.005;
};

// "Changes with a footprint >= 0.3 m and a depth >= 3 cm" (issue 5).
ChangeFilter issueFilter();

double truthFootprint(const sim::TruthChange& truth);
bool isRequired(const sim::TruthChange& truth, const ChangeFilter& filter);

struct MatchedPair {
  std::size_t detection = 0;  // index into ScoreReport::detections
  std::size_t truth = 0;      // index into ScoreReport::truth
  bool required = true;       // the truth change passed the filter (counts as a true positive)
  bool kind_correct = false;
  double center_error_m = 0;        // |detection centre - truth ref_box centre|
  double displacement_error_m = 0;  // |detected - true max_displacement_m|
};

struct ScoreReport {
  // The inputs, kept so that describe() can print them.
  std::vector<DetectedChange> detections;
  std::vector<sim::TruthChange> truth;
  std::vector<bool> required;  // per truth change

  std::vector<MatchedPair> matches;  // every pair, required first, each in matching order
  std::size_t tp = 0, fp = 0, fn = 0;
  std::size_t optional_matched = 0;  // detections matched to optional truth changes
  double precision = 1;              // tp / (tp + fp); 1 when there is no such detection
  double recall = 1;                 // tp / (tp + fn); 1 when no truth change is required
  double f1 = 1;                     // harmonic mean of precision and recall; 0 when both are 0

  // Over the true positives only (the pairs the figures are about). With none: accuracy 1,
  // errors 0 (nothing was measured wrongly).
  std::size_t kind_correct = 0;
  double kind_accuracy = 1;
  double median_center_error_m = 0, max_center_error_m = 0;
  double median_displacement_error_m = 0, max_displacement_error_m = 0;

  std::vector<std::size_t> unmatched_detections;  // the false positives
  std::vector<std::size_t> missed_truth;          // required truth changes not found (the FN)
  std::vector<std::size_t> unmatched_optional;    // optional truth changes not found
};

ScoreReport scoreChanges(const std::vector<DetectedChange>& detections,
                         const std::vector<sim::TruthChange>& truth,
                         const ChangeFilter& filter = {}, double match_margin_m = 0.25);

// Reads changes.json and truth.json (throws InputError as their readers do) and scores them.
ScoreReport scoreFiles(const std::filesystem::path& changes_json,
                       const std::filesystem::path& truth_json,
                       const ChangeFilter& filter = issueFilter());

// A table for failure messages and docs: the figures, then one row per truth change (with its
// match) and one per false positive.
std::string describe(const ScoreReport& report);

}  // namespace sw::test
