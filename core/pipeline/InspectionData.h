#pragma once
// What the desktop app shows of an inspection, loaded from its output directory
// (Inspection.h): both volumes, their meshes, the current mesh's displacement from the
// reference, the changes and the developed view. Built on a worker thread, then handed to the
// widgets; every member is immutable once loaded, so views can share them.

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "core/change/ChangesFile.h"
#include "core/change/DevelopedView.h"
#include "core/change/ShaftAxis.h"
#include "core/pipeline/Inspection.h"
#include "core/tsd/Mesh.h"
#include "core/tsd/TsdVolume.h"
#include "core/util/Progress.h"

namespace sw {

struct InspectionData {
  explicit InspectionData(const std::filesystem::path& dir) : paths(dir) {}

  InspectionPaths paths;
  std::shared_ptr<const TsdVolume> reference, current;  // null when that step has not run
  std::shared_ptr<const TriangleMesh> reference_mesh, current_mesh;
  // Per current-mesh vertex: the reference's signed distance there (metres, positive in front
  // of the reference wall: a gain), NaN where the reference did not observe the point
  // (core/tsd/VertexDisplacement.h).
  std::vector<float> current_displacement_m;
  std::optional<LoadedChanges> changes;  // with the changes step
  std::optional<ShaftAxis> axis;         // with the reference
  DisplacementGrid developed;            // empty without both volumes

  bool complete() const { return reference && current && changes.has_value(); }
};

// Loads what exists of the inspection in `dir` (at least the reference volume). Throws
// InputError for a damaged file (naming it), std::runtime_error when `dir` holds no inspection
// (its message says what is missing), and Cancelled when asked to.
InspectionData loadInspectionData(const std::filesystem::path& dir,
                                  Progress& progress = NullProgress::instance());

}  // namespace sw
