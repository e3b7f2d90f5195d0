// libFuzzer target for the volume file reader, parseVolume (docs/volume-format.md,
// docs/fuzzing.md).
//
// The CRC-32C in the trailer makes almost every mutation fail at the checksum, so the fuzzer
// would never reach the block parser (duplicate and out-of-range indices, tsd_q and weight
// checks). Hence: when the lowest bit of the input's last byte is set, the target first writes
// the correct CRC-32C of everything before the last four bytes into those four bytes, as a
// writer would, and then parses. Inputs with that bit clear are parsed as they are, which keeps
// the checksum check itself fuzzed. (The bit belongs to the CRC field, which patching
// overwrites, so both halves of the input space stay reachable.)
//
// A volume that parses must also write back and parse again to an identical volume, and the
// second writing must give the same bytes as the first (the writer is deterministic).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "core/tsd/VolumeFile.h"
#include "core/util/Checksum.h"
#include "core/util/Error.h"

namespace {

std::span<const std::byte> asBytes(const std::string& s) {
  return {reinterpret_cast<const std::byte*>(s.data()), s.size()};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::byte> bytes(size);
  if (size > 0) std::memcpy(bytes.data(), data, size);
  if (size >= 4 && (data[size - 1] & 1u) != 0) {
    const std::uint32_t crc = sw::crc32c(std::span<const std::byte>(bytes).first(size - 4));
    for (int i = 0; i < 4; ++i)  // little-endian, as in the file
      bytes[size - 4 + static_cast<std::size_t>(i)] = static_cast<std::byte>(crc >> (8 * i));
  }
  std::optional<sw::LoadedVolume> loaded;
  try {
    loaded.emplace(sw::parseVolume(bytes, "fuzz/volume.swvol"));
  } catch (const sw::InputError&) {
    return 0;
  }
  // Outside the try: an InputError from our own output is a finding too.
  std::ostringstream first;
  sw::writeVolume(first, loaded->volume, loaded->info);
  const std::string once = first.str();
  const sw::LoadedVolume again = sw::parseVolume(asBytes(once), "fuzz/rewritten.swvol");
  if (!again.volume.identical(loaded->volume)) __builtin_trap();
  std::ostringstream second;
  sw::writeVolume(second, again.volume, again.info);
  if (second.str() != once) __builtin_trap();
  return 0;
}
