// Mesh extraction speed on a shaft-wall volume: radius 2.3 m, 5 m tall, 2 cm voxels, written from
// the analytic signed distance with the fusion defaults (truncation and free-space band 6 cm, so
// blocks exist only along the wall). "voxels_per_second" counts every voxel of every allocated
// block (blocks * 512 / time), the figure the target of 100 M voxels/s refers to.
#include <benchmark/benchmark.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <limits>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "core/tsd/Mesh.h"

namespace {

const sw::TsdVolume& shaftWall() {
  static const sw::TsdVolume volume = [] {
    constexpr double kRadius = 2.3, kHeight = 5.0;
    sw::VolumeConfig config;  // 2 cm voxels, 6 cm truncation and free-space band
    sw::TsdVolume v(config, Eigen::Vector3d(0.0, 0.0, 0.0));
    const double h = config.voxel_size_m, band = config.free_space_m;
    const int reach = static_cast<int>(std::ceil((kRadius + band) / h / sw::kBlockSide)) + 1;
    const int layers = static_cast<int>(std::ceil(kHeight / h / sw::kBlockSide));
    for (int bz = -layers; bz < 0; ++bz)
      for (int by = -reach; by <= reach; ++by)
        for (int bx = -reach; bx <= reach; ++bx) {
          const sw::BlockIndex b{bx, by, bz};
          sw::VoxelBlock voxels{};
          bool any = false;
          for (int i = 0; i < sw::kBlockVoxels; ++i) {
            const sw::VoxelIndex vi = sw::voxelInBlock(b, i);
            const double sd = kRadius - std::hypot(h * vi.x + 0.0037, h * vi.y - 0.0051);
            if (sd < -config.truncation_m || sd > band) continue;
            const double tsd = std::clamp(sd / config.truncation_m, -1.0, 1.0);
            voxels[static_cast<std::size_t>(i)] = {
                static_cast<std::int16_t>(std::lround(tsd * double{sw::Voxel::kScale})), 8};
            any = true;
          }
          if (any) v.block(v.allocate(b)) = voxels;
        }
    return v;
  }();
  return volume;
}

// glibc hands large freed blocks back to the kernel, so every iteration first-touches fresh pages
// for its output (an 11 MB mesh here, about 2,900 faults per call). On the shared VM a fault
// costs about 10 us (bare metal: well under 1 us), which is more than the extraction itself. The
// "Warm" variants keep freed memory in the process (they run after the cold ones, and the setting
// stays), so they measure the extraction; the cold ones measure what a one-shot command sees.
void keepFreedMemory() {
#ifdef __GLIBC__
  static const bool once = [] {
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
    return true;
  }();
  (void)once;
#endif
}

template <typename Extract>
void run(benchmark::State& state, bool one_thread, bool warm, Extract&& extract) {
  if (warm) keepFreedMemory();
  const sw::TsdVolume& volume = shaftWall();
  tbb::task_arena arena(one_thread ? 1 : tbb::task_arena::automatic);
  std::size_t n = 0;
  for (auto _ : state)
    arena.execute([&] { n = extract(volume); });
  state.counters["voxels_per_second"] =
      benchmark::Counter(static_cast<double>(volume.blockCount() * sw::kBlockVoxels),
                         benchmark::Counter::kIsIterationInvariantRate);
  state.counters["blocks"] = static_cast<double>(volume.blockCount());
  state.counters["output"] = static_cast<double>(n);  // triangles or points
}

std::size_t mesh(const sw::TsdVolume& volume) {
  const sw::TriangleMesh m = sw::extractMesh(volume);
  benchmark::DoNotOptimize(m.vertices.data());
  return m.triangles.size();
}

std::size_t points(const sw::TsdVolume& volume) {
  const sw::SurfacePoints p = sw::extractSurfacePoints(volume);
  benchmark::DoNotOptimize(p.points.data());
  return p.points.size();
}

void BM_MeshShaftWall(benchmark::State& s) {
  run(s, false, false, mesh);
}
void BM_MeshShaftWallOneThread(benchmark::State& s) {
  run(s, true, false, mesh);
}
void BM_SurfacePointsShaftWallOneThread(benchmark::State& s) {
  run(s, true, false, points);
}
void BM_MeshShaftWallWarm(benchmark::State& s) {
  run(s, false, true, mesh);
}
void BM_MeshShaftWallOneThreadWarm(benchmark::State& s) {
  run(s, true, true, mesh);
}
void BM_SurfacePointsShaftWallOneThreadWarm(benchmark::State& s) {
  run(s, true, true, points);
}

}  // namespace

// Real time: the default variants run on several threads.
BENCHMARK(BM_MeshShaftWall)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MeshShaftWallOneThread)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SurfacePointsShaftWallOneThread)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MeshShaftWallWarm)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MeshShaftWallOneThreadWarm)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SurfacePointsShaftWallOneThreadWarm)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
