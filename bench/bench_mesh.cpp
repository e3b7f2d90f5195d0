// Mesh extraction speed on a shaft-wall volume: radius 2.3 m, 5 m tall, 2 cm voxels, written from
// the analytic signed distance with the fusion defaults (truncation and free-space band 6 cm, so
// blocks exist only along the wall). "voxels_per_second" counts every voxel of every allocated
// block (blocks * 512 / time), the figure the target of 100 M voxels/s refers to.
#include <benchmark/benchmark.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>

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

void report(benchmark::State& state, const sw::TsdVolume& volume, std::size_t triangles) {
  state.counters["voxels_per_second"] =
      benchmark::Counter(static_cast<double>(volume.blockCount() * sw::kBlockVoxels),
                         benchmark::Counter::kIsIterationInvariantRate);
  state.counters["blocks"] = static_cast<double>(volume.blockCount());
  state.counters["triangles"] = static_cast<double>(triangles);
}

void BM_MeshShaftWall(benchmark::State& state) {
  const sw::TsdVolume& volume = shaftWall();
  std::size_t triangles = 0;
  for (auto _ : state) {
    const sw::TriangleMesh mesh = sw::extractMesh(volume);
    triangles = mesh.triangles.size();
    benchmark::DoNotOptimize(mesh.vertices.data());
  }
  report(state, volume, triangles);
}

void BM_MeshShaftWallOneThread(benchmark::State& state) {
  const sw::TsdVolume& volume = shaftWall();
  tbb::task_arena arena(1);
  std::size_t triangles = 0;
  for (auto _ : state) {
    arena.execute([&] {
      const sw::TriangleMesh mesh = sw::extractMesh(volume);
      triangles = mesh.triangles.size();
      benchmark::DoNotOptimize(mesh.vertices.data());
    });
  }
  report(state, volume, triangles);
}

void BM_SurfacePointsShaftWallOneThread(benchmark::State& state) {
  const sw::TsdVolume& volume = shaftWall();
  tbb::task_arena arena(1);
  std::size_t points = 0;
  for (auto _ : state) {
    arena.execute([&] {
      const sw::SurfacePoints sp = sw::extractSurfacePoints(volume);
      points = sp.points.size();
      benchmark::DoNotOptimize(sp.points.data());
    });
  }
  report(state, volume, 0);
  state.counters["points"] = static_cast<double>(points);
}

}  // namespace

BENCHMARK(BM_MeshShaftWall)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MeshShaftWallOneThread)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SurfacePointsShaftWallOneThread)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
