#pragma once
// The body shared by the point-cloud fuzz targets: parse arbitrary bytes, accept InputError, and
// trap on anything accepted that is not a consistent cloud (attributes empty or one per point,
// every coordinate finite). Any other exception escapes and is a finding too.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "core/io/PointCloudIO.h"
#include "core/util/Error.h"

namespace sw::fuzz {

using CloudParser = PointCloud (*)(std::span<const std::byte>, const std::string&,
                                   const CloudReadOptions&);

inline int fuzzCloudParser(CloudParser parse, const char* name, const std::uint8_t* data,
                           std::size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  try {
    const PointCloud c = parse(bytes, name, {});
    if (c.hasIntensity() && c.intensity.size() != c.size()) __builtin_trap();
    if (c.hasColor() && c.rgb.size() != c.size()) __builtin_trap();
    if (!c.origin.allFinite()) __builtin_trap();
    for (const auto& p : c.points)
      if (!p.allFinite()) __builtin_trap();
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace sw::fuzz
