// libFuzzer target for the LAS reader (docs/fuzzing.md).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/io/PointCloudIO.h"
#include "core/util/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  try {
    const sw::PointCloud cloud = sw::parseLas(bytes, "fuzz.las");
    // Whatever parses is consistent: one intensity per point, colour empty or one per point,
    // and every stored coordinate finite.
    if (cloud.intensity.size() != cloud.size()) __builtin_trap();
    if (cloud.hasColor() && cloud.rgb.size() != cloud.size()) __builtin_trap();
    if (!cloud.origin.allFinite()) __builtin_trap();
    for (const auto& p : cloud.points)
      if (!p.allFinite()) __builtin_trap();
  } catch (const sw::InputError&) {
  }
  return 0;
}
