#include "core/tsd/Fusion.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "core/campaign/CampaignCheck.h"
#include "core/io/Tiff3D.h"
#include "core/util/OrderedPipeline.h"
#include "core/util/Statistics.h"

namespace sw {

const char* toString(PointsProjection p) {
  switch (p) {
    case PointsProjection::Auto:
      return "auto";
    case PointsProjection::CubeMap:
      return "cube-map";
    case PointsProjection::Cylindrical:
      return "cylindrical";
  }
  return "?";
}

double frameSpacing(const Campaign& campaign, std::size_t i) {
  const std::vector<Frame>& f = campaign.frames;
  if (f.size() < 2 || i >= f.size()) return 0;
  const std::size_t before = i > 0 ? i - 1 : i, after = i + 1 < f.size() ? i + 1 : i;
  const double span =
      (f[after].T_world_sensor.translation() - f[before].T_world_sensor.translation()).norm();
  return span / static_cast<double>(after - before);
}

PointsProjection choosePointsProjection(const Campaign& campaign) {
  if (campaign.sensor == SensorType::Tiff3D || campaign.frames.empty())
    return PointsProjection::CubeMap;
  const std::size_t middle = campaign.frames.size() / 2;
  const double spacing = frameSpacing(campaign, middle);
  if (!(spacing > 0)) return PointsProjection::CubeMap;
  const PointCloud cloud = readFramePoints(campaign, middle);
  // Along the sensor's z axis, about which a profiler turns; points not finite are skipped.
  const std::optional<double> span = sampledCentralSpan(cloud.size(), [&](std::size_t i) {
    const Eigen::Vector3f& p = cloud.points[i];
    return p.allFinite() ? double{p.z()} : std::numeric_limits<double>::quiet_NaN();
  });
  return span && *span < 0.5 * spacing ? PointsProjection::Cylindrical : PointsProjection::CubeMap;
}

FuseConfig resolveProjection(FuseConfig config, const Campaign& campaign) {
  if (config.projection == PointsProjection::Auto)
    config.projection = choosePointsProjection(campaign);
  return config;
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
  if (config.projection == PointsProjection::Auto)
    throw std::invalid_argument(
        "makeSensorModel: an automatic projection must be resolved first (resolveProjection)");
  PointCloud cloud = readFramePoints(campaign, frame_index);
  if (points != nullptr) *points = cloud.size();
  if (config.projection == PointsProjection::Cylindrical) {
    CylindricalConfig cylindrical = config.cylindrical;
    if (cylindrical.frame_spacing_m == 0)
      cylindrical.frame_spacing_m = frameSpacing(campaign, frame_index);
    return std::make_unique<CylindricalModel>(std::move(cloud), cylindrical,
                                              config.volume.voxel_size_m, truncation);
  }
  return std::make_unique<PointsModel>(std::move(cloud), truncation);
}

FuseResult fuseCampaign(const Campaign& campaign, const FuseConfig& requested, Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const FuseConfig config = resolveProjection(requested, campaign);
  FuseResult result{TsdVolume(config.volume, config.origin.value_or(inspectionOrigin(campaign)))};
  result.projection = config.projection;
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
