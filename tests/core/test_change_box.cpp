// The box of a change on analytic volumes with a known answer: a flat wall at x = 1 m whose
// current campaign has a 0.4 x 0.2 m patch moved 5 cm towards the shaft, and beside it, 10 cm
// off, a splinter of 6 x 6 cm that the merge gap joins to it. (Not a square patch: the PCA axes of
// a square are any two perpendicular directions in it.)
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/change/ChangeClusters.h"
#include "core/change/ChangeDetection.h"
#include "core/change/ShaftAxis.h"
#include "core/tsd/TsdVolume.h"

namespace sw {
namespace {

constexpr double kVoxel = 0.02;
constexpr double kWallX = 1.0;

struct Patch {
  double y0, y1, z0, z1;  // world metres
  bool contains(double y, double z) const { return y >= y0 && y < y1 && z >= z0 && z < z1; }
};

// The wall x = kWallX, moved to kWallX - moved_m inside the patches, fused as a perfect sensor
// looking along +x would: tsd = (wall - x) / truncation, clamped, weight 10, over
// 0.7 <= x < 1.3, |y| < 0.5, |z| < 0.5.
TsdVolume wallVolume(const std::vector<Patch>& moved, double moved_m) {
  TsdVolume volume(VolumeConfig{}, Eigen::Vector3d::Zero());
  const double truncation = volume.config().truncation_m;
  for (int bz = -4; bz < 4; ++bz)
    for (int by = -4; by < 4; ++by)
      for (int bx = 4; bx < 9; ++bx) {
        const BlockIndex b{bx, by, bz};
        VoxelBlock& block = volume.block(volume.allocate(b));
        for (int k = 0; k < kBlockVoxels; ++k) {
          const VoxelIndex v = voxelInBlock(b, k);
          const double x = kVoxel * v.x, y = kVoxel * v.y, z = kVoxel * v.z;
          double wall = kWallX;
          for (const Patch& p : moved)
            if (p.contains(y, z)) wall = kWallX - moved_m;
          const double tsd = std::clamp((wall - x) / truncation, -1.0, 1.0);
          block[static_cast<std::size_t>(k)] = Voxel{
              static_cast<std::int16_t>(std::lround(tsd * static_cast<double>(Voxel::kScale))), 10};
        }
      }
  return volume;
}

// The voxels in front of the reference wall that the current's wall now fills: the gain.
std::vector<ChangedVoxel> gainVoxels(const std::vector<Patch>& moved, double moved_m) {
  std::vector<ChangedVoxel> out;
  for (const Patch& p : moved)
    for (int z = static_cast<int>(std::lround(p.z0 / kVoxel));
         z < static_cast<int>(std::lround(p.z1 / kVoxel)); ++z)
      for (int y = static_cast<int>(std::lround(p.y0 / kVoxel));
           y < static_cast<int>(std::lround(p.y1 / kVoxel)); ++y)
        for (int x = static_cast<int>(std::lround((kWallX - moved_m) / kVoxel));
             x < static_cast<int>(std::lround(kWallX / kVoxel)); ++x)
          out.push_back({{x, y, z}, ChangeKind::Gain});
  return out;
}

// The reference wall, the current one with `moved` patches moved `moved_m` towards the shaft,
// and what measureChanges needs besides the voxels: the defaults with a 7 mm threshold, and no
// false-alarm limit (a few clusters at most: no tail to fit).
struct WallScene {
  WallScene(const std::vector<Patch>& moved, double moved_m)
      : reference(wallVolume({}, 0)), current(wallVolume(moved, moved_m)) {
    config.false_rate_per_100m = 0;
    limit.threshold_m = 0.007;
    ShaftAxis::Sample sample;
    sample.radius_m = kWallX;
    axis = ShaftAxis({sample}, 1.0);
  }
  MeasuredChanges measure(const std::vector<ChangedVoxel>& voxels) const {
    const ClusterContext context{reference, current, Eigen::Vector3i::Zero(), config, limit,
                                 axis,      1.0};
    return measureChanges(voxels, context);
  }
  // The longest and the middle side of a change's box.
  static Eigen::Vector2d longSides(const DetectedChange& c) {
    Eigen::Vector3d sides = c.box.extent;
    std::sort(sides.data(), sides.data() + 3);
    return {sides[2], sides[1]};
  }

  TsdVolume reference, current;
  ChangeConfig config;
  DetectionLimit limit;
  ShaftAxis axis;
};

TEST(ChangeBox, ASplinterJoinedByTheMergeGapCountsInTheAreaButDoesNotStretchTheBox) {
  const Patch change{-0.2, 0.2, -0.1, 0.1};
  const Patch splinter{0.3, 0.36, -0.03, 0.03};  // 10 cm beyond the change's edge
  const double moved_m = 0.05;
  const WallScene scene({change, splinter}, moved_m);
  ASSERT_GT(scene.config.merge_gap_m, 0.1);

  const MeasuredChanges with_splinter = scene.measure(gainVoxels({change, splinter}, moved_m));
  const MeasuredChanges alone = scene.measure(gainVoxels({change}, moved_m));
  ASSERT_EQ(with_splinter.changes.size(), 1u);
  ASSERT_EQ(alone.changes.size(), 1u);
  const DetectedChange& joined = with_splinter.changes.front();
  const DetectedChange& own = alone.changes.front();

  // Measured: the splinter is part of the change.
  EXPECT_EQ(joined.voxels, own.voxels + gainVoxels({splinter}, moved_m).size());
  EXPECT_GT(joined.area_m2, own.area_m2 + 0.002);
  EXPECT_NEAR(joined.mean_displacement_m, own.mean_displacement_m, 0.002);
  EXPECT_NEAR(joined.mean_displacement_m, moved_m, 0.01);
  // Boxed: the change alone, centred on it, 0.4 m by 0.2 m on the wall.
  EXPECT_LT((joined.box.center - own.box.center).norm(), 1e-6);
  EXPECT_NEAR(joined.box.center.y(), 0.0, 0.02);
  EXPECT_NEAR(joined.box.center.z(), 0.0, 0.02);
  const Eigen::Vector2d sides = WallScene::longSides(joined);
  EXPECT_NEAR(sides[0], 0.4, 0.05);
  EXPECT_NEAR(sides[1], 0.2, 0.05);
}

// A small piece just beyond the change's edge (4 cm off) is its broken edge: it places the box.
TEST(ChangeBox, ASmallPieceAtTheEdgeOfAChangeIsBoxedWithIt) {
  const Patch change{-0.2, 0.2, -0.1, 0.1};
  const Patch edge{0.24, 0.30, -0.03, 0.03};
  const double moved_m = 0.05;
  const WallScene scene({change, edge}, moved_m);
  const MeasuredChanges measured = scene.measure(gainVoxels({change, edge}, moved_m));
  ASSERT_EQ(measured.changes.size(), 1u);
  const DetectedChange& c = measured.changes.front();
  EXPECT_NEAR(c.box.center.y(), 0.05, 0.02);  // from -0.2 to 0.3
  EXPECT_NEAR(WallScene::longSides(c)[0], 0.5, 0.05);
}

// A change that the noise broke into pieces, none of them large enough alone, keeps the box of
// all of them.
TEST(ChangeBox, AChangeOfSplintersOnlyIsBoxedWhole) {
  const std::vector<Patch> pieces = {
      {-0.15, -0.09, -0.03, 0.03}, {-0.03, 0.03, -0.03, 0.03}, {0.09, 0.15, -0.03, 0.03}};
  const double moved_m = 0.05;
  WallScene scene(pieces, moved_m);
  scene.config.min_area_m2 = 0.01;  // the three together pass (0.019 m2), each alone does not
  const MeasuredChanges measured = scene.measure(gainVoxels(pieces, moved_m));
  ASSERT_EQ(measured.changes.size(), 1u);
  const DetectedChange& c = measured.changes.front();
  EXPECT_NEAR(c.box.center.y(), 0.0, 0.02);
  EXPECT_NEAR(WallScene::longSides(c)[0], 0.3, 0.05);  // from the first piece to the last
}

}  // namespace
}  // namespace sw
