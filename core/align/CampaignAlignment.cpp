#include "core/align/CampaignAlignment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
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
    s.pooled += f.pooled_frames > 1 ? 1 : 0;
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

// How far the measured points reach along the sensor's z axis, about which a profiler turns
// (centralSpan; 0 without points).
double extentAlongSensorZ(const Measurements& m) {
  return sampledCentralSpan(m.size(),
                            [&](std::size_t i) { return static_cast<double>(m.point(i).z()); })
      .value_or(0);
}

struct PooledFrame {
  const Measurements* measurements;
  Pose T_world_sensor;  // estimated
};

// The measurements of the frames in the sensor frame of the one at T_world_sensor, each placed
// by its estimated pose relative to it. Every frame contributes, but only every k-th of its
// measurements (frame j from the (j mod k)-th on, so that neighbouring rings fill in each other's
// azimuths): as many rays as kPooledFramesWorth frames have, however many are pooled.
constexpr std::size_t kPooledFramesWorth = 8;
Measurements poolMeasurements(const std::vector<PooledFrame>& frames, const Pose& T_world_sensor) {
  Measurements pooled;
  const std::size_t k =
      std::max<std::size_t>(1, (frames.size() + kPooledFramesWorth - 1) / kPooledFramesWorth);
  std::size_t total = 0;
  for (const PooledFrame& f : frames)
    total += f.measurements->size() / k + 1;
  pooled.rays.origins_sensor.reserve(total);
  pooled.rays.directions_sensor.reserve(total);
  pooled.range_m.reserve(total);
  const Pose T_sensor_world = T_world_sensor.inverse();
  for (std::size_t j = 0; j < frames.size(); ++j) {
    const PooledFrame& f = frames[j];
    const Pose T = T_sensor_world * f.T_world_sensor;
    const Eigen::Matrix3f R = T.linear().cast<float>();
    const Eigen::Vector3f t = T.translation().cast<float>();
    const Measurements& m = *f.measurements;
    for (std::size_t i = j % k; i < m.size(); i += k) {
      pooled.rays.origins_sensor.push_back(R * m.rays.origins_sensor[i] + t);
      pooled.rays.directions_sensor.push_back(R * m.rays.directions_sensor[i]);
      pooled.range_m.push_back(m.range_m[i]);
    }
    pooled.rays.max_range_m = std::max(pooled.rays.max_range_m, m.rays.max_range_m + t.norm());
  }
  return pooled;
}

}  // namespace

void MotionPrior::validate() const {
  if (!(translation_m > 0) || !(rotation_deg > 0) || !(initial_translation_m > 0) ||
      !(initial_rotation_deg > 0) || !(translation_per_m >= 0) || !(rotation_deg_per_m >= 0))
    throw std::invalid_argument(
        "motion prior: standard deviations must be > 0 and rates per metre >= 0");
}

void AlignConfig::validate() const {
  frame.validate();
  prior.validate();
  if (!(pool_m >= 0) || !std::isfinite(pool_m))
    throw std::invalid_argument("alignment: pool_m must be a finite length >= 0");
}

AlignResult alignCampaign(const TsdVolume& model, const Campaign& current,
                          const AlignConfig& requested, Progress& progress) {
  requested.validate();
  const auto start = std::chrono::steady_clock::now();
  AlignConfig config = requested;
  config.fuse = resolveProjection(requested.fuse, current);
  AlignResult result;
  result.aligned = current;
  result.projection = config.fuse.projection;
  if (config.fuse_scene)
    result.scene.emplace(config.fuse.volume, config.fuse.origin.value_or(model.origin()));

  const std::size_t n = current.frames.size();
  const double half_pool = 0.5 * config.pool_m;
  Pose T_fix = Pose::Identity();
  // Every frame is cast into the one model: what raycasting needs of it is worked out once.
  const RaycastIndex model_index(model);

  // The frames read and not yet dropped, in order: those still to align (a thin one waits for
  // the frames within half_pool ahead of it), and those aligned that a thin frame after them
  // may still pool with.
  struct Loaded {
    std::size_t index = 0;
    std::unique_ptr<SensorModel> sensor;  // released once aligned
    Measurements measurements;
    double along_m = 0;  // travel from the first frame, estimated poses
    double extent_m = 0;
    bool aligned = false;
  };
  std::deque<Loaded> loaded;
  double along_m = 0;

  auto alignOne = [&](Loaded& frame) {
    const std::size_t i = frame.index;
    FrameCorrection f;
    f.index = i;
    f.T_world_sensor_estimated = current.frames[i].T_world_sensor;
    f.extent_m = frame.extent_m;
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
    if (frame.extent_m < config.pool_m) {
      std::vector<PooledFrame> pool;
      for (const Loaded& other : loaded)
        if (std::abs(other.along_m - frame.along_m) <= half_pool)
          pool.push_back({&other.measurements, current.frames[other.index].T_world_sensor});
      f.pooled_frames = pool.size();
      const Measurements pooled = poolMeasurements(pool, f.T_world_sensor_estimated);
      f.alignment = alignFrame(model_index, pooled, prior, config.frame);
    } else {
      f.alignment = alignFrame(model_index, frame.measurements, prior, config.frame);
    }
    f.T_world_sensor_corrected = f.alignment.T_world_sensor;
    f.T_fix = f.T_world_sensor_corrected * f.T_world_sensor_estimated.inverse();
    f.correction_m =
        (f.T_world_sensor_corrected.translation() - f.T_world_sensor_estimated.translation())
            .norm();
    f.correction_deg = rotationAngle(f.T_fix) / kDeg;
    f.step_m =
        (f.T_world_sensor_corrected.translation() - prior.T_world_sensor.translation()).norm();
    f.step_deg = rotationAngle(prior.T_world_sensor.inverse() * f.T_world_sensor_corrected) / kDeg;
    T_fix = f.T_fix;
    result.aligned.frames[i].T_world_sensor = f.T_world_sensor_corrected;
    // The navigation's pose is kept; a campaign aligned before keeps its original one.
    nlohmann::json& extra = result.aligned.frames[i].extra;
    if (!extra.contains("T_world_sensor_estimated"))
      extra["T_world_sensor_estimated"] = toRowMajor(f.T_world_sensor_estimated);
    if (result.scene) frame.sensor->integrate(*result.scene, f.T_world_sensor_corrected);
    frame.sensor.reset();
    frame.aligned = true;
    result.frames.push_back(std::move(f));
    progress.update("aligning", static_cast<double>(result.frames.size()) / static_cast<double>(n));
  };

  // Aligns the frames, in order, that have what they pool with (all of them at the end), and
  // drops those no frame left to align can pool with.
  auto alignReady = [&](bool at_end) {
    for (Loaded& frame : loaded) {
      if (frame.aligned) continue;
      const bool ready = at_end || frame.extent_m >= config.pool_m ||
                         loaded.back().along_m - frame.along_m > half_pool;
      if (!ready) break;
      alignOne(frame);
    }
    // The next frame to align is at least as far along as the last one read.
    const auto next =
        std::find_if(loaded.begin(), loaded.end(), [](const Loaded& f) { return !f.aligned; });
    const double next_along = next != loaded.end() ? next->along_m : along_m;
    while (!loaded.empty() && loaded.front().aligned &&
           next_along - loaded.front().along_m > half_pool)
      loaded.pop_front();
  };

  progress.update("aligning", 0.0);
  forEachInOrder(
      n, progress,
      [&](std::size_t i) {
        Loaded frame;
        frame.index = i;
        frame.sensor = makeSensorModel(current, i, config.fuse);
        frame.measurements = frame.sensor->measurements();
        frame.extent_m = extentAlongSensorZ(frame.measurements);
        return frame;
      },
      [&](std::size_t i, Loaded frame) {
        if (i > 0)
          along_m += (current.frames[i].T_world_sensor.translation() -
                      current.frames[i - 1].T_world_sensor.translation())
                         .norm();
        frame.along_m = along_m;
        loaded.push_back(std::move(frame));
        alignReady(false);
      });
  progress.checkCancel();
  alignReady(true);
  if (result.scene) result.scene->removeUnobservedBlocks();
  result.summary =
      summarise(result.frames,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return result;
}

}  // namespace sw
