#pragma once
// The volume file, extension .swvol (docs/volume-format.md): a versioned little-endian binary file
// holding a TsdVolume with its voxel size, truncation, conventions and a CRC-32C, so that a fused
// campaign reopens in a fraction of the fusion time.
//
// Layout: 8 magic bytes "SWTSDVOL", u32 format version, u32 header length, a JSON header, one
// record per block (int32 bx, by, bz; 512 voxels of int16 tsd_q + uint16 weight; 512 x 3 uint8
// colour when the volume keeps colour), in version 2 the free-space bricks (FreeSpace.h), and a
// trailer (u64 block count, u32 CRC-32C of every byte
// before the CRC). Writers store blocks in ascending (bz, by, bx) order, so one volume content
// always gives the same bytes; readers accept any order.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <span>
#include <string>

#include "core/tsd/TsdVolume.h"
#include "core/util/Progress.h"

namespace sw {

inline constexpr std::uint32_t kVolumeFormatVersion = 2;  // the newest version this build reads
inline constexpr const char* kVolumeFileExtension = ".swvol";

// Descriptive metadata stored with a volume; not needed to use it.
struct VolumeInfo {
  std::string source;      // what was fused, e.g. the campaign path or name
  std::string created_by;  // "shaftwatch 0.1.0"
  // Further optional top-level header keys, kept on a round trip. Must be an object and must not
  // use a key of the format itself ("origin", "block_count", ...): saving throws
  // std::invalid_argument then, before anything is written.
  nlohmann::json extra = nlohmann::json::object();
};

struct LoadedVolume {
  TsdVolume volume;
  VolumeInfo info;
};

// Writes atomically (writeFileAtomically): a half-written file never replaces a good one, also
// when writing fails or `progress` cancels (Cancelled propagates, the old file stays).
void saveVolume(const std::filesystem::path& path, const TsdVolume& volume,
                const VolumeInfo& info = {}, Progress& progress = NullProgress::instance());

// The bytes of a volume file, streamed block by block into `out` (saveVolume's body). Throws
// std::runtime_error when the stream fails.
void writeVolume(std::ostream& out, const TsdVolume& volume, const VolumeInfo& info = {},
                 Progress& progress = NullProgress::instance());

// Throws InputError naming the file and the problem for anything that is not a complete, intact
// volume file of a version this build understands (the checks are listed in
// docs/volume-format.md). Memory-maps the file and copies voxels straight into the blocks.
LoadedVolume loadVolume(const std::filesystem::path& path,
                        Progress& progress = NullProgress::instance());

// The same from memory; `name` appears in messages (used by the fuzzer and the tests).
LoadedVolume parseVolume(std::span<const std::byte> bytes, const std::string& name);

// True when the file starts with the volume file's magic bytes (for `info` dispatch). False for
// anything unreadable, never throws.
bool looksLikeVolumeFile(const std::filesystem::path& path);

}  // namespace sw
