#include "core/align/CampaignAlignment.h"

#include <algorithm>
#include <chrono>
#include <numbers>
#include <stdexcept>

#include "core/util/OrderedPipeline.h"
#include "core/util/Statistics.h"

namespace sw {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

AlignmentSummary summarise(const std::vector<FrameCorrection>& frames, double seconds) {
  AlignmentSummary s;
  s.frames = frames.size();
  s.seconds = seconds;
  std::vector<double> rms, inliers;
  for (const FrameCorrection& f : frames) {
    s.converged += f.alignment.converged ? 1 : 0;
    s.degenerate += f.alignment.degenerate() ? 1 : 0;
    s.without_overlap += f.alignment.iterations == 0 ? 1 : 0;
    if (f.correction_m > s.max_correction_m) {
      s.max_correction_m = f.correction_m;
      s.max_correction_frame = f.index;
    }
    s.max_correction_deg = std::max(s.max_correction_deg, f.correction_deg);
    rms.push_back(f.alignment.rms_m);
    inliers.push_back(f.alignment.inlier_ratio);
  }
  if (!frames.empty()) {
    s.final_correction_m = frames.back().correction_m;
    s.final_correction_deg = frames.back().correction_deg;
  }
  s.median_rms_m = median(std::move(rms));
  s.median_inlier_ratio = median(std::move(inliers));
  return s;
}

}  // namespace

void MotionPrior::validate() const {
  if (!(translation_m > 0) || !(rotation_deg > 0) || !(initial_translation_m > 0) ||
      !(initial_rotation_deg > 0) || !(translation_per_m >= 0) || !(rotation_deg_per_m >= 0))
    throw std::invalid_argument(
        "motion prior: standard deviations must be > 0 and rates per metre >= 0");
}

AlignResult alignCampaign(const TsdVolume& model, const Campaign& current,
                          const AlignConfig& config, Progress& progress) {
  config.frame.validate();
  config.prior.validate();
  const auto start = std::chrono::steady_clock::now();
  AlignResult result;
  result.aligned = current;
  if (config.fuse_scene)
    result.scene.emplace(config.fuse.volume, config.fuse.origin.value_or(model.origin()));

  const std::size_t n = current.frames.size();
  Pose T_fix = Pose::Identity();
  progress.update("aligning", 0.0);
  // Every frame is cast into the one model: what raycasting needs of it is worked out once.
  const RaycastIndex model_index(model);
  forEachInOrder(
      n, progress, [&](std::size_t i) { return makeSensorModel(current, i, config.fuse); },
      [&](std::size_t i, std::unique_ptr<SensorModel> sensor) {
        FrameCorrection f;
        f.index = i;
        f.T_world_sensor_estimated = current.frames[i].T_world_sensor;
        const MotionPrior& mp = config.prior;
        PosePrior prior;
        prior.T_world_sensor = T_fix * f.T_world_sensor_estimated;
        if (i == 0) {
          prior.information =
              isotropicInformation(mp.initial_rotation_deg * kDeg, mp.initial_translation_m);
        } else {
          f.travel_m = (f.T_world_sensor_estimated.translation() -
                        current.frames[i - 1].T_world_sensor.translation())
                           .norm();
          prior.information =
              isotropicInformation((mp.rotation_deg + mp.rotation_deg_per_m * f.travel_m) * kDeg,
                                   mp.translation_m + mp.translation_per_m * f.travel_m);
        }
        f.alignment = alignFrame(model_index, sensor->measurements(), prior, config.frame);
        f.T_world_sensor_corrected = f.alignment.T_world_sensor;
        f.T_fix = f.T_world_sensor_corrected * f.T_world_sensor_estimated.inverse();
        f.correction_m =
            (f.T_world_sensor_corrected.translation() - f.T_world_sensor_estimated.translation())
                .norm();
        f.correction_deg = rotationAngle(f.T_fix) / kDeg;
        f.step_m =
            (f.T_world_sensor_corrected.translation() - prior.T_world_sensor.translation()).norm();
        f.step_deg =
            rotationAngle(prior.T_world_sensor.inverse() * f.T_world_sensor_corrected) / kDeg;
        T_fix = f.T_fix;
        result.aligned.frames[i].T_world_sensor = f.T_world_sensor_corrected;
        // The navigation's pose is kept; a campaign aligned before keeps its original one.
        nlohmann::json& extra = result.aligned.frames[i].extra;
        if (!extra.contains("T_world_sensor_estimated"))
          extra["T_world_sensor_estimated"] = toRowMajor(f.T_world_sensor_estimated);
        if (result.scene) sensor->integrate(*result.scene, f.T_world_sensor_corrected);
        result.frames.push_back(std::move(f));
        progress.update("aligning",
                        static_cast<double>(result.frames.size()) / static_cast<double>(n));
      });
  progress.checkCancel();
  if (result.scene) result.scene->removeUnobservedBlocks();
  result.summary =
      summarise(result.frames,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return result;
}

}  // namespace sw
