// Fusion and raycasting on real RGB-D frames (../shared/data/real/rgbd-7scenes, see its README):
// 100 Kinect depth images of an office scene with camera poses from an independent tracker.
// Simulated shafts only show that fusion agrees with our own assumptions; these frames show
// that it agrees with a real sensor and real poses. The poses themselves bring two frames into
// agreement at about 1 cm median, so that is the floor for every figure here.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/geometry/Pose.h"
#include "core/tsd/Raycast.h"
#include "core/tsd/SensorModel.h"
#include "core/tsd/TsdVolume.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

// Every second frame of 0..198.
constexpr int kFrameCount = 100;
constexpr int kFrameStep = 2;

struct RgbdFrame {
  std::vector<float> depth_m;  // z-depth, metres, row-major; 0 = no measurement
  Pose T_world_camera;
};

struct RgbdSequence {
  PinholeIntrinsics intrinsics;
  std::vector<RgbdFrame> frames;
  double max_rotation_deviation = 0;  // before orthonormalisation, see readPose
};

std::string framePath(int frame, const char* suffix) {
  char name[64];
  std::snprintf(name, sizeof name, "rgbd-7scenes/frame-%06d.%s", frame, suffix);
  return test::realData(name).string();
}

template <std::size_t N>
std::array<double, N> readNumbers(const std::string& path) {
  std::ifstream in(path);
  std::array<double, N> m{};
  for (double& x : m)
    if (!(in >> x)) throw std::runtime_error(path + ": expected " + std::to_string(N) + " numbers");
  return m;
}

// The uint16 millimetre PNG as metres. 0 means no measurement; 65535, the other "invalid" code
// of the original 7-Scenes release, is dropped as well (none of these frames has it).
std::vector<float> readDepth(const std::string& path, const PinholeIntrinsics& k) {
  const cv::Mat mm = cv::imread(path, cv::IMREAD_ANYDEPTH);
  if (mm.empty() || mm.type() != CV_16UC1 || mm.cols != k.width || mm.rows != k.height)
    throw std::runtime_error(path + ": not a 640 x 480 uint16 depth image");
  std::vector<float> depth_m(static_cast<std::size_t>(k.width) *
                             static_cast<std::size_t>(k.height));
  for (int v = 0; v < k.height; ++v) {
    const std::uint16_t* row = mm.ptr<std::uint16_t>(v);
    for (int u = 0; u < k.width; ++u) {
      const std::uint16_t d = row[u];
      depth_m[static_cast<std::size_t>(v * k.width + u)] =
          d == 0 || d == 65535 ? 0.0f : static_cast<float>(d) * 1e-3f;
    }
  }
  return depth_m;
}

// The 7-Scenes poses come from a tracker and are orthonormal only to about 2e-4, beyond the
// 1e-4 that poseFromRowMajor accepts for printed poses, so the rotation is projected onto the
// nearest rotation here (SVD). `deviation` gets the largest |R R^T - I| entry.
Pose readPose(const std::string& path, double* deviation) {
  const std::array<double, 16> m = readNumbers<16>(path);
  Eigen::Matrix4d T;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      T(r, c) = m[static_cast<std::size_t>(4 * r + c)];
  if (!T.allFinite() || T.row(3) != Eigen::RowVector4d(0, 0, 0, 1))
    throw std::runtime_error(path + ": not a rigid 4 x 4 pose");
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  *deviation = (R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Pose pose = Pose::Identity();
  pose.linear() = svd.matrixU() * svd.matrixV().transpose();
  if (!(pose.linear().determinant() > 0)) throw std::runtime_error(path + ": a reflection");
  pose.translation() = T.topRightCorner<3, 1>();
  return pose;
}

RgbdSequence readSequence() {
  RgbdSequence s;
  const auto K = readNumbers<9>(test::realData("rgbd-7scenes/camera-intrinsics.txt").string());
  s.intrinsics = PinholeIntrinsics{640, 480, K[0], K[4], K[2], K[5]};
  for (int i = 0; i < kFrameCount; ++i) {
    const int frame = kFrameStep * i;
    double deviation = 0;
    const Pose pose = readPose(framePath(frame, "pose.txt"), &deviation);
    s.max_rotation_deviation = std::max(s.max_rotation_deviation, deviation);
    s.frames.push_back({readDepth(framePath(frame, "depth.png"), s.intrinsics), pose});
  }
  return s;
}

// Read once for all tests of this file.
const RgbdSequence& sequence() {
  static const RgbdSequence s = readSequence();
  return s;
}

VolumeConfig realVolume(double voxel) {
  VolumeConfig c;
  c.voxel_size_m = voxel;
  c.truncation_m = 3 * voxel;
  c.free_space_m = 3 * voxel;
  return c;
}

// A unit direction per frame, spread evenly over the sphere (golden-angle spiral), so that a
// perturbation moves every frame differently.
Eigen::Vector3d spreadDirection(std::size_t i, std::size_t n) {
  const double z = 1.0 - (2.0 * static_cast<double>(i) + 1.0) / static_cast<double>(n);
  const double a = 2.399963229728653 * static_cast<double>(i);
  const double r = std::sqrt(1.0 - z * z);
  return {r * std::cos(a), r * std::sin(a), z};
}

// Fuses every `frame_stride`-th frame, in order, from its own pose moved by `pose_error_m`
// (world frame, a different direction per frame; 0 for the poses as given).
TsdVolume fuse(const RgbdSequence& s, const VolumeConfig& config, int frame_stride,
               double pose_error_m = 0) {
  TsdVolume volume(config, s.frames.front().T_world_camera.translation());
  for (std::size_t i = 0; i < s.frames.size(); i += static_cast<std::size_t>(frame_stride)) {
    Pose T_world_camera = s.frames[i].T_world_camera;
    T_world_camera.translation() += pose_error_m * spreadDirection(i, s.frames.size());
    PinholeModel(s.intrinsics, s.frames[i].depth_m).integrate(volume, T_world_camera);
  }
  return volume;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

struct Agreement {
  std::size_t points = 0;    // depth points tested
  std::size_t observed = 0;  // of them, inside eight observed voxels
  double median_abs_m = NAN, p90_abs_m = NAN, median_signed_m = NAN;
  double observedFraction() const {
    return points == 0 ? 0 : static_cast<double>(observed) / static_cast<double>(points);
  }
};

// Signed distance of the frames' own depth points (every 4th pixel and row, to world with the
// frame's pose) to the fused surface: trilinear tsd times truncation. Saturates at one
// truncation, so a wildly wrong volume shows up as p90 at the truncation.
Agreement surfaceAgreement(const TsdVolume& volume, const RgbdSequence& s,
                           const std::vector<int>& frames) {
  Agreement a;
  std::vector<double> abs_sd_m, sd_m;
  for (int i : frames) {
    const RgbdFrame& f = s.frames[static_cast<std::size_t>(i)];
    const PointCloud points_camera = PinholeModel(s.intrinsics, f.depth_m).points(4);
    for (const Eigen::Vector3f& p : points_camera.points) {
      ++a.points;
      const Eigen::Vector3d p_world = f.T_world_camera * p.cast<double>();
      const std::optional<float> tsd = volume.interpolate(volume.toVolume(p_world));
      if (!tsd) continue;
      ++a.observed;
      sd_m.push_back(static_cast<double>(*tsd * volume.truncation()));
      abs_sd_m.push_back(std::abs(sd_m.back()));
    }
  }
  a.median_abs_m = quantile(abs_sd_m, 0.5);
  a.p90_abs_m = quantile(abs_sd_m, 0.9);
  a.median_signed_m = quantile(sd_m, 0.5);
  return a;
}

void print(const char* what, const Agreement& a) {
  std::printf(
      "%s: %zu points, %.1f %% observed, |sd| median %.2f mm, p90 %.2f mm, signed sd "
      "median %.2f mm\n",
      what, a.points, 100.0 * a.observedFraction(), a.median_abs_m * 1e3, a.p90_abs_m * 1e3,
      a.median_signed_m * 1e3);
}

struct RaycastAgreement {
  std::size_t measured = 0;  // rays through a pixel with a depth measurement
  std::size_t hits = 0;      // of them, rays that hit the fused surface
  double median_abs_m = NAN, p90_abs_m = NAN, median_signed_m = NAN;
  double hitFraction() const {
    return measured == 0 ? 0 : static_cast<double>(hits) / static_cast<double>(measured);
  }
};

// Raycasts the volume from frame i's pose through every 4th pixel and compares the range along
// each ray with the range the frame measured there (z-depth times the ray's length per unit z).
RaycastAgreement raycastAgreement(const TsdVolume& volume, const RgbdSequence& s, int i) {
  const RgbdFrame& f = s.frames[static_cast<std::size_t>(i)];
  const PinholeIntrinsics& k = s.intrinsics;
  constexpr int kStride = 4;
  const RaySet rays = PinholeModel(k, f.depth_m).rays(kStride);
  const RaycastResult r = raycast(volume, f.T_world_camera, rays);
  const int cols = (k.width + kStride - 1) / kStride;
  EXPECT_EQ(rays.size(), static_cast<std::size_t>(cols * ((k.height + kStride - 1) / kStride)));
  RaycastAgreement a;
  std::vector<double> abs_diff_m, diff_m;
  for (std::size_t j = 0; j < rays.size(); ++j) {
    const int u = static_cast<int>(j) % cols * kStride, v = static_cast<int>(j) / cols * kStride;
    const double z = f.depth_m[static_cast<std::size_t>(v * k.width + u)];
    if (!(z > 0)) continue;
    ++a.measured;
    if (!r.hit[j]) continue;
    ++a.hits;
    const double measured_range_m =
        z * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0).norm();
    diff_m.push_back(static_cast<double>(r.range_m[j]) - measured_range_m);
    abs_diff_m.push_back(std::abs(diff_m.back()));
  }
  a.median_abs_m = quantile(abs_diff_m, 0.5);
  a.p90_abs_m = quantile(abs_diff_m, 0.9);
  a.median_signed_m = quantile(diff_m, 0.5);
  return a;
}

std::vector<int> everyTenthFrame() {
  std::vector<int> frames;
  for (int i = 0; i < kFrameCount; i += 10)
    frames.push_back(i);
  return frames;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(TsdReal, SequenceReadsAsDocumented) {
  const RgbdSequence& s = sequence();
  EXPECT_EQ(s.intrinsics.fx, 585.0);
  EXPECT_EQ(s.intrinsics.fy, 585.0);
  EXPECT_EQ(s.intrinsics.cx, 320.0);
  EXPECT_EQ(s.intrinsics.cy, 240.0);
  ASSERT_EQ(s.frames.size(), static_cast<std::size_t>(kFrameCount));
  std::size_t valid = 0;
  float max_depth = 0;
  for (float d : s.frames.front().depth_m) {
    valid += d > 0 ? 1 : 0;
    max_depth = std::max(max_depth, d);
  }
  // An office desk seen from about a metre: most pixels measured, nothing beyond a few metres.
  EXPECT_GT(valid, 640u * 480u / 2);
  EXPECT_GT(max_depth, 1.0f);
  EXPECT_LT(max_depth, 8.0f);
  std::printf("largest |R R^T - I| entry of the poses: %.2g\n", s.max_rotation_deviation);
  EXPECT_LT(s.max_rotation_deviation, 1e-3);
}

// The frame the raycasts look from: the middle of the sequence.
constexpr int kRaycastFrame = 50;

void print(const char* what, const RaycastAgreement& r) {
  std::printf(
      "%s: %zu of %zu measured rays hit (%.1f %%), |range - measured| median %.2f mm, p90 "
      "%.2f mm, signed median %.2f mm\n",
      what, r.hits, r.measured, 100.0 * r.hitFraction(), r.median_abs_m * 1e3, r.p90_abs_m * 1e3,
      r.median_signed_m * 1e3);
}

TsdVolume fuseTimed(const RgbdSequence& s, double voxel) {
  const auto start = std::chrono::steady_clock::now();
  TsdVolume volume = fuse(s, realVolume(voxel), 1);
  std::printf("fused %d frames at %.0f cm in %.2f s: %zu blocks, %zu observed voxels\n",
              kFrameCount, voxel * 100, secondsSince(start), volume.blockCount(),
              volume.observedVoxelCount());
  return volume;
}

// A single frame fused alone and raycast from its own pose: no pose error is involved, so this
// measures the engine itself on real depth (noise, edges, slanted surfaces). Measured: 1 cm
// voxels 2.30 mm median (0.23 voxel), signed 0.00 mm, 89.7 % of the measured rays hit (the rest
// graze edges or end in cells with an unobserved corner); 2 cm voxels 3.14 mm, 85.2 %.
TEST(TsdReal, OneFrameRaycastFromItsOwnPoseReproducesItsDepth) {
  const RgbdSequence& s = sequence();
  const RgbdFrame& f = s.frames[kRaycastFrame];
  struct Case {
    double voxel_m, max_median_m;
  };
  // About a third above the measured medians; the Kinect's own depth noise at 1-2 m is a few mm.
  for (const Case c : {Case{0.01, 0.003}, Case{0.02, 0.004}}) {
    TsdVolume volume(realVolume(c.voxel_m), f.T_world_camera.translation());
    PinholeModel(s.intrinsics, f.depth_m).integrate(volume, f.T_world_camera);
    const RaycastAgreement r = raycastAgreement(volume, s, kRaycastFrame);
    print(c.voxel_m == 0.01 ? "one frame, 1 cm" : "one frame, 2 cm", r);
    EXPECT_GT(r.measured, 15000u);
    EXPECT_GT(r.hitFraction(), 0.8);
    EXPECT_LT(r.median_abs_m, c.max_median_m);
    EXPECT_LT(std::abs(r.median_signed_m), 0.5e-3);
  }
}

// All 100 frames at 2 cm (truncation 6 cm): every 10th frame's depth points lie on the fused
// surface about as well as the poses allow (README: two frames agree at 1.0 cm median).
// Measured: 98.3 % observed, |sd| median 9.0 mm, p90 25.5 mm, signed median +1.8 mm (points
// slightly in front of the surface); frames 1, 11, ..., 91 give the same figures (8.8 / 25.5 mm),
// so including the tested frames in the fusion does not flatter them. Raycast from frame 50:
// 98.9 % hit, median 11.4 mm, signed +5.3 mm (frame 50 sits about 5 mm in front of the
// consensus of the others; fused alone it has no bias, see above).
// With every pose moved 5 cm (a different direction per frame) the same figures are |sd| median
// 16.2 mm, p90 35.4 mm, signed +14.0 mm, raycast median 33.5 mm, signed +32.6 mm: every bound
// below except the observed and hit fractions fails.
TEST(TsdReal, AllFramesAt2cmAgreeWithTheirDepthWithinThePoseAccuracy) {
  const RgbdSequence& s = sequence();
  const TsdVolume volume = fuseTimed(s, 0.02);
  const Agreement a = surfaceAgreement(volume, s, everyTenthFrame());
  print("depth points vs fused surface, 2 cm", a);
  EXPECT_GT(a.points, 150000u);
  EXPECT_GT(a.observedFraction(), 0.95);
  EXPECT_LT(a.median_abs_m, 0.012);
  EXPECT_LT(a.p90_abs_m, 0.032);
  EXPECT_LT(std::abs(a.median_signed_m), 0.005);

  const RaycastAgreement r = raycastAgreement(volume, s, kRaycastFrame);
  print("raycast from frame 50 vs its depth, 2 cm", r);
  EXPECT_GT(r.hitFraction(), 0.95);
  EXPECT_LT(r.median_abs_m, 0.015);
  EXPECT_LT(std::abs(r.median_signed_m), 0.010);
}

// The same at 1 cm (truncation 3 cm): finer voxels keep more of the real detail. Measured:
// 99.2 % observed, |sd| median 7.3 mm, p90 17.2 mm; raycast from frame 50: 99.3 % hit, median
// 10.3 mm. With the poses 5 cm off: |sd| median 15.3 mm, p90 22.4 mm (near the 3 cm
// saturation), signed +15.1 mm, raycast median 61 mm. Fusion takes 3.4-5.4 s in the Debug -O1
// build on the shared 2-core machine (2 cm: 3.4-5.8 s).
TEST(TsdReal, AllFramesAt1cmAgreeWithTheirDepthWithinThePoseAccuracy) {
  const RgbdSequence& s = sequence();
  const TsdVolume volume = fuseTimed(s, 0.01);
  const Agreement a = surfaceAgreement(volume, s, everyTenthFrame());
  print("depth points vs fused surface, 1 cm", a);
  EXPECT_GT(a.observedFraction(), 0.97);
  EXPECT_LT(a.median_abs_m, 0.0095);
  EXPECT_LT(a.p90_abs_m, 0.022);
  EXPECT_LT(std::abs(a.median_signed_m), 0.005);

  const RaycastAgreement r = raycastAgreement(volume, s, kRaycastFrame);
  print("raycast from frame 50 vs its depth, 1 cm", r);
  EXPECT_GT(r.hitFraction(), 0.95);
  EXPECT_LT(r.median_abs_m, 0.014);
}

// The bounds above must be able to fail: fused from every 5th frame with each pose moved 5 cm,
// the agreement is well outside them. Measured: |sd| median 19.4 mm, p90 38.9 mm, signed
// +17.3 mm (the poses as given, every 5th frame: 8.8 / 24.7 / +1.8 mm).
TEST(TsdReal, PosesFiveCentimetresOffFallOutsideTheBounds) {
  const RgbdSequence& s = sequence();
  const TsdVolume volume = fuse(s, realVolume(0.02), 5, 0.05);
  const Agreement a = surfaceAgreement(volume, s, everyTenthFrame());
  print("depth points vs surface fused from poses 5 cm off, 2 cm", a);
  EXPECT_GT(a.median_abs_m, 0.015);
  EXPECT_GT(a.p90_abs_m, 0.035);
  EXPECT_GT(a.median_signed_m, 0.010);
}

}  // namespace
}  // namespace sw
