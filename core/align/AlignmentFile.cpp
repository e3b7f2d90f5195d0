#include "core/align/AlignmentFile.h"

#include <cmath>

namespace sw {
namespace {

using nlohmann::json;

json pose(const Pose& T) {
  return toRowMajor(T);
}

// JSON has no infinity: an unconstrained quantity is written as null.
json finiteOrNull(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json parameters(const AlignConfig& c, PointsProjection projection) {
  json stages = json::array();
  for (const AlignStage& s : c.frame.stages)
    stages.push_back({{"kernel_width_m", s.kernel_width_m}, {"max_rays", s.max_rays}});
  const FrameAlignConfig& f = c.frame;
  const MotionPrior& p = c.prior;
  return {{"stages", stages},
          {"max_iterations", f.max_iterations},
          {"hold_tilt", f.hold_tilt},
          {"search_extent_m", f.search_extent_m},
          {"search_prior_sigmas", f.search_prior_sigmas},
          {"search_after_stage", f.search_after_stage},
          {"search_points", f.search_points},
          {"search_min_gain", f.search_min_gain},
          {"search_significance", f.search_significance},
          {"max_incidence_deg", f.max_incidence_deg},
          {"ray_window_m", f.ray_window_m},
          {"kernel_sigmas", f.kernel_sigmas},
          {"converged_step_m", f.converged_step_m},
          {"min_noise_m", f.min_noise_m},
          {"up_world", {f.up_world.x(), f.up_world.y(), f.up_world.z()}},
          {"min_matches", f.min_matches},
          {"pool_m", c.pool_m},
          {"prior",
           {{"translation_m", p.translation_m},
            {"translation_per_m", p.translation_per_m},
            {"rotation_deg", p.rotation_deg},
            {"rotation_deg_per_m", p.rotation_deg_per_m},
            {"initial_translation_m", p.initial_translation_m},
            {"initial_rotation_deg", p.initial_rotation_deg}}},
          {"projection", toString(projection)}};
}

json frameJson(const FrameCorrection& f, const Campaign& current) {
  const FrameAlignment& a = f.alignment;
  const Constraint& c = a.constraint;
  return {{"index", f.index},
          {"file", current.frames[f.index].file},
          {"T_world_sensor_estimated", pose(f.T_world_sensor_estimated)},
          {"T_world_sensor_corrected", pose(f.T_world_sensor_corrected)},
          {"T_fix", pose(f.T_fix)},
          {"correction_m", f.correction_m},
          {"correction_deg", f.correction_deg},
          {"step_m", f.step_m},
          {"step_deg", f.step_deg},
          {"travel_m", f.travel_m},
          {"extent_m", f.extent_m},
          {"pooled_frames", f.pooled_frames},
          {"rms_m", a.rms_m},
          {"inlier_ratio", a.inlier_ratio},
          {"rays", a.rays},
          {"matches", a.matches},
          {"inliers", a.inliers},
          {"iterations", a.iterations},
          {"converged", a.converged},
          {"degenerate", a.degenerate()},
          {"axis_shift_held", a.axis_shift_held},
          {"axis_turn_held", a.axis_turn_held},
          {"weak_directions", c.weak_directions},
          {"smallest_eigenvalue", c.eigenvalues.size() > 0 ? c.eigenvalues(0) : 0.0},
          {"condition", finiteOrNull(c.condition)},
          {"weakest_sigma_m", finiteOrNull(c.weakest_sigma_m)},
          {"noise_sigma_m", a.noise_sigma_m},
          {"kernel_width_m", a.kernel_width_m},
          {"search_moved_m", a.search_moved_m}};
}

}  // namespace

json alignmentToJson(const AlignResult& result, const AlignConfig& config,
                     const AlignmentSources& sources) {
  const AlignmentSummary& s = result.summary;
  json frames = json::array();
  for (const FrameCorrection& f : result.frames)
    frames.push_back(frameJson(f, result.aligned));
  return {{"format", "shaftwatch-alignment"},
          {"version", 1},
          {"created_by", sources.created_by},
          {"reference", sources.reference},
          {"current", sources.current},
          {"convention", "T_world_sensor_corrected = T_fix * T_world_sensor_estimated"},
          {"parameters", parameters(config, result.projection)},
          {"summary",
           {{"frames", s.frames},
            {"converged", s.converged},
            {"degenerate", s.degenerate},
            {"without_overlap", s.without_overlap},
            {"pooled", s.pooled},
            {"max_correction_m", s.max_correction_m},
            {"max_correction_deg", s.max_correction_deg},
            {"max_correction_frame", s.max_correction_frame},
            {"final_correction_m", s.final_correction_m},
            {"final_correction_deg", s.final_correction_deg},
            {"median_rms_m", s.median_rms_m},
            {"median_inlier_ratio", s.median_inlier_ratio},
            {"seconds", s.seconds}}},
          {"frames", frames}};
}

Campaign campaignReferencedFrom(const Campaign& campaign, const std::filesystem::path& directory) {
  namespace fs = std::filesystem;
  Campaign out = campaign;
  // weakly_canonical resolves links and "..", so the relative path is right wherever DIR is;
  // where it cannot (a permission problem), the plain absolute path serves.
  auto resolved = [](const fs::path& p) {
    std::error_code ec;
    fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
    return ec ? fs::absolute(p).lexically_normal() : r;
  };
  const fs::path target = resolved(directory);
  for (std::size_t i = 0; i < out.frames.size(); ++i) {
    const fs::path frame = resolved(campaign.framePath(i));
    const fs::path relative = frame.lexically_relative(target);
    out.frames[i].file = (relative.empty() ? frame : relative).generic_string();
  }
  out.directory = directory;
  return out;
}

}  // namespace sw
