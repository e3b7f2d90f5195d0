// Campaigns of profiles, the rings of a 2D profiler moved along the shaft: the projection chosen
// for them and how one ring stands for the wall between its neighbours.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <span>
#include <stdexcept>
#include <vector>

#include "core/campaign/Campaign.h"
#include "core/sim/Presets.h"
#include "core/sim/Simulator.h"
#include "core/tsd/Fusion.h"
#include "core/tsd/SensorModel.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

// A ring of points at height 0 in the sensor frame on a circle of `radius` metres.
PointCloud ring(double radius, int points = 720) {
  PointCloud cloud;
  for (int i = 0; i < points; ++i) {
    const double a = 2 * std::numbers::pi * i / points;
    cloud.points.emplace_back(static_cast<float>(radius * std::cos(a)),
                              static_cast<float>(radius * std::sin(a)), 0.0f);
  }
  return cloud;
}

VolumeConfig volumeConfig() {
  VolumeConfig v;
  v.voxel_size_m = 0.02;
  v.truncation_m = 0.06;
  v.free_space_m = 0.2;
  return v;
}

// Whether the voxel nearest to world point (x, 0, z) was observed.
bool observedAt(const TsdVolume& volume, double x, double z) {
  return volume.voxel(volume.nearestVoxel(volume.toVolume(Eigen::Vector3d(x, 0, z)))).observed();
}

TEST(Profiles, ARingStandsForTheWallHalfWayToItsNeighbours) {
  const VolumeConfig v = volumeConfig();
  CylindricalConfig config;
  config.frame_spacing_m = 0.1;  // rings 10 cm apart
  const CylindricalModel profile(ring(2.0), config, v.voxel_size_m);
  EXPECT_NEAR(profile.sliceHeight(), 0.12, 1e-12);  // 1.2 spacings: neighbours overlap a little
  EXPECT_EQ(profile.slices(), 1);

  TsdVolume volume(v, Eigen::Vector3d::Zero());
  profile.integrate(volume, Pose::Identity());
  // The wall's voxels (centres 2 cm apart, on the ring's height among them) within 6 cm of the
  // ring either way are observed, those beyond are not.
  for (double z : {-0.04, -0.02, 0.0, 0.02, 0.04})
    EXPECT_TRUE(observedAt(volume, 2.0, z)) << "z " << z;
  for (double z : {-0.08, 0.08})
    EXPECT_FALSE(observedAt(volume, 2.0, z)) << "z " << z;

  // Without a spacing the slice is one voxel high, centred on the ring.
  const CylindricalModel alone(ring(2.0), {}, v.voxel_size_m);
  EXPECT_DOUBLE_EQ(alone.sliceHeight(), v.voxel_size_m);
  EXPECT_EQ(alone.slices(), 1);
}

TEST(Profiles, AFrameDeeperThanItsSpacingKeepsVoxelSlices) {
  PointCloud band = ring(2.0);
  for (Eigen::Vector3f& p : band.points)
    p.z() = 0.3f * std::sin(7 * p.x());  // +-30 cm
  CylindricalConfig config;
  config.frame_spacing_m = 0.1;
  const CylindricalModel model(band, config, 0.02);
  EXPECT_DOUBLE_EQ(model.sliceHeight(), 0.02);
  EXPECT_GE(model.slices(), 30);
}

sim::SimConfig shortDemo(sim::SensorKind sensor) {
  sim::SimConfig c = sim::presetConfig("demo", 1);
  c.sensor = sensor;
  c.shaft_length_m = 3;
  c.changes.clear();  // those of the demo lie deeper
  return c;
}

TEST(Profiles, TheAutomaticProjectionIsCylindricalForRingsOnly) {
  for (const auto& [sensor, expected] :
       {std::pair{sim::SensorKind::Profiler, PointsProjection::Cylindrical},
        std::pair{sim::SensorKind::Points, PointsProjection::CubeMap},
        std::pair{sim::SensorKind::Tiff3D, PointsProjection::CubeMap}}) {
    test::TempDir dir;
    sim::simulate(shortDemo(sensor), dir.path());
    const Campaign campaign = loadCampaign(dir / "reference");
    EXPECT_EQ(choosePointsProjection(campaign), expected) << sim::toString(sensor);
    FuseConfig fuse;
    EXPECT_EQ(fuse.projection, PointsProjection::Auto);
    EXPECT_EQ(resolveProjection(fuse, campaign).projection, expected);
    // An explicit choice is kept.
    fuse.projection = PointsProjection::CubeMap;
    EXPECT_EQ(resolveProjection(fuse, campaign).projection, PointsProjection::CubeMap);
  }
}

// Observed wall voxels (|tsd| < 1) per voxel layer, for the layers whose centres lie between
// world heights z_lo and z_hi.
std::vector<int> wallVoxelsPerLayer(const TsdVolume& volume, double z_lo, double z_hi) {
  const auto layer = [&](double z) {
    return volume.nearestVoxel(volume.toVolume(Eigen::Vector3d(0, 0, z))).z;
  };
  const int first = layer(z_lo), last = layer(z_hi);
  std::vector<int> counts(static_cast<std::size_t>(last - first + 1), 0);
  const std::span<const BlockIndex> keys = volume.blockIndices();
  for (std::uint32_t slot = 0; slot < keys.size(); ++slot) {
    const VoxelBlock& block = volume.block(slot);
    for (int k = 0; k < kBlockVoxels; ++k) {
      const Voxel& v = block[static_cast<std::size_t>(k)];
      if (!v.observed() || !(std::abs(v.tsd()) < 1)) continue;
      const int z = voxelInBlock(keys[slot], k).z;
      if (z >= first && z <= last) ++counts[static_cast<std::size_t>(z - first)];
    }
  }
  return counts;
}

TEST(Profiles, TheRingsOfACampaignTileTheWall) {
  test::TempDir dir;
  const sim::SimConfig config = shortDemo(sim::SensorKind::Profiler);
  sim::simulate(config, dir.path());
  const Campaign campaign = loadCampaign(dir / "reference");
  ASSERT_GT(campaign.frames.size(), 10u);
  for (std::size_t i : {std::size_t{0}, campaign.frames.size() / 2, campaign.frames.size() - 1})
    EXPECT_NEAR(frameSpacing(campaign, i), config.profiler_spacing_m, 0.005) << "frame " << i;

  // Rings 3 cm apart, voxels of 2 cm: with slices one voxel high, some voxel layers fall between
  // two rings and few rings observe them (6 of the 51 layers have less than half the typical
  // count, measured 2026-12-24); with a ring standing for the wall half way to its neighbours,
  // none does.
  FuseConfig fuse;
  fuse.volume = volumeConfig();
  const FuseResult tiled = fuseCampaign(campaign, fuse);
  EXPECT_EQ(tiled.projection, PointsProjection::Cylindrical);
  fuse.projection = PointsProjection::Cylindrical;
  fuse.cylindrical.slice_height_m = fuse.volume.voxel_size_m;
  const FuseResult voxel_slices = fuseCampaign(campaign, fuse);
  const std::vector<int> with = wallVoxelsPerLayer(tiled.volume, -2.5, -1.5);
  const std::vector<int> without = wallVoxelsPerLayer(voxel_slices.volume, -2.5, -1.5);
  ASSERT_EQ(with.size(), without.size());
  const auto median = [](std::vector<int> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const int typical = median(with);
  std::size_t thin_with = 0, thin_without = 0;
  for (std::size_t k = 0; k < with.size(); ++k) {
    thin_with += with[k] < typical / 2 ? 1 : 0;
    thin_without += without[k] < typical / 2 ? 1 : 0;
  }
  std::printf(
      "wall voxels per layer: median %d; layers with fewer than half: %zu of %zu tiled, "
      "%zu with slices of one voxel\n",
      typical, thin_with, with.size(), thin_without);
  EXPECT_GT(typical, 500);
  EXPECT_EQ(thin_with, 0u);
  EXPECT_GE(thin_without, with.size() / 10);
}

TEST(Profiles, MakeSensorModelRefusesAnUnresolvedProjection) {
  test::TempDir dir;
  sim::simulate(shortDemo(sim::SensorKind::Profiler), dir.path());
  const Campaign campaign = loadCampaign(dir / "reference");
  EXPECT_THROW(makeSensorModel(campaign, 0, FuseConfig{}), std::invalid_argument);
}

}  // namespace
}  // namespace sw
