#pragma once
// import-cloud: turns one world-frame cloud of a whole shaft (as the paper's inspection device
// exports it) into a campaign of depth slices, each with a sensor pose on the shaft axis.
//
// The axis is estimated per slice (a robust circle fit across the shaft), so inclined and
// meandering shafts are followed. Each slice becomes a frame whose points are written in its
// sensor frame: origin on the axis at mid-slice, z along the axis pointing up the shaft.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "core/campaign/Campaign.h"
#include "core/geometry/PointCloud.h"
#include "core/util/Progress.h"

namespace sw {

struct ImportCloudConfig {
  double slice_height_m = 0.5;  // along the shaft axis
  // Sparser slices are not fitted; their axis point is interpolated and they are reported.
  std::size_t min_points_per_slice = 50;
};

struct ImportedSlice {
  Pose T_world_sensor;             // world frame; translation includes the cloud's origin
  PointCloud points_sensor;        // in the slice's sensor frame, origin zero
  double radius_m = 0;             // of the fitted circle, a plausibility figure for the report
  bool axis_interpolated = false;  // too sparse to fit: axis point taken from the neighbours
};

struct ImportCloudResult {
  std::vector<ImportedSlice> slices;  // from the top of the shaft downwards
  Eigen::Vector3d axis_down_world = -Eigen::Vector3d::UnitZ();  // overall direction
  double length_m = 0;                                          // along the axis
  std::size_t interpolated_slices = 0;  // too sparse to fit; axis from the neighbours
};

ImportCloudResult sliceCloud(const PointCloud& cloud_world, const ImportCloudConfig& config,
                             Progress& progress);

// Writes DIR/campaign.json and DIR/frames/NNNNNN.ply (binary float, sensor frame). The directory
// is staged and renamed into place, so an interrupted import leaves no campaign behind.
Campaign writeImportedCampaign(const ImportCloudResult& result, const std::string& source_name,
                               const ImportCloudConfig& config,
                               const std::filesystem::path& directory, Progress& progress);

}  // namespace sw
