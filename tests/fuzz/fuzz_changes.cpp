// libFuzzer target for the changes.json reader (docs/fuzzing.md, docs/changes-format.md).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/change/ChangesFile.h"
#include "core/util/Error.h"

namespace {

bool sameBox(const sw::Box3& a, const sw::Box3& b) {
  return a.center == b.center && a.extent == b.extent && a.axes == b.axes;
}

bool sameChange(const sw::DetectedChange& a, const sw::DetectedChange& b) {
  return a.id == b.id && a.kind == b.kind && sameBox(a.box, b.box) &&
         a.max_displacement_m == b.max_displacement_m &&
         a.mean_displacement_m == b.mean_displacement_m && a.area_m2 == b.area_m2 &&
         a.volume_m3 == b.volume_m3 && a.depth_m == b.depth_m && a.bearing_deg == b.bearing_deg &&
         a.score == b.score && a.voxels == b.voxels && a.z_min == b.z_min && a.z_max == b.z_max;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const sw::LoadedChanges in = sw::parseChanges(text, "fuzz/changes.json");
    // A set with its detection limit (the writer always writes one) must write, and read back
    // field for field.
    if (!in.has_detection_limit) return 0;
    const sw::ChangesSources sources{in.reference, in.current, in.created_by, {}};
    const std::string written = sw::changesText(sw::changesToJson(in.set, {}, sources));
    const sw::LoadedChanges out = sw::parseChanges(written, "again.json");
    if (out.set.changes.size() != in.set.changes.size() ||
        out.set.uncovered.size() != in.set.uncovered.size() ||
        out.set.limit.lod95_m != in.set.limit.lod95_m || out.set.z_min != in.set.z_min)
      __builtin_trap();
    for (std::size_t i = 0; i < in.set.changes.size(); ++i)
      if (!sameChange(in.set.changes[i], out.set.changes[i])) __builtin_trap();
    for (std::size_t i = 0; i < in.set.uncovered.size(); ++i)
      if (!sameBox(in.set.uncovered[i].box, out.set.uncovered[i].box)) __builtin_trap();
  } catch (const sw::InputError&) {
  }
  return 0;
}
