// Reader throughput: how fast a campaign's frames come off the disk (page cache warm).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#ifdef SHAFTWATCH_HAVE_PCL_IO
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>
#endif

#include "core/io/PointCloudIO.h"
#include "core/util/FileIO.h"

namespace {

std::filesystem::path makeCloud(sw::PlyEncoding encoding, std::size_t n, const char* name) {
  const auto path = std::filesystem::temp_directory_path() / name;
  if (std::filesystem::exists(path)) return path;
  sw::PointCloud cloud;
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-3, 3);
  for (std::size_t i = 0; i < n; ++i)
    cloud.points.emplace_back(u(rng), u(rng), u(rng));
  cloud.intensity.assign(n, 0.5f);
  sw::PlyWriteOptions o;
  o.encoding = encoding;
  sw::writePly(path, cloud, o);
  return path;
}

void readPly(benchmark::State& state, sw::PlyEncoding encoding, const char* name) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const auto path = makeCloud(encoding, n, name);
  for (auto _ : state) {
    const sw::PointCloud c = sw::readPointCloud(path);
    benchmark::DoNotOptimize(c.points.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() *
                          static_cast<std::int64_t>(std::filesystem::file_size(path)));
}

void BM_ReadPlyBinary(benchmark::State& state) {
  readPly(state, sw::PlyEncoding::BinaryLittleEndian, "shaftwatch-bench-1m.ply");
}
void BM_ReadPlyAscii(benchmark::State& state) {
  readPly(state, sw::PlyEncoding::Ascii, "shaftwatch-bench-1m-ascii.ply");
}

#ifdef SHAFTWATCH_HAVE_PCL_IO
// The peer: PCL 1.13's PLY reader on the same file, into PointXYZI (the same fields).
void readPlyPcl(benchmark::State& state, sw::PlyEncoding encoding, const char* name) {
  const auto path = makeCloud(encoding, static_cast<std::size_t>(state.range(0)), name);
  for (auto _ : state) {
    pcl::PointCloud<pcl::PointXYZI> cloud;
    if (pcl::io::loadPLYFile(path.string(), cloud) != 0) state.SkipWithError("PCL failed");
    benchmark::DoNotOptimize(cloud.points.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
void BM_ReadPlyBinaryPcl(benchmark::State& state) {
  readPlyPcl(state, sw::PlyEncoding::BinaryLittleEndian, "shaftwatch-bench-1m.ply");
}
void BM_ReadPlyAsciiPcl(benchmark::State& state) {
  readPlyPcl(state, sw::PlyEncoding::Ascii, "shaftwatch-bench-1m-ascii.ply");
}
#endif

}  // namespace

BENCHMARK(BM_ReadPlyBinary)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadPlyAscii)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
#ifdef SHAFTWATCH_HAVE_PCL_IO
BENCHMARK(BM_ReadPlyBinaryPcl)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadPlyAsciiPcl)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
#endif
BENCHMARK_MAIN();
