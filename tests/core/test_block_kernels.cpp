// The block updates of the cube map (PointsModel) and of a pinhole depth image: the AVX2 variants
// give the portable ones' voxels to the bit, and both do what the running average says.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "core/tsd/CubeMap.h"
#include "core/tsd/PinholeKernel.h"

namespace sw::detail {
namespace {

struct Scene {
  int n = 24;
  std::vector<CubePlane> planes;
  VoxelUpdate update{1.0f / 0.06f, -0.06f, 32};
};

// Planes facing the sensor at 1 to 4 m with random tilts; one pixel in five empty.
Scene randomScene(std::mt19937& rng) {
  Scene s;
  std::uniform_real_distribution<float> unit(-1, 1), range(1, 4);
  s.planes.resize(6 * static_cast<std::size_t>(s.n * s.n));
  for (CubePlane& p : s.planes) {
    if (unit(rng) < -0.6f) continue;  // NaN: empty
    Eigen::Vector3f normal(unit(rng), unit(rng), unit(rng));
    normal.normalize();
    p.nx = normal.x(), p.ny = normal.y(), p.nz = normal.z();
    p.d = -range(rng);
  }
  return s;
}

// A block of 2 cm voxels somewhere within 4 m of the sensor, turned at random, so that many of
// its rows cross from one cube face to another, with random voxels already in it.
BlockInSensor randomBlock(std::mt19937& rng, VoxelBlock* voxels) {
  std::uniform_real_distribution<float> unit(-1, 1);
  const Eigen::Quaternionf q =
      Eigen::Quaternionf(unit(rng), unit(rng), unit(rng), unit(rng)).normalized();
  const Eigen::Matrix3f R = q.toRotationMatrix() * 0.02f;
  const Eigen::Vector3f p0 = Eigen::Vector3f(unit(rng), unit(rng), unit(rng)) * 4.0f;
  std::uniform_int_distribution<int> tsd(-32767, 32767), weight(0, 32);
  for (Voxel& v : *voxels) {
    v.weight = static_cast<std::uint16_t>(weight(rng));
    v.tsd_q = v.weight == 0 ? 0 : static_cast<std::int16_t>(tsd(rng));
  }
  return {p0, R.col(0), R.col(1), R.col(2)};
}

TEST(CubeMap, Avx2UpdatesBlocksAsThePortableCodeDoes) {
  if (!cpuHasAvx2()) GTEST_SKIP() << "this CPU has no AVX2";
  std::mt19937 rng(7);
  std::size_t changed = 0, compared = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Scene scene = randomScene(rng);
    const CubeMap map{scene.planes.data(), scene.n};
    VoxelBlock before;
    const BlockInSensor block = randomBlock(rng, &before);
    VoxelBlock portable = before, avx2 = before;
    updateCubeBlockPortable(map, block, scene.update, portable);
    updateCubeBlockAvx2(map, block, scene.update, avx2);
    for (std::size_t i = 0; i < portable.size(); ++i) {
      ASSERT_EQ(portable[i], avx2[i]) << "trial " << trial << ", voxel " << i;
      changed += portable[i] == before[i] ? 0 : 1;
    }
    compared += portable.size();
  }
  // The comparison means something only if the update did something.
  EXPECT_GT(changed, compared / 5);
}

TEST(CubeMap, Avx2ClassifiesFreeSpaceCornersAsThePortableCodeDoes) {
  if (!cpuHasAvx2()) GTEST_SKIP() << "this CPU has no AVX2";
  std::mt19937 rng(11);
  std::array<std::size_t, 3> counts{};
  for (int trial = 0; trial < 400; ++trial) {
    const Scene scene = randomScene(rng);
    const CubeMap map{scene.planes.data(), scene.n};
    VoxelBlock unused;
    const BlockInSensor row = randomBlock(rng, &unused);
    const int count = 1 + trial % 37;  // runs of eight and a rest
    std::vector<std::uint8_t> portable(static_cast<std::size_t>(count), 9), avx2 = portable;
    classifyCubeRowPortable(map, row.p0, row.step_x * 4.0f, count, 0.06f, portable.data());
    classifyCubeRowAvx2(map, row.p0, row.step_x * 4.0f, count, 0.06f, avx2.data());
    ASSERT_EQ(portable, avx2) << "trial " << trial;
    for (std::uint8_t s : portable) {
      ASSERT_LE(s, 2);
      ++counts[s];
    }
  }
  for (std::size_t c : counts)
    EXPECT_GT(c, 500u);  // every state came up
}

TEST(PinholeKernel, Avx2UpdatesBlocksAsThePortableCodeDoes) {
  if (!cpuHasAvx2()) GTEST_SKIP() << "this CPU has no AVX2";
  std::mt19937 rng(5);
  // A 64 x 48 depth image of 1 to 4 m with holes (0) and a few NaN, wide enough (fx 40) that
  // the random blocks fall inside, outside and across its edges and behind the camera.
  constexpr int kWidth = 64, kHeight = 48;
  std::uniform_real_distribution<float> depth(1, 4), coin(0, 1);
  std::vector<float> image(kWidth * kHeight);
  for (float& d : image) {
    const float c = coin(rng);
    d = c < 0.1f ? 0.0f : (c < 0.12f ? std::numeric_limits<float>::quiet_NaN() : depth(rng));
  }
  const PinholeImage camera{image.data(), kWidth, kHeight, 40, 40, 31.5f, 23.5f};
  const VoxelUpdate update{1.0f / 0.06f, -0.06f, 32};
  std::size_t changed = 0, compared = 0;
  for (int trial = 0; trial < 400; ++trial) {
    VoxelBlock before;
    const BlockInSensor block = randomBlock(rng, &before);
    VoxelBlock portable = before, avx2 = before;
    updatePinholeBlockPortable(camera, block, update, portable);
    updatePinholeBlockAvx2(camera, block, update, avx2);
    for (std::size_t i = 0; i < portable.size(); ++i) {
      ASSERT_EQ(portable[i], avx2[i]) << "trial " << trial << ", voxel " << i;
      changed += portable[i] == before[i] ? 0 : 1;
    }
    compared += portable.size();
  }
  EXPECT_GT(changed, compared / 50);  // 2.9 % of the voxels: most blocks miss the image
}

TEST(CubeMap, AVoxelTakesThePlaneDistanceOfItsPixel) {
  // One plane for every pixel: the wall x = 2 m, seen from the origin. A block on the x axis
  // straddles it; its voxels get (2 - x) / truncation, clamped to 1, and those more than a
  // truncation behind the wall are left alone.
  constexpr int n = 8;
  std::vector<CubePlane> planes(6 * n * n, CubePlane{-1, 0, 0, -2});
  const CubeMap map{planes.data(), n};
  const VoxelUpdate update{1.0f / 0.06f, -0.06f, 32};
  const BlockInSensor block{Eigen::Vector3f(1.93f, 0.01f, -0.07f), Eigen::Vector3f(0.02f, 0, 0),
                            Eigen::Vector3f(0, 0.02f, 0), Eigen::Vector3f(0, 0, 0.02f)};
  for (const bool avx2 : {false, true}) {
    if (avx2 && !cpuHasAvx2()) continue;
    VoxelBlock voxels{};
    (avx2 ? updateCubeBlockAvx2 : updateCubeBlockPortable)(map, block, update, voxels);
    for (int x = 0; x < kBlockSide; ++x) {
      const float p = 1.93f + 0.02f * static_cast<float>(x);
      const Voxel& v = voxels[static_cast<std::size_t>(x)];
      SCOPED_TRACE(testing::Message() << "avx2 " << avx2 << ", x = " << p);
      if (2.0f - p < -0.06f - 1e-6f) {
        EXPECT_EQ(v.weight, 0);
        continue;
      }
      EXPECT_EQ(v.weight, 1);
      EXPECT_NEAR(v.tsd(), std::min((2.0f - p) / 0.06f, 1.0f), 1e-4f);
    }
  }
}

}  // namespace
}  // namespace sw::detail
