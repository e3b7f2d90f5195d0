// Whole campaigns aligned against the reference (issue 4, "Done when"): simulated shafts with
// known true poses in the reference's world.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "core/align/CampaignAlignment.h"
#include "core/campaign/Campaign.h"
#include "core/sim/Presets.h"
#include "core/sim/Simulator.h"
#include "core/sim/Truth.h"
#include "core/tsd/Fusion.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct PoseErrors {
  double rms_m = 0, rms_deg = 0, max_m = 0, max_deg = 0;
  std::size_t worst_frame = 0;
};

PoseErrors poseErrors(const std::vector<Pose>& estimate, const std::vector<Pose>& target) {
  PoseErrors e;
  double sq_t = 0, sq_r = 0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const double t = (estimate[i].translation() - target[i].translation()).norm();
    const double r = rotationAngle(estimate[i].inverse() * target[i]) / kDeg;
    sq_t += t * t;
    sq_r += r * r;
    if (t > e.max_m) {
      e.max_m = t;
      e.worst_frame = i;
    }
    e.max_deg = std::max(e.max_deg, r);
  }
  e.rms_m = std::sqrt(sq_t / static_cast<double>(estimate.size()));
  e.rms_deg = std::sqrt(sq_r / static_cast<double>(estimate.size()));
  return e;
}

struct Aligned {
  AlignResult result;
  PoseErrors before, after;
};

Aligned simulateAndAlign(const sim::SimConfig& config) {
  test::TempDir dir;
  sim::simulate(config, dir.path());
  const Campaign reference = loadCampaign(dir / "reference");
  const Campaign current = loadCampaign(dir / "current");
  const sim::Truth truth = sim::loadTruth(dir / "truth.json");
  FuseConfig fuse;
  const FuseResult model = fuseCampaign(reference, fuse);
  AlignConfig config_align;
  config_align.fuse.origin = model.volume.origin();
  const auto t0 = std::chrono::steady_clock::now();
  Aligned out{alignCampaign(model.volume, current, config_align), {}, {}};
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<Pose> estimated, corrected;
  for (const FrameCorrection& f : out.result.frames) {
    estimated.push_back(f.T_world_sensor_estimated);
    corrected.push_back(f.T_world_sensor_corrected);
  }
  for (std::size_t i = 0; i < corrected.size(); i += 4) {
    const Pose& t = truth.current_T_world_sensor_in_ref[i];
    const Eigen::AngleAxisd d((corrected[i] * t.inverse()).linear());
    const Eigen::Vector3d w = d.angle() * d.axis() / kDeg;
    const Eigen::Vector3d dt = corrected[i].translation() - t.translation();
    std::printf(
        "  %zu: dt %.1f %.1f %.1f mm  rot %.3f %.3f %.3f deg  rms %.1f mm it %d weak %d search "
        "%.2f\n",
        i, dt.x() * 1e3, dt.y() * 1e3, dt.z() * 1e3, w.x(), w.y(), w.z(),
        out.result.frames[i].alignment.rms_m * 1e3, out.result.frames[i].alignment.iterations,
        out.result.frames[i].alignment.constraint.weak_directions,
        out.result.frames[i].alignment.search_shift_m);
  }
  out.before = poseErrors(estimated, truth.current_T_world_sensor_in_ref);
  out.after = poseErrors(corrected, truth.current_T_world_sensor_in_ref);
  const AlignmentSummary& s = out.result.summary;
  std::printf(
      "%s: %zu frames, before rms %.3f m max %.3f m; after rms %.1f mm %.3f deg, max %.1f mm "
      "(frame %zu) %.3f deg; converged %zu degenerate %zu; max correction %.2f m %.2f deg; %.1f "
      "s\n",
      config.preset.c_str(), s.frames, out.before.rms_m, out.before.max_m, out.after.rms_m * 1e3,
      out.after.rms_deg, out.after.max_m * 1e3, out.after.worst_frame, out.after.max_deg,
      s.converged, s.degenerate, s.max_correction_m, s.max_correction_deg, seconds);
  return out;
}

TEST(CampaignAlignment, DemoPosesMatchTheirTargets) {
  const Aligned a = simulateAndAlign(sim::presetConfig("demo", 1));
  EXPECT_LT(a.after.rms_m, 0.02);
  EXPECT_LT(a.after.rms_deg, 0.1);
  EXPECT_LT(a.after.max_m, 0.05);
}

}  // namespace
}  // namespace sw
