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
  Auto,         // decided for each campaign by choosePointsProjection (the default)
  CubeMap,      // PointsModel: a cube map of range images around the sensor (scanners, lidars)
  Cylindrical,  // the paper's slices and beams around the sensor's z axis (profilers, imported
                // whole-shaft clouds)
};

const char* toString(PointsProjection p);  // "auto", "cube-map", "cylindrical"

struct FuseConfig {
  VolumeConfig volume;
  PointsProjection projection = PointsProjection::Auto;
  CylindricalConfig cylindrical;
  // World point the volume's lattice is anchored near; default inspectionOrigin(campaign). Pass
  // the reference campaign's origin when fusing the current one, so both share one origin.
  std::optional<Eigen::Vector3d> origin;
};

struct FuseResult {
  TsdVolume volume;
  PointsProjection projection = PointsProjection::CubeMap;  // the one used (never Auto)
  std::size_t frames = 0;
  std::size_t points = 0;  // measurements integrated (valid depth pixels or points)
  double seconds = 0;
};

// Half the distance between the frames before and after frame i (the whole distance to the one
// neighbour at an end), from the campaign's poses; 0 for a campaign of one frame.
double frameSpacing(const Campaign& campaign, std::size_t i);

// The projection for a campaign's points frames: Cylindrical when they are the rings of a
// profiler (the middle frame's points span less along the sensor's z axis, 5th to 95th
// percentile, than half the distance between frames there), else CubeMap. Reads that frame; throws
// InputError when it cannot be read. CubeMap for Tiff3D campaigns, which use the rig.
PointsProjection choosePointsProjection(const Campaign& campaign);
// `config` with an Auto projection replaced by choosePointsProjection(campaign).
FuseConfig resolveProjection(FuseConfig config, const Campaign& campaign);

// The sensor model of one frame, read from its file. Throws InputError for a bad file, and
// std::invalid_argument for an Auto projection (resolve it first: resolveProjection).
std::unique_ptr<SensorModel> makeSensorModel(const Campaign& campaign, std::size_t frame_index,
                                             const FuseConfig& config,
                                             std::size_t* points = nullptr);

// Throws InputError naming the frame file that cannot be read, Cancelled when cancelled.
FuseResult fuseCampaign(const Campaign& campaign, const FuseConfig& config,
                        Progress& progress = NullProgress::instance());

}  // namespace sw
