// TSD engine speed and memory on simulated shaft scans (issue 3; docs/performance.md, "TSD
// engine"). The frames are scans of the demo shaft (seed 1) from their true poses, one every
// 0.5 m of depth, made in memory before any timing.
//
//  - Integration of one 100k-point frame (points sensor, 500 azimuths x 200 elevations, about
//    98k valid points after dropouts) through PointsModel::integrate, in two settings:
//      "Neighbours": the volume already holds the 21 frames from 5 m to 15 m depth, and each
//                    iteration integrates the next of those frames again (so every block exists;
//                    this is the steady state of a campaign, where a new frame mostly overlaps the
//                    frames before it);
//      "Fresh":      each iteration integrates one frame into an empty volume (block allocation
//                    and first touch of the block memory included; the volume is made and
//                    destroyed outside the timing).
//    The time split: PointsModel's constructor (the cube map) and the band allocation of
//    integrate (detail::allocateBands on the filled volume, i.e. the lookups only, along the raw
//    points: an upper bound) are timed alone; the voxel update is the rest.
//  - Raycasting the 100k rays of the middle frame from its pose into the 21 fused frames,
//    through the volume ("index:0") or through a RaycastIndex built once before the timing
//    ("index:1", as the alignment casts); the index's construction is timed alone.
//  - Memory: a 20 m stretch (41 frames at the simulator's default density, 250 x 80 rays, as in
//    the survey presets) fused at 2 cm and 1 cm; TsdVolume::memoryBytes() per metre.
//
// "threads:1" runs inside tbb::task_arena(1); "threads:2" in the default arena (2 cores here).
// Voxel size v: truncation and free-space band 3 v, max weight 32 (the fuse command's defaults).
#include <benchmark/benchmark.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cstddef>
#include <deque>
#include <map>
#include <optional>
#include <vector>

#include "core/sim/Drift.h"
#include "core/sim/Presets.h"
#include "core/sim/Random.h"
#include "core/sim/Sensors.h"
#include "core/sim/ShaftModel.h"
#include "core/tsd/ProjectiveIntegration.h"  // detail::allocateBands, for the time split only
#include "core/tsd/Raycast.h"
#include "core/tsd/SensorModel.h"

namespace {

constexpr double kMB = 1e6;  // bytes, as the fuse command prints them

// Frames of the demo shaft, sensor frame, with their true poses.
struct Stretch {
  std::vector<sw::Pose> T_world_sensor;
  std::vector<sw::PointCloud> clouds;
  std::vector<double> depth_m;  // true depth of each frame below the collar
  Eigen::Vector3d origin_hint = Eigen::Vector3d::Zero();  // world, the first frame's position
};

Stretch scanStretch(int azimuth_count, int elevation_count, std::size_t first, std::size_t last) {
  sw::sim::SimConfig c = sw::sim::presetConfig("demo", 1);
  c.points_azimuth_count = azimuth_count;
  c.points_elevation_count = elevation_count;
  const sw::sim::ShaftModel model = sw::sim::buildShaftModel(c);
  const sw::sim::Trajectory trajectory =
      sw::sim::makeTrajectory(c, sw::sim::makeShaftAxis(c), sw::sim::CampaignRole::Reference);
  const sw::sim::MeasurementModel measurement = sw::sim::MeasurementModel::fromConfig(c);
  Stretch s;
  s.depth_m.assign(trajectory.depth_m.begin() + static_cast<std::ptrdiff_t>(first),
                   trajectory.depth_m.begin() + static_cast<std::ptrdiff_t>(last) + 1);
  s.T_world_sensor.assign(
      trajectory.T_world_sensor_true.begin() + static_cast<std::ptrdiff_t>(first),
      trajectory.T_world_sensor_true.begin() + static_cast<std::ptrdiff_t>(last) + 1);
  s.origin_hint = s.T_world_sensor.front().translation();
  s.clouds.resize(s.T_world_sensor.size());
  tbb::parallel_for(std::size_t{0}, s.clouds.size(), [&](std::size_t i) {
    sw::sim::Rng rng(sw::sim::hashSeed(c.seed, 1, first + i));
    const auto dirs = sw::sim::pointsRayDirections(c, rng);
    s.clouds[i] = sw::sim::scanCloud(model.reference, s.T_world_sensor[i], dirs, measurement, rng);
  });
  return s;
}

// Frames 8..28 of the demo trajectory: 5 m to 15 m depth, 100k rays each.
const Stretch& denseStretch() {
  static const Stretch s = scanStretch(500, 200, 8, 28);
  return s;
}

// Frames 0..40: 1 m to 21 m depth at the default density.
const Stretch& longStretch() {
  static const Stretch s = scanStretch(250, 80, 0, 40);
  return s;
}

sw::VolumeConfig volumeConfig(int voxel_mm) {
  sw::VolumeConfig c;
  c.voxel_size_m = voxel_mm / 1000.0;
  c.truncation_m = 3 * c.voxel_size_m;
  c.free_space_m = c.truncation_m;
  return c;
}

template <class F>
void runWith(int threads, F&& f) {
  if (threads == 1) {
    static tbb::task_arena one(1);
    one.execute(f);
  } else {
    f();
  }
}

struct DenseModels {
  std::deque<sw::PointsModel> models;  // one per frame of denseStretch()
  double points_per_frame = 0;
};

const DenseModels& denseModels(int voxel_mm) {
  static std::map<int, DenseModels> cache;
  auto [it, fresh] = cache.try_emplace(voxel_mm);
  if (fresh) {
    const Stretch& s = denseStretch();
    const auto truncation = static_cast<float>(volumeConfig(voxel_mm).truncation_m);
    for (const sw::PointCloud& cloud : s.clouds) {
      it->second.models.emplace_back(cloud, truncation);
      it->second.points_per_frame += static_cast<double>(cloud.size());
    }
    it->second.points_per_frame /= static_cast<double>(s.clouds.size());
  }
  return it->second;
}

// The dense stretch fused once, frame by frame in order (default arena).
sw::TsdVolume fuseDense(int voxel_mm) {
  const Stretch& s = denseStretch();
  const DenseModels& m = denseModels(voxel_mm);
  sw::TsdVolume volume(volumeConfig(voxel_mm), s.origin_hint);
  for (std::size_t i = 0; i < m.models.size(); ++i)
    m.models[i].integrate(volume, s.T_world_sensor[i]);
  return volume;
}

// Per frame of the dense stretch, integrated alone into an empty volume: blocks touched and
// voxels updated (every updated voxel of an empty volume becomes observed). Means over frames.
struct FrameWork {
  double blocks = 0, voxels_updated = 0;
};

const FrameWork& frameWork(int voxel_mm) {
  static std::map<int, FrameWork> cache;
  auto [it, fresh] = cache.try_emplace(voxel_mm);
  if (fresh) {
    const Stretch& s = denseStretch();
    const DenseModels& m = denseModels(voxel_mm);
    for (std::size_t i = 0; i < m.models.size(); ++i) {
      sw::TsdVolume v(volumeConfig(voxel_mm), s.origin_hint);
      m.models[i].integrate(v, s.T_world_sensor[i]);
      it->second.blocks += static_cast<double>(v.blockCount());
      it->second.voxels_updated += static_cast<double>(v.observedVoxelCount());
    }
    it->second.blocks /= static_cast<double>(m.models.size());
    it->second.voxels_updated /= static_cast<double>(m.models.size());
  }
  return it->second;
}

void integrationCounters(benchmark::State& state, int voxel_mm) {
  const FrameWork& w = frameWork(voxel_mm);
  const double frames = static_cast<double>(state.iterations());
  state.counters["points"] = denseModels(voxel_mm).points_per_frame;
  state.counters["points_per_second"] = benchmark::Counter(
      denseModels(voxel_mm).points_per_frame * frames, benchmark::Counter::kIsRate);
  state.counters["blocks"] = w.blocks;
  state.counters["voxels_visited_per_second"] =
      benchmark::Counter(w.blocks * sw::kBlockVoxels * frames, benchmark::Counter::kIsRate);
  state.counters["voxel_updates_per_second"] =
      benchmark::Counter(w.voxels_updated * frames, benchmark::Counter::kIsRate);
}

void BM_IntegratePoints100kNeighbours(benchmark::State& state) {
  const int voxel_mm = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  static std::map<int, sw::TsdVolume> volumes;
  if (!volumes.contains(voxel_mm)) volumes.emplace(voxel_mm, fuseDense(voxel_mm));
  sw::TsdVolume& volume = volumes.at(voxel_mm);
  const Stretch& s = denseStretch();
  const DenseModels& m = denseModels(voxel_mm);
  std::size_t next = 0;
  for (auto _ : state) {
    const std::size_t i = next++ % m.models.size();
    runWith(threads, [&] { m.models[i].integrate(volume, s.T_world_sensor[i]); });
  }
  integrationCounters(state, voxel_mm);
  state.counters["volume_blocks"] = static_cast<double>(volume.blockCount());
}

void BM_IntegratePoints100kFresh(benchmark::State& state) {
  const int voxel_mm = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const Stretch& s = denseStretch();
  const DenseModels& m = denseModels(voxel_mm);
  sw::TsdVolume volume(volumeConfig(voxel_mm), s.origin_hint);
  std::size_t next = 0;
  for (auto _ : state) {
    const std::size_t i = next++ % m.models.size();
    state.PauseTiming();
    volume = sw::TsdVolume(volumeConfig(voxel_mm), s.origin_hint);
    state.ResumeTiming();
    runWith(threads, [&] { m.models[i].integrate(volume, s.T_world_sensor[i]); });
  }
  integrationCounters(state, voxel_mm);
}

// The cube map alone: PointsModel's constructor on a 100k-point frame (serial code).
void BM_PointsModelBuild100k(benchmark::State& state) {
  const int voxel_mm = static_cast<int>(state.range(0));
  const Stretch& s = denseStretch();
  const auto truncation = static_cast<float>(volumeConfig(voxel_mm).truncation_m);
  std::size_t next = 0;
  double points = 0;
  for (auto _ : state) {
    state.PauseTiming();
    sw::PointCloud cloud = s.clouds[next++ % s.clouds.size()];
    points += static_cast<double>(cloud.size());
    state.ResumeTiming();
    sw::PointsModel model(std::move(cloud), truncation);
    benchmark::DoNotOptimize(model.faceResolution());
  }
  state.counters["points_per_second"] = benchmark::Counter(points, benchmark::Counter::kIsRate);
}

// The first stage of integrate alone, on a volume that already holds every block: the DDA
// along each point's band, the sort of the block keys and the hash lookups. integrate runs it
// on the cube map's pixel means, which are private and fewer than the points, so this run on
// the raw points is an upper bound of that stage.
void BM_AllocateBands100k(benchmark::State& state) {
  const int voxel_mm = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  sw::TsdVolume volume = fuseDense(voxel_mm);
  const Stretch& s = denseStretch();
  std::size_t next = 0, slots = 0;
  for (auto _ : state) {
    const std::size_t i = next++ % s.clouds.size();
    const sw::Pose T_volume_sensor = volume.T_volume_world() * s.T_world_sensor[i];
    runWith(threads, [&] {
      slots += sw::detail::allocateBands(volume, T_volume_sensor, s.clouds[i].points, false).size();
    });
  }
  state.counters["blocks"] = static_cast<double>(slots) /
                             static_cast<double>(std::max<std::int64_t>(state.iterations(), 1));
}

void BM_Raycast100k(benchmark::State& state) {
  const int voxel_mm = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  static std::map<int, sw::TsdVolume> volumes;
  if (!volumes.contains(voxel_mm)) volumes.emplace(voxel_mm, fuseDense(voxel_mm));
  const sw::TsdVolume& volume = volumes.at(voxel_mm);
  const Stretch& s = denseStretch();
  const std::size_t mid = s.clouds.size() / 2;
  const sw::RaySet rays = denseModels(voxel_mm).models[mid].rays();
  // reuse 1: one result for every call, as the alignment keeps one between its stages;
  // reuse 0: a fresh result a call, whose first touch costs page faults.
  const bool reuse = state.range(2) != 0;
  std::optional<sw::RaycastIndex> index;
  if (state.range(3) != 0) index.emplace(volume);
  std::size_t hits = 0;
  sw::RaycastResult r;
  for (auto _ : state) {
    runWith(threads, [&] {
      if (!reuse) r = {};
      if (index)
        sw::raycast(*index, s.T_world_sensor[mid], rays, {}, r);
      else
        sw::raycast(volume, s.T_world_sensor[mid], rays, {}, r);
      hits = r.hits;
      benchmark::DoNotOptimize(r.range_m.data());
    });
  }
  state.counters["rays"] = static_cast<double>(rays.size());
  state.counters["hits"] = static_cast<double>(hits);
  state.counters["rays_per_second"] =
      benchmark::Counter(static_cast<double>(rays.size()) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

// The index alone, on the 21 fused frames (25.5k blocks at 2 cm).
void BM_RaycastIndexBuild(benchmark::State& state) {
  const sw::TsdVolume volume = fuseDense(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const sw::RaycastIndex index(volume);
    benchmark::DoNotOptimize(&index);
  }
  state.counters["blocks"] = static_cast<double>(volume.blockCount());
}

// Fuses the 41 frames of the 20 m stretch into a fresh volume per iteration (default arena),
// and drops the never-observed blocks at the end as fuseCampaign does (blocks_allocated counts
// them before). The figures are for the volume that remains.
// MB_per_m divides the whole volume by the 20 m between the first and the last frame, which
// includes the scanner's reach beyond both ends (about 3.6 m each); MB_per_m_marginal is the
// growth over the second 10 m of frames, which is what a long shaft costs per metre.
void BM_FuseMemory20m(benchmark::State& state) {
  const int voxel_mm = static_cast<int>(state.range(0));
  const Stretch& s = longStretch();
  const auto truncation = static_cast<float>(volumeConfig(voxel_mm).truncation_m);
  std::vector<sw::PointsModel> models;
  models.reserve(s.clouds.size());
  for (const sw::PointCloud& cloud : s.clouds)
    models.emplace_back(cloud, truncation);
  const std::size_t half = models.size() / 2;  // frame 20, 10 m after the first
  std::size_t bytes = 0, bytes_half = 0, blocks = 0, blocks_half = 0, blocks_allocated = 0;
  for (auto _ : state) {
    sw::TsdVolume volume(volumeConfig(voxel_mm), s.origin_hint);
    for (std::size_t i = 0; i < models.size(); ++i) {
      models[i].integrate(volume, s.T_world_sensor[i]);
      if (i == half) {
        state.PauseTiming();
        volume.removeUnobservedBlocks();
        bytes_half = volume.memoryBytes(), blocks_half = volume.blockCount();
        state.ResumeTiming();
      }
    }
    blocks_allocated = volume.blockCount();
    volume.removeUnobservedBlocks();  // as fuseCampaign does at the end
    bytes = volume.memoryBytes();
    blocks = volume.blockCount();
    state.PauseTiming();
    volume = sw::TsdVolume(volumeConfig(voxel_mm));  // free it outside the timing
    state.ResumeTiming();
  }
  const double length = s.depth_m.back() - s.depth_m.front();
  const double second_half = s.depth_m.back() - s.depth_m[half];
  state.counters["frames"] = static_cast<double>(models.size());
  state.counters["blocks"] = static_cast<double>(blocks);
  state.counters["blocks_allocated"] = static_cast<double>(blocks_allocated);
  state.counters["MB"] = static_cast<double>(bytes) / kMB;
  state.counters["MB_per_m"] = static_cast<double>(bytes) / kMB / length;
  state.counters["blocks_per_m"] = static_cast<double>(blocks) / length;
  state.counters["MB_per_m_marginal"] = static_cast<double>(bytes - bytes_half) / kMB / second_half;
  state.counters["blocks_per_m_marginal"] = static_cast<double>(blocks - blocks_half) / second_half;
}

void voxelsAndThreads(benchmark::internal::Benchmark* b) {
  b->ArgNames({"voxel_mm", "threads"});
  for (int voxel_mm : {20, 50})
    for (int threads : {1, 2})
      b->Args({voxel_mm, threads});
}

}  // namespace

BENCHMARK(BM_IntegratePoints100kNeighbours)
    ->Apply(voxelsAndThreads)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_IntegratePoints100kFresh)
    ->Apply(voxelsAndThreads)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_PointsModelBuild100k)
    ->ArgName("voxel_mm")
    ->Arg(20)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_AllocateBands100k)
    ->Apply(voxelsAndThreads)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Raycast100k)
    ->ArgNames({"voxel_mm", "threads", "reuse", "index"})
    ->Args({20, 1, 1, 0})
    ->Args({20, 1, 1, 1})
    ->Args({20, 1, 0, 0})
    ->Args({20, 2, 1, 0})
    ->Args({20, 2, 1, 1})
    ->Args({20, 2, 0, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RaycastIndexBuild)->ArgNames({"voxel_mm"})->Arg(20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FuseMemory20m)
    ->ArgName("voxel_mm")
    ->Arg(20)
    ->Arg(10)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_MAIN();
