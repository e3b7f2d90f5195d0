#include "core/tsd/Fusion.h"

#include <chrono>

#include "core/campaign/CampaignCheck.h"
#include "core/io/Tiff3D.h"
#include "core/util/OrderedPipeline.h"

namespace sw {

const char* toString(PointsProjection p) {
  switch (p) {
    case PointsProjection::CubeMap:
      return "cube-map";
    case PointsProjection::Cylindrical:
      return "cylindrical";
  }
  return "?";
}

std::unique_ptr<SensorModel> makeSensorModel(const Campaign& campaign, std::size_t frame_index,
                                             const FuseConfig& config, std::size_t* points) {
  const auto truncation = static_cast<float>(config.volume.truncation_m);
  if (campaign.sensor == SensorType::Tiff3D) {
    const Tiff3DFrame frame = readTiff3D(campaign.framePath(frame_index));
    if (points != nullptr) {
      *points = 0;
      for (const Tiff3DCamera& c : frame.cameras)
        for (float d : c.depth_m)
          *points += d > 0 ? 1 : 0;
    }
    return std::make_unique<RigModel>(frame);
  }
  PointCloud cloud = readFramePoints(campaign, frame_index);
  if (points != nullptr) *points = cloud.size();
  if (config.projection == PointsProjection::Cylindrical)
    return std::make_unique<CylindricalModel>(std::move(cloud), config.cylindrical,
                                              config.volume.voxel_size_m, truncation);
  return std::make_unique<PointsModel>(std::move(cloud), truncation);
}

FuseResult fuseCampaign(const Campaign& campaign, const FuseConfig& config, Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  FuseResult result{TsdVolume(config.volume, config.origin.value_or(inspectionOrigin(campaign)))};
  const std::size_t n = campaign.frames.size();
  struct Item {
    std::unique_ptr<SensorModel> model;
    std::size_t points = 0;
  };
  progress.update("fusing", 0.0);
  forEachInOrder(
      n, progress,
      [&](std::size_t i) {
        Item item;
        item.model = makeSensorModel(campaign, i, config, &item.points);
        return item;
      },
      [&](std::size_t i, Item item) {
        item.model->integrate(result.volume, campaign.frames[i].T_world_sensor);
        result.points += item.points;
        ++result.frames;
        progress.update("fusing", static_cast<double>(result.frames) / static_cast<double>(n));
      });
  progress.checkCancel();
  result.volume.removeUnobservedBlocks();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace sw
