// Fusion and raycasting on simulated shafts with known answers (issue 3, "Done when").
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>

#include "core/tsd/Mesh.h"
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

// A spall: rock in the reference is free space in the current campaign. Fused separately (as
// change detection does) and one after the other into one volume, the current observations must
// carve the region towards +1.
TEST(Fusion, FreeSpaceIsCarvedWhereMaterialDisappeared) {
  sim::SimConfig config = test::shortShaftConfig(6, 0.0);
  sim::ChangeSpec spall;
  spall.type = sim::ChangeType::Spall;
  spall.depth_m = 4.0;
  spall.bearing_deg = 100;
  spall.width_m = 0.8;
  spall.height_m = 0.6;
  spall.displacement_m = 0.08;
  config.changes = {spall};
  VolumeConfig v = defaultVolume();
  v.free_space_m = 0.15;
  const SimulatedFrames ref = test::simulateFrames(config, false);
  const SimulatedFrames cur = test::simulateFrames(config, true);
  const TsdVolume ref_volume = fusePoints(ref, v);
  const TsdVolume cur_volume = fusePoints(cur, v);
  TsdVolume both = fusePoints(ref, v);
  for (std::size_t i = 0; i < cur.clouds.size(); ++i)
    PointsModel(cur.clouds[i]).integrate(both, cur.T_world_sensor_true[i]);

  ASSERT_EQ(ref.model.changes.size(), 1u);
  const sim::OrientedBox& box = ref.model.changes[0].box;
  std::size_t region = 0, cur_free = 0, cur_seen = 0, ref_solid = 0, ref_seen = 0, raised = 0,
              both_seen = 0;
  const double step = 0.01;
  for (double a = -0.5; a <= 0.5; a += step / box.extent[0])
    for (double b = -0.5; b <= 0.5; b += step / box.extent[1])
      for (double c = -0.5; c <= 0.5; c += step / box.extent[2]) {
        const Eigen::Vector3d p =
            box.center + box.axes.transpose() * Eigen::Vector3d(a * box.extent[0],
                                                                b * box.extent[1],
                                                                c * box.extent[2]);
        // Well inside the removed material: 1 cm from both walls.
        if (ref.model.reference.isFree(p) || !cur.model.current.isFree(p)) continue;
        const Eigen::Vector3d n = box.axes.row(0).transpose();
        if (ref.model.reference.isFree(p - 0.01 * n) || !cur.model.current.isFree(p + 0.01 * n))
          continue;
        ++region;
        const Voxel vc = cur_volume.voxel(cur_volume.nearestVoxel(cur_volume.toVolume(p)));
        const Voxel vr = ref_volume.voxel(ref_volume.nearestVoxel(ref_volume.toVolume(p)));
        const Voxel vb = both.voxel(both.nearestVoxel(both.toVolume(p)));
        if (vc.observed()) {
          ++cur_seen;
          cur_free += vc.tsd() > 0 ? 1 : 0;
        }
        if (vr.observed()) {
          ++ref_seen;
          ref_solid += vr.tsd() < 0 ? 1 : 0;
          if (vb.observed()) {
            ++both_seen;
            raised += vb.tsd() > vr.tsd() + 0.2f ? 1 : 0;
          }
        }
      }
  std::printf(
      "spall region %zu voxels: current observed %zu, free %zu; reference observed %zu, "
      "solid %zu; sequential raised %zu of %zu\n",
      region, cur_seen, cur_free, ref_seen, ref_solid, raised, both_seen);
  ASSERT_GT(region, 500u);
  EXPECT_GT(static_cast<double>(cur_seen), 0.9 * static_cast<double>(region));
  EXPECT_GT(static_cast<double>(cur_free), 0.95 * static_cast<double>(cur_seen));
  EXPECT_GT(static_cast<double>(ref_solid), 0.98 * static_cast<double>(ref_seen));
  ASSERT_GT(both_seen, 100u);
  EXPECT_GT(static_cast<double>(raised), 0.9 * static_cast<double>(both_seen));
}

// Weight 0 ("never observed") is kept apart from observed free space: rock deeper than the
// truncation is unobserved even inside allocated blocks, the shaft's middle has no blocks at
// all, and free space 4 cm in front of the wall is observed and positive.
TEST(Fusion, NeverObservedIsNotFreeSpace) {
  const SimulatedFrames f = test::simulateFrames(test::shortShaftConfig(6, 0.0));
  const TsdVolume volume = fusePoints(f, defaultVolume());
  std::size_t behind_in_blocks = 0, behind_observed = 0, front = 0, front_free = 0;
  for (int bearing = 0; bearing < 360; bearing += 3) {
    const double az = bearing * M_PI / 180;
    const Eigen::Vector3d dir(std::sin(az), std::cos(az), 0);
    const Eigen::Vector3d from(0, 0, -4.0);
    const auto hit = f.model.reference.castRay(from, dir, 5.0);
    if (!hit || hit->solid >= 0) continue;  // the wall only
    const Eigen::Vector3d wall = from + hit->t * dir;
    for (double d = 0.12; d <= 0.161; d += 0.02) {  // in the rock, beyond the truncation
      const VoxelIndex v = volume.nearestVoxel(volume.toVolume(wall + d * dir));
      if (volume.findSlot(blockOf(v)) == TsdVolume::kNoSlot) continue;
      ++behind_in_blocks;
      behind_observed += volume.voxel(v).observed() ? 1 : 0;
    }
    const Voxel in_front = volume.voxel(volume.nearestVoxel(volume.toVolume(wall - 0.04 * dir)));
    ++front;
    front_free += in_front.observed() && in_front.tsd() > 0.4f ? 1 : 0;
  }
  const Voxel middle = volume.voxel(volume.nearestVoxel(volume.toVolume({0, 0, -4.0})));
  std::printf("behind the wall in blocks %zu, observed %zu; in front %zu, free %zu\n",
              behind_in_blocks, behind_observed, front, front_free);
  EXPECT_FALSE(middle.observed());
  ASSERT_GT(behind_in_blocks, 20u);
  EXPECT_LE(behind_observed * 50, behind_in_blocks);
  EXPECT_GT(static_cast<double>(front_free), 0.9 * static_cast<double>(front));
}

// The same shaft through every sensor model: the points frames through the cube map and through
// the paper's cylindrical model, the Tiff3D frames through the 8-camera rig and through one of
// its cameras as a lone pinhole. Each surface, raycast along the same rays, lies within a voxel
// of the truth and of the others.
TEST(Fusion, EverySensorModelGivesTheSameSurface) {
  const sim::SimConfig points_config = test::shortShaftConfig(6, 0.0);
  const SimulatedFrames points = test::simulateFrames(points_config);
  const SimulatedFrames rig =
      test::simulateFrames(test::shortShaftConfig(6, 0.0, sim::SensorKind::Tiff3D));
  const VolumeConfig v = defaultVolume();
  const Eigen::Vector3d origin = points.T_world_sensor_true.front().translation();
  TsdVolume cube(v, origin), cylinder(v, origin), eight(v, origin), pinhole(v, origin);
  for (std::size_t i = 0; i < points.clouds.size(); ++i) {
    PointsModel(points.clouds[i]).integrate(cube, points.T_world_sensor_true[i]);
    CylindricalModel(points.clouds[i], {}, v.voxel_size_m, cube.truncation())
        .integrate(cylinder, points.T_world_sensor_true[i]);
  }
  for (std::size_t i = 0; i < rig.rigs.size(); ++i) {
    const RigModel model(rig.rigs[i]);
    model.integrate(eight, rig.T_world_sensor_true[i]);
    model.cameras()[0].integrate(pinhole, rig.T_world_sensor_true[i]);
  }

  const std::size_t k = points.clouds.size() / 2;
  const RaySet rays = PointsModel(points.clouds[k]).rays();
  const Pose& T = points.T_world_sensor_true[k];
  const RaycastResult r_cube = raycast(cube, T, rays);
  struct Named {
    const char* name;
    const TsdVolume* volume;
  };
  for (const Named& m : {Named{"cube map", &cube}, Named{"cylindrical", &cylinder},
                         Named{"rig", &eight}, Named{"pinhole", &pinhole}}) {
    const RaycastResult r = raycast(*m.volume, T, rays);
    std::vector<double> to_truth, to_cube;
    for (std::size_t i = 0; i < r.hit.size(); ++i) {
      if (!r.hit[i] || r.points_world[i].z() > -2.5 || r.points_world[i].z() < -5.5) continue;
      to_truth.push_back(test::signedErrorToTruth(points.model.reference, r.points_world[i],
                                                  r.normals_world[i].cast<double>()));
      if (r_cube.hit[i]) to_cube.push_back(r.range_m[i] - r_cube.range_m[i]);
    }
    const ErrorStats truth = test::errorStats(to_truth), other = test::errorStats(to_cube);
    std::printf(
        "%-11s hits %zu: to truth mean %.2f mm p95 %.2f; to the cube map median %.2f mm p95 %.2f\n",
        m.name, r.hits, truth.mean_abs * 1e3, truth.p95_abs * 1e3, other.median_abs * 1e3,
        other.p95_abs * 1e3);
    EXPECT_GT(truth.count, 300u) << m.name;
    EXPECT_LT(truth.mean_abs, 0.5 * v.voxel_size_m) << m.name;
    // Rays that graze an installation's edge can meet it in one volume and miss it in another,
    // so the comparison between models is made on the median and on 95 % of the rays.
    EXPECT_LT(other.median_abs, 0.25 * v.voxel_size_m) << m.name;
    EXPECT_LT(other.p95_abs, v.voxel_size_m) << m.name;
  }
}

// The mesh the 3D view and `shaftwatch mesh` show: its vertices against the true surface, over
// the stretch seen from above and below.
TEST(Fusion, NoiseFreeMeshVerticesWithinAQuarterVoxel) {
  const SimulatedFrames f = test::simulateFrames(test::shortShaftConfig(6, 0.0));
  const TsdVolume volume = fusePoints(f, defaultVolume());
  const TriangleMesh mesh = extractMesh(volume);
  std::vector<double> errors;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d p = mesh.absolute(i);
    if (p.z() > -2.5 || p.z() < -5.5) continue;
    errors.push_back(
        test::signedErrorToTruth(f.model.reference, p, mesh.normals[i].cast<double>()));
  }
  const ErrorStats s = test::errorStats(errors);
  print("noise-free mesh vertices", s);
  ASSERT_GT(s.count, 50000u);
  EXPECT_LT(s.mean_abs, 0.25 * 0.02);
}

// The raycaster alone, on a volume written from an analytic signed distance: a vertical
// cylinder of radius 2.5 m seen from inside, truncated at 6 cm, rays from near the axis.
TEST(Raycast, AnalyticCylinderIsHitWithinATenthOfAMillimetre) {
  const VolumeConfig v = defaultVolume();
  TsdVolume volume(v);
  const double radius = 2.5;
  for (int bz = -8; bz < 8; ++bz)
    for (int by = -25; by < 25; ++by)
      for (int bx = -25; bx < 25; ++bx) {
        const BlockIndex b{bx, by, bz};
        const Eigen::Vector3f c = volume.centre(firstVoxel(b)) + Eigen::Vector3f::Constant(0.07f);
        if (std::abs(static_cast<double>(std::hypot(c.x(), c.y())) - radius) > 0.25) continue;
        const std::uint32_t slot = volume.allocate(b);
        for (int o = 0; o < kBlockVoxels; ++o) {
          const Eigen::Vector3f p = volume.centre(voxelInBlock(b, o));
          const double sd = radius - static_cast<double>(std::hypot(p.x(), p.y()));
          if (sd < -v.truncation_m) continue;  // behind the band: never observed
          Voxel& voxel = volume.block(slot)[static_cast<std::size_t>(o)];
          voxel.tsd_q = static_cast<std::int16_t>(std::lround(
              std::clamp(sd / v.truncation_m, -1.0, 1.0) * static_cast<double>(Voxel::kScale)));
          voxel.weight = 5;
        }
      }
  RaySet rays;
  for (int i = 0; i < 2000; ++i) {
    const double az = i * 0.0031, el = (i % 37 - 18) * 0.04;
    rays.origins_sensor.emplace_back(0.1f, -0.05f, 0.0f);
    rays.directions_sensor.push_back(
        Eigen::Vector3d(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el))
            .cast<float>());
  }
  rays.max_range_m = 5;
  const RaycastResult r = raycast(volume, Pose::Identity(), rays);
  std::vector<double> errors;
  double normal_error = 0;
  for (std::size_t k = 0; k < r.hit.size(); ++k) {
    if (!r.hit[k]) continue;
    const Eigen::Vector3d& p = r.points_world[k];
    errors.push_back(std::hypot(p.x(), p.y()) - radius);
    const Eigen::Vector3d inward = Eigen::Vector3d(-p.x(), -p.y(), 0).normalized();
    normal_error = std::max(normal_error, 1.0 - inward.dot(r.normals_world[k].cast<double>()));
  }
  const ErrorStats s = test::errorStats(errors);
  print("analytic cylinder", s);
  // Rays steeper than the 2.56 m of blocks leave through the top or bottom without a hit.
  EXPECT_GT(r.hits, 1200u);
  EXPECT_LT(s.mean_abs, 1e-4);
  EXPECT_LT(s.p95_abs, 1e-4);
  EXPECT_LT(normal_error, 0.01);
}

}  // namespace
}  // namespace sw
