// Frame alignment side by side with PCL 1.13's GICP and point-to-point ICP (issue 4;
// docs/performance.md, "Alignment"), on the same frames in the same run, and the cost of a whole
// campaign.
//
// Frames: the demo preset (seed 1) is simulated into a temporary directory and read back as a
// user's campaigns would be. Current frames 8..38 (31 frames, 5 m to 20 m below the collar,
// about 20k points each) are aligned; each starts from its target pose (truth.json
// current_T_world_sensor_in_ref) perturbed by 12 cm along a seeded random direction and 2 degrees
// about a seeded random axis ("tilted"), or 2 degrees about the world z axis only ("yaw", what
// navigation drift does). Errors are taken against the target: the sensor position (mm) and the
// angle of R_est^T R_target (degrees).
//
//  - Ours: alignFrame against the reference campaign fused by fuseCampaign (2 cm, defaults), from
//    PointsModel::measurements() of the raw frame (built before the timing, a copy of the points).
//    The prior is the first frame's of alignCampaign: 10 degrees and 1 m per axis.
//    "6dof" is FrameAlignConfig::hold_tilt = false (like PCL), "hold_tilt" our default.
//  - PCL: target = the points of the reference frames within +-4 m of the frame's target depth,
//    each moved into the reference world by its T_world_sensor, relative to the volume's origin
//    (float keeps sub-millimetres there), then pcl::VoxelGrid with a 5 cm leaf. Source = the
//    current frame in its sensor frame, VoxelGrid 5 cm. Guess = the same start pose as ours.
//    The target's kd-tree and (GICP) covariances are built before the timing, since ours gets its
//    model ready-made too; BM_PclTargetPrep times that part alone. The timed part is
//    setInputSource/Target + align: the source kd-tree, the source covariances (GICP) and the
//    iterations.
//    GICP: PCL's defaults (k = 20, 200 outer iterations, epsilons 5e-4 / 2e-3) except a maximum
//    correspondence distance of 0.5 m (about 4x the offset; the default is 5 m).
//    ICP: point-to-point (SVD), 100 iterations, transformation epsilon 1e-8, 0.5 m.
//    "GICP tight": GICP with translation and rotation epsilons of 1e-6, to see whether the
//    defaults stop it early.
//    PCL 1.13's GICP and ICP have no threads; they run once, with 1 thread. ICP, which takes
//    seconds a frame, runs one repetition and the tilted scenario only.
//  - Threads: ours under tbb::global_control(max_allowed_parallelism, 1 or 2).
//  - One iteration aligns all 31 frames and times each call alone (manual time = their sum).
//    Counters: ms_per_frame (median frame, wall), cpu_ms_per_frame (median frame, process CPU
//    time: the steadier figure on a shared machine with one thread; with two, both threads'
//    work), ms_per_frame_mean, err_t_median_mm, err_t_max_mm,
//    err_r_median_deg, err_r_max_deg, and the points each method used. The repetitions of every
//    case are interleaved at random unless --benchmark_enable_random_interleaving is given, so
//    load from other work falls on all methods alike. A table with the ratios follows the run;
//    --print-frames also prints every frame's error to stderr.
//
// Whole campaign (a separate process, so that /usr/bin/time -v sees only it):
//   bench_align --simulate PRESET DIR            writes a simulation (as `shaftwatch simulate`)
//   bench_align --align-campaign DIR [--threads N] [--out FILE.json]
//       fuses DIR/reference (fuseCampaign defaults), aligns DIR/current with alignCampaign
//       (AlignConfig defaults) and prints wall times, peak RSS after each step (getrusage) and
//       the pose errors against DIR/truth.json.

// GCC 12 reports a false -Warray-bounds in Eigen's umeyama (PCL's SVD step of ICP) against
// xmmintrin.h, which the first Eigen include brings in; so the pragma comes before every include.
#pragma GCC diagnostic ignored "-Warray-bounds"
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "core/align/CampaignAlignment.h"
#include "core/align/FrameAlignment.h"
#include "core/campaign/Campaign.h"
#include "core/campaign/CampaignCheck.h"
#include "core/sim/Presets.h"
#include "core/sim/Random.h"
#include "core/sim/Simulator.h"
#include "core/sim/Truth.h"
#include "core/tsd/Fusion.h"
#include "core/tsd/SensorModel.h"
#include "core/util/FileIO.h"

#if SHAFTWATCH_HAVE_PCL_REGISTRATION
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>
#endif

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kDeg = std::numbers::pi / 180;
constexpr std::size_t kFirstFrame = 8, kLastFrame = 38;  // demo: 5 m .. 20 m depth
constexpr double kOffsetM = 0.12, kOffsetDeg = 2.0;
constexpr std::uint64_t kPerturbationSeed = 4;
constexpr double kCropHalfM = 4.0;  // PCL target: reference frames within this depth
constexpr float kLeafM = 0.05f;     // PCL VoxelGrid leaf, target and source
constexpr double kMaxCorrespondenceM = 0.5;

enum class Method { Ours6Dof, OursHoldTilt, PclGicp, PclIcp, PclGicpTight };
enum class Scenario { Tilted, Yaw };

const char* methodName(Method m) {
  switch (m) {
    case Method::Ours6Dof:
      return "ours 6dof";
    case Method::OursHoldTilt:
      return "ours hold_tilt";
    case Method::PclGicp:
      return "PCL GICP";
    case Method::PclIcp:
      return "PCL ICP";
    case Method::PclGicpTight:
      return "PCL GICP tight";
  }
  return "?";
}
const char* scenarioName(Scenario s) {
  return s == Scenario::Tilted ? "tilted" : "yaw";
}

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// CPU time of the whole process, seconds: on a shared machine the steadier figure for one
// thread; with two it is the work of both.
double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double translationError(const sw::Pose& a, const sw::Pose& b) {
  return (a.translation() - b.translation()).norm();
}
double rotationErrorDeg(const sw::Pose& a, const sw::Pose& b) {
  return sw::rotationAngle(a.inverse() * b) / kDeg;
}

Eigen::Vector3d randomUnit(sw::sim::Rng& rng) {
  return Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
}

// A simulation in a fresh temporary directory, removed again when done.
class TempSimulation {
 public:
  explicit TempSimulation(const sw::sim::SimConfig& config)
      : dir_(fs::temp_directory_path() / ("bench_align_" + std::to_string(::getpid()))) {
    fs::remove_all(dir_);
    sw::sim::simulate(config, dir_);
  }
  ~TempSimulation() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  TempSimulation(const TempSimulation&) = delete;
  TempSimulation& operator=(const TempSimulation&) = delete;
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
};

#if SHAFTWATCH_HAVE_PCL_REGISTRATION
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using KdTree = pcl::search::KdTree<pcl::PointXYZ>;

// Exposes GICP's own covariance estimate, so the target's can be made before the timing.
class Gicp : public pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> {
 public:
  using pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>::computeCovariances;
};

Cloud::Ptr voxelDownsample(const Cloud::Ptr& cloud) {
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setLeafSize(kLeafM, kLeafM, kLeafM);
  grid.setInputCloud(cloud);
  auto out = std::make_shared<Cloud>();
  grid.filter(*out);
  return out;
}

// A frame's PCL target with what a user would build once per map and reuse.
struct PclTarget {
  Cloud::Ptr cloud;
  KdTree::Ptr tree;
  std::shared_ptr<Gicp::MatricesVector> covariances;
  std::size_t raw_points = 0;
};
#endif

// Everything the cases share, made once before any timing.
struct Scene {
  std::vector<std::size_t> frames;  // current frame indices
  std::vector<sw::Pose> target;     // current_T_world_sensor_in_ref of each
  std::map<Scenario, std::vector<sw::Pose>> start;
  std::optional<sw::TsdVolume> model;
  std::optional<sw::RaycastIndex> model_index;  // built once, as alignCampaign does
  std::vector<sw::Measurements> measurements;
  double model_seconds = 0;
  double measurements_mean = 0;
#if SHAFTWATCH_HAVE_PCL_REGISTRATION
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // world; PCL works in world - origin
  std::vector<Cloud::Ptr> reference_local;           // every reference frame, world - origin
  std::vector<double> reference_depth_m;             // -z of each reference frame's pose
  std::vector<Cloud::Ptr> sources;                   // sensor frame, downsampled
  std::vector<PclTarget> targets;
  double source_points_mean = 0, target_points_mean = 0, target_raw_points_mean = 0;
#endif
};

#if SHAFTWATCH_HAVE_PCL_REGISTRATION
// The reference frames within kCropHalfM of `depth_m`, merged and downsampled, with the kd-tree,
// and GICP's covariances when `covariances` is set.
PclTarget makeTarget(const Scene& s, double depth_m, bool covariances) {
  auto merged = std::make_shared<Cloud>();
  for (std::size_t j = 0; j < s.reference_local.size(); ++j)
    if (std::abs(s.reference_depth_m[j] - depth_m) <= kCropHalfM) *merged += *s.reference_local[j];
  PclTarget t;
  t.raw_points = merged->size();
  t.cloud = voxelDownsample(merged);
  t.tree = std::make_shared<KdTree>();
  t.tree->setInputCloud(t.cloud);
  if (covariances) {
    Gicp gicp;
    t.covariances = std::make_shared<Gicp::MatricesVector>();
    gicp.computeCovariances<pcl::PointXYZ>(t.cloud, t.tree, *t.covariances);
  }
  return t;
}

Cloud::Ptr toPcl(const sw::PointCloud& cloud, const Eigen::Isometry3d& T) {
  auto out = std::make_shared<Cloud>();
  out->reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f p = (T * cloud.absolute(i)).cast<float>();
    out->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  return out;
}
#endif

const Scene& scene() {
  static const Scene s = [] {
    Scene out;
    const TempSimulation sim(sw::sim::presetConfig("demo", 1));
    const sw::Campaign reference = sw::loadCampaign(sim.dir() / "reference");
    const sw::Campaign current = sw::loadCampaign(sim.dir() / "current");
    const sw::sim::Truth truth = sw::sim::loadTruth(sim.dir() / "truth.json");
    const auto t0 = Clock::now();
    sw::FuseConfig fuse;
    out.model.emplace(sw::fuseCampaign(reference, fuse).volume);
    out.model_index.emplace(*out.model);
    out.model_seconds = seconds(t0, Clock::now());
    const auto truncation = static_cast<float>(fuse.volume.truncation_m);

#if SHAFTWATCH_HAVE_PCL_REGISTRATION
    out.origin = out.model->origin();
    const Eigen::Isometry3d T_local_world = sw::localFromWorld(out.origin);
    for (std::size_t j = 0; j < reference.frames.size(); ++j) {
      out.reference_local.push_back(toPcl(sw::readFramePoints(reference, j),
                                          T_local_world * reference.frames[j].T_world_sensor));
      out.reference_depth_m.push_back(-reference.frames[j].T_world_sensor.translation().z());
    }
#endif
    for (std::size_t i = kFirstFrame; i <= kLastFrame && i < current.frames.size(); ++i) {
      out.frames.push_back(i);
      const sw::Pose& target = truth.current_T_world_sensor_in_ref.at(i);
      out.target.push_back(target);
      // One seeded stream per frame: the same offset direction in both scenarios.
      sw::sim::Rng rng(sw::sim::hashSeed(kPerturbationSeed, i));
      const Eigen::Vector3d shift = kOffsetM * randomUnit(rng);
      const Eigen::Vector3d axis = randomUnit(rng);
      const double sign = rng.uniform() < 0.5 ? -1.0 : 1.0;
      for (Scenario sc : {Scenario::Tilted, Scenario::Yaw}) {
        const Eigen::Vector3d a = sc == Scenario::Tilted ? axis : Eigen::Vector3d::UnitZ();
        const double angle = (sc == Scenario::Tilted ? 1.0 : sign) * kOffsetDeg * kDeg;
        // Rotation about the sensor position, world axes.
        sw::Pose start = target;
        start.linear() = Eigen::AngleAxisd(angle, a).toRotationMatrix() * target.linear();
        start.translation() = target.translation() + shift;
        out.start[sc].push_back(start);
      }
      const sw::PointCloud cloud = sw::readFramePoints(current, i);
      out.measurements.push_back(sw::PointsModel(cloud, truncation).measurements());
      out.measurements_mean += static_cast<double>(out.measurements.back().size());
#if SHAFTWATCH_HAVE_PCL_REGISTRATION
      out.sources.push_back(voxelDownsample(toPcl(cloud, Eigen::Isometry3d::Identity())));
      out.source_points_mean += static_cast<double>(out.sources.back()->size());
      out.targets.push_back(makeTarget(out, -target.translation().z(), true));
      out.target_points_mean += static_cast<double>(out.targets.back().cloud->size());
      out.target_raw_points_mean += static_cast<double>(out.targets.back().raw_points);
#endif
    }
    const auto n = static_cast<double>(out.frames.size());
    out.measurements_mean /= n;
#if SHAFTWATCH_HAVE_PCL_REGISTRATION
    out.source_points_mean /= n;
    out.target_points_mean /= n;
    out.target_raw_points_mean /= n;
#endif
    return out;
  }();
  return s;
}

struct FrameResult {
  sw::Pose T_world_sensor = sw::Pose::Identity();
  double seconds = 0, cpu_seconds = 0;
  bool converged = false;
};

FrameResult alignOurs(const Scene& s, std::size_t k, const sw::Pose& start, bool hold_tilt) {
  sw::PosePrior prior;
  prior.T_world_sensor = start;
  prior.information = sw::isotropicInformation(10 * kDeg, 1.0);
  sw::FrameAlignConfig config;
  config.hold_tilt = hold_tilt;
  FrameResult r;
  const double c0 = processCpuSeconds();
  const auto t0 = Clock::now();
  const sw::FrameAlignment a = sw::alignFrame(*s.model_index, s.measurements[k], prior, config);
  r.seconds = seconds(t0, Clock::now());
  r.cpu_seconds = processCpuSeconds() - c0;
  r.T_world_sensor = a.T_world_sensor;
  r.converged = a.converged;
  return r;
}

#if SHAFTWATCH_HAVE_PCL_REGISTRATION
template <class Registration>
FrameResult alignPcl(Registration& reg, const Scene& s, std::size_t k, const sw::Pose& start) {
  const Eigen::Isometry3d T_local_world = sw::localFromWorld(s.origin);
  const Eigen::Matrix4f guess = (T_local_world * start).matrix().cast<float>();
  const PclTarget& target = s.targets[k];
  Cloud aligned;
  FrameResult r;
  const double c0 = processCpuSeconds();
  const auto t0 = Clock::now();
  reg.setInputSource(s.sources[k]);
  reg.setInputTarget(target.cloud);
  reg.setSearchMethodTarget(target.tree, true);  // built before the timing
  if constexpr (std::is_same_v<Registration, Gicp>) reg.setTargetCovariances(target.covariances);
  reg.align(aligned, guess);
  r.seconds = seconds(t0, Clock::now());
  r.cpu_seconds = processCpuSeconds() - c0;
  Eigen::Isometry3d T_local_sensor(reg.getFinalTransformation().template cast<double>());
  // Re-orthonormalise the float rotation before measuring angles of a few millidegrees.
  const Eigen::Quaterniond q(T_local_sensor.linear());
  T_local_sensor.linear() = q.normalized().toRotationMatrix();
  r.T_world_sensor = T_local_world.inverse() * T_local_sensor;
  r.converged = reg.hasConverged();
  return r;
}
#endif

struct CaseSummary {
  std::vector<double> ms_per_frame;      // median frame, one per repetition
  std::vector<double> cpu_ms_per_frame;  // the same for the process CPU time
  double err_t_median_mm = 0, err_t_max_mm = 0, err_r_median_deg = 0, err_r_max_deg = 0;
  std::size_t frames = 0, converged = 0;
};

using CaseKey = std::tuple<Method, Scenario, int>;
std::map<CaseKey, CaseSummary>& summaries() {
  static std::map<CaseKey, CaseSummary> m;
  return m;
}

bool g_print_frames = false;  // --print-frames: each frame's error, to stderr

void BM_AlignFrames(benchmark::State& state) {
  const auto method = static_cast<Method>(state.range(0));
  const auto scenario = static_cast<Scenario>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  const Scene& s = scene();
  const std::vector<sw::Pose>& start = s.start.at(scenario);
  std::vector<FrameResult> results(s.frames.size());
  for (auto _ : state) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(threads));
#if SHAFTWATCH_HAVE_PCL_REGISTRATION
    Gicp gicp;
    gicp.setMaxCorrespondenceDistance(kMaxCorrespondenceM);
    Gicp gicp_tight;
    gicp_tight.setMaxCorrespondenceDistance(kMaxCorrespondenceM);
    gicp_tight.setTransformationEpsilon(1e-6);
    gicp_tight.setRotationEpsilon(1e-6);
    pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
    icp.setMaxCorrespondenceDistance(kMaxCorrespondenceM);
    icp.setMaximumIterations(100);
    icp.setTransformationEpsilon(1e-8);
#endif
    double total = 0;
    for (std::size_t k = 0; k < s.frames.size(); ++k) {
      switch (method) {
        case Method::Ours6Dof:
          results[k] = alignOurs(s, k, start[k], false);
          break;
        case Method::OursHoldTilt:
          results[k] = alignOurs(s, k, start[k], true);
          break;
#if SHAFTWATCH_HAVE_PCL_REGISTRATION
        case Method::PclGicp:
          results[k] = alignPcl(gicp, s, k, start[k]);
          break;
        case Method::PclIcp:
          results[k] = alignPcl(icp, s, k, start[k]);
          break;
        case Method::PclGicpTight:
          results[k] = alignPcl(gicp_tight, s, k, start[k]);
          break;
#else
        default:
          state.SkipWithError("built without PCL registration");
          return;
#endif
      }
      total += results[k].seconds;
    }
    state.SetIterationTime(total);
  }
  std::vector<double> ms, cpu_ms, et, er;
  std::size_t converged = 0;
  for (std::size_t k = 0; k < results.size(); ++k) {
    ms.push_back(results[k].seconds * 1e3);
    cpu_ms.push_back(results[k].cpu_seconds * 1e3);
    et.push_back(translationError(results[k].T_world_sensor, s.target[k]) * 1e3);
    er.push_back(rotationErrorDeg(results[k].T_world_sensor, s.target[k]));
    converged += results[k].converged ? 1 : 0;
    if (g_print_frames) {
      const Eigen::Vector3d d = results[k].T_world_sensor.translation() - s.target[k].translation();
      std::fprintf(stderr, "%s %s frame %zu: %.1f ms  dt %.1f %.1f %.1f mm  %.3f deg\n",
                   methodName(method), scenarioName(scenario), s.frames[k], ms.back(), d.x() * 1e3,
                   d.y() * 1e3, d.z() * 1e3, er.back());
    }
  }
  double mean = 0;
  for (double v : ms)
    mean += v;
  mean /= static_cast<double>(ms.size());
  CaseSummary& sum = summaries()[{method, scenario, threads}];
  sum.ms_per_frame.push_back(median(ms));
  sum.cpu_ms_per_frame.push_back(median(cpu_ms));
  sum.err_t_median_mm = median(et);
  sum.err_t_max_mm = *std::max_element(et.begin(), et.end());
  sum.err_r_median_deg = median(er);
  sum.err_r_max_deg = *std::max_element(er.begin(), er.end());
  sum.frames = results.size();
  sum.converged = converged;

  state.SetLabel(std::string(methodName(method)) + ", " + scenarioName(scenario));
  state.counters["frames"] = static_cast<double>(results.size());
  state.counters["converged"] = static_cast<double>(converged);
  state.counters["ms_per_frame"] = median(ms);
  state.counters["ms_per_frame_mean"] = mean;
  state.counters["ms_per_frame_max"] = *std::max_element(ms.begin(), ms.end());
  state.counters["cpu_ms_per_frame"] = median(cpu_ms);
  state.counters["err_t_median_mm"] = sum.err_t_median_mm;
  state.counters["err_t_max_mm"] = sum.err_t_max_mm;
  state.counters["err_r_median_deg"] = sum.err_r_median_deg;
  state.counters["err_r_max_deg"] = sum.err_r_max_deg;
  const bool ours = method == Method::Ours6Dof || method == Method::OursHoldTilt;
#if SHAFTWATCH_HAVE_PCL_REGISTRATION
  state.counters["source_points"] = ours ? s.measurements_mean : s.source_points_mean;
  if (!ours) state.counters["target_points"] = s.target_points_mean;
#else
  state.counters["source_points"] = ours ? s.measurements_mean : 0.0;
#endif
}

#if SHAFTWATCH_HAVE_PCL_REGISTRATION
// What the timed PCL part leaves out: per frame, cropping and merging the reference frames,
// the VoxelGrid, the target kd-tree and GICP's target covariances (arg 1) or not (arg 0).
void BM_PclTargetPrep(benchmark::State& state) {
  const bool covariances = state.range(0) != 0;
  const Scene& s = scene();
  std::vector<double> ms;
  for (auto _ : state) {
    ms.clear();
    double total = 0;
    for (const sw::Pose& target : s.target) {
      const auto t0 = Clock::now();
      const PclTarget t = makeTarget(s, -target.translation().z(), covariances);
      benchmark::DoNotOptimize(t.cloud->size());
      ms.push_back(seconds(t0, Clock::now()) * 1e3);
      total += ms.back() / 1e3;
    }
    state.SetIterationTime(total);
  }
  state.counters["ms_per_frame"] = median(ms);
  state.counters["target_raw_points"] = s.target_raw_points_mean;
  state.counters["target_points"] = s.target_points_mean;
}
#endif

void printSummary() {
  auto& m = summaries();
  if (m.empty()) return;
  const Scene& s = scene();
  std::printf(
      "\nAlignment of %zu demo frames (%.0f points each), start 12 cm / 2 deg off; fused "
      "reference %.1f s (%zu blocks)\n",
      s.frames.size(), s.measurements_mean, s.model_seconds, s.model->blockCount());
#if SHAFTWATCH_HAVE_PCL_REGISTRATION
  std::printf("PCL: source %.0f points after a %.0f cm VoxelGrid, target %.0f (from %.0f)\n",
              s.source_points_mean, static_cast<double>(kLeafM) * 100.0, s.target_points_mean,
              s.target_raw_points_mean);
#endif
  std::printf("%-9s %-16s %7s %10s %10s %10s %10s %10s %10s %9s %11s %11s\n", "scenario", "method",
              "threads", "ms/frame", "cpu ms", "t med mm", "t max mm", "r med deg", "r max deg",
              "converged", "GICP/this", "(cpu)");
  for (Scenario sc : {Scenario::Tilted, Scenario::Yaw}) {
    const auto gicp = m.find({Method::PclGicp, sc, 1});
    for (const auto& [key, sum] : m) {
      if (std::get<1>(key) != sc) continue;
      const double t = median(sum.ms_per_frame), c = median(sum.cpu_ms_per_frame);
      char ratio[32] = "-", ratio_cpu[32] = "-";
      if (gicp != m.end() && t > 0 && c > 0) {
        std::snprintf(ratio, sizeof ratio, "%.2fx", median(gicp->second.ms_per_frame) / t);
        std::snprintf(ratio_cpu, sizeof ratio_cpu, "%.2fx",
                      median(gicp->second.cpu_ms_per_frame) / c);
      }
      std::printf("%-9s %-16s %7d %10.1f %10.1f %10.2f %10.2f %10.3f %10.3f %6zu/%zu %11s %11s\n",
                  scenarioName(sc), methodName(std::get<0>(key)), std::get<2>(key), t, c,
                  sum.err_t_median_mm, sum.err_t_max_mm, sum.err_r_median_deg, sum.err_r_max_deg,
                  sum.converged, sum.frames, ratio, ratio_cpu);
    }
  }
  std::printf(
      "ms/frame (wall) and cpu ms (process CPU, both threads with 2): the median frame, then the "
      "median over the repetitions (5 unless the case says 1)\n");
}

// ---- whole campaign --------------------------------------------------------------------------

double peakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // KiB on Linux
}

int simulateMain(const std::string& preset, const fs::path& dir) {
  const auto t0 = Clock::now();
  const sw::sim::SimulationSummary s = sw::sim::simulate(sw::sim::presetConfig(preset, 1), dir);
  std::printf("simulated %s: %zu + %zu frames, %.1f s\n", preset.c_str(), s.reference.frames,
              s.current.frames, seconds(t0, Clock::now()));
  return 0;
}

int alignCampaignMain(const fs::path& dir, int threads, const std::string& out_path) {
  std::optional<tbb::global_control> limit;
  if (threads > 0)
    limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  const sw::Campaign reference = sw::loadCampaign(dir / "reference");
  const sw::Campaign current = sw::loadCampaign(dir / "current");
  const auto t0 = Clock::now();
  sw::FuseResult model = sw::fuseCampaign(reference, sw::FuseConfig{});
  const double fuse_s = seconds(t0, Clock::now());
  const double rss_fuse = peakRssMb();
  sw::AlignConfig config;
  config.fuse.origin = model.volume.origin();
  const auto t1 = Clock::now();
  const sw::AlignResult r = sw::alignCampaign(model.volume, current, config);
  const double align_s = seconds(t1, Clock::now());
  const double rss_align = peakRssMb();

  nlohmann::json j = {
      {"machine", std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) + " cores"},
      {"threads", threads > 0 ? threads : static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN))},
      {"frames", r.summary.frames},
      {"reference_frames", reference.frames.size()},
      {"fuse_s", fuse_s},
      {"model_MB", static_cast<double>(model.volume.memoryBytes()) / 1e6},
      {"peak_rss_after_fuse_MB", rss_fuse},
      {"align_s", align_s},
      {"align_ms_per_frame", align_s * 1e3 / static_cast<double>(r.frames.size())},
      {"peak_rss_after_align_MB", rss_align},
      {"converged", r.summary.converged},
      {"degenerate", r.summary.degenerate},
      {"max_correction_m", r.summary.max_correction_m}};
  if (fs::exists(dir / "truth.json")) {
    const sw::sim::Truth truth = sw::sim::loadTruth(dir / "truth.json");
    std::vector<double> et, er, et_before;
    for (const sw::FrameCorrection& f : r.frames) {
      const sw::Pose& target = truth.current_T_world_sensor_in_ref.at(f.index);
      et.push_back(translationError(f.T_world_sensor_corrected, target) * 1e3);
      er.push_back(rotationErrorDeg(f.T_world_sensor_corrected, target));
      et_before.push_back(translationError(f.T_world_sensor_estimated, target));
    }
    j["err_before_max_m"] = *std::max_element(et_before.begin(), et_before.end());
    j["err_t_median_mm"] = median(et);
    j["err_t_max_mm"] = *std::max_element(et.begin(), et.end());
    j["err_r_median_deg"] = median(er);
    j["err_r_max_deg"] = *std::max_element(er.begin(), er.end());
  }
  const std::string text = j.dump(1) + "\n";
  std::fputs(text.c_str(), stdout);
  if (!out_path.empty()) sw::writeTextAtomically(out_path, text);
  return 0;
}

}  // namespace

BENCHMARK(BM_AlignFrames)
    ->ArgNames({"method", "scenario", "threads"})
    // method 0 = ours 6dof, 1 = ours hold_tilt, 2 = PCL GICP, 3 = PCL ICP, 4 = PCL GICP tight;
    // scenario 0 = tilted (random axes), 1 = yaw (world z)
    ->Args({0, 0, 1})
    ->Args({0, 0, 2})
#if SHAFTWATCH_HAVE_PCL_REGISTRATION
    ->Args({2, 0, 1})
#endif
    ->Args({1, 1, 1})
    ->Args({1, 1, 2})
    ->Args({0, 1, 1})
#if SHAFTWATCH_HAVE_PCL_REGISTRATION
    ->Args({2, 1, 1})
#endif
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
#if SHAFTWATCH_HAVE_PCL_REGISTRATION
// Point-to-point ICP takes seconds a frame (it runs its 100 iterations), and GICP with tight
// epsilons (1e-6 for translation and rotation: does GICP stop too early?) most of a second: one
// repetition each, tilted scenario only, to keep the run within minutes.
BENCHMARK(BM_AlignFrames)
    ->ArgNames({"method", "scenario", "threads"})
    ->Args({3, 0, 1})
    ->Args({4, 0, 1})
    ->Iterations(1)
    ->Repetitions(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
#endif
#if SHAFTWATCH_HAVE_PCL_REGISTRATION
BENCHMARK(BM_PclTargetPrep)
    ->ArgName("covariances")
    ->Arg(1)
    ->Arg(0)
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
#endif

int main(int argc, char** argv) {
  try {
    if (argc >= 4 && std::strcmp(argv[1], "--simulate") == 0) return simulateMain(argv[2], argv[3]);
    if (argc >= 3 && std::strcmp(argv[1], "--align-campaign") == 0) {
      int threads = 0;
      std::string out;
      for (int i = 3; i + 1 < argc; i += 2) {
        if (std::strcmp(argv[i], "--threads") == 0) threads = std::atoi(argv[i + 1]);
        if (std::strcmp(argv[i], "--out") == 0) out = argv[i + 1];
      }
      return alignCampaignMain(argv[2], threads, out);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_align: %s\n", e.what());
    return 1;
  }
  // Interleave the repetitions unless told otherwise (see the top of the file).
  std::vector<char*> args(argv, argv + argc);
  bool interleave_given = false;
  for (int i = 1; i < argc; ++i)
    interleave_given |= std::strstr(argv[i], "benchmark_enable_random_interleaving") != nullptr;
  const auto print = std::find_if(args.begin(), args.end(), [](const char* a) {
    return std::strcmp(a, "--print-frames") == 0;
  });
  if (print != args.end()) {
    g_print_frames = true;
    args.erase(print);
  }
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  if (!interleave_given) args.insert(args.begin() + 1, interleave);
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  printSummary();
  return 0;
}
