#include "core/sim/ShaftModel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "core/sim/Random.h"
#include "core/util/Error.h"

namespace sw::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kRailDx = 0.12, kRailDy = 0.10;  // guide rail section (m): across, along
constexpr double kEmbed = 0.3;     // how far buntons reach into the rock past the base wall (m)
constexpr double kBracket = 0.08;  // pipe bracket section (m)
constexpr double kFlangeExtra = 0.06, kFlangeHalf = 0.03;  // flange: extra radius, half height
constexpr double kBelow = 10;  // installations continue this far below the last frame (m)

[[noreturn]] void failAt(const std::string& name, const std::string& key,
                         const std::string& problem) {
  throw InputError(name, InputLocation::atKey(key), problem);
}

std::string changeKey(std::size_t i) {
  return "changes[" + std::to_string(i) + "]";
}

CrossSection makeSection(const SimConfig& c) {
  if (c.shape == ShaftShape::Circle) return CrossSection::circle(c.radius_m);
  return {c.size_m.x() / 2, c.size_m.y() / 2, c.corner_radius_m};
}

SurfaceNoise makeTexture(const SimConfig& c, std::uint64_t seed, double perimeter) {
  const double a = c.undulation_amplitude_m, la = c.undulation_wavelength_m;
  const double r = c.roughness_amplitude_m, lr = c.roughness_wavelength_m;
  // Two octaves of undulation (metres-scale waviness of the excavation) and three of roughness
  // (centimetre-scale texture, correlation length about roughness_wavelength_m).
  return SurfaceNoise(seed, perimeter,
                      {{0.6 * a, 2.5 * la, 3.0 * la},
                       {0.4 * a, la, la},
                       {0.5 * r, lr, lr},
                       {0.35 * r, 0.5 * lr, 0.5 * lr},
                       {0.15 * r, 0.25 * lr, 0.25 * lr}});
}

// Half length of the chord of the base section at |x| (m).
double chordHalfLength(const CrossSection& s, double x) {
  const double ax = std::abs(x), inner_x = s.halfX() - s.cornerRadius();
  if (ax <= inner_x) return s.halfY();
  const double dx = ax - inner_x, rc = s.cornerRadius();
  return s.halfY() - rc + std::sqrt(std::max(0.0, rc * rc - dx * dx));
}

Pose translation(const Eigen::Vector3d& t) {
  Pose T = Pose::Identity();
  T.translation() = t;
  return T;
}

struct BuntonSegment {
  int level = 0, side = 0, segment = 0;
  std::size_t solid = 0;  // index into Layout::solids
};

struct Layout {
  std::vector<Solid> solids;
  std::vector<BuntonSegment> segments;
  std::vector<double> depths;
};

Layout buildLayout(const SimConfig& c, const CrossSection& section, const ShaftAxis& axis) {
  Layout out;
  const double last_depth = c.shaft_length_m + kBelow;
  const auto at = [&](double z, double x, double y) {
    const Eigen::Vector2d xy = axis.center(z) + Eigen::Vector2d(x, y);
    return Eigen::Vector3d(xy.x(), xy.y(), z);
  };
  if (c.buntons) {
    for (double d = c.bunton_first_depth_m; d <= last_depth + 1e-9; d += c.bunton_spacing_m)
      out.depths.push_back(d);
  }
  const double w = c.bunton_width_m, h = c.bunton_height_m, off = c.bunton_offset_m;
  const double chord = chordHalfLength(section, off);
  const double split = 0.35 * chord;
  const double bounds[4] = {-chord - kEmbed, -split, split, chord + kEmbed};
  for (std::size_t k = 0; k < out.depths.size(); ++k) {
    const double z = -out.depths[k];
    for (int side = 0; side < 2; ++side) {
      const double x = side == 0 ? off : -off;
      for (int seg = 0; seg < 3; ++seg) {
        const double y0 = bounds[seg], y1 = bounds[seg + 1];
        out.segments.push_back({static_cast<int>(k), side, seg, out.solids.size()});
        out.solids.push_back(makeBox(translation(at(z, x, 0.5 * (y0 + y1))),
                                     {w / 2, (y1 - y0) / 2, h / 2}, Material::Steel));
      }
    }
  }
  // Rails and the pipe run from the collar down, straight between bunton levels (they are
  // fixed to the buntons, so they follow the meandering axis piecewise).
  std::vector<double> nodes = {0.0};
  for (double d : out.depths)
    nodes.push_back(d);
  if (out.depths.empty()) nodes.push_back(last_depth);
  if (c.guide_rails && c.buntons) {
    for (int side = 0; side < 2; ++side) {
      const double sx = side == 0 ? 1.0 : -1.0;
      const double xr = sx * (off - w / 2 - kRailDx / 2);
      for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
        out.solids.push_back(makeBeam(at(-nodes[i + 1], xr, 0), at(-nodes[i], xr, 0), kRailDx / 2,
                                      kRailDy / 2, Material::Steel));
    }
  }
  if (c.pipe_column) {
    const double px = c.pipe_position_m.x(), py = c.pipe_position_m.y(), r = c.pipe_radius_m;
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
      out.solids.push_back(
          makeCylinder(at(-nodes[i + 1], px, py), at(-nodes[i], px, py), r, Material::Steel));
    for (double d = c.flange_spacing_m / 2; d <= nodes.back(); d += c.flange_spacing_m) {
      const Eigen::Vector3d centre = at(-d, px, py);
      const Eigen::Vector3d t = axis.tangentUp(-d);
      out.solids.push_back(makeCylinder(centre - kFlangeHalf * t, centre + kFlangeHalf * t,
                                        r + kFlangeExtra, Material::Steel));
    }
    // Brackets from the pipe to the bunton line it stands behind.
    const double sx = px >= 0 ? 1.0 : -1.0;
    const double x_face = sx * (off + w / 2), x_pipe = px - sx * r;
    if (c.buntons && sx * (x_pipe - x_face) > 0.01 && std::abs(py) < chord) {
      for (double d : out.depths) {
        const double z = -d;
        out.solids.push_back(makeBox(translation(at(z, 0.5 * (x_face + x_pipe), py)),
                                     {0.5 * std::abs(x_pipe - x_face), kBracket / 2, kBracket / 2},
                                     Material::Steel));
      }
    }
  }
  return out;
}

OrientedBox fitBox(const std::vector<Eigen::Vector3d>& points, const Eigen::Matrix3d& axes) {
  OrientedBox b;
  b.axes = axes;
  if (points.empty()) return b;
  const Eigen::Vector3d ref = points.front();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q = axes * (p - ref);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  b.center = ref + axes.transpose() * (0.5 * (lo + hi));
  b.extent = hi - lo;
  return b;
}

Eigen::Matrix3d axesFrom(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1) {
  Eigen::Matrix3d axes;
  axes.row(0) = a0.normalized().transpose();
  axes.row(1) = a1.normalized().transpose();
  axes.row(2) = axes.row(0).cross(axes.row(1));
  return axes;
}

double bearingDegOf(const Eigen::Vector3d& p, const ShaftAxis& axis) {
  const Eigen::Vector2d q = p.head<2>() - axis.center(p.z());
  double b = std::atan2(q.x(), q.y()) / kDeg;
  if (b < 0) b += 360;
  return b >= 360 ? 0 : b;
}

// A number with a fixed count of decimals, for descriptions.
std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

const char* sideName(int side) {
  return side == 0 ? "east" : "west";
}
const char* segmentName(int seg) {
  static const char* kNames[] = {"south", "middle", "north"};
  return kNames[seg];
}

}  // namespace

bool OrientedBox::contains(const Eigen::Vector3d& p, double margin) const {
  const Eigen::Vector3d q = axes * (p - center);
  return (q.cwiseAbs().array() <= (0.5 * extent.array() + margin)).all();
}

std::uint64_t geometrySeed(const SimConfig& config) {
  return hashSeed(config.seed, 0x6E0);
}

std::uint64_t measurementSeed(const SimConfig& config) {
  return hashSeed(config.seed, 0x3EA5, static_cast<std::uint64_t>(config.noise_stream));
}

ShaftAxis makeShaftAxis(const SimConfig& c) {
  AxisParams p;
  p.inclination_rad = c.inclination_deg * kDeg;
  p.inclination_bearing_rad = c.inclination_bearing_deg * kDeg;
  p.meander_amplitude_m = c.meander_amplitude_m;
  p.meander_wavelength_m = c.meander_wavelength_m;
  return ShaftAxis(hashSeed(geometrySeed(c), 2), p);
}

ShaftModel buildShaftModel(const SimConfig& c, const std::string& config_name) {
  auto fail = [&](const std::string& key, const std::string& problem) {
    failAt(config_name, key, problem);
  };
  if (c.shape == ShaftShape::Rectangle &&
      c.corner_radius_m > 0.5 * std::min(c.size_m.x(), c.size_m.y()))
    fail("corner_radius_m", "must not exceed half the shorter side of size_m");
  const CrossSection section = makeSection(c);
  const ShaftAxis axis = makeShaftAxis(c);
  const SurfaceNoise texture = makeTexture(c, hashSeed(geometrySeed(c), 1), section.perimeter());

  // The wall may reach this far inside the base section; buntons, pipe and sensor need room.
  double max_gain = 0;
  for (const ChangeSpec& ch : c.changes)
    if (ch.type == ChangeType::Bulge) max_gain = std::max(max_gain, ch.displacement_m);
  const double band = texture.amplitudeBound() + max_gain;
  if (axis.slopeBound() > 0.5)
    fail("meander_amplitude_m", "makes the axis too steep (slope " +
                                    std::to_string(axis.slopeBound()) +
                                    "); lower it or raise meander_wavelength_m");
  if (band + 0.1 > Wall::maxInwardBand(section, axis))
    fail(c.shape == ShaftShape::Circle ? "radius_m" : "corner_radius_m",
         "too small for the wall undulation, roughness and bulges (they reach " +
             std::to_string(band) + " m inwards)");
  const double off = c.bunton_offset_m, w = c.bunton_width_m;
  if (c.buntons) {
    if (off + w / 2 > section.halfX() - band - 0.05)
      fail("bunton_offset_m", "the buntons must lie inside the shaft (|x| + width/2 < half width)");
    if (off - w / 2 - kRailDx < 0.4)
      fail("bunton_offset_m", "leaves no room for the conveyance between the buntons");
  }
  if (c.pipe_column) {
    const double reach = c.pipe_radius_m + kFlangeExtra;
    if (section.project(c.pipe_position_m).sd + reach + band > -0.02)
      fail("pipe_position_m", "the pipe column (with its flanges) must be clear of the wall");
    if (c.pipe_position_m.norm() < reach + 0.4)
      fail("pipe_position_m", "the pipe column blocks the conveyance near the axis");
    if (c.buntons && std::abs(std::abs(c.pipe_position_m.x()) - off) < w / 2 + reach + 0.01)
      fail("pipe_position_m", "the pipe column runs through a bunton line");
  }

  Layout layout = buildLayout(c, section, axis);
  const Wall wall_ref(section, axis, texture, {});

  std::vector<WallBump> bumps;
  std::vector<std::size_t> bump_change;  // change index of each bump
  std::vector<std::size_t> removed;      // solids missing in the current scene
  std::vector<Solid> added;
  std::vector<std::size_t> carrying;  // bunton segments with a fallen block on them
  ShaftModel model;
  model.bunton_depths_m = layout.depths;
  model.changes.resize(c.changes.size());

  auto findSegment = [&](const ChangeSpec& ch, std::size_t i) -> const BuntonSegment& {
    if (!c.buntons) fail(changeKey(i), "needs buntons (\"buntons\": true)");
    if (ch.level >= static_cast<int>(layout.depths.size()))
      fail(changeKey(i) + ".level", "level " + std::to_string(ch.level) +
                                        " does not exist (the shaft has " +
                                        std::to_string(layout.depths.size()) + " bunton levels)");
    for (const BuntonSegment& s : layout.segments)
      if (s.level == ch.level && s.side == ch.side && s.segment == ch.segment) return s;
    failAt(config_name, changeKey(i), "no such bunton segment");
  };

  for (std::size_t i = 0; i < c.changes.size(); ++i) {
    const ChangeSpec& ch = c.changes[i];
    ChangeTruth& truth = model.changes[i];
    truth.type = ch.type;
    if (ch.type == ChangeType::Bulge || ch.type == ChangeType::Spall) {
      WallBump b;
      b.u0 = section.uAtBearing(ch.bearing_deg * kDeg);
      b.z0 = -ch.depth_m;
      b.half_u = ch.width_m / 2;
      b.half_z = ch.height_m / 2;
      b.flat_fraction = ch.flat_fraction;
      b.displacement_m = ch.type == ChangeType::Bulge ? -ch.displacement_m : ch.displacement_m;
      if (ch.width_m > 0.45 * section.perimeter())
        fail(changeKey(i) + ".width_m", "is more than 45 % of the shaft's perimeter");
      for (std::size_t j = 0; j < bumps.size(); ++j) {
        const WallBump& o = bumps[j];
        const double du = std::abs(std::remainder(b.u0 - o.u0, section.perimeter()));
        if (du < b.half_u + o.half_u && std::abs(b.z0 - o.z0) < b.half_z + o.half_z)
          fail(changeKey(i), "overlaps " + changeKey(bump_change[j]) +
                                 "; wall changes must have separate footprints");
      }
      bumps.push_back(b);
      bump_change.push_back(i);
      truth.gain = ch.type == ChangeType::Bulge;
      truth.max_displacement_m = ch.displacement_m;
      truth.description =
          std::string(ch.type == ChangeType::Bulge ? "bulge (wall moved inward) "
                                                   : "spall (wall moved outward) ") +
          fixed(ch.width_m, 2) + " m wide x " + fixed(ch.height_m, 2) + " m high, " +
          fixed(ch.displacement_m * 1000, 0) + " mm, at " + fixed(ch.depth_m, 2) +
          " m depth, bearing " + fixed(std::fmod(std::fmod(ch.bearing_deg, 360) + 360, 360), 0) +
          " deg";
    } else if (ch.type == ChangeType::MissingBunton) {
      const BuntonSegment& seg = findSegment(ch, i);
      if (std::find(removed.begin(), removed.end(), seg.solid) != removed.end())
        fail(changeKey(i), "this bunton segment is already missing");
      if (std::find(carrying.begin(), carrying.end(), seg.solid) != carrying.end())
        fail(changeKey(i), "a fallen block lies on this bunton segment");
      removed.push_back(seg.solid);
      truth.gain = false;
      truth.max_displacement_m = w;
      truth.description = "missing bunton segment: " + std::string(sideName(ch.side)) +
                          " bunton, level " + std::to_string(ch.level) + " at " +
                          fixed(layout.depths[static_cast<std::size_t>(ch.level)], 2) +
                          " m depth, " + segmentName(ch.segment) + " segment";
    } else {
      const BuntonSegment& seg = findSegment(ch, i);
      if (std::find(removed.begin(), removed.end(), seg.solid) != removed.end())
        fail(changeKey(i), "this bunton segment is missing; the block cannot lie on it");
      carrying.push_back(seg.solid);
      const Solid& bunton = layout.solids[seg.solid];
      const Eigen::Vector3d& bs = ch.block_size_m;
      Pose T = Pose::Identity();
      T.linear() = Eigen::AngleAxisd(std::numbers::pi / 2 - ch.block_yaw_deg * kDeg,
                                     Eigen::Vector3d::UnitZ())
                       .toRotationMatrix();
      T.translation() = bunton.T_world_local.translation() +
                        Eigen::Vector3d(0, ch.block_offset_m, bunton.half_extent.z() + bs.z() / 2);
      added.push_back(makeBox(T, bs / 2, Material::Rubble));
      truth.gain = true;
      truth.max_displacement_m = bs.z();
      truth.description = "fallen block " + fixed(bs.x(), 2) + " x " + fixed(bs.y(), 2) + " x " +
                          fixed(bs.z(), 2) + " m lying on the " + sideName(ch.side) +
                          " bunton, level " + std::to_string(ch.level) + " at " +
                          fixed(layout.depths[static_cast<std::size_t>(ch.level)], 2) +
                          " m depth, " + segmentName(ch.segment) + " segment";
    }
    if (!ch.description.empty()) truth.description = ch.description;
  }

  model.reference = Scene(wall_ref, layout.solids);
  std::vector<Solid> current_solids;
  for (std::size_t i = 0; i < layout.solids.size(); ++i)
    if (std::find(removed.begin(), removed.end(), i) == removed.end())
      current_solids.push_back(layout.solids[i]);
  for (const Solid& s : added)
    current_solids.push_back(s);
  const Wall wall_cur(section, axis, texture, bumps);
  model.current = Scene(wall_cur, std::move(current_solids));

  // The true boxes, from dense samples of everything that differs.
  std::size_t bump_index = 0, removed_index = 0, added_index = 0;
  for (std::size_t i = 0; i < c.changes.size(); ++i) {
    const ChangeSpec& ch = c.changes[i];
    ChangeTruth& truth = model.changes[i];
    std::vector<Eigen::Vector3d> samples;
    if (ch.type == ChangeType::Bulge || ch.type == ChangeType::Spall) {
      const WallBump& b = bumps[bump_index++];
      constexpr int kN = 64;
      for (int a = 0; a <= kN; ++a) {
        for (int e = 0; e <= kN; ++e) {
          const double du = b.half_u * (2.0 * a / kN - 1), dz = b.half_z * (2.0 * e / kN - 1);
          if (b.profile(du, dz) <= 0) continue;
          samples.push_back(wall_ref.surfacePoint(b.u0 + du, b.z0 + dz));
          samples.push_back(wall_cur.surfacePoint(b.u0 + du, b.z0 + dz));
        }
      }
      // The rim of the footprint, where the displacement falls to zero.
      for (int a = 0; a < 4 * kN; ++a) {
        const double phi = 2 * std::numbers::pi * a / (4 * kN);
        samples.push_back(wall_ref.surfacePoint(b.u0 + b.half_u * std::cos(phi),
                                                b.z0 + b.half_z * std::sin(phi)));
      }
      Eigen::Vector3d n;
      wall_ref.surfacePoint(b.u0, b.z0, &n);
      truth.box = fitBox(samples, axesFrom(n, Eigen::Vector3d::UnitZ().cross(n)));
    } else if (ch.type == ChangeType::MissingBunton) {
      const Solid& s = layout.solids[removed[removed_index++]];
      const Eigen::Vector3d& h = s.half_extent;
      const int ny = static_cast<int>(std::ceil(2 * h.y() / 0.005));
      for (int a = 0; a <= 4; ++a)
        for (int e = 0; e <= ny; ++e)
          for (int f = 0; f <= 4; ++f) {
            const Eigen::Vector3d p =
                s.T_world_local * Eigen::Vector3d(h.x() * (a / 2.0 - 1), h.y() * (2.0 * e / ny - 1),
                                                  h.z() * (f / 2.0 - 1));
            if (wall_ref.implicit(p) < 0) samples.push_back(p);
          }
      const Eigen::Vector3d a0(ch.side == 0 ? 1.0 : -1.0, 0, 0);
      truth.box = fitBox(samples, axesFrom(a0, Eigen::Vector3d::UnitZ().cross(a0)));
    } else {
      const Solid& s = added[added_index++];
      const Eigen::Vector3d& h = s.half_extent;
      // The block must lie in free space of the reference scene (it may touch the bunton).
      for (int a = 0; a <= 4; ++a)
        for (int e = 0; e <= 4; ++e)
          for (int f = 0; f <= 4; ++f) {
            const Eigen::Vector3d local((h.x() - 1e-3) * (a / 2.0 - 1),
                                        (h.y() - 1e-3) * (e / 2.0 - 1),
                                        (h.z() - 1e-3) * (f / 2.0 - 1));
            const Eigen::Vector3d p = s.T_world_local * local;
            if (!model.reference.isFree(p) || wall_cur.implicit(p) >= 0)
              fail(changeKey(i),
                   "the fallen block does not fit there (it meets the wall or "
                   "another installation); change offset_m, segment or size_m");
            samples.push_back(s.T_world_local * Eigen::Vector3d(h.x() * (a / 2.0 - 1),
                                                                h.y() * (e / 2.0 - 1),
                                                                h.z() * (f / 2.0 - 1)));
          }
      const Eigen::Vector3d a1 = s.T_world_local.linear().col(0);
      truth.box = fitBox(samples, axesFrom(-Eigen::Vector3d::UnitZ(), a1));
    }
    truth.depth_m = -truth.box.center.z();
    truth.bearing_deg = bearingDegOf(truth.box.center, axis);
  }
  return model;
}

}  // namespace sw::sim
