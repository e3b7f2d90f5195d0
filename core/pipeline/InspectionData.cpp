#include "core/pipeline/InspectionData.h"

#include <stdexcept>

#include "core/tsd/VertexDisplacement.h"
#include "core/tsd/VolumeFile.h"
#include "core/util/Error.h"

namespace sw {

namespace fs = std::filesystem;

InspectionData loadInspectionData(const fs::path& dir, Progress& progress) {
  InspectionData data(dir);
  const InspectionPaths& paths = data.paths;
  if (!isInspectionDirectory(dir))
    throw std::runtime_error(displayName(dir) + " is not an inspection (it has no inspect.json)");
  if (!fs::exists(paths.reference_volume))
    throw std::runtime_error(displayName(dir) +
                             ": the inspection has not fused the reference yet (no " +
                             displayName(paths.reference_volume) + ")");

  auto reference = std::make_shared<TsdVolume>(loadVolume(paths.reference_volume, progress).volume);
  data.reference = reference;
  data.reference_mesh = std::make_shared<TriangleMesh>(extractMesh(*reference, progress));
  try {
    data.axis = estimateShaftAxis(*reference, {}, progress);
  } catch (const std::invalid_argument&) {
    // A reference without a wall has no axis: the views then fall back to the bounds.
  }
  if (fs::exists(paths.current_volume)) {
    auto current = std::make_shared<TsdVolume>(loadVolume(paths.current_volume, progress).volume);
    data.current = current;
    auto mesh = std::make_shared<TriangleMesh>(extractMesh(*current, progress));
    data.current_displacement_m = vertexDisplacement(*reference, *mesh, {}, progress);
    data.current_mesh = std::move(mesh);
  }
  if (fs::exists(paths.changes)) data.changes = loadChanges(paths.changes);
  if (data.current && data.axis)
    data.developed = sampleDisplacement(
        *data.reference, *data.current, *data.axis,
        developedViewConfigFor(data.changes ? data.changes->set.limit : DetectionLimit{}),
        progress);
  return data;
}

}  // namespace sw
