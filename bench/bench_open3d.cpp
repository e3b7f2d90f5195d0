// Depth-image integration side by side with Open3D 0.16 (issue 3): the 100 real RGB-D frames of
// ../shared/data/real/rgbd-7scenes (640 x 480 z-depth in mm, camera-to-world poses, fx = fy =
// 585, cx = 320, cy = 240), the same frames, voxel size and truncation for both.
//
//  - Depth: mm / 1000, pixels beyond 4 m set to 0 (no measurement), converted once before any
//    timing; both libraries get the same float image.
//  - Ours: PinholeModel::integrate into a TsdVolume with truncation and free-space band 3 voxels
//    (the fuse command's defaults), max weight 32.
//  - Open3D: pipelines::integration::ScalableTSDFVolume(voxel, sdf_trunc = 3 voxels, NoColor)
//    with its defaults (16^3-voxel units, units found from every 4th pixel); Integrate() with
//    the world-to-camera extrinsic. NoColor reads no colour; a constant grey image fills the
//    RGBD image's colour slot.
//  - One iteration fuses all 100 frames into a fresh volume; each frame's integrate call is
//    timed alone. ms_per_frame is the total over 100, frame_median_ms the median frame.
//  - Threads: ours runs in tbb::task_arena(1) or the default arena (2 cores here); Open3D's
//    OpenMP gets omp_set_num_threads(1 or 2) (the same as OMP_NUM_THREADS).
//
// After the timing, the last volume of each setting is described by counters: allocated blocks
// and voxels, and the zero crossings between observed neighbours (extractSurfacePoints, Open3D's
// ExtractPointCloud), to show that both did comparable work.
#include <benchmark/benchmark.h>
#include <omp.h>
#include <open3d/camera/PinholeCameraIntrinsic.h>
#include <open3d/geometry/Image.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/RGBDImage.h>
#include <open3d/pipelines/integration/ScalableTSDFVolume.h>
#include <open3d/pipelines/integration/UniformTSDFVolume.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/tsd/Mesh.h"
#include "core/tsd/SensorModel.h"

namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 640, kHeight = 480;
constexpr double kFocal = 585, kCx = 320, kCy = 240;
constexpr float kDepthTruncM = 4.0f;
constexpr int kFrames = 100;  // frames 0, 2, .., 198

fs::path dataDir() {
  if (const char* env = std::getenv("SHAFTWATCH_REAL_DATA")) return fs::path(env) / "rgbd-7scenes";
  return fs::path(SHAFTWATCH_REAL_DATA) / "rgbd-7scenes";
}

struct Frames {
  std::vector<std::vector<float>> depth_m;  // row-major, 0 = no measurement
  std::vector<Eigen::Matrix4d> T_world_camera;
  std::size_t valid_pixels = 0;
};

Eigen::Matrix4d readPose(const fs::path& path) {
  std::ifstream in(path);
  Eigen::Matrix4d T;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      if (!(in >> T(r, c)))
        throw std::runtime_error("cannot read 16 numbers from " + path.string());
  return T;
}

const Frames& frames() {
  static const Frames f = [] {
    Frames out;
    for (int k = 0; k < kFrames; ++k) {
      char name[64];
      std::snprintf(name, sizeof name, "frame-%06d", 2 * k);
      const fs::path base = dataDir() / name;
      const cv::Mat raw = cv::imread(base.string() + ".depth.png", cv::IMREAD_ANYDEPTH);
      if (raw.type() != CV_16UC1 || raw.cols != kWidth || raw.rows != kHeight)
        throw std::runtime_error("not a 640 x 480 16-bit depth image: " + base.string() +
                                 ".depth.png");
      std::vector<float> depth(static_cast<std::size_t>(kWidth) * kHeight);
      for (int v = 0; v < kHeight; ++v)
        for (int u = 0; u < kWidth; ++u) {
          const float d = static_cast<float>(raw.at<std::uint16_t>(v, u)) * 0.001f;
          const float kept = d > kDepthTruncM ? 0.0f : d;
          depth[static_cast<std::size_t>(v) * kWidth + static_cast<std::size_t>(u)] = kept;
          out.valid_pixels += kept > 0 ? 1 : 0;
        }
      out.depth_m.push_back(std::move(depth));
      out.T_world_camera.push_back(readPose(base.string() + ".pose.txt"));
    }
    return out;
  }();
  return f;
}

double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

// Wall and calling-thread CPU milliseconds of one call.
struct FrameTimes {
  std::vector<double> wall_ms, cpu_ms;
  void clear() { wall_ms.clear(), cpu_ms.clear(); }
  template <class F>
  void time(F&& f) {
    const double cpu0 = threadCpuMs();
    const auto start = std::chrono::steady_clock::now();
    f();
    wall_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    cpu_ms.push_back(threadCpuMs() - cpu0);
  }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double mean(const std::vector<double>& v) {
  double total = 0;
  for (double t : v)
    total += t;
  return v.empty() ? 0.0 : total / static_cast<double>(v.size());
}

// With one thread all work runs on the calling thread, so its CPU time is the work itself and
// less disturbed by other load than the wall time; with two it would miss the helper thread.
void frameCounters(benchmark::State& state, const FrameTimes& t, int threads) {
  state.counters["ms_per_frame"] = mean(t.wall_ms);
  state.counters["frame_median_ms"] = median(t.wall_ms);
  if (threads == 1) {
    state.counters["cpu_ms_per_frame"] = mean(t.cpu_ms);
    state.counters["frame_cpu_median_ms"] = median(t.cpu_ms);
  }
  state.counters["frames"] = static_cast<double>(t.wall_ms.size());
  state.counters["depth_pixels_per_frame"] =
      static_cast<double>(frames().valid_pixels) / static_cast<double>(kFrames);
}

// ---- ours ---------------------------------------------------------------------------------------

const std::vector<sw::PinholeModel>& ourModels() {
  static const std::vector<sw::PinholeModel> models = [] {
    const sw::PinholeIntrinsics k{kWidth, kHeight, kFocal, kFocal, kCx, kCy};
    std::vector<sw::PinholeModel> out;
    for (const std::vector<float>& d : frames().depth_m)
      out.emplace_back(k, d);
    return out;
  }();
  return models;
}

void BM_Fuse7ScenesOurs(benchmark::State& state) {
  const double voxel = static_cast<double>(state.range(0)) / 1000.0;
  const int threads = static_cast<int>(state.range(1));
  sw::VolumeConfig config;
  config.voxel_size_m = voxel;
  config.truncation_m = 3 * voxel;
  config.free_space_m = config.truncation_m;
  const std::vector<sw::PinholeModel>& models = ourModels();
  const Frames& f = frames();
  std::vector<sw::Pose> poses;
  for (const Eigen::Matrix4d& T : f.T_world_camera)
    poses.emplace_back(T);
  tbb::task_arena one(1);
  std::unique_ptr<sw::TsdVolume> volume;
  FrameTimes times;
  for (auto _ : state) {
    state.PauseTiming();
    volume = std::make_unique<sw::TsdVolume>(config, poses.front().translation());
    times.clear();
    state.ResumeTiming();
    for (std::size_t i = 0; i < models.size(); ++i) {
      auto integrate = [&] { models[i].integrate(*volume, poses[i]); };
      times.time([&] {
        if (threads == 1)
          one.execute(integrate);
        else
          integrate();
      });
    }
  }
  frameCounters(state, times, threads);
  static std::map<int, std::size_t> surface_points;
  if (!surface_points.contains(static_cast<int>(state.range(0))))
    surface_points[static_cast<int>(state.range(0))] =
        sw::extractSurfacePoints(*volume).points.size();
  state.counters["blocks"] = static_cast<double>(volume->blockCount());
  state.counters["allocated_voxels"] = static_cast<double>(volume->blockCount() * sw::kBlockVoxels);
  state.counters["observed_voxels"] = static_cast<double>(volume->observedVoxelCount());
  state.counters["surface_points"] =
      static_cast<double>(surface_points[static_cast<int>(state.range(0))]);
  state.counters["MB"] = static_cast<double>(volume->memoryBytes()) / 1e6;
}

// ---- Open3D -------------------------------------------------------------------------------------

const std::vector<open3d::geometry::RGBDImage>& open3dImages() {
  static const std::vector<open3d::geometry::RGBDImage> images = [] {
    std::vector<open3d::geometry::RGBDImage> out(kFrames);
    for (int k = 0; k < kFrames; ++k) {
      open3d::geometry::RGBDImage& rgbd = out[static_cast<std::size_t>(k)];
      rgbd.depth_.Prepare(kWidth, kHeight, 1, 4);
      std::memcpy(rgbd.depth_.data_.data(), frames().depth_m[static_cast<std::size_t>(k)].data(),
                  rgbd.depth_.data_.size());
      rgbd.color_.Prepare(kWidth, kHeight, 3, 1);
      std::fill(rgbd.color_.data_.begin(), rgbd.color_.data_.end(), std::uint8_t{128});
    }
    return out;
  }();
  return images;
}

void BM_Fuse7ScenesOpen3D(benchmark::State& state) {
  const double voxel = static_cast<double>(state.range(0)) / 1000.0;
  const int threads = static_cast<int>(state.range(1));
  const auto& images = open3dImages();
  const open3d::camera::PinholeCameraIntrinsic intrinsic(kWidth, kHeight, kFocal, kFocal, kCx, kCy);
  std::vector<Eigen::Matrix4d> extrinsics;  // world -> camera
  for (const Eigen::Matrix4d& T : frames().T_world_camera)
    extrinsics.push_back(T.inverse());
  // Open3D 0.16 sizes its parallel loops with utility::EstimateMaxThreads(), which returns the
  // number of physical cores unless OMP_NUM_THREADS is set (read on every call), and
  // omp_get_max_threads() when it is. So both are set: the variable for Open3D's check, the
  // call for libgomp, which read the variable once at start-up.
  setenv("OMP_NUM_THREADS", std::to_string(threads).c_str(), 1);
  omp_set_num_threads(threads);
  using open3d::pipelines::integration::ScalableTSDFVolume;
  using open3d::pipelines::integration::TSDFVolumeColorType;
  std::unique_ptr<ScalableTSDFVolume> volume;
  FrameTimes times;
  for (auto _ : state) {
    state.PauseTiming();
    volume = std::make_unique<ScalableTSDFVolume>(voxel, 3 * voxel, TSDFVolumeColorType::NoColor);
    times.clear();
    state.ResumeTiming();
    for (std::size_t i = 0; i < images.size(); ++i)
      times.time([&] { volume->Integrate(images[i], intrinsic, extrinsics[i]); });
  }
  frameCounters(state, times, threads);
  static std::map<int, std::size_t> surface_points;
  if (!surface_points.contains(static_cast<int>(state.range(0))))
    surface_points[static_cast<int>(state.range(0))] = volume->ExtractPointCloud()->points_.size();
  const double res = volume->volume_unit_resolution_;
  std::size_t observed = 0;
  for (const auto& [index, unit] : volume->volume_units_)
    for (const auto& v : unit.volume_->voxels_)
      observed += v.weight_ > 0 ? 1 : 0;
  state.counters["blocks"] = static_cast<double>(volume->volume_units_.size());
  state.counters["allocated_voxels"] =
      static_cast<double>(volume->volume_units_.size()) * res * res * res;
  state.counters["observed_voxels"] = static_cast<double>(observed);
  state.counters["surface_points"] =
      static_cast<double>(surface_points[static_cast<int>(state.range(0))]);
  // The voxel arrays alone (Open3D's voxel also keeps its grid index and a colour).
  state.counters["MB"] = static_cast<double>(volume->volume_units_.size()) * res * res * res *
                         sizeof(open3d::geometry::TSDFVoxel) / 1e6;
  unsetenv("OMP_NUM_THREADS");
  omp_set_num_threads(omp_get_num_procs());
}

void voxelsAndThreads(benchmark::internal::Benchmark* b) {
  b->ArgNames({"voxel_mm", "threads"});
  for (int voxel_mm : {20, 10})
    for (int threads : {1, 2})
      b->Args({voxel_mm, threads});
}

}  // namespace

BENCHMARK(BM_Fuse7ScenesOurs)
    ->Apply(voxelsAndThreads)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Fuse7ScenesOpen3D)
    ->Apply(voxelsAndThreads)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_MAIN();
