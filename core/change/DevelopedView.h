#pragma once
// The developed view: the shaft wall unrolled about the shaft axis, bearing across (north at the
// left edge, east to the right) and depth down, each pixel coloured by the signed displacement of
// the current wall relative to the reference (positive = gain, material in the shaft space), with
// every change's footprint outlined and labelled.
//
// Sampling: the current volume's zero crossings are binned by (bearing, depth). Per cell the
// innermost wall is kept, as a ray cast outward from the axis would see it: the points within
// kInnermostBand_m of the cell's smallest distance from the axis. Each such point's displacement
// is the reference's signed distance there (tsd * truncation, metres); beyond the truncation band
// the reference's zero crossing is followed along the current normal. A cell is "compared" when
// the reference knows its points; cells only one campaign saw are grey, never a change.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/change/Changes.h"
#include "core/change/ShaftAxis.h"
#include "core/tsd/Mesh.h"
#include "core/tsd/TsdVolume.h"
#include "core/util/Progress.h"

namespace sw {

struct DevelopedViewConfig {
  // World z range shown (metres); unset: everything either volume holds.
  std::optional<double> z_min, z_max;
  double depth_step_m = 0;       // height of a data row before the cap; 0: the voxel size
  double arc_step_m = 0;         // wall arc of a column at the axis's typical radius; 0: voxel size
  int max_height_px = 4000;      // data rows at most; a longer range gets taller rows (averaged)
  int max_width_px = 4000;       // data columns at most
  double colour_range_m = 0.05;  // displacement at the ends of the colour scale (clipped beyond)
  double max_follow_m = 0.5;     // how far the reference wall is followed along the normal
  // Current wall points whose voxel was seen fewer times are skipped: single outliers leave
  // small surfaces floating in the shaft that a ray from the axis would take for the wall.
  int min_weight = 2;
  // The current's wall is read a stretch of rows at a time, holding the points of about this
  // many blocks at once (a few tens of megabytes at the default); the view does not depend on it.
  std::size_t stretch_blocks = 65536;
  int min_size_px = 600;  // the data's shorter side is scaled up to at least this (integer)
  bool annotate = true;   // title, axes, legend
  std::string title;      // empty: "Developed view of the shaft wall"

  // Throws std::invalid_argument naming the bad parameter.
  void validate() const;
};

// The defaults, with min_weight no higher than the change detection's (DetectionLimit::
// min_weight_used): where each campaign saw its walls once or twice, the view shows what was
// compared instead of skipping most of the wall. A limit that does not say (0) changes nothing.
DevelopedViewConfig developedViewConfigFor(const DetectionLimit& limit);

// Points this far (metres) behind the innermost one of a cell still count as its wall.
inline constexpr double kInnermostBand_m = 0.03;

enum class WallCoverage : std::uint8_t { None, ReferenceOnly, CurrentOnly, Compared };

// The sampled data. Cell (col, row) covers bearings [col, col + 1) * col_deg and world heights
// (z_top - (row + 1) * row_m, z_top - row * row_m]: row 0 is the shallowest.
struct DisplacementGrid {
  int width = 0, height = 0;
  double z_top = 0;                    // world z of the top edge of row 0 (metres)
  double row_m = 0;                    // height of a row (metres)
  double col_deg = 0;                  // 360 / width
  double radius_m = 0;                 // radius the arc step refers to (the axis's typical radius)
  std::vector<float> displacement_m;   // width * height, row-major; NaN unless compared
  std::vector<WallCoverage> coverage;  // width * height
  std::size_t filled = 0;  // cells without points of their own, filled from their neighbours

  bool empty() const { return width == 0 || height == 0; }
  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(col);
  }
  double zBottom() const { return z_top - height * row_m; }
  // The cell holding a bearing (wrapped into [0, 360)) and height; nullopt outside the rows.
  std::optional<std::array<int, 2>> cellAt(double bearing_deg, double z_world) const;
  double comparedFraction() const;
};

// Where the data and the outlines landed in the image (pixels, row 0 at the top), so that a
// viewer can map a click to a bearing, a depth and a change.
struct FootprintOutline {
  int id = 0;
  ChangeKind kind = ChangeKind::Gain;
  // Bearing range (degrees; bearing_min in [0, 360), bearing_max may exceed 360 when the
  // footprint wraps past north) and world z range of the box's projection.
  double bearing_min_deg = 0, bearing_max_deg = 0;
  double z_min = 0, z_max = 0;
  // Closed polygons in image pixels: two when the footprint wraps past north.
  std::vector<std::vector<Eigen::Vector2d>> polygons_px;
};

struct DevelopedViewLayout {
  int image_width = 0, image_height = 0;
  int data_x = 0, data_y = 0, data_width = 0, data_height = 0;
  double z_top = 0, z_bottom = 0;  // world z at the data's top and bottom edges
  std::vector<FootprintOutline> outlines;

  // Image pixel of a bearing (degrees, 0 .. 360) and world height.
  Eigen::Vector2d toImage(double bearing_deg, double z_world) const;
  double bearingAt(double x_px) const;
  double zAt(double y_px) const;
  // The id of the change whose outline contains the pixel, 0 for none.
  int changeAt(double x_px, double y_px) const;
};

// Throws std::invalid_argument when a volume is empty, the voxel sizes differ, the axis is empty
// or the configuration is bad; Cancelled when cancelled.
DisplacementGrid sampleDisplacement(const TsdVolume& reference, const TsdVolume& current,
                                    const ShaftAxis& axis, const DevelopedViewConfig& config = {},
                                    Progress& progress = NullProgress::instance());
// The same, reading the current's wall from `current_wall` (SurfacePointStretches of the current
// volume), which several windows of one shaft can share.
DisplacementGrid sampleDisplacement(const TsdVolume& reference,
                                    const SurfacePointStretches& current_wall,
                                    const ShaftAxis& axis, const DevelopedViewConfig& config = {},
                                    Progress& progress = NullProgress::instance());

// The diverging colour of a displacement (metres), RGB: ColorBrewer's RdBu, red for gain, blue
// for loss, near white for none; clipped at +-range_m. NaN gives kUnobservedRgb.
std::array<std::uint8_t, 3> displacementColorRgb(float displacement_m, double range_m);

// The picture as PNG bytes. Throws std::invalid_argument for an empty grid or bad configuration.
std::vector<std::uint8_t> encodeDevelopedViewPng(const DisplacementGrid& grid,
                                                 const ChangeSet& changes, const ShaftAxis& axis,
                                                 const DevelopedViewConfig& config = {},
                                                 DevelopedViewLayout* layout = nullptr);

// Written atomically (a failed write leaves the previous file).
DevelopedViewLayout writeDevelopedViewPng(const std::filesystem::path& path,
                                          const DisplacementGrid& grid, const ChangeSet& changes,
                                          const ShaftAxis& axis,
                                          const DevelopedViewConfig& config = {});

}  // namespace sw
