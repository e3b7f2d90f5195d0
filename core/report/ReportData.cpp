#include "core/report/ReportData.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <system_error>

#include "core/campaign/Campaign.h"
#include "core/change/ReviewFile.h"
#include "core/pipeline/Inspection.h"
#include "core/util/Error.h"
#include "core/util/FileIO.h"
#include "core/util/JsonReader.h"
#include "core/util/Sha256.h"

namespace sw {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Largest distance (metres) between a decision's box centre and its change's: the tolerance
// carryOverReviews uses to recognise a change (core/change/ReviewFile.h).
constexpr double kSameChangeTolerance_m = CarryOverConfig{}.tolerance_m;

bool isFile(const fs::path& p) {
  std::error_code ec;
  return !p.empty() && fs::is_regular_file(p, ec);
}

fs::path ifExists(const fs::path& p) {
  return isFile(p) ? p : fs::path();
}

// Name, date and frame count from DIR/campaign.json; leaves `out` as it is when unreadable (the
// report still shows what the project recorded, and says the campaign is missing).
void readCampaignManifest(const fs::path& dir, ReportCampaign& out) {
  const fs::path manifest = dir / "campaign.json";
  if (!isFile(manifest)) return;
  try {
    const MappedFile file(manifest);
    const Campaign c = parseCampaign(file.text(), displayName(manifest), dir);
    out.name = c.name;
    out.date = c.date;
    out.frames = c.frames.size();
  } catch (const InputError&) {
    // A damaged manifest of a campaign is a problem of that campaign, not of the report: the
    // fingerprint then differs from the recorded SHA-256, which the cover shows.
  }
}

}  // namespace

ReportAlignment parseReportAlignment(std::string_view text, const std::string& name) {
  ReportAlignment out;
  const json doc = parseJson(text, name);
  const JsonReader r(name);
  r.header(doc, "shaftwatch-alignment", "an alignment file", 1);
  out.present = true;
  const json& frames = r.member(doc, "frames", "frames");
  if (!frames.is_array()) r.fail("frames", "must be an array");
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::string p = "frames[" + std::to_string(i) + "].";
    const json& f = frames[i];
    if (!f.is_object()) r.fail(p.substr(0, p.size() - 1), "must be an object");
    ReportAlignmentFrame a;
    a.index = static_cast<int>(i);
    if (const auto it = f.find("index"); it != f.end() && it->is_number_integer())
      a.index = it->get<int>();
    const Pose corrected =
        r.pose(r.member(f, "T_world_sensor_corrected", p + "T_world_sensor_corrected"),
               p + "T_world_sensor_corrected");
    const Pose fix = r.pose(r.member(f, "T_fix", p + "T_fix"), p + "T_fix");
    a.depth_m = -corrected.translation().z();
    for (int k = 0; k < 3; ++k)
      a.translation_m[k] = fix.translation()[k];
    a.correction_m = r.number(r.member(f, "correction_m", p + "correction_m"), p + "correction_m");
    a.correction_deg =
        r.number(r.member(f, "correction_deg", p + "correction_deg"), p + "correction_deg");
    a.rms_m = r.number(r.member(f, "rms_m", p + "rms_m"), p + "rms_m");
    if (const auto it = f.find("converged"); it != f.end() && it->is_boolean())
      a.converged = it->get<bool>();
    if (const auto it = f.find("degenerate"); it != f.end() && it->is_boolean())
      a.degenerate = it->get<bool>();
    out.frames.push_back(a);
  }
  if (const auto it = doc.find("summary"); it != doc.end() && it->is_object()) {
    const json& s = *it;
    // Informative only: a figure that is missing or not a finite number reads as 0, a count
    // also where it is negative or beyond an int.
    const auto num = [&](const char* key) {
      const auto k = s.find(key);
      const double v = k != s.end() && k->is_number() ? k->get<double>() : 0.0;
      return std::isfinite(v) ? v : 0.0;
    };
    const auto count = [&](const char* key) {
      const double v = num(key);
      return v >= 0 && v <= std::numeric_limits<int>::max() ? static_cast<int>(v) : 0;
    };
    out.median_rms_m = num("median_rms_m");
    out.max_correction_m = num("max_correction_m");
    out.max_correction_deg = num("max_correction_deg");
    out.final_correction_m = num("final_correction_m");
    out.final_correction_deg = num("final_correction_deg");
    out.degenerate = count("degenerate");
    out.converged = count("converged");
    out.without_overlap = count("without_overlap");
    out.pooled = count("pooled");
  }
  if (const auto it = doc.find("parameters"); it != doc.end() && it->is_object()) {
    const auto k = it->find("pool_m");
    if (k != it->end() && k->is_number() && std::isfinite(k->get<double>()))
      out.pool_m = k->get<double>();
  }
  return out;
}

namespace {

ReportAlignment readAlignment(const fs::path& path) {
  if (!isFile(path)) return {};
  const MappedFile file(path);
  return parseReportAlignment(file.text(), displayName(path));
}

std::string imageName(int id, const char* which) {
  char name[64];
  std::snprintf(name, sizeof name, "change-%03d-%s.png", id, which);
  return name;
}

std::pair<double, double> wallSize(const Box3& box) {
  std::array<double, 3> e = {box.extent.x(), box.extent.y(), box.extent.z()};
  std::sort(e.begin(), e.end(), std::greater<>());
  return {e[0], e[1]};
}

// The changes, images and alignment of an inspection folder; decisions are applied afterwards.
void readInspection(const fs::path& dir, ReportData& d) {
  const InspectionPaths paths(dir);
  d.inspection_dir = dir;
  if (!isFile(paths.changes))
    throw InputError(displayName(paths.changes),
                     "not found: the inspection has not finished (run `shaftwatch inspect`)");
  d.changes = loadChanges(paths.changes);
  d.changes_sha256 = sha256HexOfFile(paths.changes);
  d.alignment = readAlignment(paths.aligned_dir / "alignment.json");
  d.developed_view = ifExists(paths.developedView());
  d.reference_volume = ifExists(paths.reference_volume);
  d.current_volume = ifExists(paths.current_volume);
  std::vector<DetectedChange> changes = d.changes.set.changes;
  std::sort(changes.begin(), changes.end(),
            [](const DetectedChange& a, const DetectedChange& b) { return a.id < b.id; });
  for (const DetectedChange& c : changes) {
    ReportFinding f;
    f.change = c;
    std::tie(f.length_m, f.width_m) = wallSize(c.box);
    f.slice_reference = ifExists(paths.images / imageName(c.id, "reference"));
    f.slice_current = ifExists(paths.images / imageName(c.id, "current"));
    f.cross_section = ifExists(paths.images / imageName(c.id, "section"));
    d.findings.push_back(std::move(f));
  }
}

// Each record goes to the change with its id when kind and box centre agree (the identity rule
// of review.json); anything else is kept as unmatched.
void applyDecisions(const ReviewDocument& review, ReportData& d) {
  for (const ReviewRecord& r : review.decisions) {
    const auto it = std::find_if(d.findings.begin(), d.findings.end(), [&](const ReportFinding& f) {
      return f.change.id == r.change_id && f.change.kind == r.kind &&
             (f.change.box.center - r.center).stableNorm() <= kSameChangeTolerance_m;
    });
    if (it == d.findings.end()) {
      d.unmatched_decisions.push_back(r);
      continue;
    }
    it->review = r.review;
  }
  if (!d.unmatched_decisions.empty())
    d.warnings.push_back(std::to_string(d.unmatched_decisions.size()) +
                         " decision(s) of the project match no change of changes.json; they "
                         "are listed at the end and not counted");
  if (!review.parameters.empty() &&
      parametersFingerprint(review.parameters) != parametersFingerprint(d.changes.parameters))
    d.warnings.push_back(
        "the decisions were made on a detection with other parameters than changes.json");
}

void count(ReportData& d) {
  ReportCounts& c = d.counts;
  for (const ReportFinding& f : d.findings) {
    (f.change.kind == ChangeKind::Gain ? c.gain : c.loss)++;
    switch (f.review.status) {
      case ReviewStatus::Pending:
        ++c.pending;
        break;
      case ReviewStatus::Confirmed:
        ++c.confirmed;
        break;
      case ReviewStatus::Rejected:
        ++c.rejected;
        break;
    }
    ++c.severity[static_cast<std::size_t>(f.review.severity)];
  }
}

std::string joinSite(const ProjectSite& s) {
  std::string out = s.mine;
  for (const std::string* part : {&s.shaft, &s.compartment}) {
    if (part->empty()) continue;
    if (!out.empty()) out += ", ";
    out += *part;
  }
  return out;
}

void finish(ReportData& d, const std::vector<ReviewRecord>& decisions) {
  count(d);
  d.title_site = joinSite(d.site);
  d.software_version = SHAFTWATCH_VERSION;
  d.fingerprint_text = reportFingerprintText(d.reference.manifest_sha256, d.current.manifest_sha256,
                                             d.changes_sha256, d.parameters, decisions);
  d.fingerprint = sha256Hex(d.fingerprint_text);
}

// A path as written into changes.json or alignment.json (relative to where `inspect` ran), tried
// as given, then beside the inspection folder and inside it.
fs::path findCampaign(const std::string& written, const fs::path& inspect_dir) {
  if (written.empty()) return {};
  const fs::path p(written);
  std::vector<fs::path> candidates = {p};
  if (p.is_relative()) {
    candidates.push_back(inspect_dir / p);
    candidates.push_back(inspect_dir.parent_path() / p);
    candidates.push_back(inspect_dir.parent_path() / p.filename());
  }
  for (const fs::path& c : candidates)
    if (isFile(c / "campaign.json")) return fs::absolute(c).lexically_normal();
  return {};
}

}  // namespace

std::string reportFingerprintText(const std::string& reference_manifest_sha256,
                                  const std::string& current_manifest_sha256,
                                  const std::string& changes_sha256, const json& parameters,
                                  const std::vector<ReviewRecord>& decisions) {
  ReviewDocument doc;
  doc.decisions = decisions;
  const json records = reviewToJson(doc)["decisions"];
  return "shaftwatch-report-fingerprint 1\n"
         "reference_manifest_sha256 " +
         reference_manifest_sha256 + "\ncurrent_manifest_sha256 " + current_manifest_sha256 +
         "\nchanges_sha256 " + changes_sha256 + "\nparameters " +
         parametersFingerprint(parameters) + "\ndecisions " + parametersFingerprint(records) + "\n";
}

ReportData makeReportData(const Project& project, const fs::path& project_file) {
  ReportData d;
  d.source = project_file;
  d.from_project = true;
  d.has_decisions = true;
  d.site = project.site;
  d.inspector = project.inspector;
  d.parameters = project.parameters.is_object() ? project.parameters : json::object();
  const std::string name = project_file.empty() ? "project" : displayName(project_file);
  if (project.inspection_dir.empty())
    throw InputError(name, InputLocation::atKey("inspection"),
                     "the project has no inspection results yet: run the inspection first");
  for (const auto& [in, out] :
       {std::pair{&project.reference, &d.reference}, std::pair{&project.current, &d.current}}) {
    out->path = in->path;
    out->manifest_sha256 = in->manifest_sha256;
    readCampaignManifest(in->path, *out);
    const fs::path manifest = in->path / "campaign.json";
    out->manifest_changed = !isFile(manifest) || sha256HexOfFile(manifest) != in->manifest_sha256;
  }
  readInspection(project.inspection_dir, d);
  if (d.reference.manifest_changed)
    d.warnings.push_back(
        "the reference campaign's campaign.json differs from the one recorded "
        "in the project (or is missing)");
  if (d.current.manifest_changed)
    d.warnings.push_back(
        "the current campaign's campaign.json differs from the one recorded "
        "in the project (or is missing)");
  applyDecisions(project.review, d);
  finish(d, project.review.decisions);
  return d;
}

ReportData makeReportDataFromInspection(const fs::path& inspect_dir) {
  ReportData d;
  d.source = inspect_dir;
  const fs::path dir = fs::absolute(inspect_dir).lexically_normal();
  readInspection(dir, d);
  d.parameters = d.changes.parameters;
  d.reference.path = findCampaign(d.changes.reference, dir);
  d.current.path = findCampaign(d.changes.current, dir);
  for (ReportCampaign* c : {&d.reference, &d.current}) {
    if (c->path.empty()) continue;
    readCampaignManifest(c->path, *c);
    c->manifest_sha256 = sha256HexOfFile(c->path / "campaign.json");
  }
  // The aligned campaign keeps the current's name and date when its original is elsewhere.
  if (d.current.path.empty()) readCampaignManifest(InspectionPaths(dir).aligned_dir, d.current);
  // The site is in the campaigns' manifests.
  for (const ReportCampaign* c : {&d.reference, &d.current}) {
    if (c->path.empty() || !d.site.mine.empty()) continue;
    try {
      const Campaign campaign = loadCampaign(c->path);
      d.site.mine = campaign.mine;
      d.site.shaft = campaign.shaft;
    } catch (const InputError&) {
    }
  }
  if (d.reference.path.empty())
    d.warnings.push_back("the reference campaign \"" + d.changes.reference +
                         "\" was not found; its manifest is not in the fingerprint");
  if (d.current.path.empty())
    d.warnings.push_back("the current campaign \"" + d.changes.current +
                         "\" was not found; its manifest is not in the fingerprint");
  finish(d, {});
  return d;
}

}  // namespace sw
