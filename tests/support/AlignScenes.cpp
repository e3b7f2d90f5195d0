#include "support/AlignScenes.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/campaign/Campaign.h"
#include "core/sim/Simulator.h"
#include "core/sim/Truth.h"
#include "core/tsd/Fusion.h"
#include "support/TestSupport.h"

namespace sw::test {

PoseErrors poseErrors(const std::vector<Pose>& estimate, const std::vector<Pose>& target) {
  PoseErrors e;
  double sq_t = 0, sq_r = 0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const double t = (estimate[i].translation() - target[i].translation()).norm();
    const double r = rotationAngle(estimate[i].inverse() * target[i]) * 180 / std::numbers::pi;
    sq_t += t * t;
    sq_r += r * r;
    if (t > e.max_m) {
      e.max_m = t;
      e.worst_frame = i;
    }
    e.max_deg = std::max(e.max_deg, r);
  }
  const auto n = static_cast<double>(std::max<std::size_t>(estimate.size(), 1));
  e.rms_m = std::sqrt(sq_t / n);
  e.rms_deg = std::sqrt(sq_r / n);
  return e;
}

TsdVolume fuseSimulatedReference(const std::filesystem::path& simulation) {
  return fuseCampaign(loadCampaign(simulation / "reference"), FuseConfig{}).volume;
}

AlignedScene simulateAndAlign(const sim::SimConfig& config, const std::string& label,
                              AlignConfig align, const ModelBuilder& build_model) {
  TempDir dir;
  sim::simulate(config, dir.path());
  const Campaign current = loadCampaign(dir / "current");
  const sim::Truth truth = sim::loadTruth(dir / "truth.json");
  const TsdVolume model = build_model(dir.path());
  align.fuse.origin = model.origin();
  const auto start = std::chrono::steady_clock::now();
  AlignedScene out;
  out.result = alignCampaign(model, current, align);
  out.align_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.target = truth.current_T_world_sensor_in_ref;
  std::vector<Pose> estimated, corrected;
  for (const FrameCorrection& f : out.result.frames) {
    estimated.push_back(f.T_world_sensor_estimated);
    corrected.push_back(f.T_world_sensor_corrected);
  }
  out.before = poseErrors(estimated, out.target);
  out.after = poseErrors(corrected, out.target);
  const AlignmentSummary& s = out.result.summary;
  std::printf(
      "%s: %zu frames; drift before: rms %.3f m, max %.3f m; after: rms %.1f mm %.3f deg, "
      "max %.1f mm (frame %zu) %.3f deg; converged %zu, degenerate %zu; largest correction "
      "%.2f m %.2f deg; aligned in %.1f s\n",
      label.c_str(), s.frames, out.before.rms_m, out.before.max_m, out.after.rms_m * 1e3,
      out.after.rms_deg, out.after.max_m * 1e3, out.after.worst_frame, out.after.max_deg,
      s.converged, s.degenerate, s.max_correction_m, s.max_correction_deg, out.align_seconds);
  return out;
}

}  // namespace sw::test
