#pragma once
// Fusing a whole campaign into a TsdVolume: frames are read and turned into sensor models in
// parallel, and integrated strictly in campaign order, so the volume does not depend on the
// number of threads.

#include <cstddef>
#include <memory>
#include <optional>

#include "core/campaign/Campaign.h"
#include "core/tsd/SensorModel.h"
#include "core/tsd/TsdVolume.h"
#include "core/util/Progress.h"

namespace sw {

// How the frames of a `points` campaign are projected. Tiff3D campaigns always use the rig.
enum class PointsProjection {
  CubeMap,      // PointsModel: a cube map of range images around the sensor (scanners, lidars)
  Cylindrical,  // the paper's slices and beams around the sensor's z axis (profilers, imported
                // whole-shaft clouds)
};

const char* toString(PointsProjection p);

struct FuseConfig {
  VolumeConfig volume;
  PointsProjection projection = PointsProjection::CubeMap;
  CylindricalConfig cylindrical;
  // World point the volume's lattice is anchored near; default inspectionOrigin(campaign). Pass
  // the reference campaign's origin when fusing the current one, so both share one origin.
  std::optional<Eigen::Vector3d> origin;
};

struct FuseResult {
  TsdVolume volume;
  std::size_t frames = 0;
  std::size_t points = 0;  // measurements integrated (valid depth pixels or points)
  double seconds = 0;
};

// The sensor model of one frame, read from its file. Throws InputError for a bad file.
std::unique_ptr<SensorModel> makeSensorModel(const Campaign& campaign, std::size_t frame_index,
                                             const FuseConfig& config,
                                             std::size_t* points = nullptr);

// Throws InputError naming the frame file that cannot be read, Cancelled when cancelled.
FuseResult fuseCampaign(const Campaign& campaign, const FuseConfig& config,
                        Progress& progress = NullProgress::instance());

}  // namespace sw
