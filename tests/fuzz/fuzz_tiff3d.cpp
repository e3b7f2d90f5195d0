// libFuzzer target for the Tiff3D reader (docs/tiff3d.md). Only InputError is an expected
// outcome; any other exception, crash, leak or sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/io/Tiff3D.h"
#include "core/util/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const sw::Tiff3DFrame frame =
        sw::parseTiff3D(std::span(reinterpret_cast<const std::byte*>(data), size), "fuzz.tif");
    // What the reader accepts keeps the promises of Tiff3D.h and is safe to turn into points.
    if (frame.cameras.empty()) __builtin_trap();
    for (const sw::Tiff3DCamera& cam : frame.cameras) {
      const auto pixels = static_cast<std::size_t>(cam.intrinsics.width) *
                          static_cast<std::size_t>(cam.intrinsics.height);
      if (pixels == 0 || cam.depth_m.size() != pixels || cam.rgb.size() != 3 * pixels ||
          !(cam.intrinsics.fx > 0) || !(cam.intrinsics.fy > 0))
        __builtin_trap();
    }
    (void)sw::pointsInRigFrame(frame, 3);
  } catch (const sw::InputError&) {
  }
  return 0;
}
