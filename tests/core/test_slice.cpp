#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "core/cli/Commands.h"
#include "core/tsd/Slice.h"
#include "core/tsd/VolumeFile.h"
#include "core/util/Error.h"
#include "core/util/FileIO.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

std::int16_t quantise(double tsd) {
  return static_cast<std::int16_t>(std::lround(std::clamp(tsd, -1.0, 1.0) * double{Voxel::kScale}));
}

// A vertical circular shaft seen from inside, written voxel by voxel from its analytic signed
// distance sd = r - hypot(x, y) (positive in the free space inside). Voxels within `band_m` of
// the wall are observed, the others in an allocated block are not, as after fusion. Two sectors
// are left unobserved: south-east (atan2(y, x) in [-80, -50] deg) has blocks but no
// observations, north-west ([100, 130] deg) has no blocks at all.
struct ShaftVolume {
  static constexpr double kRadius = 2.3;  // metres
  static constexpr double kVoxel = 0.03;  // 2.3 m is 76.67 voxels: the wall lies between centres
  static constexpr double kTrunc = 0.09;  // metres
  static constexpr double kBand = 0.15;   // metres either side of the wall
  static constexpr int kLayerLo = -400;   // voxel layers (volume frame) holding blocks:
  static constexpr int kLayerHi = -337;   // blocks -50 .. -43, 8 layers each

  TsdVolume volume;

  static VolumeConfig config() {
    VolumeConfig c;
    c.voxel_size_m = kVoxel;
    c.truncation_m = kTrunc;
    c.free_space_m = kBand;
    return c;
  }
  static double degrees(double x, double y) { return std::atan2(y, x) * 180.0 / M_PI; }

  ShaftVolume() : volume(config(), Eigen::Vector3d(0.31, -0.58, 0.0)) {
    const Eigen::Vector3d o = volume.origin();
    const int reach = static_cast<int>(std::ceil((kRadius + kBand) / kVoxel)) + 12;
    for (int bz = kLayerLo >> kBlockShift; bz <= kLayerHi >> kBlockShift; ++bz)
      for (int by = -reach / kBlockSide - 1; by <= reach / kBlockSide + 1; ++by)
        for (int bx = -reach / kBlockSide - 1; bx <= reach / kBlockSide + 1; ++bx)
          fillBlock({bx, by, bz}, o);
  }

  void fillBlock(const BlockIndex& b, const Eigen::Vector3d& o) {
    VoxelBlock voxels{};
    bool any_in_band = false, any_observed = false;
    for (int i = 0; i < kBlockVoxels; ++i) {
      const VoxelIndex v = voxelInBlock(b, i);
      const double x = o.x() + kVoxel * v.x, y = o.y() + kVoxel * v.y;
      const double sd = kRadius - std::hypot(x, y);
      if (std::abs(sd) > kBand) continue;
      const double deg = degrees(x, y);
      if (deg >= 100 && deg <= 130) continue;  // no blocks here
      any_in_band = true;
      if (deg >= -80 && deg <= -50) continue;  // blocks, never observed
      voxels[static_cast<std::size_t>(offsetInBlock(v))] = {quantise(sd / kTrunc), 5};
      any_observed = true;
    }
    if (!any_in_band) return;
    const std::uint32_t slot = volume.allocate(b);
    if (any_observed) volume.block(slot) = voxels;
  }

  double layerZ(int k) const { return volume.origin().z() + kVoxel * k; }
};

const ShaftVolume& shaft() {
  static const ShaftVolume s;
  return s;
}

// Column and row of the slice pixel nearest to a world point.
int colOf(const SliceImage& s, double x) {
  return static_cast<int>(std::lround((x - s.x0) / s.pixel_m));
}
int rowOf(const SliceImage& s, double y) {
  return static_cast<int>(std::lround((y - s.y0) / s.pixel_m));
}

TEST(ExtractSlice, TakesTheNearestLayerAndReportsItsHeight) {
  const ShaftVolume& sh = shaft();
  const int k = -371;
  const SliceImage a = extractSlice(sh.volume, sh.layerZ(k) + 0.4 * ShaftVolume::kVoxel);
  EXPECT_DOUBLE_EQ(a.z_world, sh.layerZ(k));
  const SliceImage b = extractSlice(sh.volume, sh.layerZ(k) + 0.6 * ShaftVolume::kVoxel);
  EXPECT_DOUBLE_EQ(b.z_world, sh.layerZ(k + 1));
  const SliceImage c = extractSlice(sh.volume, sh.layerZ(k) - 0.45 * ShaftVolume::kVoxel);
  EXPECT_DOUBLE_EQ(c.z_world, sh.layerZ(k));
  EXPECT_DOUBLE_EQ(a.pixel_m, ShaftVolume::kVoxel);
  // The lowest and highest layers that hold blocks.
  EXPECT_DOUBLE_EQ(extractSlice(sh.volume, sh.layerZ(ShaftVolume::kLayerLo)).z_world,
                   sh.layerZ(ShaftVolume::kLayerLo));
  EXPECT_GT(extractSlice(sh.volume, sh.layerZ(ShaftVolume::kLayerHi)).width, 0);
  const std::optional<LayerZRange> range = layerZRange(sh.volume);
  ASSERT_TRUE(range);
  EXPECT_DOUBLE_EQ(range->z_min, sh.layerZ(ShaftVolume::kLayerLo));
  EXPECT_DOUBLE_EQ(range->z_max, sh.layerZ(ShaftVolume::kLayerHi));
}

TEST(ExtractSlice, CropCoversTheBlocksOfTheLayerWithOneVoxelMargin) {
  const ShaftVolume& sh = shaft();
  const int k = -366;  // block layer -46, layer 2 inside it
  const SliceImage s = extractSlice(sh.volume, sh.layerZ(k));
  int bx_min = 1 << 30, bx_max = -(1 << 30), by_min = 1 << 30, by_max = -(1 << 30);
  int blocks = 0;
  for (const BlockIndex& b : sh.volume.blockIndices()) {
    if (b.z != -46) continue;
    ++blocks;
    bx_min = std::min(bx_min, b.x), bx_max = std::max(bx_max, b.x);
    by_min = std::min(by_min, b.y), by_max = std::max(by_max, b.y);
  }
  ASSERT_GT(blocks, 100);
  EXPECT_EQ(s.width, (bx_max - bx_min + 1) * kBlockSide + 2);
  EXPECT_EQ(s.height, (by_max - by_min + 1) * kBlockSide + 2);
  const Eigen::Vector3d o = sh.volume.origin();
  EXPECT_DOUBLE_EQ(s.x0, o.x() + ShaftVolume::kVoxel * (bx_min * kBlockSide - 1));
  EXPECT_DOUBLE_EQ(s.y0, o.y() + ShaftVolume::kVoxel * (by_min * kBlockSide - 1));
  ASSERT_EQ(s.tsd.size(), static_cast<std::size_t>(s.width) * s.height);
  ASSERT_EQ(s.weight.size(), s.tsd.size());

  // Every pixel is the voxel the hash table gives for it (the slow path).
  const int i0 = bx_min * kBlockSide - 1, j0 = by_min * kBlockSide - 1;
  std::size_t observed = 0;
  for (int row = 0; row < s.height; ++row)
    for (int col = 0; col < s.width; ++col) {
      const Voxel v = sh.volume.voxel({i0 + col, j0 + row, k});
      const std::size_t i = s.index(col, row);
      ASSERT_EQ(s.weight[i], v.weight) << col << "," << row;
      if (v.observed()) {
        ASSERT_EQ(s.tsd[i], v.tsd());
        ++observed;
      } else {
        ASSERT_TRUE(std::isnan(s.tsd[i]));
      }
    }
  EXPECT_GT(observed, 3000u);
  EXPECT_EQ(s.observedCount(), observed);
  EXPECT_DOUBLE_EQ(s.observedFraction(), static_cast<double>(observed) / (s.width * s.height));
  // The margin lies outside every block.
  for (int col = 0; col < s.width; ++col) {
    EXPECT_FALSE(s.observed(col, 0));
    EXPECT_FALSE(s.observed(col, s.height - 1));
  }
  for (int row = 0; row < s.height; ++row) {
    EXPECT_FALSE(s.observed(0, row));
    EXPECT_FALSE(s.observed(s.width - 1, row));
  }
}

// Where the tsd along a row (or column) of observed pixels changes sign, linearly interpolated.
double zeroCrossing(const SliceImage& s, int col0, int row0, int dcol, int drow, double* at) {
  for (int c = col0, r = row0;
       c + dcol >= 0 && c + dcol < s.width && r + drow >= 0 && r + drow < s.height;
       c += dcol, r += drow) {
    if (!s.observed(c, r) || !s.observed(c + dcol, r + drow)) continue;
    const float a = s.tsd[s.index(c, r)], b = s.tsd[s.index(c + dcol, r + drow)];
    if ((a < 0) != (b < 0)) {
      const double t = a / (a - b);
      *at = t;
      return dcol != 0 ? s.x0 + (c + t * dcol) * s.pixel_m : s.y0 + (r + t * drow) * s.pixel_m;
    }
  }
  return NAN;
}

TEST(ExtractSlice, ZeroCrossingLiesOnTheAnalyticWall) {
  const ShaftVolume& sh = shaft();
  const SliceImage s = extractSlice(sh.volume, sh.layerZ(-380));
  const double r = ShaftVolume::kRadius, tol = 0.1 * ShaftVolume::kVoxel;
  double t = 0;
  // The row through the shaft's centre, walked from the west edge and from the east edge.
  const int row = rowOf(s, 0.0);
  const double y = s.y0 + row * s.pixel_m;
  const double wall_x = std::sqrt(r * r - y * y);
  EXPECT_NEAR(zeroCrossing(s, 0, row, 1, 0, &t), -wall_x, tol);
  EXPECT_GT(t, 0.05);  // the wall is between voxel centres, so this is an interpolation
  EXPECT_LT(t, 0.95);
  EXPECT_NEAR(zeroCrossing(s, s.width - 1, row, -1, 0, &t), wall_x, tol);
  // The column through the centre, from the north edge and from the south edge.
  const int col = colOf(s, 0.0);
  const double x = s.x0 + col * s.pixel_m;
  const double wall_y = std::sqrt(r * r - x * x);
  EXPECT_NEAR(zeroCrossing(s, col, s.height - 1, 0, -1, &t), wall_y, tol);
  EXPECT_NEAR(zeroCrossing(s, col, 0, 0, 1, &t), -wall_y, tol);
}

TEST(ExtractSlice, UnobservedPixelsAreNanWithWeightZero) {
  const ShaftVolume& sh = shaft();
  const SliceImage s = extractSlice(sh.volume, sh.layerZ(-380));
  const double r = ShaftVolume::kRadius;
  auto at = [&](double deg, double dist) {
    const double a = deg * M_PI / 180.0;
    return s.index(colOf(s, dist * std::cos(a)), rowOf(s, dist * std::sin(a)));
  };
  for (const double dist : {r - 0.1, r, r + 0.1}) {
    // Blocks exist but were never observed.
    EXPECT_EQ(s.weight[at(-65, dist)], 0) << dist;
    EXPECT_TRUE(std::isnan(s.tsd[at(-65, dist)])) << dist;
    // No blocks at all.
    EXPECT_EQ(s.weight[at(115, dist)], 0) << dist;
    EXPECT_TRUE(std::isnan(s.tsd[at(115, dist)])) << dist;
    // Observed elsewhere on the same circle.
    EXPECT_NE(s.weight[at(20, dist)], 0) << dist;
  }
  // The middle of the shaft is free space in the world but was never observed: not +1.
  EXPECT_EQ(s.weight[at(0, 0)], 0);
  EXPECT_TRUE(std::isnan(s.tsd[at(0, 0)]));
}

TEST(ExtractSlice, HeightWithoutBlocksGivesAnEmptySlice) {
  const ShaftVolume& sh = shaft();
  const SliceImage above = extractSlice(sh.volume, sh.layerZ(ShaftVolume::kLayerHi + 1));
  EXPECT_EQ(above.width, 0);
  EXPECT_EQ(above.height, 0);
  EXPECT_TRUE(above.empty());
  EXPECT_TRUE(above.tsd.empty());
  EXPECT_DOUBLE_EQ(above.z_world, sh.layerZ(ShaftVolume::kLayerHi + 1));
  EXPECT_EQ(extractSlice(sh.volume, sh.layerZ(ShaftVolume::kLayerLo - 1)).width, 0);
  EXPECT_EQ(extractSlice(sh.volume, 1e12).width, 0);  // beyond any block index
  EXPECT_FALSE(layerZRange(TsdVolume(ShaftVolume::config())));
  EXPECT_THROW(extractSlice(sh.volume, NAN), std::invalid_argument);
}

TEST(ExtractSlice, RefusesAbsurdlySpreadBlocks) {
  TsdVolume v(ShaftVolume::config());
  v.allocate({0, 0, 0});
  v.allocate({3000, 0, 0});  // 24000 voxels apart
  try {
    extractSlice(v, 0.0);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("would be 24010 x 10 voxels (more than 20000 per side)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(extractSlice(v, 1.0).width, 0);  // other layers are fine
}

// ---- rendering ------------------------------------------------------------------------------

cv::Vec3b pixelOf(const cv::Mat& img, const SliceRenderLayout& l, const SliceImage& s, int col,
                  int row) {
  const int x = l.data_x + col * l.scale + l.scale / 2;
  const int y = l.data_y + (s.height - 1 - row) * l.scale + l.scale / 2;
  return img.at<cv::Vec3b>(y, x);  // BGR
}
int red(const cv::Vec3b& c) {
  return c[2];
}
int green(const cv::Vec3b& c) {
  return c[1];
}
int blue(const cv::Vec3b& c) {
  return c[0];
}
int brightness(const cv::Vec3b& c) {
  return c[0] + c[1] + c[2];
}
bool isGrey128(const cv::Vec3b& c) {
  return c == cv::Vec3b(128, 128, 128);
}

struct Rendered {
  cv::Mat image;
  SliceRenderLayout layout;
};
Rendered render(const SliceImage& s, const SliceRenderOptions& o, const test::TempDir& tmp,
                const std::string& name) {
  const std::filesystem::path p = tmp / name;
  const SliceRenderLayout l = writeSlicePng(p, s, o);
  cv::Mat img = cv::imread(p.string(), cv::IMREAD_COLOR);
  EXPECT_FALSE(img.empty());
  EXPECT_EQ(img.cols, l.image_width);
  EXPECT_EQ(img.rows, l.image_height);
  return {img, l};
}

TEST(SliceColor, RedForRockBlueForFreeBrightestAtTheSurfaceGreyUnobserved) {
  const auto rock = sliceColorRgb(-1), free = sliceColorRgb(1);
  EXPECT_GT(rock[0], rock[2] + 60);
  EXPECT_GT(free[2], free[0] + 60);
  auto sum = [](const std::array<std::uint8_t, 3>& c) { return c[0] + c[1] + c[2]; };
  EXPECT_GT(sum(sliceColorRgb(-0.02f)), sum(rock) + 100);
  EXPECT_GT(sum(sliceColorRgb(0.02f)), sum(free) + 100);
  EXPECT_GT(sum(sliceColorRgb(-0.5f)), sum(rock));  // monotonic darkening
  EXPECT_GT(sum(sliceColorRgb(0.5f)), sum(free));
  EXPECT_GT(sum(rock), 100);  // never black
  EXPECT_GT(sum(free), 100);
  EXPECT_EQ(sliceColorRgb(NAN), kUnobservedRgb);
  EXPECT_NE(free, kUnobservedRgb);
}

TEST(WriteSlicePng, DataImageHasTheExpectedSizeAndColours) {
  test::TempDir tmp;
  const ShaftVolume& sh = shaft();
  const SliceImage s = extractSlice(sh.volume, sh.layerZ(-380));
  const Rendered r = render(s, {600, false}, tmp, "data.png");
  const int scale = (600 + std::min(s.width, s.height) - 1) / std::min(s.width, s.height);
  EXPECT_EQ(r.layout.scale, scale);
  EXPECT_EQ(r.image.cols, s.width * scale);
  EXPECT_EQ(r.image.rows, s.height * scale);
  EXPECT_GE(std::min(r.image.cols, r.image.rows), 600);
  EXPECT_LT(std::min(s.width, s.height) * (scale - 1), 600);  // the smallest scale that does
  EXPECT_EQ(r.layout.data_x, 0);
  EXPECT_EQ(r.layout.data_y, 0);

  const double radius = ShaftVolume::kRadius;
  const int row = rowOf(s, 0.0);
  const int rock_col = colOf(s, -(radius + 0.12));  // tsd -1
  const int free_col = colOf(s, -(radius - 0.12));  // tsd +1
  const int wall_col = colOf(s, -radius);           // |tsd| < 0.2
  ASSERT_FLOAT_EQ(s.tsd[s.index(rock_col, row)], -1.0f);
  ASSERT_FLOAT_EQ(s.tsd[s.index(free_col, row)], 1.0f);
  ASSERT_LT(std::abs(s.tsd[s.index(wall_col, row)]), 0.2f);
  const cv::Vec3b rock = pixelOf(r.image, r.layout, s, rock_col, row);
  const cv::Vec3b free = pixelOf(r.image, r.layout, s, free_col, row);
  const cv::Vec3b wall = pixelOf(r.image, r.layout, s, wall_col, row);
  EXPECT_GT(red(rock), blue(rock) + 60);
  EXPECT_GT(red(rock), green(rock) + 60);
  EXPECT_GT(blue(free), red(free) + 60);
  EXPECT_GT(blue(free), green(free) + 40);
  const cv::Vec3b& far_same_side = s.tsd[s.index(wall_col, row)] < 0 ? rock : free;
  EXPECT_GT(brightness(wall), brightness(far_same_side) + 100);
  // Unobserved: the shaft's middle, a sector with blocks but no data, one without blocks, and
  // the margin. All exactly the neutral grey, never the free-space blue.
  EXPECT_TRUE(isGrey128(pixelOf(r.image, r.layout, s, colOf(s, 0), rowOf(s, 0))));
  const double a = -65 * M_PI / 180, b = 115 * M_PI / 180;
  EXPECT_TRUE(isGrey128(pixelOf(r.image, r.layout, s, colOf(s, radius * std::cos(a)),
                                rowOf(s, radius * std::sin(a)))));
  EXPECT_TRUE(isGrey128(pixelOf(r.image, r.layout, s, colOf(s, (radius - 0.12) * std::cos(b)),
                                rowOf(s, (radius - 0.12) * std::sin(b)))));
  EXPECT_TRUE(isGrey128(r.image.at<cv::Vec3b>(0, 0)));
  EXPECT_LT(std::filesystem::file_size(tmp / "data.png"), 200u * 1024u);
}

// North-west block rock, south-west block free, south-east block allocated but unobserved, no
// north-east block: every quadrant differs, so a flip or a transposition shows.
SliceImage quadrants() {
  static TsdVolume v = [] {
    TsdVolume vol(ShaftVolume::config());
    VoxelBlock rock{}, free{};
    rock.fill({quantise(-1), 3});
    free.fill({quantise(1), 3});
    vol.block(vol.allocate({0, 1, 0})) = rock;
    vol.block(vol.allocate({0, 0, 0})) = free;
    vol.allocate({1, 0, 0});
    return vol;
  }();
  return extractSlice(v, 0.0);
}

TEST(WriteSlicePng, NorthIsUpAndEastIsRight) {
  test::TempDir tmp;
  const SliceImage s = quadrants();
  ASSERT_EQ(s.width, 18);
  ASSERT_EQ(s.height, 18);
  for (const bool annotate : {false, true}) {
    const Rendered r = render(s, {300, annotate}, tmp, "q.png");
    const cv::Mat& img = r.image;
    const SliceRenderLayout& l = r.layout;
    ASSERT_EQ(l.scale, 17);  // ceil(300 / 18)
    // Image coordinates straight, not through the slice's row convention.
    auto at = [&](double fx, double fy) {  // fractions of the data rectangle, y from the top
      return img.at<cv::Vec3b>(l.data_y + static_cast<int>(fy * l.data_height),
                               l.data_x + static_cast<int>(fx * l.data_width));
    };
    EXPECT_GT(red(at(0.25, 0.25)), blue(at(0.25, 0.25)) + 60) << annotate;  // top-left: rock
    EXPECT_GT(blue(at(0.25, 0.75)), red(at(0.25, 0.75)) + 60) << annotate;  // bottom-left: free
    EXPECT_TRUE(isGrey128(at(0.75, 0.75))) << annotate;  // bottom-right: unobserved block
    EXPECT_TRUE(isGrey128(at(0.75, 0.25))) << annotate;  // top-right: no block
    EXPECT_EQ(l.data_width, 18 * 17);
    EXPECT_EQ(l.data_height, 18 * 17);
  }
}

TEST(WriteSlicePng, AnnotationsSitInAMarginAndNeverCoverData) {
  test::TempDir tmp;
  const ShaftVolume& sh = shaft();
  const SliceImage s = extractSlice(sh.volume, sh.layerZ(-380));
  const Rendered plain = render(s, {600, false}, tmp, "plain.png");
  const Rendered ann = render(s, {600, true}, tmp, "annotated.png");
  const SliceRenderLayout& l = ann.layout;
  EXPECT_EQ(l.scale, plain.layout.scale);
  EXPECT_EQ(l.data_width, plain.image.cols);
  EXPECT_EQ(l.data_height, plain.image.rows);
  EXPECT_GT(l.data_y, 40);                                   // a title band above
  EXPECT_GT(l.image_height - l.data_y - l.data_height, 40);  // a legend band below
  const cv::Rect data(l.data_x, l.data_y, l.data_width, l.data_height);
  ASSERT_TRUE((data & cv::Rect(0, 0, l.image_width, l.image_height)) == data);
  // The data region is pixel for pixel the plain rendering.
  cv::Mat diff;
  cv::absdiff(ann.image(data), plain.image, diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);

  // Something is drawn in the bands: dark text above, the legend below with its red and blue
  // gradient and the grey swatch.
  const cv::Mat top = ann.image(cv::Rect(0, 0, l.image_width, l.data_y - 2));
  const cv::Mat bottom = ann.image(cv::Rect(0, l.data_y + l.data_height + 2, l.image_width,
                                            l.image_height - l.data_y - l.data_height - 2));
  auto count = [](const cv::Mat& m, auto pred) {
    int n = 0;
    for (int y = 0; y < m.rows; ++y)
      for (int x = 0; x < m.cols; ++x)
        n += pred(m.at<cv::Vec3b>(y, x)) ? 1 : 0;
    return n;
  };
  EXPECT_GT(count(top, [](const cv::Vec3b& c) { return brightness(c) < 200; }), 200);
  EXPECT_GT(count(bottom, [](const cv::Vec3b& c) { return red(c) > blue(c) + 60; }), 500);
  EXPECT_GT(count(bottom, [](const cv::Vec3b& c) { return blue(c) > red(c) + 60; }), 500);
  EXPECT_GE(count(bottom, isGrey128), 100);
  EXPECT_EQ(count(top, [](const cv::Vec3b& c) { return red(c) > blue(c) + 60; }), 0);
  EXPECT_LT(std::filesystem::file_size(tmp / "annotated.png"), 200u * 1024u);
}

TEST(WriteSlicePng, ScaleBarLengthIsRoundAndAFifthToAThirdOfTheWidth) {
  EXPECT_DOUBLE_EQ(scaleBarLengthM(4.0), 1.0);
  EXPECT_DOUBLE_EQ(scaleBarLengthM(3.0), 1.0);  // exactly a third
  EXPECT_DOUBLE_EQ(scaleBarLengthM(7.0), 2.0);
  EXPECT_DOUBLE_EQ(scaleBarLengthM(0.45), 0.1);
  EXPECT_DOUBLE_EQ(scaleBarLengthM(5.34), 1.5);  // 1 m is under a fifth, 2 m over a third
  EXPECT_DOUBLE_EQ(scaleBarLengthM(1.4), 0.3);   // no 1-2-5 value fits [0.28, 0.467]
  EXPECT_DOUBLE_EQ(scaleBarLengthM(15.0), 5.0);
  for (double w = 0.3; w < 400; w *= 1.07) {
    const double l = scaleBarLengthM(w);
    EXPECT_GE(l, w / 5 * (1 - 1e-9)) << w;
    EXPECT_LE(l, w / 3 * (1 + 1e-9)) << w;
  }
  EXPECT_THROW(scaleBarLengthM(0), std::invalid_argument);
}

TEST(WriteSlicePng, SmallMinimumSizeKeepsOneVoxelPerPixel) {
  test::TempDir tmp;
  const SliceImage s = quadrants();
  const Rendered r = render(s, {10, false}, tmp, "small.png");
  EXPECT_EQ(r.layout.scale, 1);
  EXPECT_EQ(r.image.cols, 18);
  EXPECT_EQ(r.image.rows, 18);
}

TEST(WriteSlicePng, RefusesEmptyOrInconsistentSlices) {
  test::TempDir tmp;
  EXPECT_THROW(writeSlicePng(tmp / "e.png", SliceImage{}), std::invalid_argument);
  SliceImage bad = quadrants();
  bad.weight.pop_back();
  EXPECT_THROW(writeSlicePng(tmp / "e.png", bad), std::invalid_argument);
  EXPECT_THROW(writeSlicePng(tmp / "e.png", quadrants(), {0, true}), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(tmp / "e.png"));
}

TEST(WriteSlicePng, AFailedWriteLeavesTheOldFile) {
  test::TempDir tmp;
  const std::filesystem::path p = tmp / "slice.png";
  writeSlicePng(p, quadrants());
  const std::string before = test::readFile(p);
  ASSERT_GT(before.size(), 1000u);
  // The writer's temporary name is taken by a directory, so creating the temporary fails.
  const std::filesystem::path blocker = p.string() + ".tmp-" + std::to_string(::getpid());
  std::filesystem::create_directories(blocker / "keep");
  const SliceImage other = extractSlice(shaft().volume, shaft().layerZ(-380));
  EXPECT_THROW(writeSlicePng(p, other), std::runtime_error);
  EXPECT_EQ(test::readFile(p), before);
  std::filesystem::remove_all(blocker);
  // An empty slice is refused before anything is written.
  EXPECT_THROW(writeSlicePng(p, SliceImage{}), std::invalid_argument);
  EXPECT_EQ(test::readFile(p), before);
  // And a good write replaces it.
  writeSlicePng(p, other);
  EXPECT_NE(test::readFile(p), before);
}

// ---- the command ----------------------------------------------------------------------------

TEST(SliceCommand, WritesTheImageAndSaysWhatItDrew) {
  test::TempDir tmp;
  const std::filesystem::path vol = tmp / "shaft.swv", png = tmp / "s.png";
  saveVolume(vol, shaft().volume);
  testing::internal::CaptureStdout();
  const int status = cli::runSlice({vol.string(), "--depth", "11.41", "--out", png.string(),
                                    "--size", "300", "--no-annotations"},
                                   NullProgress::instance());
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(status, 0);
  const SliceImage s = extractSlice(shaft().volume, -11.41);
  ASSERT_DOUBLE_EQ(s.z_world, shaft().layerZ(-380));  // -11.40 m
  const int scale = (300 + std::min(s.width, s.height) - 1) / std::min(s.width, s.height);
  char expected[200];
  std::snprintf(expected, sizeof expected,
                "at depth 11.40 m (z -11.400 m): %d x %d voxels of 0.030 m, %.1f%% observed, "
                "%d x %d px image",
                s.width, s.height, 100.0 * s.observedFraction(), s.width * scale, s.height * scale);
  EXPECT_NE(out.find(expected), std::string::npos) << out;
  const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);
  EXPECT_EQ(img.cols, s.width * scale);
  EXPECT_EQ(img.rows, s.height * scale);
}

TEST(SliceCommand, ADepthWithoutBlocksNamesTheVolumeAndItsDepthRange) {
  test::TempDir tmp;
  const std::filesystem::path vol = tmp / "shaft.swv", png = tmp / "s.png";
  saveVolume(vol, shaft().volume);
  try {
    cli::runSlice({vol.string(), "--depth", "30", "--out", png.string()}, NullProgress::instance());
    FAIL() << "accepted";
  } catch (const UsageError& e) {
    FAIL() << "a usage error (exit 2) instead of a failure (exit 1): " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              vol.string() +
                  " has no blocks at depth 30.00 m; its blocks span depths 10.11 .. 12.00 m "
                  "below the collar");
  }
  EXPECT_FALSE(std::filesystem::exists(png));
  EXPECT_THROW(cli::runSlice({vol.string(), "--out", png.string()}, NullProgress::instance()),
               UsageError);  // --depth is required
}

}  // namespace
}  // namespace sw
