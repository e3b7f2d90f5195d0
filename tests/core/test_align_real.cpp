// Cloud-to-cloud registration (core/align/CloudRegistration.h) on real scans that nobody on this
// project made (../shared/data/real, see its README), next to a synthetic surface with a known
// answer and the kd-tree it rests on.
//
// - bunny-scans: six Stanford range scans taken around the bunny at 0, 45, 90, 180, 270 and 315
//   degrees, with the published alignment. Each scan is registered against the union of its two
//   neighbours on that ring, placed with their published poses. That is the fair problem: a scan
//   overlaps most with its neighbours (the 90-degree gaps at 180 leave bun180 only its two
//   90-degree neighbours), and two neighbours cover the scan from both sides, so no part of it is
//   registered against nothing. The published poses are themselves good to about 0.3 mm (their
//   median nearest-neighbour residual), which is the floor of every figure here.
// - lidar-pair: two outdoor LiDAR scans, about 40 m across, with a reference transform that a
//   further ICP moves by 0.17 degrees / 1.3 cm; that is the floor there.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/align/CloudKdTree.h"
#include "core/align/CloudRegistration.h"
#include "core/geometry/PointCloud.h"
#include "core/geometry/Pose.h"
#include "core/io/PointCloudIO.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

Pose rotationAbout(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double angle) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  T.translation() = centre - T.linear() * centre;
  return T;
}

Pose translation(const Eigen::Vector3d& t) {
  Pose T = Pose::Identity();
  T.translation() = t;
  return T;
}

Eigen::Vector3d centroid(const PointCloud& cloud) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < cloud.size(); ++i)
    sum += cloud.absolute(i);
  return sum / static_cast<double>(cloud.size());
}

Eigen::Vector3d randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Vector3d v;
  do {
    v = {n(rng), n(rng), n(rng)};
  } while (v.norm() < 1e-6);
  return v.normalized();
}

struct PoseError {
  double rotation_deg = 0;
  double translation_mm = 0;  // displacement of `point` between the two poses
};

PoseError poseError(const Pose& T_est, const Pose& T_true, const Eigen::Vector3d& point) {
  return {rotationAngle(T_est * T_true.inverse()) / kDeg,
          (T_est * point - T_true * point).norm() * 1e3};
}

// ---------------------------------------------------------------------------------------------
// Bunny: bun.conf maps each scan into the common frame as p_common = R^T p + t, with R the
// rotation of the quaternion whose vector part is (a, b, c) and scalar part d (README).

std::map<std::string, Pose> readBunnyConf() {
  const std::string path = test::realData("bunny-scans/bun.conf").string();
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::map<std::string, Pose> poses;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string tag, file;
    double tx, ty, tz, a, b, c, d;
    if (!(fields >> tag) || tag != "bmesh") continue;
    if (!(fields >> file >> tx >> ty >> tz >> a >> b >> c >> d))
      throw std::runtime_error(path + ": bad bmesh line: " + line);
    Pose T = Pose::Identity();
    T.linear() = Eigen::Quaterniond(d, a, b, c).normalized().toRotationMatrix().transpose();
    T.translation() = Eigen::Vector3d(tx, ty, tz);
    poses[file] = T;
  }
  return poses;
}

PointCloud readScan(const std::string& name) {
  return readPointCloud(test::realData("bunny-scans/" + name));
}

// Several scans in the common frame, as one cloud.
PointCloud unionInCommonFrame(const std::vector<std::string>& names,
                              const std::map<std::string, Pose>& T_common_scan) {
  PointCloudBuilder builder(Eigen::Vector3d::Zero());
  for (const std::string& name : names) {
    const PointCloud scan = readScan(name);
    const Pose& T = T_common_scan.at(name);
    for (std::size_t i = 0; i < scan.size(); ++i)
      builder.add(T * scan.absolute(i));
  }
  return std::move(builder).finish();
}

TEST(CloudRegistrationReal, BunnyScansReturnToTheirPublishedPoses) {
  const std::map<std::string, Pose> T_common_scan = readBunnyConf();
  // The ring of scans around the bunny, in order of viewing angle.
  const std::vector<std::string> ring = {"bun000.ply", "bun045.ply", "bun090.ply",
                                         "bun180.ply", "bun270.ply", "bun315.ply"};
  constexpr int kTrials = 3;
  std::mt19937 rng(20240521);
  double worst_rotation_deg = 0, worst_translation_mm = 0;
  for (std::size_t s = 0; s < ring.size(); ++s) {
    const std::string& name = ring[s];
    const PointCloud target = unionInCommonFrame(
        {ring[(s + ring.size() - 1) % ring.size()], ring[(s + 1) % ring.size()]}, T_common_scan);
    const PointCloud source = readScan(name);
    const CloudTarget prepared(target);
    const Pose& T_true = T_common_scan.at(name);
    const Eigen::Vector3d c_scan = centroid(source);
    for (int trial = 0; trial < kTrials; ++trial) {
      // 10 degrees about a random axis through the scan's centre, and 1 cm in a random direction.
      const Pose T_start = translation(0.01 * randomUnit(rng)) *
                           rotationAbout(T_true * c_scan, randomUnit(rng), 10 * kDeg) * T_true;
      const PoseError start = poseError(T_start, T_true, c_scan);
      const auto t0 = std::chrono::steady_clock::now();
      const CloudRegistrationResult r = registerClouds(prepared, source, T_start);
      const double time_s = seconds(t0);
      const PoseError e = poseError(r.T_target_source, T_true, c_scan);
      std::printf(
          "%s trial %d: start %.1f deg %.1f mm -> %.3f deg %.3f mm; %d iterations, rms %.3f mm, "
          "inliers %.2f, kernel %.1f -> %.2f mm, %.2f s\n",
          name.c_str(), trial, start.rotation_deg, start.translation_mm, e.rotation_deg,
          e.translation_mm, r.iterations, r.rms_m * 1e3, r.inlier_ratio, r.start_kernel_m * 1e3,
          r.final_kernel_m * 1e3, time_s);
      EXPECT_TRUE(r.converged) << name << " trial " << trial;
      EXPECT_LT(e.rotation_deg, 0.5) << name << " trial " << trial;
      EXPECT_LT(e.translation_mm, 1.0) << name << " trial " << trial;
      EXPECT_EQ(r.constraint.weak_directions, 0) << name << " trial " << trial;
      worst_rotation_deg = std::max(worst_rotation_deg, e.rotation_deg);
      worst_translation_mm = std::max(worst_translation_mm, e.translation_mm);
    }
  }
  std::printf("bunny worst: %.3f deg, %.3f mm\n", worst_rotation_deg, worst_translation_mm);
}

// ---------------------------------------------------------------------------------------------
// LiDAR pair.

Pose readMatrix(const std::string& path) {
  std::ifstream in(path);
  std::array<double, 16> m{};
  for (double& x : m)
    if (!(in >> x)) throw std::runtime_error(path + ": expected 16 numbers");
  std::string why;
  const std::optional<Pose> T = poseFromRowMajor(m, &why);
  if (!T) throw std::runtime_error(path + ": " + why);
  return *T;
}

TEST(CloudRegistrationReal, LidarPairMatchesItsReferenceFromIdentity) {
  const PointCloud source = readPointCloud(test::realData("lidar-pair/source.ply"));
  const CloudTarget target(readPointCloud(test::realData("lidar-pair/target.ply")));
  const Pose T_ref = readMatrix(test::realData("lidar-pair/T_target_source.txt").string());
  // The sensor sits at the source frame's origin; its displacement is the translation error.
  const Eigen::Vector3d sensor = Eigen::Vector3d::Zero();
  // Identity is an honest start: the scans are 0.7 degrees and half a metre apart.
  const PoseError start = poseError(Pose::Identity(), T_ref, sensor);
  const auto t0 = std::chrono::steady_clock::now();
  const CloudRegistrationResult r = registerClouds(target, source, Pose::Identity());
  const double time_s = seconds(t0);
  const PoseError e = poseError(r.T_target_source, T_ref, sensor);
  std::printf(
      "lidar pair: start %.2f deg %.1f mm -> %.3f deg %.1f mm; %d iterations, rms %.1f mm, "
      "inliers %.2f, spacing %.1f mm, kernel %.2f -> %.3f m, normals %zu of %zu, %.2f s\n",
      start.rotation_deg, start.translation_mm, e.rotation_deg, e.translation_mm, r.iterations,
      r.rms_m * 1e3, r.inlier_ratio, r.target_spacing_m * 1e3, r.start_kernel_m, r.final_kernel_m,
      r.reliable_normals, target.size(), time_s);
  EXPECT_GT(start.translation_mm, 400.0);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(e.rotation_deg, 0.2);
  EXPECT_LT(e.translation_mm, 20.0);
  EXPECT_EQ(r.constraint.weak_directions, 0);

  // Started from the reference itself, it goes to the same pose: the remaining difference is
  // where this estimator's optimum lies, not an unfinished descent.
  const CloudRegistrationResult from_ref = registerClouds(target, source, T_ref);
  const PoseError apart = poseError(from_ref.T_target_source, r.T_target_source, sensor);
  std::printf("lidar pair from the reference: %.4f deg %.2f mm from the run from identity\n",
              apart.rotation_deg, apart.translation_mm);
  EXPECT_LT(apart.rotation_deg, 0.01);
  EXPECT_LT(apart.translation_mm, 1.0);
}

// ---------------------------------------------------------------------------------------------
// Synthetic: an analytic terrain (two waves and a mound, so nothing slides), sampled twice on
// staggered grids, the source window overlapping part of the target, with 1 mm noise, moved by
// a known transform, and both clouds stored far from their origins as survey data would be.

double terrain(double x, double y) {
  return 0.15 * std::sin(2.1 * x) * std::cos(1.7 * y) +
         0.10 * std::exp(-((x - 0.3) * (x - 0.3) + (y + 0.2) * (y + 0.2)) / 0.05);
}

struct SyntheticPair {
  PointCloud target, source;
  Pose T_target_source;
};

SyntheticPair syntheticPair() {
  SyntheticPair pair;
  const Eigen::Vector3d target_origin(512000, 5430000, 310);  // UTM-like
  const Eigen::Vector3d site(512000.4, 5430000.7, 311.2);     // the terrain's centre
  // 8 degrees about an oblique axis through the site, and several centimetres.
  pair.T_target_source =
      translation({0.05, -0.03, 0.04}) * rotationAbout(site, {0.3, -0.5, 1.0}, 8 * kDeg);
  constexpr double kStep = 0.02;  // metres
  PointCloudBuilder target(target_origin);
  for (double x = -1; x <= 1; x += kStep)
    for (double y = -1; y <= 1; y += kStep)
      target.add(site + Eigen::Vector3d(x, y, terrain(x, y)));
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.001);
  PointCloudBuilder source;  // origin: the first point, rounded, as the readers do
  const Pose T_source_target = pair.T_target_source.inverse();
  for (double x = -0.7 + kStep / 2; x <= 0.9; x += kStep)
    for (double y = -0.8 + kStep / 2; y <= 0.7; y += kStep) {
      const Eigen::Vector3d p(x, y, terrain(x, y) + noise(rng));
      source.add(T_source_target * (site + p));
    }
  pair.target = std::move(target).finish();
  pair.source = std::move(source).finish();
  return pair;
}

TEST(CloudRegistration, SyntheticTerrainRecoversTheKnownTransform) {
  const SyntheticPair pair = syntheticPair();
  const Pose T_start = Pose::Identity();
  const Eigen::Vector3d c_source = centroid(pair.source);
  const PoseError start = poseError(T_start, pair.T_target_source, c_source);
  const CloudRegistrationResult r = registerClouds(pair.target, pair.source, T_start);
  const PoseError e = poseError(r.T_target_source, pair.T_target_source, c_source);
  std::printf("synthetic: start %.1f deg %.1f mm -> %.4f deg %.3f mm; %d iterations, rms %.2f mm\n",
              start.rotation_deg, start.translation_mm, e.rotation_deg, e.translation_mm,
              r.iterations, r.rms_m * 1e3);
  EXPECT_GT(start.translation_mm, 50.0);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(e.rotation_deg, 0.02);
  EXPECT_LT(e.translation_mm, 0.3);
  EXPECT_NEAR(r.rms_m, 0.001, 0.0003);  // the noise added
  EXPECT_GT(r.inlier_ratio, 0.95);
  EXPECT_EQ(r.constraint.weak_directions, 0);
  EXPECT_NEAR(r.target_spacing_m, 0.02, 0.001);
  EXPECT_EQ(r.source_points, pair.source.size());

  // Thinned to one point per 4.5 cm cube (the grid is 2 cm), it still lands on the answer.
  CloudRegistrationConfig thin;
  thin.source_voxel_m = 0.045;
  const CloudRegistrationResult t = registerClouds(pair.target, pair.source, T_start, thin);
  const PoseError et = poseError(t.T_target_source, pair.T_target_source, c_source);
  std::printf("synthetic thinned to %zu of %zu points: %.4f deg %.3f mm\n", t.source_points,
              pair.source.size(), et.rotation_deg, et.translation_mm);
  EXPECT_LT(t.source_points, pair.source.size() / 3);
  EXPECT_GT(t.source_points, pair.source.size() / 8);
  EXPECT_LT(et.rotation_deg, 0.05);
  EXPECT_LT(et.translation_mm, 0.6);
}

TEST(CloudRegistration, ResultDoesNotDependOnTheThreadCount) {
  const SyntheticPair pair = syntheticPair();
  CloudRegistrationResult one;
  {
    const tbb::global_control serial(tbb::global_control::max_allowed_parallelism, 1);
    one = registerClouds(pair.target, pair.source, Pose::Identity());
  }
  const CloudRegistrationResult many = registerClouds(pair.target, pair.source, Pose::Identity());
  EXPECT_EQ(one.iterations, many.iterations);
  EXPECT_EQ(one.inliers, many.inliers);
  EXPECT_TRUE(one.T_target_source.matrix() == many.T_target_source.matrix());
}

TEST(CloudRegistration, FlatTargetReportsWeakDirections) {
  // A plane fixes only the offset along its normal and the two tilts.
  PointCloudBuilder plane(Eigen::Vector3d::Zero());
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j)
      plane.add({0.02 * i, 0.02 * j, 0.0});
  const PointCloud cloud = std::move(plane).finish();
  const CloudRegistrationResult r = registerClouds(cloud, cloud, translation({0.0, 0.0, 0.01}));
  EXPECT_NEAR(r.T_target_source.translation().z(), 0.0, 1e-6);
  EXPECT_EQ(r.constraint.weak_directions, 3);
  EXPECT_TRUE(r.degenerate());
}

TEST(CloudRegistration, BadConfigAndTooSmallCloudsAreRefused) {
  auto message = [](const CloudRegistrationConfig& c) {
    try {
      c.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({}), "accepted");
  CloudRegistrationConfig c;
  c.stages = 0;
  EXPECT_EQ(message(c), "cloud registration: stages must be in [1, 50]");
  c = {};
  c.normal_neighbours = 2;
  EXPECT_EQ(message(c), "cloud registration: normal_neighbours must be in [3, 100]");
  c = {};
  c.start_kernel_fraction = 0;
  EXPECT_EQ(message(c),
            "cloud registration: start_kernel_fraction must be > 0 when start_kernel_m is 0");
  c.start_kernel_m = 0.5;  // an explicit start needs no fraction
  EXPECT_EQ(message(c), "accepted");
  c = {};
  c.final_kernel_m = std::nan("");
  EXPECT_EQ(message(c), "cloud registration: final_kernel_m must be >= 0");
  c = {};
  c.max_thickness_ratio = 1.5;
  EXPECT_EQ(message(c), "cloud registration: max_thickness_ratio must be in (0, 1]");
  c = {};
  c.prior_sigma_rotation_rad = 0;
  EXPECT_EQ(message(c), "cloud registration: prior_sigma_rotation_rad must be > 0");
  c = {};
  c.min_matches = 5;
  EXPECT_EQ(message(c), "cloud registration: min_matches must be >= 6 (six unknowns)");
  c = {};
  c.source_voxel_m = -0.1;
  EXPECT_EQ(message(c), "cloud registration: source_voxel_m must be >= 0");
  c = {};
  c.kernel_sigmas = 0;
  EXPECT_EQ(message(c), "cloud registration: kernel_sigmas must be > 0");
  c = {};
  c.max_iterations = 0;
  EXPECT_EQ(message(c), "cloud registration: max_iterations must be >= 1");

  // registerClouds validates too.
  const SyntheticPair pair = syntheticPair();
  c = {};
  c.stages = 0;
  EXPECT_THROW(registerClouds(pair.target, pair.source, Pose::Identity(), c),
               std::invalid_argument);

  PointCloud tiny;
  for (int i = 0; i < 10; ++i)
    tiny.points.emplace_back(0.1f * static_cast<float>(i), 0.0f, 0.0f);
  try {
    registerClouds(tiny, pair.source, Pose::Identity());
    FAIL() << "a 10-point target was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "cloud registration: the target has 10 finite points, fewer than the normal "
                 "neighbourhood needs");
  }
  try {
    registerClouds(pair.target, tiny, Pose::Identity());
    FAIL() << "a 10-point source was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "cloud registration: the source has 10 finite points, fewer than 50 "
                 "(min_matches)");
  }
  // A line has no reliable normal anywhere.
  PointCloud line;
  for (int i = 0; i < 200; ++i)
    line.points.emplace_back(0.01f * static_cast<float>(i), 0.0f, 0.0f);
  EXPECT_THROW(
      {
        try {
          CloudTarget t(line);
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(),
                       "cloud registration: the target has only 0 points with a reliable normal");
          throw;
        }
      },
      std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// The kd-tree against brute force.

TEST(CloudKdTree, MatchesBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 3000; ++i)
    points.emplace_back(u(rng), u(rng), 0.2f * u(rng));
  // Duplicates and a coplanar sheet stress the median splits.
  for (int i = 0; i < 200; ++i)
    points.push_back(points[static_cast<std::size_t>(i)]);
  for (int i = 0; i < 300; ++i)
    points.emplace_back(u(rng), 0.5f, u(rng));
  const CloudKdTree tree(points);
  std::vector<CloudNeighbour> knn;
  for (int q = 0; q < 300; ++q) {
    const Eigen::Vector3f query(u(rng), u(rng), u(rng));
    std::vector<CloudNeighbour> all;
    for (std::size_t i = 0; i < points.size(); ++i)
      all.push_back({static_cast<std::uint32_t>(i), (points[i] - query).squaredNorm()});
    std::sort(all.begin(), all.end(), [](const CloudNeighbour& a, const CloudNeighbour& b) {
      return a.distance_sq < b.distance_sq || (a.distance_sq == b.distance_sq && a.index < b.index);
    });
    tree.nearestK(query, 12, &knn);
    ASSERT_EQ(knn.size(), 12u);
    for (std::size_t k = 0; k < knn.size(); ++k) {
      EXPECT_EQ(knn[k].index, all[k].index) << "query " << q << " rank " << k;
      EXPECT_EQ(knn[k].distance_sq, all[k].distance_sq);
    }
    CloudNeighbour n;
    ASSERT_TRUE(tree.nearest(query, 10.0f, &n));
    EXPECT_EQ(n.index, all[0].index);
    // Closer than the bound only.
    const float just = std::sqrt(all[0].distance_sq);
    EXPECT_FALSE(tree.nearest(query, just * 0.999f, &n));
  }
  EXPECT_FALSE(CloudKdTree({}).nearest(Eigen::Vector3f::Zero(), 1.0f, &knn.emplace_back()));
  EXPECT_THROW(CloudKdTree({Eigen::Vector3f(0, std::nanf(""), 0)}), std::invalid_argument);
}

}  // namespace
}  // namespace sw
