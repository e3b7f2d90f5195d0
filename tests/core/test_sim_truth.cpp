// The simulator's changes: the reference and current scenes differ exactly where truth.json
// says, by the displacement it says.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/sim/Presets.h"
#include "core/sim/Random.h"
#include "core/sim/ShaftModel.h"
#include "core/util/Error.h"

namespace sw::sim {
namespace {

constexpr double kPi = std::numbers::pi;

bool isWallChange(ChangeType t) {
  return t == ChangeType::Bulge || t == ChangeType::Spall;
}

// Largest and smallest-but-checked difference of rays cast into both scenes.
struct RayStats {
  double max_diff = 0;
  double worst_excess = -1e9;  // largest diff - max_displacement
  int rays = 0;
};

// Wall changes: rays along the base normal, from inside the shaft, over the footprint. Along
// such a ray the wall crossing is exactly where the displacement puts it.
RayStats wallRays(const ShaftModel& m, const ChangeTruth& truth, const WallBump& b) {
  RayStats s;
  const Wall& wall = m.reference.wall();
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 40; ++j) {
      const double u = b.u0 + b.half_u * (i / 20.0 - 1), z = b.z0 + b.half_z * (j / 20.0 - 1);
      Eigen::Vector3d n;
      const Eigen::Vector3d p = wall.surfacePoint(u, z, &n);
      const Eigen::Vector3d o = p - 0.4 * n;
      const auto r = m.reference.castRay(o, n, 2), c = m.current.castRay(o, n, 2);
      if (!r || !c) continue;
      const double diff = truth.gain ? r->t - c->t : c->t - r->t;
      s.max_diff = std::max(s.max_diff, diff);
      s.worst_excess = std::max(s.worst_excess, diff - truth.max_displacement_m);
      EXPECT_GE(diff, -1e-4);
      if (std::abs(diff) > 1e-3) {
        EXPECT_TRUE(truth.box.contains(o + r->t * n, 1e-3)) << truth.description;
        EXPECT_TRUE(truth.box.contains(o + c->t * n, 1e-3)) << truth.description;
      }
      ++s.rays;
    }
  }
  return s;
}

// Solid changes: rays along axes[0] through the box, the hits clipped to the box.
RayStats solidRays(const ShaftModel& m, const ChangeTruth& truth) {
  RayStats s;
  const OrientedBox& box = truth.box;
  const Eigen::Vector3d a0 = box.axes.row(0), a1 = box.axes.row(1), a2 = box.axes.row(2);
  const double lead = 0.3, t_in = lead, t_out = lead + box.extent.x();
  for (int i = 0; i <= 30; ++i) {
    for (int j = 0; j <= 30; ++j) {
      const Eigen::Vector3d o = box.center - (0.5 * box.extent.x() + lead) * a0 +
                                box.extent.y() * (i / 30.0 - 0.5) * a1 +
                                box.extent.z() * (j / 30.0 - 0.5) * a2;
      const auto r = m.reference.castRay(o, a0, 20), c = m.current.castRay(o, a0, 20);
      const double tr = std::clamp(r ? r->t : 1e9, t_in, t_out);
      const double tc = std::clamp(c ? c->t : 1e9, t_in, t_out);
      const double diff = std::abs(tr - tc);
      s.max_diff = std::max(s.max_diff, diff);
      s.worst_excess = std::max(s.worst_excess, diff - truth.max_displacement_m);
      ++s.rays;
    }
  }
  return s;
}

void checkDisplacements(const std::string& preset) {
  const SimConfig config = presetConfig(preset, 1);
  const ShaftModel m = buildShaftModel(config);
  ASSERT_EQ(m.changes.size(), config.changes.size());
  std::size_t bump = 0;
  for (const ChangeTruth& t : m.changes) {
    const RayStats s =
        isWallChange(t.type) ? wallRays(m, t, m.current.wall().bumps()[bump++]) : solidRays(m, t);
    EXPECT_GT(s.rays, 100) << t.description;
    EXPECT_GE(s.max_diff, 0.9 * t.max_displacement_m) << preset << ": " << t.description;
    EXPECT_LE(s.worst_excess, 1e-3) << preset << ": " << t.description;
  }
}

TEST(SimTruth, RaysDifferByTheMaxDisplacementInsideEachBoxDemo) {
  checkDisplacements("demo");
}
TEST(SimTruth, RaysDifferByTheMaxDisplacementInsideEachBoxSurvey122) {
  checkDisplacements("survey122");
}
TEST(SimTruth, RaysDifferByTheMaxDisplacementInsideEachBoxRect60) {
  checkDisplacements("rect60");
}

// Dense rays from poses near every change: wherever the two scenes give different hits, the
// nearer hit (the first place where they differ) lies in a change box inflated by 5 cm.
void checkDifferencesOnlyInBoxes(const std::string& preset) {
  const SimConfig config = presetConfig(preset, 1);
  const ShaftModel m = buildShaftModel(config);
  std::vector<int> seen(m.changes.size(), 0);
  Rng rng(3);
  int differing = 0;
  for (const ChangeTruth& t : m.changes) {
    for (double dz : {-1.2, 0.9}) {
      const double z = t.box.center.z() + dz;
      const Eigen::Vector2d c = m.reference.wall().axis().center(z);
      const Eigen::Vector3d o(c.x() + 0.05, c.y() - 0.03, z);
      for (int k = 0; k < 6000; ++k) {
        const double az = rng.uniform(0, 2 * kPi), s = rng.uniform(-1.4, 1.4);
        const double el = std::atan(s);
        const Eigen::Vector3d d(std::cos(el) * std::sin(az), std::cos(el) * std::cos(az),
                                std::sin(el));
        const auto r = m.reference.castRay(o, d, 12), cur = m.current.castRay(o, d, 12);
        if (!r && !cur) continue;
        const double tr = r ? r->t : 1e9, tc = cur ? cur->t : 1e9;
        if (std::abs(tr - tc) <= 1e-3) continue;
        ++differing;
        const Eigen::Vector3d first = o + std::min(tr, tc) * d;
        bool inside = false;
        for (std::size_t i = 0; i < m.changes.size(); ++i) {
          if (m.changes[i].box.contains(first, 0.05)) {
            inside = true;
            ++seen[i];
          }
        }
        EXPECT_TRUE(inside) << preset << ": differing hit at " << first.transpose()
                            << " is in no change box";
      }
    }
  }
  EXPECT_GT(differing, 50);
  for (std::size_t i = 0; i < m.changes.size(); ++i)
    EXPECT_GT(seen[i], 0) << preset << ": no ray saw " << m.changes[i].description;
}

TEST(SimTruth, HitPointsDifferOnlyInsideTheBoxesDemo) {
  checkDifferencesOnlyInBoxes("demo");
}
TEST(SimTruth, HitPointsDifferOnlyInsideTheBoxesRect60) {
  checkDifferencesOnlyInBoxes("rect60");
}
TEST(SimTruth, HitPointsDifferOnlyInsideTheBoxesSurvey122) {
  checkDifferencesOnlyInBoxes("survey122");
}

TEST(SimTruth, BoxesSitWhereTheChangesWereAsked) {
  const SimConfig config = presetConfig("demo", 1);
  const ShaftModel m = buildShaftModel(config);
  for (std::size_t i = 0; i < m.changes.size(); ++i) {
    const ChangeSpec& spec = config.changes[i];
    const ChangeTruth& t = m.changes[i];
    EXPECT_NEAR(t.box.axes.determinant(), 1.0, 1e-9);
    EXPECT_NEAR((t.box.axes * t.box.axes.transpose() - Eigen::Matrix3d::Identity()).norm(), 0,
                1e-9);
    if (!isWallChange(spec.type)) continue;
    EXPECT_EQ(t.gain, spec.type == ChangeType::Bulge);
    EXPECT_NEAR(t.depth_m, spec.depth_m, 0.02) << t.description;
    EXPECT_NEAR(std::remainder(t.bearing_deg - spec.bearing_deg, 360.0), 0, 1.5) << t.description;
    // axes[0] is the outward normal, so a bulge (gain) box sits inside the base wall.
    EXPECT_NEAR(t.box.extent.y(), spec.width_m, 0.03) << t.description;
    EXPECT_NEAR(t.box.extent.z(), spec.height_m, 0.03) << t.description;
    EXPECT_GE(t.box.extent.x(), spec.displacement_m) << t.description;
    EXPECT_LE(t.box.extent.x(), spec.displacement_m + 0.06) << t.description;
    EXPECT_EQ(t.max_displacement_m, spec.displacement_m);
  }
  EXPECT_EQ(m.changes[3].type, ChangeType::MissingBunton);
  EXPECT_FALSE(m.changes[3].gain);
  EXPECT_NEAR(m.changes[3].box.extent.x(), 0.15, 1e-9);  // the bunton's width along axes[0]
  EXPECT_NEAR(m.changes[3].box.extent.z(), 0.25, 1e-9);
  EXPECT_NEAR(m.changes[3].depth_m, 18.0, 1e-9);
  EXPECT_EQ(m.changes[4].type, ChangeType::FallenBlock);
  EXPECT_TRUE(m.changes[4].gain);
  EXPECT_NEAR(m.changes[4].box.axes(0, 2), -1.0, 1e-12);  // axes[0] points down
  EXPECT_NEAR(m.changes[4].box.extent.x(), 0.2, 1e-9);
}

TEST(SimTruth, NochangeSharesTheShaftOfSurvey122) {
  const ShaftModel a = buildShaftModel(presetConfig("survey122", 4));
  const ShaftModel b = buildShaftModel(presetConfig("nochange", 4));
  const ShaftModel other_seed = buildShaftModel(presetConfig("nochange", 5));
  EXPECT_TRUE(b.changes.empty());
  Rng rng(1);
  int different_seed_differs = 0;
  for (int k = 0; k < 300; ++k) {
    const double z = rng.uniform(-120, -2), az = rng.uniform(0, 2 * kPi);
    const Eigen::Vector2d c = a.reference.wall().axis().center(z);
    const Eigen::Vector3d o(c.x(), c.y(), z), d(std::sin(az), std::cos(az), rng.uniform(-1, 1));
    const auto ra = a.reference.castRay(o, d, 12), rb = b.reference.castRay(o, d, 12);
    const auto cb = b.current.castRay(o, d, 12), ro = other_seed.reference.castRay(o, d, 12);
    ASSERT_EQ(ra.has_value(), rb.has_value());
    ASSERT_EQ(rb.has_value(), cb.has_value());
    if (!ra) continue;
    EXPECT_EQ(ra->t, rb->t);
    EXPECT_EQ(rb->t, cb->t);  // no changes: current and reference are the same shaft
    if (ro && std::abs(ro->t - ra->t) > 1e-3) ++different_seed_differs;
  }
  EXPECT_GT(different_seed_differs, 200);
}

TEST(SimTruth, BadChangesAreRefusedWithTheirKey) {
  SimConfig c = presetConfig("demo", 1);
  c.changes[3].level = 99;
  try {
    buildShaftModel(c, "my.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "my.json: changes[3].level: level 99 does not exist (the shaft has 9 bunton "
                 "levels)");
  }
  c = presetConfig("demo", 1);
  c.changes[1].depth_m = 8.2;  // onto the first bulge
  c.changes[1].bearing_deg = 125;
  try {
    buildShaftModel(c, "my.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "my.json: changes[1]: overlaps changes[0]; wall changes must have separate "
                 "footprints");
  }
  c = presetConfig("demo", 1);
  c.changes[4].level = 4;  // onto the segment that changes[3] removes
  c.changes[4].segment = 2;
  try {
    buildShaftModel(c, "my.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "my.json: changes[4]: this bunton segment is missing; the block cannot lie on it");
  }
  c = presetConfig("demo", 1);
  c.changes[4].segment = 1;  // the middle segment: the block would hit the guide rail
  c.changes[4].block_offset_m = 0;
  EXPECT_THROW(buildShaftModel(c, "my.json"), InputError);
}

}  // namespace
}  // namespace sw::sim
