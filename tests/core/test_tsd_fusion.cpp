// Fusion and raycasting on simulated shafts with known answers (issue 3, "Done when").
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>

#include "core/tsd/Raycast.h"
#include "core/tsd/SensorModel.h"
#include "core/tsd/TsdVolume.h"
#include "support/ShaftScenes.h"

namespace sw {
namespace {

using test::ErrorStats;
using test::SimulatedFrames;

VolumeConfig defaultVolume(double voxel = 0.02) {
  VolumeConfig v;
  v.voxel_size_m = voxel;
  v.truncation_m = 3 * voxel;
  v.free_space_m = 3 * voxel;
  return v;
}

TsdVolume fusePoints(const SimulatedFrames& f, const VolumeConfig& config) {
  TsdVolume volume(config, f.T_world_sensor_true.front().translation());
  for (std::size_t i = 0; i < f.clouds.size(); ++i)
    PointsModel(f.clouds[i]).integrate(volume, f.T_world_sensor_true[i]);
  return volume;
}

// Raycasts the volume from every frame's true pose through the frame's own measured points and
// measures the hits against the true surface: hits between depths 2.5 and 5.5 m (frames run
// from 1 to 7 m, so this stretch is seen from above and below) whose voxel has at least
// `min_weight` observations.
ErrorStats surfaceErrorFromFrames(const TsdVolume& volume, const SimulatedFrames& f,
                                  const sim::Scene& scene, int min_weight) {
  std::vector<double> errors;
  for (std::size_t i = 0; i < f.clouds.size(); ++i) {
    const RaycastResult r =
        raycast(volume, f.T_world_sensor_true[i], PointsModel(f.clouds[i]).rays());
    for (std::size_t k = 0; k < r.hit.size(); k += 7) {
      if (!r.hit[k]) continue;
      const Eigen::Vector3d& p = r.points_world[k];
      if (p.z() > -2.5 || p.z() < -5.5) continue;
      if (volume.voxel(volume.nearestVoxel(volume.toVolume(p))).weight < min_weight) continue;
      errors.push_back(test::signedErrorToTruth(scene, p, r.normals_world[k].cast<double>()));
    }
  }
  return test::errorStats(errors);
}

void print(const char* what, const ErrorStats& s) {
  std::printf("%s: n=%zu mean %.2f mm median %.2f p95 %.2f max %.2f signed %.2f\n", what, s.count,
              s.mean_abs * 1e3, s.median_abs * 1e3, s.p95_abs * 1e3, s.max_abs * 1e3,
              s.mean_signed * 1e3);
}

// Measured: mean 2.3 mm (demo wall with 2 cm roughness at 15 cm wavelength, buntons, rails and
// pipe; 0.45 mm on a smooth cylinder).
TEST(Fusion, NoiseFreeSurfaceWithinAQuarterVoxel) {
  const SimulatedFrames f = test::simulateFrames(test::shortShaftConfig(6, 0.0));
  const TsdVolume volume = fusePoints(f, defaultVolume());
  const ErrorStats s = surfaceErrorFromFrames(volume, f, f.model.reference, 1);
  print("noise-free 2 cm", s);
  ASSERT_GT(s.count, 10000u);
  EXPECT_LT(s.mean_abs, 0.25 * 0.02);
  EXPECT_LT(std::abs(s.mean_signed), 0.001);
}

TEST(Fusion, FiveMillimetreNoiseAveragesBelowThreeMillimetres) {
  const SimulatedFrames f = test::simulateFrames(test::shortShaftConfig(6, 0.005));
  const TsdVolume volume = fusePoints(f, defaultVolume());
  const ErrorStats s = surfaceErrorFromFrames(volume, f, f.model.reference, 10);
  print("5 mm noise 2 cm", s);
  ASSERT_GT(s.count, 10000u);
  EXPECT_LE(s.mean_abs, 0.003);
}

// The demo wall's roughness (2 cm at 15 cm wavelength) is finer than the simulated scanner's
// point spacing (about 7 cm on the wall), so no fusion can reproduce every point of it; with it,
// 94 % of the points lie within half a voxel (median 2.6 mm). These walls have 5 mm roughness,
// which the points resolve. Measured: without installations 99.4 % within half a voxel (median
// 0.7 mm, p95 3.2 mm); with buntons, rails and the pipe 95 %, the rest being rays that graze
// their edges.
void expectRaycastReproducesPoints(bool installations, double fraction_within_half_voxel) {
  sim::SimConfig config = test::shortShaftConfig(6, 0.0);
  config.roughness_amplitude_m = 0.005;
  config.buntons = config.guide_rails = config.pipe_column = installations;
  const SimulatedFrames f = test::simulateFrames(config);
  const TsdVolume volume = fusePoints(f, defaultVolume());
  const std::size_t k = f.clouds.size() / 2;
  const PointsModel frame(f.clouds[k]);
  const RaycastResult r = raycast(volume, f.T_world_sensor_true[k], frame.rays());
  std::vector<double> differences;
  std::size_t within = 0;
  for (std::size_t i = 0; i < r.hit.size(); ++i) {
    if (!r.hit[i]) continue;
    const double d = (r.points_sensor[i] - f.clouds[k].points[i]).norm();
    differences.push_back(d);
    within += d <= 0.5 * 0.02 ? 1 : 0;
  }
  const ErrorStats s = test::errorStats(differences);
  print(installations ? "raycast vs measured, installations" : "raycast vs measured, bare wall", s);
  EXPECT_GT(static_cast<double>(r.hits), 0.98 * static_cast<double>(r.hit.size()));
  EXPECT_GE(static_cast<double>(within),
            fraction_within_half_voxel * static_cast<double>(r.hit.size()));
  EXPECT_LT(s.median_abs, 0.1 * 0.02);
}

TEST(Fusion, RaycastFromATruePoseReproducesTheFramesPoints) {
  expectRaycastReproducesPoints(false, 0.99);
}

TEST(Fusion, RaycastReproducesPointsExceptAtInstallationEdges) {
  expectRaycastReproducesPoints(true, 0.9);
}

}  // namespace
}  // namespace sw
