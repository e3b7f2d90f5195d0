// libFuzzer target for the PLY reader (ascii and binary) (docs/fuzzing.md).
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/io/PointCloudIO.h"
#include "core/util/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  try {
    const sw::PointCloud c = sw::parsePly(bytes, "fuzz/cloud.ply");
    // Whatever is accepted must be a consistent cloud of finite points.
    if (c.hasIntensity() && c.intensity.size() != c.size()) __builtin_trap();
    if (c.hasColor() && c.rgb.size() != c.size()) __builtin_trap();
    if (!c.origin.allFinite()) __builtin_trap();
    for (const auto& p : c.points)
      if (!p.allFinite()) __builtin_trap();
  } catch (const sw::InputError&) {
  }
  return 0;
}
