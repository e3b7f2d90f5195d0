#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/campaign/CampaignCheck.h"
#include "core/campaign/ImportCloud.h"
#include "core/util/Error.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

// A synthetic shaft around mine-grid coordinates: an axis that is inclined and meanders, a
// rough circular wall, and buntons every 5 m. The importer must find the axis from the points.
struct SyntheticShaft {
  Eigen::Vector3d collar{654000.0, 5712000.0, 300.0};  // absolute, like UTM
  double inclination_deg = 0.5;
  double length = 40.0;
  double radius = 2.5;

  // Axis point at distance s below the collar (metres along z).
  Eigen::Vector3d axis(double s) const {
    const double lean = std::tan(inclination_deg * M_PI / 180.0) * s;
    return collar + Eigen::Vector3d(lean + 0.10 * std::sin(2 * M_PI * s / 30.0),
                                    0.05 * std::cos(2 * M_PI * s / 17.0), -s);
  }
  Eigen::Vector3d axisDirectionDown(double s) const {
    return (axis(s + 1e-3) - axis(s - 1e-3)).normalized();
  }

  PointCloud cloud(std::size_t points_per_metre) const {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u01(0, 1);
    std::normal_distribution<double> noise(0, 0.003);
    PointCloudBuilder b(collar);
    const auto n = static_cast<std::size_t>(length * static_cast<double>(points_per_metre));
    for (std::size_t i = 0; i < n; ++i) {
      const double s = length * u01(rng), a = 2 * M_PI * u01(rng);
      const double r = radius + 0.02 * std::sin(3 * a + s) + noise(rng);
      // A true cylinder: the circle lies across the local axis, not in the horizontal plane.
      const Eigen::Vector3d d = axisDirectionDown(s);
      const Eigen::Vector3d e1 = d.unitOrthogonal(), e2 = d.cross(e1);
      b.add(axis(s) + r * (std::cos(a) * e1 + std::sin(a) * e2));
    }
    // Buntons: points along a beam across the shaft, which a naive centroid would follow.
    for (double s = 2.5; s < length; s += 5.0)
      for (int k = 0; k < 400; ++k)
        b.add(axis(s) + Eigen::Vector3d(-radius + 0.0125 * k, 0.8, 0.1 * u01(rng)));
    return std::move(b).finish();
  }
};

void expectFollowsAxis(const SyntheticShaft& shaft, const ImportCloudResult& r) {
  ASSERT_GT(r.slices.size(), 70u);
  double worst_offset = 0, worst_angle = 0;
  for (const ImportedSlice& slice : r.slices) {
    const Eigen::Vector3d p = slice.T_world_sensor.translation();
    const double s = shaft.collar.z() - p.z();
    const Eigen::Vector3d q = shaft.axis(s);
    worst_offset = std::max(worst_offset, (p - q).head<2>().norm());
    const Eigen::Vector3d up = slice.T_world_sensor.linear().col(2);
    worst_angle =
        std::max(worst_angle, std::acos(std::min(1.0, up.dot(-shaft.axisDirectionDown(s)))));
    if (!slice.axis_interpolated) {
      EXPECT_NEAR(slice.radius_m, shaft.radius, 0.01);
    }
  }
  EXPECT_LT(worst_offset, 0.01) << "metres from the true axis";
  EXPECT_LT(worst_angle * 180 / M_PI, 1.5) << "degrees from the true axis direction";
}

TEST(ImportCloud, FollowsAnInclinedMeanderingAxis) {
  SyntheticShaft shaft;
  const PointCloud cloud = shaft.cloud(4000);
  ImportCloudConfig config;
  const ImportCloudResult r = sliceCloud(cloud, config, NullProgress::instance());
  EXPECT_NEAR(r.length_m, shaft.length, 0.2);
  EXPECT_EQ(r.interpolated_slices, 0u);
  expectFollowsAxis(shaft, r);
}

TEST(ImportCloud, FollowsAStronglyInclinedShaft) {
  SyntheticShaft shaft;
  shaft.inclination_deg = 8.0;
  const ImportCloudResult r = sliceCloud(shaft.cloud(4000), {}, NullProgress::instance());
  const double tilt = std::acos(-r.axis_down_world.z()) * 180 / M_PI;
  EXPECT_NEAR(tilt, 8.0, 0.5);
  expectFollowsAxis(shaft, r);
}

TEST(ImportCloud, KeepsMillimetresAtMineGridCoordinates) {
  SyntheticShaft shaft;
  const PointCloud cloud = shaft.cloud(2000);
  const ImportCloudResult r = sliceCloud(cloud, {}, NullProgress::instance());
  // Every point comes back, and each lands where it was to well under a millimetre.
  std::size_t total = 0;
  double worst = 0;
  Bounds3d in = bounds(cloud), out;
  for (const ImportedSlice& slice : r.slices) {
    total += slice.points_sensor.size();
    for (const auto& p : slice.points_sensor.points)
      out.extend(slice.T_world_sensor * p.cast<double>());
  }
  EXPECT_EQ(total, cloud.size());
  worst =
      std::max((in.min - out.min).cwiseAbs().maxCoeff(), (in.max - out.max).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 0.0005);
}

TEST(ImportCloud, WritesACampaignThatReadsBack) {
  SyntheticShaft shaft;
  shaft.length = 6;
  const PointCloud cloud = shaft.cloud(3000);
  const ImportCloudResult r = sliceCloud(cloud, {}, NullProgress::instance());
  test::TempDir tmp;
  writeImportedCampaign(r, "shaft.ply", {}, tmp / "imported", NullProgress::instance());
  const Campaign c = loadCampaign(tmp / "imported");
  ASSERT_EQ(c.frames.size(), r.slices.size());
  const CampaignSummary s = checkCampaign(c, NullProgress::instance());
  EXPECT_TRUE(s.usable());
  EXPECT_EQ(s.total_points, cloud.size());
  const Bounds3d b = bounds(cloud);
  EXPECT_LT((s.extent_world.min - b.min).cwiseAbs().maxCoeff(), 0.0005);
  EXPECT_LT((s.extent_world.max - b.max).cwiseAbs().maxCoeff(), 0.0005);
  // No staging directory is left behind.
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(tmp.path()))
    ++entries;
  EXPECT_EQ(entries, 1u);
}

TEST(ImportCloud, RefusesToOverwriteSomethingElse) {
  SyntheticShaft shaft;
  shaft.length = 3;
  const ImportCloudResult r = sliceCloud(shaft.cloud(3000), {}, NullProgress::instance());
  test::TempDir tmp;
  test::writeFile(tmp / "precious/notes.txt", "keep me");
  EXPECT_THROW(writeImportedCampaign(r, "x.ply", {}, tmp / "precious", NullProgress::instance()),
               UsageError);
  EXPECT_EQ(test::readFile(tmp / "precious/notes.txt"), "keep me");
}

TEST(ImportCloud, RejectsTooFewPoints) {
  PointCloud tiny;
  tiny.points.resize(10, Eigen::Vector3f::Zero());
  EXPECT_THROW(sliceCloud(tiny, {}, NullProgress::instance()), UsageError);
}

}  // namespace
}  // namespace sw
