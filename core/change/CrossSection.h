#pragma once
// The cross-section at the depth of a change: the reference and the current wall outlines (the
// zero crossings of one horizontal voxel layer of each volume, by marching squares) overlaid on
// the reference's slice colours, with the changed part filled — the area between the two
// outlines inside the change's box — and the box's section drawn. The whole cross-section is
// shown so that the inspector sees where on the wall the change is, next to a zoomed inset
// around it. Frames: world x (east), y (north), metres; pictures north up.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/change/Changes.h"
#include "core/change/ShaftAxis.h"
#include "core/tsd/Slice.h"
#include "core/tsd/TsdVolume.h"

namespace sw {

struct CrossSectionConfig {
  double margin_m = 0.25;     // around the whole cross-section
  double inset_half_m = 0.5;  // the inset shows at least this far around the change; 0: none
  int panel_px = 720;         // longer side of the whole cross-section's panel
  int inset_px = 480;         // side of the inset
  bool annotate = true;       // title, scale bars, north arrow, legend
  std::string reference_label = "reference", current_label = "current";

  // Throws std::invalid_argument naming the bad parameter.
  void validate() const;
};

struct Segment2 {
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();  // world x, y
};

struct CrossSectionData {
  double z_world = 0;                                // the voxel layer both outlines come from
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // the shaft axis there
  std::vector<Segment2> reference, current;          // zero crossings of each layer
  SliceImage reference_slice, current_slice;
};

// The layers of both volumes nearest to z_world. Throws std::invalid_argument when a volume is
// empty, the voxel sizes differ, z is not finite or neither volume has a block at that height.
CrossSectionData sampleCrossSection(const TsdVolume& reference, const TsdVolume& current,
                                    const ShaftAxis& axis, double z_world);

// The zero crossings of a slice as segments (marching squares over cells of four observed
// voxels), world x, y.
std::vector<Segment2> sliceOutline(const SliceImage& slice);

// Distance (metres) from `from` along the bearing (degrees clockwise from north) to the nearest
// crossing of the outline; nullopt when the ray meets none.
std::optional<double> outlineDistance(const std::vector<Segment2>& outline,
                                      const Eigen::Vector2d& from, double bearing_deg);

// The section of a box by the plane z = z_world: a convex polygon (world x, y, counter-
// clockwise), empty when the plane misses the box.
std::vector<Eigen::Vector2d> boxSection(const Box3& box, double z_world);

// Where the panels landed in the image (pixels, row 0 at the top). Image pixel (u, v) of a panel
// shows world x = x0 + (u - panel_x + 0.5) / px_per_m, y = y1 - (v - panel_y + 0.5) / px_per_m.
struct CrossSectionPanel {
  int x = 0, y = 0, width = 0, height = 0;
  double x0 = 0, y1 = 0;  // world x of the left edge, y of the top edge
  double px_per_m = 0;
};
struct CrossSectionLayout {
  int image_width = 0, image_height = 0;
  CrossSectionPanel whole;
  std::optional<CrossSectionPanel> inset;
};

// Throws std::invalid_argument for data without outlines or a bad configuration.
std::vector<std::uint8_t> encodeCrossSectionPng(const CrossSectionData& data,
                                                const DetectedChange& change,
                                                const CrossSectionConfig& config = {},
                                                CrossSectionLayout* layout = nullptr);

// Samples at the height of the change's box centre and writes the picture atomically.
CrossSectionLayout writeCrossSectionPng(const std::filesystem::path& path,
                                        const TsdVolume& reference, const TsdVolume& current,
                                        const ShaftAxis& axis, const DetectedChange& change,
                                        const CrossSectionConfig& config = {});

}  // namespace sw
