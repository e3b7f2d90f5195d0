// The simulator's geometry: cross-sections, noise, the wall ray caster, solids and scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/sim/Noise.h"
#include "core/sim/Presets.h"
#include "core/sim/Random.h"
#include "core/sim/Scene.h"
#include "core/sim/ShaftGeometry.h"
#include "core/sim/ShaftModel.h"
#include "core/sim/Solids.h"

namespace sw::sim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(SimRandom, IsReproducibleAndRoughlyNormal) {
  Rng a(42), b(42), c(43);
  EXPECT_EQ(a.next(), b.next());
  EXPECT_NE(a.next(), c.next());
  Rng r(7);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
  EXPECT_NE(hashSeed(1, 2), hashSeed(2, 1));
}

TEST(SimCrossSection, CircleArcLengthIsRadiusTimesBearing) {
  const CrossSection c = CrossSection::circle(2.5);
  EXPECT_NEAR(c.perimeter(), 2 * kPi * 2.5, 1e-12);
  for (double bearing_deg : {0.0, 30.0, 90.0, 135.0, 200.0, 359.0}) {
    const double b = bearing_deg * kPi / 180;
    const Eigen::Vector2d q = 2.0 * Eigen::Vector2d(std::sin(b), std::cos(b));
    const CrossSection::Projection p = c.project(q);
    EXPECT_NEAR(p.sd, -0.5, 1e-12) << bearing_deg;
    EXPECT_NEAR(p.u, 2.5 * b, 1e-9) << bearing_deg;
    EXPECT_NEAR(p.normal.dot(q.normalized()), 1.0, 1e-12);
    EXPECT_NEAR(c.uAtBearing(b), 2.5 * b, 1e-9);
  }
}

TEST(SimCrossSection, RoundedRectangleBoundaryRoundTrips) {
  const CrossSection c(2.5, 1.5, 0.5);
  EXPECT_NEAR(c.perimeter(), 4 * (2.0 + 1.0) + 2 * kPi * 0.5, 1e-12);
  for (int i = 0; i < 400; ++i) {
    const double u = c.perimeter() * (i + 0.37) / 400;
    Eigen::Vector2d n;
    const Eigen::Vector2d q = c.boundaryPoint(u, &n);
    const CrossSection::Projection p = c.project(q);
    EXPECT_NEAR(p.sd, 0.0, 1e-12) << u;
    EXPECT_NEAR(p.u, u, 1e-9) << u;
    EXPECT_NEAR((p.normal - n).norm(), 0.0, 1e-9) << u;
    // Moving along the normal keeps the closest point and changes sd by the distance moved.
    const CrossSection::Projection in = c.project(q - 0.2 * n);
    EXPECT_NEAR(in.sd, -0.2, 1e-12) << u;
    EXPECT_NEAR(in.u, u, 1e-9) << u;
    // The tangent points towards increasing u (clockwise seen from above).
    const CrossSection::Projection ahead = c.project(q + 1e-4 * p.tangent);
    EXPECT_GT(std::remainder(ahead.u - u, c.perimeter()), 0.9e-4) << u;
  }
  // North (bearing 0) is u = 0; east (bearing 90) is a quarter of the perimeter.
  EXPECT_NEAR(c.uAtBearing(0), 0, 1e-9);
  EXPECT_NEAR(c.uAtBearing(kPi / 2), c.perimeter() / 4, 1e-9);
  EXPECT_NEAR(c.project({0, -1.0}).sd, -0.5, 1e-12);
}

TEST(SimNoise, IsPeriodicAroundTheWallAndHonoursItsSlopeBound) {
  const double period = 2 * kPi * 2.5;
  const SurfaceNoise n(5, period, {{0.04, 4, 4}, {0.01, 0.15, 0.15}, {0.004, 0.03, 0.03}});
  EXPECT_NEAR(n.amplitudeBound(), 0.054, 1e-12);
  Rng rng(1);
  double max_slope_u = 0, max_slope_z = 0;
  for (int i = 0; i < 20000; ++i) {
    const double u = rng.uniform(0, period), z = rng.uniform(-100, 0);
    EXPECT_NEAR(n.value(u + period, z), n.value(u, z), 1e-12);
    EXPECT_LE(std::abs(n.value(u, z)), n.amplitudeBound());
    const double h = 1e-5;
    max_slope_u = std::max(max_slope_u, std::abs(n.value(u + h, z) - n.value(u - h, z)) / (2 * h));
    max_slope_z = std::max(max_slope_z, std::abs(n.value(u, z + h) - n.value(u, z - h)) / (2 * h));
  }
  EXPECT_LE(max_slope_u, n.slopeBoundU());
  EXPECT_LE(max_slope_z, n.slopeBoundZ());
  // The bound is not absurdly loose either: real slopes reach a good part of it.
  EXPECT_GT(max_slope_u, 0.3 * n.slopeBoundU());
}

TEST(SimWallBump, HasAFlatTopAndCompactSupport) {
  WallBump b;
  b.half_u = 0.5;
  b.half_z = 0.25;
  b.displacement_m = -0.1;
  b.flat_fraction = 0.5;
  EXPECT_EQ(b.profile(0, 0), 1.0);
  EXPECT_EQ(b.profile(0.15, 0.05), 1.0);  // normalised radius 0.36: within the flat top
  EXPECT_EQ(b.profile(0.5, 0), 0.0);
  EXPECT_EQ(b.profile(0, 0.26), 0.0);
  EXPECT_NEAR(b.profile(0.375, 0), 0.5, 1e-12);  // halfway down the raised cosine
}

// A wall like the presets' one, with a bump, to test the ray caster against brute force.
Wall testWall(bool with_bump = true) {
  AxisParams ap;
  ap.inclination_rad = 0.4 * kPi / 180;
  ap.meander_amplitude_m = 0.1;
  ap.meander_wavelength_m = 20;
  const CrossSection section = CrossSection::circle(2.5);
  WallBump bump;
  bump.u0 = 2.5 * kPi / 2;
  bump.z0 = -5;
  bump.half_u = bump.half_z = 0.5;
  bump.displacement_m = -0.15;
  return Wall(section, ShaftAxis(3, ap),
              SurfaceNoise(9, section.perimeter(), {{0.04, 4, 4}, {0.01, 0.15, 0.15}}),
              with_bump ? std::vector<WallBump>{bump} : std::vector<WallBump>{});
}

TEST(SimWall, RayCastMatchesBruteForceMarching) {
  const Wall wall = testWall();
  Rng rng(11);
  int compared = 0;
  for (int i = 0; i < 300; ++i) {
    const double z = rng.uniform(-8, -2);
    const Eigen::Vector2d c = wall.axis().center(z);
    const Eigen::Vector3d o(c.x() + rng.uniform(-0.5, 0.5), c.y() + rng.uniform(-0.5, 0.5), z);
    const double az = rng.uniform(0, 2 * kPi), el = rng.uniform(-1.1, 1.1);
    const Eigen::Vector3d d(std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el));
    const auto t = wall.castRay(o, d, 15);
    // Brute force: 0.5 mm steps, then bisection. Above the collar the shaft is open.
    double lo = 0, hi = -1;
    for (double s = 5e-4; s <= 15 && (o + s * d).z() <= 0; s += 5e-4) {
      if (wall.implicit(o + s * d) >= 0) {
        hi = s;
        lo = s - 5e-4;
        break;
      }
    }
    if (hi < 0) {
      EXPECT_FALSE(t.has_value()) << i;
      continue;
    }
    for (int k = 0; k < 40; ++k) {
      const double m = 0.5 * (lo + hi);
      (wall.implicit(o + m * d) < 0 ? lo : hi) = m;
    }
    ASSERT_TRUE(t.has_value()) << i;
    EXPECT_NEAR(*t, lo, 2e-5) << i;
    ++compared;
  }
  EXPECT_GT(compared, 250);
}

TEST(SimWall, SurfacePointsLieOnTheWallAndTheBumpMovesThemInward) {
  const Wall wall = testWall();
  const double u0 = wall.bumps()[0].u0;
  Eigen::Vector3d n;
  const Eigen::Vector3d p = wall.surfacePoint(u0, -5, &n);
  EXPECT_NEAR(wall.implicit(p), 0.0, 1e-12);
  // The flat top: the wall is exactly 15 cm further in than without the bump.
  const Wall plain = testWall(false);
  EXPECT_NEAR(wall.displacement(u0 + 0.1, -5.1) - plain.displacement(u0 + 0.1, -5.1), -0.15, 1e-12);
  EXPECT_EQ(wall.displacement(u0 + 0.6, -5), plain.displacement(u0 + 0.6, -5));
  const Eigen::Vector2d c = wall.axis().center(-5);
  const Eigen::Vector3d o(c.x(), c.y(), -5);
  const auto t = wall.castRay(o, n, 10);
  ASSERT_TRUE(t);
  EXPECT_NEAR((o + *t * n - p).norm(), 0.0, 1e-4);
  // Away from the bump the wall normal stays close to the base normal (gentle texture).
  Eigen::Vector3d n_far;
  const Eigen::Vector3d q = wall.surfacePoint(u0 + 4, -20, &n_far);
  EXPECT_GT(wall.normalAt(q).dot(n_far), 0.8);
}

TEST(SimSolids, BoxAndCylinderIntersections) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(2, 0, 0);
  const Solid box = makeBox(T, {0.5, 1, 1}, Material::Steel);
  Eigen::Vector3d n;
  auto t = box.intersect({0, 0, 0}, {1, 0, 0}, 10, &n);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 1.5, 1e-12);
  EXPECT_NEAR((n - Eigen::Vector3d(-1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_FALSE(box.intersect({0, 0, 0}, {1, 0, 0}, 1.4));  // beyond max range
  EXPECT_FALSE(box.intersect({0, 0, 0}, {-1, 0, 0}, 10));  // behind
  EXPECT_FALSE(box.intersect({0, 0, 0}, Eigen::Vector3d(1, 2, 0).normalized(), 10));
  EXPECT_TRUE(box.contains({2.4, 0.9, -0.9}));
  EXPECT_FALSE(box.contains({2.6, 0, 0}));

  const Solid cyl = makeCylinder({1, 1, -2}, {1, 1, 2}, 0.3, Material::Steel);
  t = cyl.intersect({0, 1, 0}, {1, 0, 0}, 10, &n);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 0.7, 1e-12);
  EXPECT_NEAR((n - Eigen::Vector3d(-1, 0, 0)).norm(), 0, 1e-12);
  // Through the top cap, from above.
  t = cyl.intersect({1.1, 1, 5}, {0, 0, -1}, 10, &n);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 3.0, 1e-12);
  EXPECT_NEAR(n.z(), 1.0, 1e-12);
  EXPECT_FALSE(cyl.intersect({0, 1, 2.5}, {1, 0, 0}, 10));  // above its top
  EXPECT_NEAR(cyl.z_min, -2, 1e-12);
  EXPECT_NEAR(cyl.z_max, 2, 1e-12);
}

TEST(SimScene, NearestSurfaceWinsAndFreeSpaceIsKnown) {
  const SimConfig config = presetConfig("demo", 1);
  const ShaftModel model = buildShaftModel(config);
  const Scene& scene = model.reference;
  // A ray from the axis at a bunton level towards +x meets the guide rail first, then the
  // bunton (at x = 1.25 - 0.075), then the wall at about 2.5 m.
  const double z = -6.0;
  const Eigen::Vector2d c = scene.wall().axis().center(z);
  const Eigen::Vector3d o(c.x(), c.y(), z);
  auto hit = scene.castRay(o, {1, 0, 0}, 12);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->material, Material::Steel);
  EXPECT_NEAR(hit->t, 1.25 - 0.075 - 0.12, 0.01);
  // Just below the bunton, between levels, the same direction with a slight offset in y
  // passes the rail and meets the wall.
  const Eigen::Vector3d o2(c.x(), c.y() + 0.3, -8.0);
  hit = scene.castRay(o2, {1, 0, 0}, 12);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->solid, -1);
  EXPECT_NEAR(hit->t, std::sqrt(2.5 * 2.5 - 0.09), 0.1);
  EXPECT_TRUE(scene.isFree(o));
  EXPECT_FALSE(scene.isFree(o + Eigen::Vector3d(1.25, 0.5, 0)));  // inside the bunton
  EXPECT_FALSE(scene.isFree(o + Eigen::Vector3d(0, 3.0, 0)));     // in the rock
  // Rays that leave through the collar find nothing.
  EXPECT_FALSE(scene.castRay(Eigen::Vector3d(0, 0, -0.5), {0, 0, 1}, 12));
}

}  // namespace
}  // namespace sw::sim
