// Volume file throughput (docs/volume-format.md): saving and reopening a shaft-sized volume, and
// the CRC-32C under both. The volume is a cylinder wall of radius 2.3 m, 40 m tall, at 2 cm
// voxels, with the band from the truncation behind the wall to the free-space band in front of it
// observed, as a fusion of a shaft survey leaves it.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <streambuf>
#include <vector>

#include "core/tsd/VolumeFile.h"
#include "core/util/Checksum.h"

namespace {

namespace fs = std::filesystem;

constexpr double kRadius = 2.3;   // m
constexpr double kHeight = 40.0;  // m, from the collar down

sw::TsdVolume makeShaft() {
  sw::VolumeConfig c;
  c.voxel_size_m = 0.02;
  c.truncation_m = 0.06;
  c.free_space_m = 0.5;  // carving band in front of the wall; gives about 100k blocks
  c.max_weight = 64;
  sw::TsdVolume v(c, Eigen::Vector3d(654'000.0, 5'712'000.0, 0.0));
  const double block_m = c.voxel_size_m * sw::kBlockSide;
  const int reach = static_cast<int>(std::ceil((kRadius + c.truncation_m) / block_m)) + 1;
  const int layers = static_cast<int>(std::ceil(kHeight / block_m));
  for (int bz = -layers; bz < 0; ++bz)
    for (int by = -reach; by <= reach; ++by)
      for (int bx = -reach; bx <= reach; ++bx) {
        // Skip blocks whose centre is far from the band (a block's half-diagonal is < 0.14 m).
        const double r_centre = std::hypot((bx + 0.5) * block_m, (by + 0.5) * block_m);
        const double sd_centre = kRadius - r_centre;  // > 0 inside the shaft: free space
        if (sd_centre < -c.truncation_m - 0.14 || sd_centre > c.free_space_m + 0.14) continue;
        sw::VoxelBlock block{};
        bool any = false;
        for (int i = 0; i < sw::kBlockVoxels; ++i) {
          const sw::VoxelIndex x = sw::voxelInBlock({bx, by, bz}, i);
          const double sd = kRadius - std::hypot(x.x * c.voxel_size_m, x.y * c.voxel_size_m);
          if (sd < -c.truncation_m || sd > c.free_space_m) continue;
          const double tsd = std::clamp(sd / c.truncation_m, -1.0, 1.0);
          block[static_cast<std::size_t>(i)] =
              sw::Voxel{static_cast<std::int16_t>(std::lround(tsd * 32767.0)),
                        static_cast<std::uint16_t>(1 + (x.z & 63))};
          any = true;
        }
        if (any) v.block(v.allocate({bx, by, bz})) = block;
      }
  return v;
}

const sw::TsdVolume& shaft() {
  static const sw::TsdVolume volume = makeShaft();
  return volume;
}

fs::path shaftFile() {
  static const fs::path path = [] {
    const fs::path p = fs::temp_directory_path() / "shaftwatch-bench-shaft.swvol";
    sw::saveVolume(p, shaft());
    return p;
  }();
  return path;
}

// Counts and drops the bytes: the stream side of writing without the disk.
class DiscardBuffer : public std::streambuf {
 protected:
  int_type overflow(int_type c) override { return traits_type::not_eof(c); }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

std::int64_t fileBytes() {
  return static_cast<std::int64_t>(fs::file_size(shaftFile()));
}

void BM_WriteVolumeStream(benchmark::State& state) {
  const sw::TsdVolume& v = shaft();
  for (auto _ : state) {
    DiscardBuffer buffer;
    std::ostream out(&buffer);
    sw::writeVolume(out, v);
  }
  state.counters["blocks"] = static_cast<double>(v.blockCount());
  state.SetBytesProcessed(state.iterations() * fileBytes());
}

// saveVolume as `fuse` calls it: temporary file, fsync, rename. Includes the disk.
void BM_SaveVolumeFile(benchmark::State& state) {
  const sw::TsdVolume& v = shaft();
  const fs::path p = fs::temp_directory_path() / "shaftwatch-bench-save.swvol";
  for (auto _ : state)
    sw::saveVolume(p, v);
  state.SetBytesProcessed(state.iterations() * fileBytes());
  fs::remove(p);
}

// loadVolume from the page cache (warm): mmap, checks, CRC, copy into blocks.
void BM_LoadVolumeFile(benchmark::State& state) {
  const fs::path p = shaftFile();
  if (!sw::loadVolume(p).volume.identical(shaft())) state.SkipWithError("round trip differs");
  for (auto _ : state) {
    const sw::LoadedVolume loaded = sw::loadVolume(p);
    benchmark::DoNotOptimize(loaded.volume.blockCount());
  }
  state.counters["blocks"] = static_cast<double>(shaft().blockCount());
  state.SetBytesProcessed(state.iterations() * fileBytes());
}

// The floor under loading: allocating the same blocks in an empty volume, without any file.
// TsdVolume zeroes each new chunk of 1024 blocks, and the first touch of that memory costs page
// faults; loading pays the same before it copies a single voxel.
void BM_AllocateBlocksOnly(benchmark::State& state) {
  const sw::TsdVolume& v = shaft();
  for (auto _ : state) {
    sw::TsdVolume fresh(v.config(), v.origin());
    for (const sw::BlockIndex& b : v.blockIndices())
      fresh.allocate(b);
    benchmark::DoNotOptimize(fresh.blockCount());
  }
  state.SetBytesProcessed(state.iterations() * fileBytes());
}

std::vector<std::byte> someBytes() {
  std::vector<std::byte> data(std::size_t{64} << 20);
  for (std::size_t i = 0; i < data.size(); ++i)
    data[i] = static_cast<std::byte>((i * 2654435761u) >> 13);
  return data;
}

void BM_Crc32c(benchmark::State& state) {
  const std::vector<std::byte> data = someBytes();
  for (auto _ : state)
    benchmark::DoNotOptimize(sw::crc32c(data));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(data.size()));
}

void BM_Crc32cPortable(benchmark::State& state) {
  const std::vector<std::byte> data = someBytes();
  for (auto _ : state)
    benchmark::DoNotOptimize(sw::crc32cPortable(data));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(data.size()));
}

}  // namespace

BENCHMARK(BM_WriteVolumeStream)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SaveVolumeFile)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LoadVolumeFile)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_AllocateBlocksOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Crc32c)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Crc32cPortable)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
