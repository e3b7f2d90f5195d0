#pragma once
// Horizontal slices of a TsdVolume as images (paper section VI): the layer of voxels at one
// depth, and its red/blue rendering. Red is negative tsd (behind the surface), blue positive (in
// front), both brightest near zero; unobserved voxels are a neutral grey, never free space.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "core/tsd/TsdVolume.h"

namespace sw {

// One layer of voxels. Pixel (col, row) is the voxel centred at world
// (x0 + col * pixel_m, y0 + row * pixel_m, z_world); rows run towards +y (north).
struct SliceImage {
  int width = 0, height = 0;
  double x0 = 0, y0 = 0;   // world metres, centre of pixel (0, 0)
  double z_world = 0;      // the layer actually taken (nearest voxel layer to the request)
  double pixel_m = 0;      // = voxel size
  std::vector<float> tsd;  // width * height, row-major; NaN where unobserved
  std::vector<std::uint16_t> weight;  // 0 where unobserved

  bool empty() const { return width == 0 || height == 0; }
  bool observed(int col, int row) const { return weight[index(col, row)] != 0; }
  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(col);
  }
  std::size_t observedCount() const;
  // observedCount() / (width * height); 0 for an empty slice.
  double observedFraction() const;
};

// A slice wider or taller than this is refused (std::runtime_error): 20000 voxels is 400 m at
// 2 cm, far beyond any shaft cross-section, so such a volume is corrupt or mis-configured.
inline constexpr int kMaxSliceSidePx = 20000;

// The voxel layer nearest to `z_world`, cropped to the blocks that exist at that height plus a
// one-voxel margin. Empty (width 0) when the volume has no block at that height. Reads each
// block of the layer once; cost is O(blocks in the volume + pixels of the slice). Throws
// std::invalid_argument for a non-finite z, std::runtime_error for a slice beyond
// kMaxSliceSidePx.
SliceImage extractSlice(const TsdVolume& volume, double z_world);

// World z of the centres of the lowest and highest voxel layers held by any block (metres).
struct LayerZRange {
  double z_min = 0, z_max = 0;
};
// nullopt for a volume without blocks.
std::optional<LayerZRange> layerZRange(const TsdVolume& volume);

// The slice colour of one tsd value, RGB. NaN gives kUnobservedRgb. Shared with the UI's slice
// view and the report so that every picture uses the same colours.
inline constexpr std::array<std::uint8_t, 3> kUnobservedRgb = {128, 128, 128};
std::array<std::uint8_t, 3> sliceColorRgb(float tsd);

struct SliceRenderOptions {
  int min_size_px = 600;  // the shorter side of the data is scaled up to at least this (nearest)
  bool annotate = true;   // depth title, scale bar, colour legend and north arrow in a margin
};

// Where the data landed in the written image (pixels, image row 0 at the top). Voxel (col, row)
// of the slice covers image x in [data_x + col * scale, + scale) and image y in
// [data_y + (height - 1 - row) * scale, + scale): north up, east right.
struct SliceRenderLayout {
  int image_width = 0, image_height = 0;
  int data_x = 0, data_y = 0;
  int data_width = 0, data_height = 0;
  int scale = 1;  // image pixels per voxel along each axis
};

// The rendering as PNG bytes. The integer scale is the smallest that brings the shorter side to
// min_size_px, limited so that the longer side stays within 16384 pixels. Throws
// std::invalid_argument for an empty or inconsistent slice or options out of range
// (min_size_px 1 .. 16384).
std::vector<std::uint8_t> encodeSlicePng(const SliceImage& slice,
                                         const SliceRenderOptions& options = {},
                                         SliceRenderLayout* layout = nullptr);

// The scale bar's length for a picture `width_m` metres wide: a round number of metres (1, 2 or
// 5 times a power of ten where one fits, else 2.5, 1.5, 3, 4, 6 or 8 times one) within 1/5 .. 1/3
// of the width.
double scaleBarLengthM(double width_m);

// Writes the red/blue PNG atomically (a failed write leaves the previous file). Depth below the
// collar = -z_world (DESIGN.md).
SliceRenderLayout writeSlicePng(const std::filesystem::path& path, const SliceImage& slice,
                                const SliceRenderOptions& options = {});

}  // namespace sw
