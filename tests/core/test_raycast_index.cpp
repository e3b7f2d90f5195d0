// RaycastIndex: a cast through it is the cast through the volume, to the bit, however often it
// is repeated and from however many threads at once.
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <cstring>
#include <set>
#include <stdexcept>
#include <vector>

#include "core/tsd/Raycast.h"
#include "core/tsd/SensorModel.h"
#include "core/tsd/TsdVolume.h"
#include "support/ShaftScenes.h"

namespace sw {
namespace {

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expectSameBits(const RaycastResult& a, const RaycastResult& b) {
  EXPECT_EQ(a.hits, b.hits);
  EXPECT_TRUE(a.hit == b.hit);
  EXPECT_TRUE(sameBits(a.range_m, b.range_m));
  EXPECT_TRUE(sameBits(a.points_sensor, b.points_sensor));
  EXPECT_TRUE(sameBits(a.normals_sensor, b.normals_sensor));
  EXPECT_TRUE(sameBits(a.points_world, b.points_world));
  EXPECT_TRUE(sameBits(a.normals_world, b.normals_world));
}

struct Fused {
  test::SimulatedFrames frames;
  TsdVolume volume;
};

// The default volume (2 cm, free-space band included) over the short shaft with installations.
const Fused& fused() {
  static const Fused f = [] {
    test::SimulatedFrames frames = test::simulateFrames(test::shortShaftConfig(6, 0.0));
    TsdVolume volume(VolumeConfig{}, frames.T_world_sensor_true.front().translation());
    for (std::size_t i = 0; i < frames.clouds.size(); ++i)
      PointsModel(frames.clouds[i]).integrate(volume, frames.T_world_sensor_true[i]);
    return Fused{std::move(frames), std::move(volume)};
  }();
  return f;
}

TEST(RaycastIndex, CastsAsTheVolumeDoesToTheBit) {
  const Fused& f = fused();
  const RaycastIndex index(f.volume);
  for (std::size_t k = 0; k < f.frames.clouds.size(); k += 2) {
    const RaySet rays = PointsModel(f.frames.clouds[k]).rays();
    const Pose& T = f.frames.T_world_sensor_true[k];
    const RaycastResult direct = raycast(f.volume, T, rays);
    ASSERT_GT(static_cast<double>(direct.hits), 0.9 * static_cast<double>(rays.size()));
    // The first cast through the index finds out which blocks no crossing can end in, the
    // second passes them unread; both cast as the volume alone does.
    for (int pass = 0; pass < 2; ++pass) {
      RaycastResult through;
      raycast(index, T, rays, {}, through);
      expectSameBits(direct, through);
    }
    // A windowed cast, as the alignment makes them.
    std::vector<float> start(rays.size()), end(rays.size());
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const float range = f.frames.clouds[k].points[i].norm();
      start[i] = range - 0.1f;
      end[i] = range + 0.1f;
    }
    RaycastConfig windowed;
    windowed.start_range_m = start;
    windowed.end_range_m = end;
    RaycastResult a, b;
    raycast(f.volume, T, rays, windowed, a);
    raycast(index, T, rays, windowed, b);
    ASSERT_GT(a.hits, 0u);
    expectSameBits(a, b);
  }
}

// Casts from several threads at once through one index, each itself parallel: TBB may start one
// cast on a thread that is waiting for the rays of another. Each frame's rays are cast in eight
// parts, so that there are many casts, of different reaches.
TEST(RaycastIndex, CastsFromManyThreadsAtOnceAsOneAtATime) {
  const Fused& f = fused();
  const RaycastIndex index(f.volume);
  std::vector<RaySet> parts;
  std::vector<Pose> poses;
  for (std::size_t k = 0; k < f.frames.clouds.size(); ++k) {
    const RaySet rays = PointsModel(f.frames.clouds[k]).rays();
    for (std::size_t part = 0; part < 8; ++part) {
      RaySet p;
      p.max_range_m = rays.max_range_m * (0.5f + 0.0625f * static_cast<float>(part));
      for (std::size_t i = part; i < rays.size(); i += 8) {
        p.origins_sensor.push_back(rays.origins_sensor[i]);
        p.directions_sensor.push_back(rays.directions_sensor[i]);
      }
      parts.push_back(std::move(p));
      poses.push_back(f.frames.T_world_sensor_true[k]);
    }
  }
  const std::size_t n = parts.size();
  std::vector<RaycastResult> alone(n), together(n);
  for (std::size_t k = 0; k < n; ++k)
    alone[k] = raycast(f.volume, poses[k], parts[k]);
  for (int round = 0; round < 3; ++round) {
    tbb::parallel_for(std::size_t{0}, n,
                      [&](std::size_t k) { raycast(index, poses[k], parts[k], {}, together[k]); });
    for (std::size_t k = 0; k < n; ++k)
      expectSameBits(alone[k], together[k]);
  }
}

TEST(RaycastIndex, EveryBlockIsInItsLayerOnce) {
  const TsdVolume& volume = fused().volume;
  const RaycastIndex index(volume);
  const Eigen::Vector3i lo = index.blockLo(), hi = index.blockHi();
  ASSERT_LT(lo.z(), hi.z());
  std::set<std::uint32_t> seen;
  for (std::int32_t z = lo.z(); z <= hi.z(); ++z)
    for (const std::uint32_t slot : index.slotsInLayers(z, z)) {
      EXPECT_EQ(volume.blockIndex(slot).z, z);
      EXPECT_TRUE(seen.insert(slot).second);
    }
  EXPECT_EQ(seen.size(), volume.blockCount());
  for (const BlockIndex& b : volume.blockIndices()) {
    EXPECT_TRUE((Eigen::Vector3i(b.x, b.y, b.z).array() >= lo.array()).all());
    EXPECT_TRUE((Eigen::Vector3i(b.x, b.y, b.z).array() <= hi.array()).all());
  }
  EXPECT_EQ(index.slotsInLayers(lo.z() - 100, hi.z() + 100).size(), volume.blockCount());
  EXPECT_EQ(index.slotsInLayers(lo.z() + 1, lo.z()).size(), 0u);  // an empty range
  EXPECT_EQ(index.slotsInLayers(hi.z() + 1, hi.z() + 9).size(), 0u);
  EXPECT_EQ(index.slotsInLayers(lo.z() - 9, lo.z() - 1).size(), 0u);
}

TEST(RaycastIndex, RefusesAVolumeThatGainedBlocksSinceItWasBuilt) {
  TsdVolume volume(VolumeConfig{});
  volume.allocate({0, 0, 0});
  const RaycastIndex index(volume);
  volume.allocate({1, 0, 0});
  RaySet rays;
  rays.origins_sensor.assign(1, Eigen::Vector3f::Zero());
  rays.directions_sensor.assign(1, Eigen::Vector3f::UnitX());
  rays.max_range_m = 1;
  RaycastResult r;
  EXPECT_THROW(raycast(index, Pose::Identity(), rays, {}, r), std::logic_error);
}

TEST(RaycastIndex, AnEmptyVolumeIsHitNowhere) {
  const TsdVolume volume(VolumeConfig{});
  const RaycastIndex index(volume);
  EXPECT_TRUE(index.slotsInLayers(-5, 5).empty());
  RaySet rays;
  rays.origins_sensor.assign(3, Eigen::Vector3f::Zero());
  rays.directions_sensor = {Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY(),
                            Eigen::Vector3f::UnitZ()};
  rays.max_range_m = 10;
  RaycastResult r;
  raycast(index, Pose::Identity(), rays, {}, r);
  EXPECT_EQ(r.hits, 0u);
  ASSERT_EQ(r.hit.size(), 3u);
}

}  // namespace
}  // namespace sw
