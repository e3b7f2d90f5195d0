#pragma once
// Everything the inspection report shows (docs/report.md), gathered from a project or an
// `inspect` output folder into plain data: the site and campaigns, the parameters and detection
// limit, the registration quality per frame, the changes joined with their decisions, the counts,
// the image files, and the fingerprint that ties a report to its inputs and decisions.
//
// The PDF (ui/report/ReportPdf.h) and the findings exports (Findings.h) only read this struct, so
// that both show the same figures. Positions are in the reference campaign's world (metres);
// depth is below the collar (-z).

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/change/Changes.h"
#include "core/change/ChangesFile.h"
#include "core/change/Review.h"
#include "core/project/Project.h"

namespace sw {

struct ReportCampaign {
  std::filesystem::path path;  // campaign directory; empty when it could not be found
  std::string name, date;      // from campaign.json ("" when absent)
  std::size_t frames = 0;
  // SHA-256 of campaign.json as recorded in the project (for a folder: of the file found now).
  std::string manifest_sha256;
  // For a project: the manifest on disk now differs from the recorded one (or is missing).
  bool manifest_changed = false;
};

// One frame of the alignment (aligned/alignment.json), for the registration-quality plot.
struct ReportAlignmentFrame {
  int index = 0;
  double depth_m = 0;  // of the corrected sensor position, below the collar
  // The world-frame correction T_fix: its translation (metres, world x y z) and rotation angle
  // (degrees); correction_m is how far it moved the sensor.
  std::array<double, 3> translation_m = {0, 0, 0};
  double correction_m = 0;
  double correction_deg = 0;
  double rms_m = 0;  // point-to-plane residual of the inliers
  bool converged = true;
  bool degenerate = false;
};

struct ReportAlignment {
  bool present = false;                      // aligned/alignment.json was found
  std::vector<ReportAlignmentFrame> frames;  // in file order
  double median_rms_m = 0;
  double max_correction_m = 0, max_correction_deg = 0;
  double final_correction_m = 0, final_correction_deg = 0;
  int degenerate = 0, converged = 0, without_overlap = 0;
  int pooled = 0;     // profile frames aligned together with their neighbours (optional key)
  double pool_m = 0;  // ... with those within pool_m / 2 of travel (parameters.pool_m)
};

// aligned/alignment.json (docs/alignment-format.md) as the report reads it. Throws InputError
// naming `name` and the key where the file is not one.
ReportAlignment parseReportAlignment(std::string_view text, const std::string& name);

// A change and the decision on it.
struct ReportFinding {
  DetectedChange change;
  ChangeReview review;               // pending and blank when nothing was decided
  double length_m = 0, width_m = 0;  // the box's two largest side lengths (on the wall)
  // Images in DIR/images (docs/change-images.md); empty when that file does not exist.
  std::filesystem::path slice_reference, slice_current, cross_section;
};

struct ReportCounts {
  int gain = 0, loss = 0;
  int pending = 0, confirmed = 0, rejected = 0;
  std::array<int, 5> severity = {0, 0, 0, 0, 0};  // by Severity: none, low, medium, high, critical
};

struct ReportData {
  std::string title_site;  // "Example mine, Shaft 2" (for running heads)
  ProjectSite site;
  std::string inspector;
  std::string software_version;  // SHAFTWATCH_VERSION of this build
  std::filesystem::path source;  // the project file or the inspection folder given
  bool from_project = false;
  // False for an inspection folder: every change counts as pending, and the report says so.
  bool has_decisions = false;
  ReportCampaign reference, current;
  std::filesystem::path inspection_dir;
  std::filesystem::path developed_view;  // DIR/images/developed-view.png, empty if missing
  std::filesystem::path reference_volume, current_volume;  // empty when missing

  LoadedChanges changes;  // changes.json as read
  std::string changes_sha256;
  nlohmann::json parameters = nlohmann::json::object();  // the project's (or changes.json's)
  ReportAlignment alignment;
  std::vector<ReportFinding> findings;  // in change id order
  ReportCounts counts;
  // Decisions of the project that matched no change of changes.json (other parameters, or a
  // re-run moved the change): they are listed, not silently dropped.
  std::vector<ReviewRecord> unmatched_decisions;
  std::vector<std::string> warnings;  // plain English, shown on the cover

  // The canonical text the fingerprint is the SHA-256 of (docs/report.md), and its hex digest.
  std::string fingerprint_text;
  std::string fingerprint;
};

// Throws InputError naming the file for a missing or damaged changes.json or alignment.json,
// and when the project has no inspection folder yet.
ReportData makeReportData(const Project& project, const std::filesystem::path& project_file = {});
ReportData makeReportDataFromInspection(const std::filesystem::path& inspect_dir);

// The fingerprint's canonical text, from its parts (exposed so that tests and docs/report.md
// can recompute it).
std::string reportFingerprintText(const std::string& reference_manifest_sha256,
                                  const std::string& current_manifest_sha256,
                                  const std::string& changes_sha256,
                                  const nlohmann::json& parameters,
                                  const std::vector<ReviewRecord>& decisions);

}  // namespace sw
