// The inspection pipeline: see Inspection.h.
#include "core/pipeline/Inspection.h"

#include <chrono>
#include <cinttypes>
#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <stdexcept>
#include <system_error>

#include "core/align/AlignmentFile.h"
#include "core/campaign/Campaign.h"
#include "core/change/ChangesFile.h"
#include "core/change/CrossSection.h"
#include "core/change/DevelopedView.h"
#include "core/change/PointCheck.h"
#include "core/change/ShaftAxis.h"
#include "core/tsd/Fusion.h"
#include "core/tsd/Slice.h"
#include "core/tsd/VolumeFile.h"
#include "core/util/Checksum.h"
#include "core/util/Error.h"
#include "core/util/FileIO.h"
#include "core/util/Log.h"
#include "core/util/Memory.h"

namespace sw {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

__attribute__((format(printf, 1, 2))) std::string formatText(const char* format, ...) {
  char line[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(line, sizeof line, format, args);
  va_end(args);
  return line;
}

// The steps in order, each with the revision of its method: the date of the last change to the
// code that gives the same inputs and parameters other outputs. A revision is part of its step's
// fingerprint and recorded beside it in inspect.json, so that resuming a folder made by an older
// build redoes that step, and the ones after it, and says why. Bump it with any such change
// (the fusion's for both volume steps).
struct StepMethod {
  const char* step;
  const char* method;
};
constexpr StepMethod kSteps[] = {{"reference", "fusion 2026-12-24"},
                                 {"align", "alignment 2026-12-24"},
                                 {"current", "fusion 2026-12-24"},
                                 {"changes", "detection 2026-12-24"}};

std::string methodOf(const std::string& step) {
  for (const StepMethod& s : kSteps)
    if (step == s.step) return s.method;
  throw std::logic_error("inspect: no step " + step);
}

std::string readTextFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(displayName(path), "cannot be read");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string hex(std::uint32_t a, std::uint32_t b) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%08" PRIx32 "%08" PRIx32, a, b);
  return buf;
}

// ", as profiles: cylindrical projection" where a points campaign was fused so, else "".
const char* projectionNote(const Campaign& campaign, PointsProjection projection) {
  return campaign.sensor != SensorType::Tiff3D && projection == PointsProjection::Cylindrical
             ? ", as profiles: cylindrical projection"
             : "";
}

// A fingerprint of text: two CRC-32C of it (forwards, and seeded differently), which is plenty
// to notice that an input or a parameter changed (this is no protection against tampering).
std::string fingerprint(const std::string& text) {
  const auto bytes = std::as_bytes(std::span(text.data(), text.size()));
  return hex(crc32c(bytes), crc32c(bytes, 0x9E3779B9u));
}

// A step's fingerprint: of its name, its method's revision and `inputs`, the text of its inputs
// and parameters (with the fingerprint of the step before it).
std::string stepFingerprint(const std::string& step, const std::string& inputs) {
  return fingerprint(step + " " + methodOf(step) + "\n" + inputs);
}

// What identifies a campaign's content without reading gigabytes of frames: its campaign.json
// and the size and modification time of every frame file.
std::string campaignIdentity(const fs::path& path, const Campaign& campaign) {
  std::string id = displayName(path) + "\n";
  const fs::path manifest = fs::is_directory(path) ? path / "campaign.json" : path;
  std::error_code ec;
  id += std::to_string(fs::file_size(manifest, ec)) + " ";
  id += std::to_string(fs::last_write_time(manifest, ec).time_since_epoch().count()) + "\n";
  for (std::size_t i = 0; i < campaign.frames.size(); ++i) {
    const fs::path frame = campaign.framePath(i);
    id += campaign.frames[i].file + " " + std::to_string(fs::file_size(frame, ec)) + " " +
          std::to_string(fs::last_write_time(frame, ec).time_since_epoch().count()) + "\n";
  }
  return id;
}

// The detection parameters exactly as changes.json writes them.
std::string changeParameterText(const ChangeConfig& change) {
  ChangeSet empty;
  empty.limit.registration_source = "given";
  return changesToJson(empty, change, ChangesSources{})["parameters"].dump();
}

// A string member of a record, "" when it is missing or not a string: a damaged inspect.json
// has its steps redone rather than failing the run.
std::string textOf(const json& object, const char* key) {
  const auto it = object.find(key);
  return it != object.end() && it->is_string() ? it->get<std::string>() : std::string();
}

class InspectDirectory {
 public:
  explicit InspectDirectory(fs::path dir) : dir_(std::move(dir)) {
    std::error_code ec;
    if (fs::exists(InspectionPaths(dir_).record)) {
      try {
        record_ = json::parse(readTextFile(InspectionPaths(dir_).record));
      } catch (const std::exception&) {
        record_ = json::object();  // damaged: every step is redone
      }
      if (!record_.is_object() || textOf(record_, "format") != "shaftwatch-inspect")
        record_ = json::object();
    } else if (fs::exists(dir_) && !fs::is_empty(dir_, ec)) {
      throw UsageError("--out " + dir_.string() +
                       " exists and is not an inspect output (no inspect.json); choose a new "
                       "directory");
    }
    fs::create_directories(dir_);
    if (!record_["steps"].is_object()) record_["steps"] = json::object();
    record_["format"] = "shaftwatch-inspect";
    record_["version"] = 1;
  }

  const fs::path& dir() const { return dir_; }

  // nullopt when `step` is recorded with this fingerprint and method and its outputs exist: it
  // is kept. Else why it must be done (again): "" for a step not recorded (a first run, or an
  // earlier step was redone).
  std::optional<std::string> whyRedo(const char* step, const std::string& fp) const {
    const json& steps = record_["steps"];
    if (!steps.contains(step) || !steps[step].is_object()) return "";
    const std::string method = textOf(steps[step], "method");
    if (method != methodOf(step))
      return "made by an earlier method (" + (method.empty() ? "not recorded" : method) + "; now " +
             methodOf(step) + ")";
    if (textOf(steps[step], "fingerprint") != fp) return "its inputs or parameters changed";
    if (!outputsExist(step)) return "its outputs are missing";
    return std::nullopt;
  }
  // Forgets `step` and every later one and removes their outputs.
  void invalidateFrom(const char* step) {
    bool later = false;
    for (const StepMethod& s : kSteps) {
      later = later || std::string(s.step) == step;
      if (!later) continue;
      record_["steps"].erase(s.step);
      for (const fs::path& p : outputsOf(s.step)) {
        std::error_code ec;
        fs::remove_all(p, ec);
      }
    }
    save();
  }
  void finish(const char* step, const std::string& fp) {
    record_["steps"][step] = {{"fingerprint", fp}, {"method", methodOf(step)}};
    save();
  }

  std::vector<fs::path> outputsOf(const std::string& step) const {
    const InspectionPaths p(dir_);
    if (step == "reference") return {p.reference_volume};
    if (step == "align") return {p.aligned_dir};
    if (step == "current") return {p.current_volume};
    return {p.changes, p.images, p.summary};
  }
  bool outputsExist(const std::string& step) const {
    for (const fs::path& p : outputsOf(step))
      if (!fs::exists(p)) return false;
    return true;
  }

 private:
  void save() const { writeTextAtomically(InspectionPaths(dir_).record, record_.dump(1) + "\n"); }

  fs::path dir_;
  json record_ = json::object();
};

// Runs `step` unless it is recorded with this fingerprint and method and its outputs exist.
template <class Run>
void runStep(InspectDirectory& dir, const char* step, const std::string& fp,
             std::vector<InspectionStep>& steps, Progress& progress, Run&& run) {
  progress.checkCancel();
  InspectionStep done{step, false, 0};
  if (const std::optional<std::string> why = dir.whyRedo(step, fp); !why) {
    logInfo(std::string(step) + ": up to date, kept");
    done.kept = true;
  } else {
    if (!why->empty()) logInfo(std::string(step) + ": redone, " + *why);
    const auto t0 = std::chrono::steady_clock::now();
    dir.invalidateFrom(step);
    run();
    dir.finish(step, fp);
    done.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  steps.push_back(std::move(done));
}

std::string summaryText(const ChangeSet& set, const AlignmentSummary* alignment,
                        const std::string& reference, const std::string& current) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "ShaftWatch %s inspection\nreference: %s\ncurrent:   %s\n\n",
                SHAFTWATCH_VERSION, reference.c_str(), current.c_str());
  out += line;
  if (alignment != nullptr) {
    std::snprintf(line, sizeof line,
                  "alignment: %zu frames, drift corrected up to %.3f m / %.2f deg; median "
                  "residual %.1f mm; %zu frames flagged degenerate\n",
                  alignment->frames, alignment->max_correction_m, alignment->max_correction_deg,
                  alignment->median_rms_m * 1e3, alignment->degenerate);
    out += line;
    if (alignment->pooled > 0) {
      std::snprintf(line, sizeof line,
                    "           %zu frames too thin along the shaft to align alone (profiles) were "
                    "aligned together with their neighbours\n",
                    alignment->pooled);
      out += line;
    }
  }
  const DetectionLimit& l = set.limit;
  std::snprintf(line, sizeof line,
                "detection limit: %.1f mm (%s; surface noise %.1f mm, registration %.1f mm %s)\n"
                "wall compared: %.0f m2; seen by the reference only: %.0f m2, by the current "
                "only: %.0f m2; by both too few times to compare: %.0f m2\n",
                l.threshold_m * 1e3, l.fixed ? "fixed threshold" : "LoD95", l.surface_noise_m * 1e3,
                l.registration_m * 1e3, l.registration_source.c_str(), set.coverage.compared_m2,
                set.coverage.reference_only_m2, set.coverage.current_only_m2,
                set.coverage.sparse_m2);
  out += line;
  if (const std::string w = describeMinWeight(l); !w.empty()) out += w + "\n";
  out += describeExcessLimit(l) + "\n";
  out += describePointCheck(set) + "\n\n";
  std::snprintf(line, sizeof line, "%zu change%s found\n", set.changes.size(),
                set.changes.size() == 1 ? "" : "s");
  out += line;
  if (!set.changes.empty())
    out += "  id  kind  depth (m)  bearing (deg)  area (m2)  max (mm)  mean (mm)  score\n";
  for (const DetectedChange& c : set.changes) {
    std::snprintf(line, sizeof line, "  %2d  %-4s  %9.2f  %13.1f  %9.3f  %8.1f  %9.1f  %5.2f\n",
                  c.id, toString(c.kind), c.depth_m, c.bearing_deg, c.area_m2,
                  c.max_displacement_m * 1e3, c.mean_displacement_m * 1e3, c.score);
    out += line;
  }
  if (!set.dismissed.empty()) {
    out +=
        "\nchanges of the volumes that the campaigns' points do not show (dismissed):\n"
        "  kind  depth (m)  bearing (deg)  area (m2)  max (mm)  stands out of the points (mm)\n";
    for (const DetectedChange& c : set.dismissed) {
      std::snprintf(line, sizeof line, "  %-4s  %9.2f  %13.1f  %9.3f  %8.1f  %29.1f\n",
                    toString(c.kind), c.depth_m, c.bearing_deg, c.area_m2,
                    c.max_displacement_m * 1e3, c.point_standout_m.value_or(0) * 1e3);
      out += line;
    }
  }
  if (!set.uncovered.empty()) {
    out += "\nareas seen by one campaign only (not compared):\n";
    for (const UncoveredArea& u : set.uncovered) {
      std::snprintf(line, sizeof line, "  %-9s  depth %.2f .. %.2f m, %.2f m2\n", u.seen_by.c_str(),
                    -u.z_max, -u.z_min, u.area_m2);
      out += line;
    }
  }
  return out;
}

}  // namespace

InspectionPaths::InspectionPaths(const fs::path& dir)
    : out_dir(dir),
      reference_volume(dir / "volumes" / "reference.swvol"),
      current_volume(dir / "volumes" / "current.swvol"),
      aligned_dir(dir / "aligned"),
      changes(dir / "changes.json"),
      images(dir / "images"),
      summary(dir / "summary.txt"),
      record(dir / "inspect.json") {}

bool isInspectionDirectory(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(InspectionPaths(dir).record, ec);
}

InspectionResult runInspection(const InspectionConfig& config, Progress& progress) {
  const fs::path& out = config.out_dir;
  const fs::path& reference_path = config.reference;
  const fs::path& current_path = config.current;
  const ChangeConfig& change = config.change;
  AlignConfig align = config.align;
  const VolumeConfig v = align.fuse.volume;

  // Both campaigns are read first: a bad one is reported before minutes of fusion.
  const Campaign reference = loadCampaign(reference_path);
  const Campaign current = loadCampaign(current_path);
  for (const auto& [campaign, path] :
       {std::pair{&reference, &reference_path}, std::pair{&current, &current_path}})
    if (campaign->frames.empty())
      throw InputError(displayName(*path), InputLocation::atKey("frames"),
                       "the campaign has no frames");

  InspectionResult result{InspectionPaths(out), {}, {}};
  const InspectionPaths& paths = result.paths;
  InspectDirectory dir(out);
  const fs::path& reference_volume = paths.reference_volume;
  const fs::path& current_volume = paths.current_volume;
  const fs::path& aligned_dir = paths.aligned_dir;

  // An automatic projection is decided for each campaign here (reading one frame of each), so
  // that the fingerprints name the projection each is fused with.
  const FuseConfig reference_fuse = resolveProjection(align.fuse, reference);
  align.fuse = resolveProjection(align.fuse, current);
  char params[256];
  std::snprintf(params, sizeof params, "voxel %.17g truncation %.17g free %.17g projection %s",
                v.voxel_size_m, v.truncation_m, v.free_space_m,
                toString(reference_fuse.projection));
  const std::string fp_reference =
      stepFingerprint("reference", params + ("\n" + campaignIdentity(reference_path, reference)));
  const std::string fp_align =
      stepFingerprint("align", fp_reference + "\n" + campaignIdentity(current_path, current) +
                                   (align.frame.hold_tilt ? "hold tilt\n" : "free tilt\n") +
                                   "projection " + toString(align.fuse.projection) + "\n" +
                                   formatText("pool %.17g\n", align.pool_m));
  const std::string fp_current = stepFingerprint("current", fp_align);
  const std::string fp_changes =
      stepFingerprint("changes", fp_current + "\n" + changeParameterText(change));

  runStep(dir, "reference", fp_reference, result.steps, progress, [&] {
    fs::create_directories(out / "volumes");
    const FuseResult fused = fuseCampaign(reference, reference_fuse, progress);
    VolumeInfo info;
    info.source = displayName(reference_path);
    saveVolume(reference_volume, fused.volume, info, progress);
    logInfo(formatText("fused the reference (%zu frames%s) in %.1f s", fused.frames,
                       projectionNote(reference, fused.projection), fused.seconds));
  });

  std::optional<AlignmentSummary> alignment;
  std::optional<TsdVolume> model;
  runStep(dir, "align", fp_align, result.steps, progress, [&] {
    model = loadVolume(reference_volume, progress).volume;
    align.fuse.volume = model->config();
    align.fuse.origin = model->origin();
    AlignResult r = alignCampaign(*model, current, align, progress);
    if (r.summary.without_overlap == r.summary.frames)
      throw std::runtime_error("no frame of " + displayName(current_path) + " overlaps " +
                               displayName(reference_path) +
                               ": are they the same shaft, in the same world coordinates?");
    StagedDirectory staged(aligned_dir, "alignment.json", "an alignment output");
    r.aligned = campaignReferencedFrom(r.aligned, aligned_dir);
    saveCampaign(r.aligned, staged.path());
    AlignmentSources sources{displayName(reference_path), displayName(current_path),
                             std::string("shaftwatch ") + SHAFTWATCH_VERSION + " inspect"};
    writeTextAtomically(staged.path() / "alignment.json",
                        alignmentToJson(r, align, sources).dump(1) + "\n");
    staged.commit();
    alignment = r.summary;
    logInfo(formatText("aligned %zu frames in %.1f s (largest correction %.3f m)", r.summary.frames,
                       r.summary.seconds, r.summary.max_correction_m));
  });

  runStep(dir, "current", fp_current, result.steps, progress, [&] {
    if (!model) model = loadVolume(reference_volume, progress).volume;
    const Campaign aligned = loadCampaign(aligned_dir);
    FuseConfig fuse = align.fuse;
    fuse.volume = model->config();
    fuse.origin = model->origin();
    const FuseResult fused = fuseCampaign(aligned, fuse, progress);
    VolumeInfo info;
    info.source = "aligned " + displayName(current_path);
    saveVolume(current_volume, fused.volume, info, progress);
    logInfo(formatText("fused the aligned current (%zu frames%s) in %.1f s", fused.frames,
                       projectionNote(aligned, fused.projection), fused.seconds));
  });

  runStep(dir, "changes", fp_changes, result.steps, progress, [&] {
    if (!model) model = loadVolume(reference_volume, progress).volume;
    const TsdVolume aligned = loadVolume(current_volume, progress).volume;
    const ShaftAxis axis = estimateShaftAxis(*model, {}, progress);
    ChangeSet set = detectChanges(*model, aligned, &axis, change, progress);
    // The comparison's scratch is freed by now, but the heap would keep part of it resident
    // beside the developed view's (0.27 GB of deep1000's peak).
    returnFreedMemory();
    if (change.point_check)
      checkChangesAgainstPoints(set, reference, loadCampaign(aligned_dir),
                                model->config().voxel_size_m, progress);

    // Images first, then changes.json and the summary: the files a reader looks for last.
    const fs::path& images = paths.images;
    fs::remove_all(images);
    fs::create_directories(images);
    // The developed view of the whole wall, and per change the reference and current slices
    // and the cross-section with both outlines.
    const DisplacementGrid grid =
        sampleDisplacement(*model, aligned, axis, developedViewConfigFor(set.limit), progress);
    writeDevelopedViewPng(paths.developedView(), grid, set, axis);
    for (const DetectedChange& c : set.changes) {
      progress.checkCancel();
      const double z = c.box.center.z();
      char name[64];
      for (const auto& [volume, which] :
           {std::pair<const TsdVolume*, const char*>{&*model, "reference"},
            std::pair<const TsdVolume*, const char*>{&aligned, "current"}}) {
        const SliceImage slice = extractSlice(*volume, z);
        if (slice.empty()) continue;
        std::snprintf(name, sizeof name, "change-%03d-%s.png", c.id, which);
        writeSlicePng(images / name, slice);
      }
      std::snprintf(name, sizeof name, "change-%03d-section.png", c.id);
      try {
        writeCrossSectionPng(images / name, *model, aligned, axis, c);
      } catch (const std::invalid_argument& e) {
        // A change at the very end of a volume may have no outline of one campaign there.
        logWarning("no cross-section for change " + std::to_string(c.id) + ": " + e.what());
      }
    }
    ChangesSources sources;
    sources.reference = displayName(reference_path);
    sources.current = displayName(current_path);
    sources.created_by = std::string("shaftwatch ") + SHAFTWATCH_VERSION + " inspect";
    sources.extra_parameters["voxel_size_m"] = model->config().voxel_size_m;
    sources.extra_parameters["truncation_m"] = model->config().truncation_m;
    sources.extra_parameters["free_space_m"] = model->config().free_space_m;
    saveChanges(paths.changes, changesToJson(set, change, sources));
    const AlignmentSummary* summary = alignment ? &*alignment : nullptr;
    writeTextAtomically(paths.summary, summaryText(set, summary, displayName(reference_path),
                                                   displayName(current_path)));
  });
  result.summary = readTextFile(paths.summary);
  return result;
}

}  // namespace sw
