#include "core/pipeline/InspectionData.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/tsd/VolumeFile.h"
#include "core/util/Error.h"

namespace sw {

namespace fs = std::filesystem;

std::vector<float> vertexDisplacement(const TsdVolume& reference, const TriangleMesh& mesh) {
  std::vector<float> displacement(mesh.vertices.size(), std::numeric_limits<float>::quiet_NaN());
  // Vertices are relative to the mesh's origin, interpolation wants the reference's volume
  // frame: one offset for all.
  const Eigen::Vector3f offset = (mesh.origin - reference.origin()).cast<float>();
  const auto truncation = static_cast<float>(reference.config().truncation_m);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.vertices.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i)
                        if (const auto tsd = reference.interpolate(mesh.vertices[i] + offset))
                          displacement[i] = *tsd * truncation;
                    });
  return displacement;
}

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
    data.current_displacement_m = vertexDisplacement(*reference, *mesh);
    data.current_mesh = std::move(mesh);
    if (data.axis)
      data.developed = sampleDisplacement(*reference, *current, *data.axis, {}, progress);
  }
  if (fs::exists(paths.changes)) data.changes = loadChanges(paths.changes);
  return data;
}

}  // namespace sw
