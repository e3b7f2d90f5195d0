#include "core/sim/ShaftGeometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/sim/Random.h"

namespace sw::sim {
namespace {

constexpr double kPi = std::numbers::pi;
// Near the wall the ray advances by at most this much per step (m), which keeps every step
// inside the band where the Lipschitz bound of f holds.
constexpr double kMaxNearStep = 0.05;
// Smallest step (m); below it the ray is advanced anyway and the crossing found by regula falsi.
constexpr double kMinStep = 2e-4;
// Width of the safety margin between the far (cross-section distance) and near regimes (m).
constexpr double kNearMargin = 0.02;
// When the safe step falls below this, the crossing is predicted from the last two samples
// (secant) and overshot a little, so the last few sphere-tracing steps are skipped; the step
// stays below kMaxSecantStep, far shorter than any feature of the wall.
constexpr double kSecantZone = 0.01, kMaxSecantStep = 0.02;
constexpr double kRootTolerance = 1e-5;
// Bumps steepen the wall only near themselves: within this margin (m, in u and z) of a bump's
// footprint the ray caster uses the steeper Lipschitz bound.
constexpr double kBumpReach = 0.1;

double wrapPeriodic(double x, double period) {
  double r = std::fmod(x, period);
  if (r < 0) r += period;
  return r >= period ? 0.0 : r;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
CrossSection::CrossSection(double half_x, double half_y, double corner_radius)
    : half_x_(half_x), half_y_(half_y), corner_radius_(corner_radius) {
  if (!(corner_radius > 0) || corner_radius > half_x || corner_radius > half_y)
    throw std::invalid_argument("CrossSection: need 0 < corner_radius <= half sizes");
  inner_x_ = half_x - corner_radius;
  inner_y_ = half_y - corner_radius;
  quarter_ = inner_x_ + inner_y_ + corner_radius * kPi / 2;
  perimeter_ = 4 * quarter_;
}

CrossSection::Projection CrossSection::project(const Eigen::Vector2d& q) const {
  // Work in the first quadrant and mirror back; u runs clockwise from north, so the first
  // quadrant (east of north) holds u in [0, P/4].
  const double sx = q.x() < 0 ? -1.0 : 1.0, sy = q.y() < 0 ? -1.0 : 1.0;
  const double x = std::abs(q.x()), y = std::abs(q.y());
  const double rc = corner_radius_;
  Projection p;
  double u1 = 0;           // arc length within the first quadrant
  Eigen::Vector2d n1, t1;  // normal and clockwise tangent in the first quadrant
  if (x > inner_x_ && y > inner_y_) {
    const Eigen::Vector2d d(x - inner_x_, y - inner_y_);
    const double len = d.norm();
    n1 = len > 0 ? Eigen::Vector2d(d / len) : Eigen::Vector2d(std::sqrt(0.5), std::sqrt(0.5));
    p.sd = len - rc;
    const double alpha = std::atan2(n1.y(), n1.x());  // [0, pi/2], 0 = east
    u1 = inner_x_ + rc * (kPi / 2 - alpha);
    t1 = Eigen::Vector2d(n1.y(), -n1.x());
    p.u_stretch = len > 0 ? rc / len : 1e9;
  } else if (half_y_ - y <= half_x_ - x) {
    n1 = Eigen::Vector2d::UnitY();
    t1 = Eigen::Vector2d::UnitX();
    p.sd = y - half_y_;
    u1 = x;
  } else {
    n1 = Eigen::Vector2d::UnitX();
    t1 = -Eigen::Vector2d::UnitY();
    p.sd = x - half_x_;
    u1 = inner_x_ + rc * kPi / 2 + (inner_y_ - y);
  }
  // Mirroring reverses the direction of u in the second and fourth quadrants.
  const double dir = sx * sy;
  if (sx > 0 && sy > 0) {
    p.u = u1;
  } else if (sx > 0) {
    p.u = perimeter_ / 2 - u1;
  } else if (sy < 0) {
    p.u = perimeter_ / 2 + u1;
  } else {
    p.u = perimeter_ - u1;
  }
  p.u = wrapPeriodic(p.u, perimeter_);
  p.normal = Eigen::Vector2d(sx * n1.x(), sy * n1.y());
  p.tangent = Eigen::Vector2d(sx * t1.x(), sy * t1.y()) * dir;
  return p;
}

double CrossSection::signedDistance(const Eigen::Vector2d& q) const {
  const double x = std::abs(q.x()), y = std::abs(q.y());
  if (x > inner_x_ && y > inner_y_) {
    const double dx = x - inner_x_, dy = y - inner_y_;
    return std::sqrt(dx * dx + dy * dy) - corner_radius_;
  }
  return std::max(y - half_y_, x - half_x_);
}

Eigen::Vector2d CrossSection::boundaryPoint(double u, Eigen::Vector2d* normal) const {
  u = wrapPeriodic(u, perimeter_);
  double sx = 1, sy = 1, u1 = u;
  if (u < quarter_) {
    u1 = u;
  } else if (u < 2 * quarter_) {
    sy = -1;
    u1 = perimeter_ / 2 - u;
  } else if (u < 3 * quarter_) {
    sx = sy = -1;
    u1 = u - perimeter_ / 2;
  } else {
    sx = -1;
    u1 = perimeter_ - u;
  }
  const double rc = corner_radius_;
  Eigen::Vector2d q, n;
  if (u1 <= inner_x_) {
    q = {u1, half_y_};
    n = Eigen::Vector2d::UnitY();
  } else if (u1 <= inner_x_ + rc * kPi / 2) {
    const double alpha = kPi / 2 - (u1 - inner_x_) / rc;
    n = {std::cos(alpha), std::sin(alpha)};
    q = Eigen::Vector2d(inner_x_, inner_y_) + rc * n;
  } else {
    q = {half_x_, inner_y_ - (u1 - inner_x_ - rc * kPi / 2)};
    n = Eigen::Vector2d::UnitX();
  }
  if (normal != nullptr) *normal = Eigen::Vector2d(sx * n.x(), sy * n.y());
  return {sx * q.x(), sy * q.y()};
}

double CrossSection::uStretchBound(double band) const {
  if (band >= corner_radius_) throw std::invalid_argument("CrossSection: band exceeds corner");
  return corner_radius_ / (corner_radius_ - band);
}

double CrossSection::uAtBearing(double bearing) const {
  // The section is convex, so sd grows monotonically along a ray from the centre.
  const Eigen::Vector2d d(std::sin(bearing), std::cos(bearing));
  double lo = 0, hi = 2 * std::max(half_x_, half_y_);
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (project(mid * d).sd < 0 ? lo : hi) = mid;
  }
  return project(0.5 * (lo + hi) * d).u;
}

// ---------------------------------------------------------------------------------------------
ShaftAxis::ShaftAxis(std::uint64_t seed, const AxisParams& params)
    : meander_(hashSeed(seed, 1), params.meander_amplitude_m, params.meander_wavelength_m) {
  const double t = std::tan(params.inclination_rad);
  incline_per_m_ = t * Eigen::Vector2d(std::sin(params.inclination_bearing_rad),
                                       std::cos(params.inclination_bearing_rad));
  const std::array<double, 2> m0 = meander_.value2(0);
  meander_at_collar_ = {m0[0], m0[1]};
  slope_bound_ = t + std::sqrt(2.0) * meander_.slopeBound();
}

Eigen::Vector2d ShaftAxis::center(double z) const {
  const std::array<double, 2> m = meander_.value2(z);
  return -z * incline_per_m_ + Eigen::Vector2d(m[0], m[1]) - meander_at_collar_;
}

Eigen::Vector2d ShaftAxis::slope(double z) const {
  constexpr double h = 1e-3;
  return (center(z + h) - center(z - h)) / (2 * h);
}

Eigen::Vector3d ShaftAxis::tangentUp(double z) const {
  const Eigen::Vector2d s = slope(z);
  return Eigen::Vector3d(s.x(), s.y(), 1.0).normalized();
}

// ---------------------------------------------------------------------------------------------
double WallBump::profile(double du, double dz) const {
  const double a = du / half_u, b = dz / half_z;
  const double s2 = a * a + b * b;
  if (s2 >= 1) return 0;
  const double s = std::sqrt(s2);
  if (s <= flat_fraction) return 1;
  return 0.5 * (1 + std::cos(kPi * (s - flat_fraction) / (1 - flat_fraction)));
}

void WallBump::profileSlope(double du, double dz, double* d_du, double* d_dz) const {
  *d_du = *d_dz = 0;
  const double a = du / half_u, b = dz / half_z;
  const double s2 = a * a + b * b;
  if (s2 >= 1 || s2 == 0) return;
  const double s = std::sqrt(s2);
  if (s <= flat_fraction) return;
  const double w = 1 - flat_fraction;
  const double dp_ds = -0.5 * kPi / w * std::sin(kPi * (s - flat_fraction) / w);
  *d_du = dp_ds * a / (s * half_u);
  *d_dz = dp_ds * b / (s * half_z);
}

double WallBump::slopeBoundU() const {
  return std::abs(displacement_m) * kPi / (2 * (1 - flat_fraction) * half_u);
}
double WallBump::slopeBoundZ() const {
  return std::abs(displacement_m) * kPi / (2 * (1 - flat_fraction) * half_z);
}

// ---------------------------------------------------------------------------------------------
Wall::Wall(CrossSection section, ShaftAxis axis, SurfaceNoise texture, std::vector<WallBump> bumps)
    : section_(section),
      axis_(std::move(axis)),
      texture_(std::move(texture)),
      bumps_(std::move(bumps)) {
  // The bumps do not overlap (the change builder checks), so the slope of their sum is bounded
  // by the largest single slope.
  double bump_in = 0, bump_su = 0, bump_sz = 0;
  for (const WallBump& b : bumps_) {
    bump_in = std::max(bump_in, -b.displacement_m);
    bump_su = std::max(bump_su, b.slopeBoundU());
    bump_sz = std::max(bump_sz, b.slopeBoundZ());
  }
  inward_band_ = texture_.amplitudeBound() + bump_in;
  near_band_ = inward_band_ + kNearMargin;
  const double speed = 1 + axis_.slopeBound();
  const double kappa = section_.uStretchBound(near_band_ + kMaxNearStep * speed);
  lipschitz_ = speed * (1 + kappa * texture_.slopeBoundU()) + texture_.slopeBoundZ();
  lipschitz_bump_ =
      speed * (1 + kappa * (texture_.slopeBoundU() + bump_su)) + texture_.slopeBoundZ() + bump_sz;
}

double Wall::maxInwardBand(const CrossSection& section, const ShaftAxis& axis) {
  return 0.9 * section.cornerRadius() - kNearMargin - kMaxNearStep * (1 + axis.slopeBound());
}

bool Wall::nearBump(double u, double z) const {
  for (const WallBump& b : bumps_) {
    if (std::abs(z - b.z0) < b.half_z + kBumpReach &&
        std::abs(std::remainder(u - b.u0, section_.perimeter())) < b.half_u + kBumpReach)
      return true;
  }
  return false;
}

double Wall::displacement(double u, double z) const {
  double d = texture_.value(u, z);
  const double period = section_.perimeter();
  for (const WallBump& b : bumps_) {
    const double dz = z - b.z0;
    if (std::abs(dz) >= b.half_z) continue;
    const double du = std::remainder(u - b.u0, period);
    if (std::abs(du) >= b.half_u) continue;
    d += b.displacement_m * b.profile(du, dz);
  }
  return d;
}

double Wall::displacementSlope(double u, double z, double* d_du, double* d_dz) const {
  double su = 0, sz = 0;
  const double d = texture_.valueAndSlope(u, z, &su, &sz);
  const double period = section_.perimeter();
  double extra = 0;
  for (const WallBump& b : bumps_) {
    const double dz = z - b.z0;
    if (std::abs(dz) >= b.half_z) continue;
    const double du = std::remainder(u - b.u0, period);
    if (std::abs(du) >= b.half_u) continue;
    double pu = 0, pz = 0;
    b.profileSlope(du, dz, &pu, &pz);
    extra += b.displacement_m * b.profile(du, dz);
    su += b.displacement_m * pu;
    sz += b.displacement_m * pz;
  }
  *d_du = su;
  *d_dz = sz;
  return d + extra;
}

double Wall::implicit(const Eigen::Vector3d& p, CrossSection::Projection* projection) const {
  const Eigen::Vector2d q = p.head<2>() - axis_.center(p.z());
  // Far inside, the displacement cannot reach: skip the arc length and the noise.
  const double sd = section_.signedDistance(q);
  if (sd < -near_band_) {
    if (projection != nullptr) projection->sd = sd;
    return sd + inward_band_;
  }
  const CrossSection::Projection pr = section_.project(q);
  if (projection != nullptr) *projection = pr;
  return pr.sd - displacement(pr.u, p.z());
}

Eigen::Vector3d Wall::surfacePoint(double u, double z, Eigen::Vector3d* base_normal) const {
  Eigen::Vector2d n;
  const Eigen::Vector2d q = section_.boundaryPoint(u, &n) + displacement(u, z) * n;
  if (base_normal != nullptr) *base_normal = Eigen::Vector3d(n.x(), n.y(), 0);
  const Eigen::Vector2d xy = axis_.center(z) + q;
  return {xy.x(), xy.y(), z};
}

Eigen::Vector3d Wall::normalAt(const Eigen::Vector3d& p) const {
  const Eigen::Vector2d q = p.head<2>() - axis_.center(p.z());
  const CrossSection::Projection pr = section_.project(q);
  double ddu = 0, ddz = 0;
  displacementSlope(pr.u, p.z(), &ddu, &ddz);
  const Eigen::Vector2d g = pr.normal - ddu * pr.u_stretch * pr.tangent;
  const Eigen::Vector3d grad(g.x(), g.y(), -g.dot(axis_.slope(p.z())) - ddz);
  return grad.normalized();
}

std::optional<double> Wall::castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                    double max_range) const {
  const double speed = 1 + axis_.slopeBound();
  // Regula falsi (Illinois variant) on a bracket lo < root <= hi, f(lo) < 0 <= f(hi). The wall is
  // smooth at the bracket's millimetre scale, so this converges in two or three evaluations.
  auto refine = [&](double lo, double f_lo, double hi, double f_hi) {
    int side = 0;
    for (int i = 0; i < 60 && hi - lo > kRootTolerance; ++i) {
      double m = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
      if (!(m > lo && m < hi)) m = 0.5 * (lo + hi);
      const double f_m = implicit(origin + m * dir);
      if (std::abs(f_m) < 1e-8) return m;
      if (f_m >= 0) {
        hi = m;
        f_hi = f_m;
        if (side > 0) f_lo *= 0.5;
        side = 1;
      } else {
        lo = m;
        f_lo = f_m;
        if (side < 0) f_hi *= 0.5;
        side = -1;
      }
    }
    return 0.5 * (lo + hi);
  };
  CrossSection::Projection pr;
  double t = 0;
  double f = implicit(origin, &pr);
  if (f >= 0) return 0.0;  // the origin is in rock: the wall is right there
  double t_prev = 0, f_prev = 0;
  bool prev_near = false;
  for (int iter = 0; iter < 1000000; ++iter) {
    double step = 0;
    const bool near = pr.sd >= -near_band_;
    if (!near) {
      // Far from the wall: the cross-section distance alone bounds the free path.
      step = (-pr.sd - inward_band_) / speed;
    } else {
      const double L = nearBump(pr.u, origin.z() + t * dir.z()) ? lipschitz_bump_ : lipschitz_;
      step = -f / L;
      if (step < kSecantZone && prev_near && f > f_prev) {
        const double predicted = -f * (t - t_prev) / (f - f_prev);
        step = std::max(step, std::min(1.25 * predicted + kMinStep, kMaxSecantStep));
      }
      step = std::clamp(step, kMinStep, kMaxNearStep);
    }
    const double next = std::min(t + step, max_range);
    const Eigen::Vector3d p = origin + next * dir;
    // Above the collar the shaft is open: a ray that gets there escapes.
    if (p.z() > 0 && dir.z() >= 0) return std::nullopt;
    const double f_next = implicit(p, &pr);
    if (f_next >= 0) return refine(t, f, next, f_next);
    if (next >= max_range) return std::nullopt;
    t_prev = t;
    f_prev = f;
    prev_near = near;
    t = next;
    f = f_next;
  }
  return std::nullopt;
}

}  // namespace sw::sim
