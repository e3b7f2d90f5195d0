// The shaft axis, the developed view and the cross-sections of changes (issue 5), on simulated
// shafts with known geometry: a reference scene and a current scene with a bulge and a spall, both
// fused from their true poses (a perfect alignment).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>

#include "core/change/CrossSection.h"
#include "core/change/DevelopedView.h"
#include "core/change/ShaftAxis.h"
#include "core/sim/ShaftModel.h"
#include "core/tsd/Mesh.h"
#include "core/tsd/SensorModel.h"
#include "support/ShaftScenes.h"
#include "support/TestSupport.h"

namespace sw {
namespace {

constexpr double kVoxel = 0.02;
constexpr double kDeg = std::numbers::pi / 180;

// The changes of the current scene (sim::ChangeSpec: bearing, depth, size, displacement). Away
// from the guide rails (about 85-95 and 250-285 deg), the pipe column (243 deg) and the bunton
// levels (2 and 6 m), so that the wall behind them is in plain view.
constexpr double kBulgeBearing = 135, kBulgeDepth = 4.0, kBulgeDisplacement = 0.05;
// Deeper than the truncation (6 cm): the displacement must follow the normal to the wall.
constexpr double kSpallBearing = 200, kSpallDepth = 5.0, kSpallDisplacement = 0.08;
constexpr double kQuietBearing = 330;  // plain wall, no change

VolumeConfig volumeConfig() {
  VolumeConfig v;
  v.voxel_size_m = kVoxel;
  v.truncation_m = 3 * kVoxel;
  v.free_space_m = 3 * kVoxel;
  return v;
}

TsdVolume fuse(const test::SimulatedFrames& f) {
  TsdVolume volume(volumeConfig(), f.T_world_sensor_true.front().translation());
  for (std::size_t i = 0; i < f.clouds.size(); ++i)
    PointsModel(f.clouds[i]).integrate(volume, f.T_world_sensor_true[i]);
  return volume;
}

sim::ChangeSpec wallChange(sim::ChangeType type, double bearing, double depth, double size,
                           double displacement) {
  sim::ChangeSpec c;
  c.type = type;
  c.bearing_deg = bearing;
  c.depth_m = depth;
  c.width_m = c.height_m = size;
  c.displacement_m = displacement;
  return c;
}

// 6 m of the demo shaft (frames from 1 to 7 m depth) with 5 mm range noise.
struct Scene {
  sim::SimConfig config;
  sim::ShaftModel model;
  TsdVolume reference, current;
  ShaftAxis axis;

  static sim::SimConfig makeConfig() {
    sim::SimConfig c = test::shortShaftConfig(6, 0.005);
    c.changes = {
        wallChange(sim::ChangeType::Bulge, kBulgeBearing, kBulgeDepth, 0.8, kBulgeDisplacement),
        wallChange(sim::ChangeType::Spall, kSpallBearing, kSpallDepth, 0.6, kSpallDisplacement)};
    return c;
  }
  Scene()
      : config(makeConfig()),
        model(sim::buildShaftModel(config)),
        reference(fuse(test::simulateFrames(config, false))),
        current(fuse(test::simulateFrames(config, true))),
        axis(estimateShaftAxis(reference)) {}

  static const Scene& get() {
    static const Scene scene;
    return scene;
  }
  Eigen::Vector2d trueCentre(double z) const { return sim::makeShaftAxis(config).center(z); }

  // The changes as the detector would report them, with the true boxes.
  ChangeSet changes() const {
    ChangeSet set;
    for (std::size_t i = 0; i < model.changes.size(); ++i) {
      const sim::ChangeTruth& t = model.changes[i];
      DetectedChange c;
      c.id = static_cast<int>(i) + 1;
      c.kind = t.gain ? ChangeKind::Gain : ChangeKind::Loss;
      c.box.center = t.box.center;
      c.box.extent = t.box.extent;
      c.box.axes = t.box.axes;
      c.max_displacement_m = t.max_displacement_m;
      c.mean_displacement_m = 0.5 * t.max_displacement_m;
      c.depth_m = t.depth_m;
      c.bearing_deg = t.bearing_deg;
      set.changes.push_back(c);
    }
    return set;
  }
};

// Mean and largest |value| of the compared cells within +-half cells of (bearing, z).
struct Patch {
  double mean = 0, max_abs = 0;
  int cells = 0;
};
Patch patch(const DisplacementGrid& g, double bearing_deg, double z, int half) {
  Patch p;
  const auto cell = g.cellAt(bearing_deg, z);
  if (!cell) return p;
  for (int dr = -half; dr <= half; ++dr)
    for (int dc = -half; dc <= half; ++dc) {
      const int row = (*cell)[1] + dr;
      const int col = ((*cell)[0] + dc + g.width) % g.width;
      if (row < 0 || row >= g.height) continue;
      const std::size_t i = g.index(col, row);
      if (g.coverage[i] != WallCoverage::Compared) continue;
      p.mean += static_cast<double>(g.displacement_m[i]);
      p.max_abs = std::max(p.max_abs, std::abs(static_cast<double>(g.displacement_m[i])));
      ++p.cells;
    }
  if (p.cells > 0) p.mean /= p.cells;
  return p;
}

double angleDifference(double a, double b) {
  return std::abs(std::remainder(a - b, 360.0));
}

cv::Mat decode(const std::vector<std::uint8_t>& png) {
  return cv::imdecode(
      cv::Mat(1, static_cast<int>(png.size()), CV_8U, const_cast<std::uint8_t*>(png.data())),
      cv::IMREAD_COLOR);
}

template <class F>
void expectInvalidArgument(F&& f, const std::string& message) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected: " << message;
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(test::contains(e.what(), message)) << e.what();
  }
}

// ---- shaft axis ---------------------------------------------------------------------------

// The simulator's axis is inclined 0.3 deg and meanders by 8 cm. On a wall without undulation
// the centre is found to about a millimetre (measured: 1.2 mm at worst).
TEST(ShaftAxis, MatchesTheSimulatedAxisOfASmoothWall) {
  sim::SimConfig c = test::shortShaftConfig(6, 0.005);
  c.undulation_amplitude_m = 0;
  const ShaftAxis axis = estimateShaftAxis(fuse(test::simulateFrames(c)));
  const sim::ShaftAxis truth = sim::makeShaftAxis(c);
  int circles = 0;
  for (const ShaftAxis::Sample& sample : axis.samples())
    circles += sample.fit == ShaftAxis::Fit::Circle ? 1 : 0;
  EXPECT_GE(circles, 10);
  double worst = 0;
  for (double z = -1.5; z >= -6.5; z -= 0.25)
    worst = std::max(worst, (axis.centreAt(z) - truth.center(z)).norm());
  EXPECT_LT(worst, 0.005);
  EXPECT_NEAR(axis.typicalRadius(), c.radius_m, 0.01);
}

// The demo wall undulates by 4 cm (metre-scale waviness with random phase): its best-fitting
// circle is genuinely off the simulator's axis, by up to 3.2 cm here (measured), slowly varying
// with depth.
TEST(ShaftAxis, WithinTheUndulationOfTheSimulatedAxis) {
  const Scene& s = Scene::get();
  double worst = 0;
  for (double z = -1.5; z >= -6.5; z -= 0.25)
    worst = std::max(worst, (s.axis.centreAt(z) - s.trueCentre(z)).norm());
  EXPECT_LT(worst, 0.04);
  EXPECT_NEAR(s.axis.typicalRadius(), s.config.radius_m, 0.03);
}

TEST(ShaftAxis, BearingOfWallPointsAtKnownBearings) {
  const Scene& s = Scene::get();
  const sim::Wall& wall = s.model.reference.wall();
  for (const double b : {0.0, 30.0, 90.0, 135.0, 180.0, 225.0, 300.0, 359.5})
    for (const double z : {-2.3, -4.0, -5.7}) {
      const Eigen::Vector3d p = wall.surfacePoint(wall.section().uAtBearing(b * kDeg), z);
      const double got = s.axis.bearingDeg(p);
      EXPECT_GE(got, 0.0);
      EXPECT_LT(got, 360.0);
      EXPECT_LT(angleDifference(got, b), 1.0) << "bearing " << b << " at z " << z;
    }
}

TEST(ShaftAxis, BearingIsClockwiseFromNorth) {
  const ShaftAxis axis({ShaftAxis::Sample{-1.0, {1.0, 2.0}, 2.0, 100, ShaftAxis::Fit::Circle},
                        ShaftAxis::Sample{-0.5, {1.0, 2.0}, 2.0, 100, ShaftAxis::Fit::Circle}},
                       0.5);
  EXPECT_NEAR(axis.bearingDeg({1.0, 3.0, -0.7}), 0.0, 1e-9);    // north
  EXPECT_NEAR(axis.bearingDeg({2.0, 2.0, -0.7}), 90.0, 1e-9);   // east
  EXPECT_NEAR(axis.bearingDeg({1.0, 1.0, -0.7}), 180.0, 1e-9);  // south
  EXPECT_NEAR(axis.bearingDeg({0.0, 2.0, -0.7}), 270.0, 1e-9);  // west
  EXPECT_NEAR(axis.bearingDeg({0.9, 3.0, -0.7}), 360 - std::atan(0.1) / kDeg, 1e-9);
  EXPECT_NEAR(axis.radialDistance({4.0, 6.0, -0.7}), 5.0, 1e-12);
}

TEST(ShaftAxis, InterpolatesBetweenBinsAndHoldsBeyondTheEnds) {
  const ShaftAxis axis({ShaftAxis::Sample{-2.0, {0.0, 0.0}, 2.0, 100, ShaftAxis::Fit::Circle},
                        ShaftAxis::Sample{-1.5, {0.1, -0.2}, 3.0, 100, ShaftAxis::Fit::Circle}},
                       0.5);
  EXPECT_NEAR(axis.centreAt(-1.75).x(), 0.05, 1e-12);
  EXPECT_NEAR(axis.centreAt(-1.75).y(), -0.1, 1e-12);
  EXPECT_NEAR(axis.radiusAt(-1.6), 2.8, 1e-12);
  EXPECT_EQ(axis.centreAt(-9.0), Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(axis.centreAt(5.0), Eigen::Vector2d(0.1, -0.2));
}

// rect60's section (5 x 3 m, rounded corners, buntons at |x| = 1.3 m): not a circle, so the
// centre is the middle of the wall's extent.
TEST(ShaftAxis, RectangularShaft) {
  sim::SimConfig c = test::shortShaftConfig(3, 0.005);
  c.shape = sim::ShaftShape::Rectangle;
  c.size_m = {5.0, 3.0};
  c.corner_radius_m = 0.5;
  c.bunton_offset_m = 1.3;
  c.pipe_position_m = {2.0, -0.8};
  const TsdVolume reference = fuse(test::simulateFrames(c));
  const ShaftAxis axis = estimateShaftAxis(reference);
  const sim::ShaftAxis truth = sim::makeShaftAxis(c);
  int extents = 0;
  for (const ShaftAxis::Sample& sample : axis.samples())
    extents += sample.fit == ShaftAxis::Fit::Extent ? 1 : 0;
  EXPECT_GE(extents, 4);
  double worst = 0;
  for (double z = -1.5; z >= -3.5; z -= 0.25)
    worst = std::max(worst, (axis.centreAt(z) - truth.center(z)).norm());
  EXPECT_LT(worst, 0.03);
  // A point on the east wall's middle, and one at the north-east corner's diagonal.
  const Eigen::Vector2d o = truth.center(-2.5);
  EXPECT_LT(angleDifference(axis.bearingDeg({o.x() + 2.5, o.y(), -2.5}), 90), 1.0);
  EXPECT_LT(angleDifference(axis.bearingDeg({o.x() + 1.5, o.y() + 1.5, -2.5}), 45), 1.0);
}

TEST(ShaftAxis, Errors) {
  const TsdVolume empty(volumeConfig());
  expectInvalidArgument([&] { estimateShaftAxis(empty); }, "the reference volume is empty");
  TsdVolume unobserved(volumeConfig());
  unobserved.allocate({0, 0, 0});
  expectInvalidArgument([&] { estimateShaftAxis(unobserved); }, "holds no wall surface");
  ShaftAxisConfig bad;
  bad.bin_m = 0;
  expectInvalidArgument([&] { estimateShaftAxis(Scene::get().reference, bad); },
                        "bin height must be at least 0.05 m");
  expectInvalidArgument([] { ShaftAxis({}, 0.5); }, "at least one sample");
  expectInvalidArgument(
      [] {
        ShaftAxis({ShaftAxis::Sample{-2.0}, ShaftAxis::Sample{-1.0}}, 0.5);
      },
      "evenly spaced");
}

// Read a few blocks at a time, the wall gives the same axis to the bit as from all of its points
// at once (how a kilometre of shaft is read).
TEST(ShaftAxis, ReadInStretchesIsTheSameAsFromAllWallPoints) {
  const Scene& s = Scene::get();
  const ShaftAxis whole = estimateShaftAxis(extractSurfacePoints(s.reference));
  ShaftAxisConfig small;
  small.stretch_blocks = 64;  // one block layer, 16 cm, a stretch
  for (const ShaftAxis& axis : {s.axis, estimateShaftAxis(s.reference, small)}) {
    ASSERT_EQ(axis.samples().size(), whole.samples().size());
    for (std::size_t i = 0; i < whole.samples().size(); ++i) {
      const ShaftAxis::Sample &a = axis.samples()[i], &b = whole.samples()[i];
      EXPECT_EQ(a.z, b.z) << i;
      EXPECT_EQ(a.centre, b.centre) << i;
      EXPECT_EQ(a.radius_m, b.radius_m) << i;
      EXPECT_EQ(a.points, b.points) << i;
      EXPECT_EQ(a.fit, b.fit) << i;
    }
  }
  ShaftAxisConfig none;
  none.stretch_blocks = 0;
  expectInvalidArgument([&] { estimateShaftAxis(s.reference, none); }, "stretch_blocks");
}

// ---- developed view -----------------------------------------------------------------------

// The same cells to the bit whether the current's wall is read one block layer at a time or all
// at once.
TEST(DevelopedView, ReadInStretchesIsTheSameAsAtOnce) {
  const Scene& s = Scene::get();
  DevelopedViewConfig at_once, small;
  at_once.stretch_blocks = std::size_t{1} << 40;
  small.stretch_blocks = 64;
  const DisplacementGrid a = sampleDisplacement(s.reference, s.current, s.axis, at_once);
  const DisplacementGrid b = sampleDisplacement(s.reference, s.current, s.axis, small);
  ASSERT_EQ(a.displacement_m.size(), b.displacement_m.size());
  EXPECT_GT(a.comparedFraction(), 0.6);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.displacement_m.size(); ++i) {
    const float x = a.displacement_m[i], y = b.displacement_m[i];
    differ += a.coverage[i] != b.coverage[i] ||
              (std::isnan(x) ? !std::isnan(y) : std::memcmp(&x, &y, sizeof x) != 0);
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(a.filled, b.filled);
  // A window read from stretches shared between calls (as the report does) is the same too.
  DevelopedViewConfig window;
  window.z_min = -5.5;
  window.z_max = -3.5;
  const SurfacePointStretches wall(s.current);
  const DisplacementGrid own = sampleDisplacement(s.reference, s.current, s.axis, window);
  const DisplacementGrid shared = sampleDisplacement(s.reference, wall, s.axis, window);
  ASSERT_EQ(own.displacement_m.size(), shared.displacement_m.size());
  EXPECT_GT(own.comparedFraction(), 0.6);
  EXPECT_EQ(std::memcmp(own.displacement_m.data(), shared.displacement_m.data(),
                        own.displacement_m.size() * sizeof(float)),
            0);
  EXPECT_TRUE(own.coverage == shared.coverage);
  DevelopedViewConfig none;
  none.stretch_blocks = 0;
  expectInvalidArgument([&] { sampleDisplacement(s.reference, s.current, s.axis, none); },
                        "stretch_blocks");
}

TEST(DevelopedView, DisplacementAtTheChangesAndNoneElsewhere) {
  const Scene& s = Scene::get();
  const DisplacementGrid g = sampleDisplacement(s.reference, s.current, s.axis);
  // About one voxel of arc per column at the shaft's radius, one voxel of depth per row.
  EXPECT_NEAR(g.width, 2 * std::numbers::pi * s.config.radius_m / kVoxel, 10);
  EXPECT_NEAR(g.row_m, kVoxel, 1e-12);
  EXPECT_NEAR(g.col_deg * g.width, 360.0, 1e-9);
  EXPECT_GT(g.comparedFraction(), 0.6);

  const Patch bulge = patch(g, kBulgeBearing, -kBulgeDepth, 2);
  ASSERT_GE(bulge.cells, 20);
  EXPECT_NEAR(bulge.mean, kBulgeDisplacement, 0.01);
  const Patch spall = patch(g, kSpallBearing, -kSpallDepth, 2);
  ASSERT_GE(spall.cells, 20);
  EXPECT_NEAR(spall.mean, -kSpallDisplacement, 0.01);
  const Patch quiet = patch(g, kQuietBearing, -kBulgeDepth, 10);
  ASSERT_GE(quiet.cells, 300);
  EXPECT_LT(std::abs(quiet.mean), 0.003);
  EXPECT_LT(quiet.max_abs, 0.015);
}

// The view skips current wall points seen fewer than min_weight times; where the change
// detection compared voxels seen fewer times (walls seen once or twice), the view follows it.
TEST(DevelopedView, TheMinimumWeightFollowsTheChangeDetection) {
  const int defaults = DevelopedViewConfig{}.min_weight;
  // A changes.json that does not say changes nothing.
  EXPECT_EQ(developedViewConfigFor(DetectionLimit{}).min_weight, defaults);
  DetectionLimit limit;
  limit.min_weight_used = 1;
  EXPECT_EQ(developedViewConfigFor(limit).min_weight, 1);
  limit.min_weight_used = 4;
  EXPECT_EQ(developedViewConfigFor(limit).min_weight, defaults);
}

TEST(DevelopedView, HeightCapAveragesRowsAndZRangeCrops) {
  const Scene& s = Scene::get();
  DevelopedViewConfig config;
  config.z_min = -6.0;
  config.z_max = -2.0;
  config.max_height_px = 80;  // 4 m in 80 rows of 5 cm
  const DisplacementGrid g = sampleDisplacement(s.reference, s.current, s.axis, config);
  EXPECT_EQ(g.height, 80);
  EXPECT_NEAR(g.z_top, -2.0, 1e-12);
  EXPECT_NEAR(g.zBottom(), -6.0, 1e-9);
  EXPECT_NEAR(g.row_m, 0.05, 1e-12);
  EXPECT_NEAR(patch(g, kBulgeBearing, -kBulgeDepth, 1).mean, kBulgeDisplacement, 0.01);
  EXPECT_FALSE(g.cellAt(10, -1.9).has_value());
  EXPECT_FALSE(g.cellAt(10, -6.1).has_value());
  EXPECT_EQ((*g.cellAt(-90, -2.01))[0], (*g.cellAt(270, -2.01))[0]);
}

TEST(DevelopedView, PngShowsTheChangesWhereTheLayoutSays) {
  const Scene& s = Scene::get();
  const DisplacementGrid g = sampleDisplacement(s.reference, s.current, s.axis);
  const ChangeSet changes = s.changes();
  DevelopedViewLayout layout;
  const std::vector<std::uint8_t> png = encodeDevelopedViewPng(g, changes, s.axis, {}, &layout);
  const cv::Mat img = decode(png);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, layout.image_width);
  EXPECT_EQ(img.rows, layout.image_height);
  // The shorter side (6.5 m of depth, about 330 rows) is scaled up to 600 pixels.
  EXPECT_EQ(layout.data_width, 2 * g.width);
  EXPECT_EQ(layout.data_height, 2 * g.height);

  ASSERT_EQ(layout.outlines.size(), 2u);
  EXPECT_EQ(layout.outlines[0].kind, ChangeKind::Gain);
  EXPECT_LT(layout.outlines[0].bearing_min_deg, kBulgeBearing);
  EXPECT_GT(layout.outlines[0].bearing_max_deg, kBulgeBearing);
  EXPECT_LT(layout.outlines[0].z_min, -kBulgeDepth);
  EXPECT_GT(layout.outlines[0].z_max, -kBulgeDepth);

  const Eigen::Vector2d at_bulge = layout.toImage(kBulgeBearing, -kBulgeDepth);
  const Eigen::Vector2d at_spall = layout.toImage(kSpallBearing, -kSpallDepth);
  const Eigen::Vector2d quiet = layout.toImage(kQuietBearing, -kBulgeDepth);
  EXPECT_EQ(layout.changeAt(at_bulge.x(), at_bulge.y()), 1);
  EXPECT_EQ(layout.changeAt(at_spall.x(), at_spall.y()), 2);
  EXPECT_EQ(layout.changeAt(quiet.x(), quiet.y()), 0);
  EXPECT_NEAR(layout.bearingAt(at_bulge.x()), kBulgeBearing, 1e-9);
  EXPECT_NEAR(layout.zAt(at_bulge.y()), -kBulgeDepth, 1e-9);

  // Gain is red, loss blue, unchanged wall near white.
  auto pixel = [&](const Eigen::Vector2d& p) {
    return img.at<cv::Vec3b>(static_cast<int>(p.y()), static_cast<int>(p.x()));  // BGR
  };
  EXPECT_GT(pixel(at_bulge)[2], pixel(at_bulge)[0] + 50);
  EXPECT_GT(pixel(at_bulge)[2], pixel(at_bulge)[1] + 80);
  EXPECT_GT(pixel(at_spall)[0], pixel(at_spall)[2] + 50);
  EXPECT_GT(pixel(quiet)[0], 200);
  EXPECT_GT(pixel(quiet)[2], 200);

  test::TempDir dir;
  const DevelopedViewLayout written =
      writeDevelopedViewPng(dir / "developed.png", g, changes, s.axis);
  const cv::Mat read = cv::imread((dir / "developed.png").string(), cv::IMREAD_COLOR);
  EXPECT_EQ(read.cols, written.image_width);
  EXPECT_EQ(read.rows, written.image_height);
  EXPECT_EQ(cv::norm(read, img, cv::NORM_INF), 0.0);
}

TEST(DevelopedView, FootprintAcrossNorthIsDrawnOnBothEdges) {
  const Scene& s = Scene::get();
  const DisplacementGrid g = sampleDisplacement(s.reference, s.current, s.axis);
  ChangeSet changes;
  DetectedChange c;
  c.id = 7;
  c.kind = ChangeKind::Loss;
  const Eigen::Vector2d centre = s.axis.centreAt(-3.0);
  c.box.center = {centre.x(), centre.y() + 2.5, -3.0};  // due north on the wall
  c.box.extent = {0.6, 0.1, 0.4};
  changes.changes.push_back(c);
  DevelopedViewLayout layout;
  encodeDevelopedViewPng(g, changes, s.axis, {}, &layout);
  ASSERT_EQ(layout.outlines.size(), 1u);
  EXPECT_EQ(layout.outlines[0].polygons_px.size(), 2u);
  EXPECT_GT(layout.outlines[0].bearing_min_deg, 350.0);
  EXPECT_GT(layout.outlines[0].bearing_max_deg, 360.0);
  const Eigen::Vector2d west = layout.toImage(359.0, -3.0), east = layout.toImage(1.0, -3.0);
  EXPECT_EQ(layout.changeAt(west.x(), west.y()), 7);
  EXPECT_EQ(layout.changeAt(east.x(), east.y()), 7);
}

TEST(DevelopedView, DisplacementColours) {
  using Rgb = std::array<std::uint8_t, 3>;
  EXPECT_EQ(displacementColorRgb(0.0f, 0.05), (Rgb{247, 247, 247}));
  EXPECT_EQ(displacementColorRgb(0.05f, 0.05), (Rgb{103, 0, 31}));
  EXPECT_EQ(displacementColorRgb(0.5f, 0.05), (Rgb{103, 0, 31}));  // clipped
  EXPECT_EQ(displacementColorRgb(-0.05f, 0.05), (Rgb{5, 48, 97}));
  EXPECT_EQ(displacementColorRgb(0.01f, 0.05), (Rgb{253, 219, 199}));
  EXPECT_EQ(displacementColorRgb(NAN, 0.05), kUnobservedRgb);
}

TEST(DevelopedView, Errors) {
  const Scene& s = Scene::get();
  const TsdVolume empty(volumeConfig());
  expectInvalidArgument([&] { sampleDisplacement(empty, s.current, s.axis); },
                        "developed view: the reference volume is empty");
  expectInvalidArgument([&] { sampleDisplacement(s.reference, empty, s.axis); },
                        "developed view: the current volume is empty");
  VolumeConfig coarse = volumeConfig();
  coarse.voxel_size_m = 0.04;
  coarse.truncation_m = coarse.free_space_m = 0.12;
  TsdVolume other(coarse);
  other.allocate({0, 0, 0});
  expectInvalidArgument([&] { sampleDisplacement(s.reference, other, s.axis); },
                        "voxel sizes differ (reference 0.020000 m, current 0.040000 m)");
  expectInvalidArgument([&] { sampleDisplacement(s.reference, s.current, ShaftAxis()); },
                        "the shaft axis is empty");
  DevelopedViewConfig c;
  c.z_min = -2;
  c.z_max = -3;
  expectInvalidArgument([&] { sampleDisplacement(s.reference, s.current, s.axis, c); },
                        "must be above z_min");
  c = {};
  c.colour_range_m = 0;
  expectInvalidArgument([&] { c.validate(); }, "colour_range_m must be positive");
  c = {};
  c.max_height_px = 4;
  expectInvalidArgument([&] { c.validate(); }, "max_height_px must be 16 .. 16384, got 4");
  expectInvalidArgument([&] { encodeDevelopedViewPng(DisplacementGrid{}, {}, s.axis); },
                        "the displacement grid is empty or inconsistent");

  DevelopedViewConfig small;
  small.z_min = -4.5;
  small.z_max = -3.5;
  const DisplacementGrid g = sampleDisplacement(s.reference, s.current, s.axis, small);
  ChangeSet changes;
  changes.changes.resize(1);
  changes.changes[0].id = 3;
  changes.changes[0].box.center = {0, 2.5, -4};
  changes.changes[0].box.extent = {1e9, 1e9, 1e9};  // drawn, clamped to the picture
  DevelopedViewLayout layout;
  EXPECT_FALSE(encodeDevelopedViewPng(g, changes, s.axis, small, &layout).empty());
  EXPECT_EQ(layout.outlines.size(), 1u);
  changes.changes[0].box.extent.x() = std::nan("");
  expectInvalidArgument([&] { encodeDevelopedViewPng(g, changes, s.axis, small); },
                        "developed view: change 3 has a non-finite box");
}

// ---- cross-section ------------------------------------------------------------------------

TEST(CrossSection, OutlinesDifferByTheChangesDisplacement) {
  const Scene& s = Scene::get();
  const CrossSectionData bulge = sampleCrossSection(s.reference, s.current, s.axis, -kBulgeDepth);
  EXPECT_NEAR(bulge.z_world, -kBulgeDepth, 0.5 * kVoxel);
  ASSERT_GT(bulge.reference.size(), 500u);
  ASSERT_GT(bulge.current.size(), 500u);
  // Mean over rays 1 deg apart: a single ray sees the fused wall's few millimetres of noise
  // (measured on plain wall: 2.2 mm rms, 5.7 mm at worst).
  auto apart = [](const CrossSectionData& d, double bearing, int half) {
    double sum = 0;
    int n = 0;
    for (int k = -half; k <= half; ++k) {
      const auto r_ref = outlineDistance(d.reference, d.centre, bearing + k);
      const auto r_cur = outlineDistance(d.current, d.centre, bearing + k);
      if (!r_ref || !r_cur) continue;
      sum += *r_ref - *r_cur;  // positive: the wall came in (gain)
      ++n;
    }
    EXPECT_EQ(n, 2 * half + 1) << "bearing " << bearing;
    return n > 0 ? sum / n : std::nan("");
  };
  EXPECT_NEAR(apart(bulge, kBulgeBearing, 2), kBulgeDisplacement, 0.01);
  EXPECT_NEAR(apart(bulge, kQuietBearing, 5), 0.0, 0.003);
  const auto r = outlineDistance(bulge.reference, bulge.centre, kQuietBearing);
  ASSERT_TRUE(r);
  EXPECT_NEAR(*r, s.config.radius_m, 0.07);  // undulation 4 cm, roughness 2 cm

  const CrossSectionData spall = sampleCrossSection(s.reference, s.current, s.axis, -kSpallDepth);
  EXPECT_NEAR(apart(spall, kSpallBearing, 2), -kSpallDisplacement, 0.01);
  EXPECT_NEAR(apart(spall, kQuietBearing, 5), 0.0, 0.003);
}

TEST(CrossSection, PngMarksTheChangedPartInTheInset) {
  const Scene& s = Scene::get();
  const ChangeSet changes = s.changes();
  const DetectedChange& bulge = changes.changes[0];
  const CrossSectionData d =
      sampleCrossSection(s.reference, s.current, s.axis, bulge.box.center.z());
  CrossSectionLayout layout;
  const cv::Mat img = decode(encodeCrossSectionPng(d, bulge, {}, &layout));
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, layout.image_width);
  EXPECT_EQ(img.rows, layout.image_height);
  EXPECT_EQ(std::max(layout.whole.width, layout.whole.height), 720);
  ASSERT_TRUE(layout.inset.has_value());
  EXPECT_EQ(layout.inset->width, 480);
  EXPECT_GT(layout.inset->px_per_m, 2 * layout.whole.px_per_m);

  // Half-way between the outlines at the change's bearing: tinted with the gain colour
  // (magenta: green well below red and blue).
  const double b = kBulgeBearing * kDeg;
  const double r = 0.5 * (*outlineDistance(d.reference, d.centre, kBulgeBearing) +
                          *outlineDistance(d.current, d.centre, kBulgeBearing));
  const Eigen::Vector2d p = d.centre + r * Eigen::Vector2d(std::sin(b), std::cos(b));
  const CrossSectionPanel& inset = *layout.inset;
  const int u = inset.x + static_cast<int>((p.x() - inset.x0) * inset.px_per_m);
  const int v = inset.y + static_cast<int>((inset.y1 - p.y()) * inset.px_per_m);
  const cv::Vec3b c = img.at<cv::Vec3b>(v, u);
  EXPECT_LT(c[1] + 60, c[2]) << c;
  EXPECT_LT(c[1] + 60, c[0]) << c;
  // The same spot seen in the whole section is where the layout says.
  const CrossSectionPanel& whole = layout.whole;
  EXPECT_GE((p.x() - whole.x0) * whole.px_per_m, 0);
  EXPECT_LE((p.x() - whole.x0) * whole.px_per_m, whole.width);

  test::TempDir dir;
  const CrossSectionLayout written =
      writeCrossSectionPng(dir / "section.png", s.reference, s.current, s.axis, bulge);
  const cv::Mat read = cv::imread((dir / "section.png").string(), cv::IMREAD_COLOR);
  EXPECT_EQ(read.cols, written.image_width);
  EXPECT_EQ(read.rows, written.image_height);
}

TEST(CrossSection, SliceOutlineOfACircle) {
  // tsd = (r - distance) / truncation around a circle of 1.3 m: the crossings lie on it.
  SliceImage s;
  s.width = s.height = 160;
  s.pixel_m = 0.02;
  s.x0 = -1.6;
  s.y0 = -1.55;
  const Eigen::Vector2d c(0.01, 0.03);
  constexpr double r = 1.3;
  for (int row = 0; row < s.height; ++row)
    for (int col = 0; col < s.width; ++col) {
      const double d =
          r - (Eigen::Vector2d(s.x0 + col * s.pixel_m, s.y0 + row * s.pixel_m) - c).norm();
      s.tsd.push_back(static_cast<float>(std::clamp(d / 0.06, -1.0, 1.0)));
      s.weight.push_back(std::abs(d) < 0.1 ? 5 : 0);
    }
  const std::vector<Segment2> outline = sliceOutline(s);
  // About one segment per voxel crossed: 2 pi r / voxel, up to sqrt(2) more on the diagonals.
  EXPECT_GT(outline.size(), 400u);
  EXPECT_LT(outline.size(), 600u);
  double worst = 0;
  for (const Segment2& seg : outline)
    worst = std::max({worst, std::abs((seg.a - c).norm() - r), std::abs((seg.b - c).norm() - r)});
  EXPECT_LT(worst, 0.001);
  for (const double b : {0.0, 77.0, 180.0, 301.0})
    EXPECT_NEAR(*outlineDistance(outline, c, b), r, 0.001) << b;
  EXPECT_FALSE(outlineDistance(outline, c + Eigen::Vector2d(5, 0), 90).has_value());
}

TEST(CrossSection, BoxSection) {
  Box3 box;
  box.center = {1, 2, -3};
  box.extent = {0.4, 2.0, 1.0};
  const double a = 30 * kDeg;  // rotated about z
  box.axes << std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1;
  const std::vector<Eigen::Vector2d> section = boxSection(box, -3.2);
  ASSERT_EQ(section.size(), 4u);
  double area = 0;  // shoelace, positive for counter-clockwise
  for (std::size_t i = 0; i < section.size(); ++i) {
    const Eigen::Vector2d& p = section[i];
    const Eigen::Vector2d& q = section[(i + 1) % section.size()];
    area += 0.5 * (p.x() * q.y() - q.x() * p.y());
  }
  EXPECT_NEAR(area, 0.8, 1e-9);
  EXPECT_TRUE(boxSection(box, -2.4).empty());
}

TEST(CrossSection, Errors) {
  const Scene& s = Scene::get();
  const TsdVolume empty(volumeConfig());
  expectInvalidArgument([&] { sampleCrossSection(empty, s.current, s.axis, -4); },
                        "cross-section: the reference volume is empty");
  expectInvalidArgument([&] { sampleCrossSection(s.reference, s.current, s.axis, std::nan("")); },
                        "cross-section: height is not finite");
  expectInvalidArgument([&] { sampleCrossSection(s.reference, s.current, s.axis, -40); },
                        "neither volume has a voxel layer at z = -40");
  expectInvalidArgument([&] { encodeCrossSectionPng(CrossSectionData{}, DetectedChange{}); },
                        "cross-section: no wall outline at z = 0");
  DetectedChange broken;
  broken.id = 4;
  broken.box.center.y() = std::nan("");
  const CrossSectionData d = sampleCrossSection(s.reference, s.current, s.axis, -4);
  expectInvalidArgument([&] { encodeCrossSectionPng(d, broken); },
                        "cross-section: change 4 has a non-finite box");
  CrossSectionConfig c;
  c.panel_px = 50;
  expectInvalidArgument([&] { c.validate(); }, "panel_px must be 100 .. 8000, got 50");
}

}  // namespace
}  // namespace sw
