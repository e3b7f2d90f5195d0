#pragma once
// The whole inspection of two campaigns, as one resumable job: fuse the reference, align the
// current against it, fuse the aligned current on the reference's lattice, and compare. Both
// `shaftwatch inspect` and the desktop app run it (the app on a worker thread, through
// Progress).
//
// Everything lands in one output directory (DESIGN.md, `inspect`):
//   volumes/reference.swvol, aligned/ (campaign.json + alignment.json), volumes/current.swvol,
//   changes.json, images/ (developed view; per change both slices and a cross-section),
//   summary.txt, and inspect.json, the record of the finished steps.
// Each step has a fingerprint of its inputs and parameters; a step whose record matches and
// whose outputs exist is kept. A step removes its own and every later step's outputs before it
// runs, writes its outputs atomically and records itself last, so a killed or cancelled run
// never leaves a changes.json that belongs to other inputs.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/align/CampaignAlignment.h"
#include "core/change/ChangeDetection.h"
#include "core/util/Progress.h"

namespace sw {

struct InspectionConfig {
  std::filesystem::path reference;  // campaign directory or campaign.json
  std::filesystem::path current;
  std::filesystem::path out_dir;
  // Fusion (voxel size, truncation, projection) and alignment; the current is fused with the
  // same volume configuration, on the reference's lattice.
  AlignConfig align;
  ChangeConfig change;
};

// Where runInspection puts its outputs in `out_dir`.
struct InspectionPaths {
  std::filesystem::path out_dir;
  std::filesystem::path reference_volume, current_volume;
  std::filesystem::path aligned_dir;  // campaign.json, alignment.json
  std::filesystem::path changes, images, summary, record;

  explicit InspectionPaths(const std::filesystem::path& dir);
  std::filesystem::path developedView() const { return images / "developed-view.png"; }
};

// Whether `dir` holds an inspect output (an inspect.json record), finished or not.
bool isInspectionDirectory(const std::filesystem::path& dir);

struct InspectionStep {
  std::string name;   // "reference", "align", "current", "changes"
  bool kept = false;  // up to date from an earlier run, not redone
  double seconds = 0;
};

struct InspectionResult {
  InspectionPaths paths;
  std::vector<InspectionStep> steps;
  std::string summary;  // the text of summary.txt
};

// Runs the steps that are not up to date. Messages about each step go to sw::log (Info).
// Throws InputError for a bad campaign (before any fusion), UsageError when `out_dir` exists and
// is not an inspect output, std::runtime_error when no current frame overlaps the reference, and
// Cancelled when `progress` asks to cancel (between and within steps: what is recorded as done
// stays usable, the interrupted step is redone next time).
InspectionResult runInspection(const InspectionConfig& config,
                               Progress& progress = NullProgress::instance());

}  // namespace sw
