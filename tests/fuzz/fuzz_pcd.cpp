// libFuzzer target for the PCD reader, including its LZF decompressor (docs/fuzzing.md).
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/io/PointCloudIO.h"
#include "core/util/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  try {
    const sw::PointCloud cloud = sw::parsePcd(bytes, "fuzz.pcd");
    // Whatever parses is consistent: attributes empty or one per point, and no point with a
    // non-finite coordinate survives (those are dropped).
    if (cloud.hasIntensity() && cloud.intensity.size() != cloud.size()) __builtin_trap();
    if (cloud.hasColor() && cloud.rgb.size() != cloud.size()) __builtin_trap();
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (!cloud.absolute(i).allFinite()) __builtin_trap();
  } catch (const sw::InputError&) {
  }
  return 0;
}
