#pragma once
// Simulated shaft frames in memory, with the true scene to measure against: the synthetic world
// with known answers that the fusion, raycasting and alignment tests share.

#include <vector>

#include "core/geometry/PointCloud.h"
#include "core/geometry/Pose.h"
#include "core/io/Tiff3D.h"
#include "core/sim/Drift.h"
#include "core/sim/ShaftModel.h"
#include "core/sim/SimConfig.h"

namespace sw::test {

// A short stretch of the demo shaft: `length_m` of frames from 1 m depth, every 0.5 m, with the
// given range noise and no dropouts or outliers (so that every measurement lies on the true
// surface up to the noise). `sensor` is "points", "tiff3d" or "profiler".
sim::SimConfig shortShaftConfig(double length_m, double range_noise_m,
                                sim::SensorKind sensor = sim::SensorKind::Points);

struct SimulatedFrames {
  sim::SimConfig config;
  sim::ShaftModel model;
  std::vector<Pose> T_world_sensor_true;
  std::vector<PointCloud> clouds;  // points / profiler: sensor frame
  std::vector<Tiff3DFrame> rigs;   // tiff3d
};

// Scans the reference (or current) scene from the true poses.
SimulatedFrames simulateFrames(const sim::SimConfig& config, bool current_scene = false);

// Distance from p (world) to the true surface of `scene`, measured along the estimated normal n
// (unit, pointing into free space): a ray from p + 0.1 n back along -n. Negative when the
// estimate lies behind the true surface (in the rock), positive in front of it. NaN when the probe
// starts outside free space or misses (edges of installations).
double signedErrorToTruth(const sim::Scene& scene, const Eigen::Vector3d& p,
                          const Eigen::Vector3d& n);

struct ErrorStats {
  std::size_t count = 0;
  double mean_abs = 0, median_abs = 0, p95_abs = 0, max_abs = 0, mean_signed = 0;
};
ErrorStats errorStats(std::vector<double> errors);  // NaNs are skipped

}  // namespace sw::test
