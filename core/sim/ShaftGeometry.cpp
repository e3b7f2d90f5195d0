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
// Smallest step (m); below it the ray is advanced anyway and the crossing found by bisection.
constexpr double kMinStep = 2e-4;
// Width of the safety margin between the far (cross-section distance) and near regimes (m).
constexpr double kNearMargin = 0.02;
constexpr double kBisectionTolerance = 1e-5;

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
  double u1 = 0;  // arc length within the first quadrant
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
    : meander_x_(hashSeed(seed, 1), params.meander_amplitude_m, params.meander_wavelength_m),
      meander_y_(hashSeed(seed, 2), params.meander_amplitude_m, params.meander_wavelength_m) {
  const double t = std::tan(params.inclination_rad);
  incline_per_m_ = t * Eigen::Vector2d(std::sin(params.inclination_bearing_rad),
                                       std::cos(params.inclination_bearing_rad));
  meander_at_collar_ = {meander_x_.value(0), meander_y_.value(0)};
  slope_bound_ = t + std::hypot(meander_x_.slopeBound(), meander_y_.slopeBound());
}

Eigen::Vector2d ShaftAxis::center(double z) const {
  return -z * incline_per_m_ + Eigen::Vector2d(meander_x_.value(z), meander_y_.value(z)) -
         meander_at_collar_;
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

double WallBump::slopeBoundU() const {
  return std::abs(displacement_m) * kPi / (2 * (1 - flat_fraction) * half_u);
}
double WallBump::slopeBoundZ() const {
  return std::abs(displacement_m) * kPi / (2 * (1 - flat_fraction) * half_z);
}

// ---------------------------------------------------------------------------------------------
Wall::Wall(CrossSection section, ShaftAxis axis, SurfaceNoise texture, std::vector<WallBump> bumps)
    : section_(section), axis_(std::move(axis)), texture_(std::move(texture)),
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
  lipschitz_ = speed * (1 + kappa * (texture_.slopeBoundU() + bump_su)) +
               texture_.slopeBoundZ() + bump_sz;
}

double Wall::displacement(double u, double z) const {
  double d = texture_.value(u, z);
  const double period = section_.perimeter();
  for (const WallBump& b : bumps_) {
    const double dz = z - b.z0;
    if (std::abs(dz) >= b.half_z) continue;
    double du = std::remainder(u - b.u0, period);
    if (std::abs(du) >= b.half_u) continue;
    d += b.displacement_m * b.profile(du, dz);
  }
  return d;
}

double Wall::implicit(const Eigen::Vector3d& p, CrossSection::Projection* projection) const {
  const Eigen::Vector2d q = p.head<2>() - axis_.center(p.z());
  const CrossSection::Projection pr = section_.project(q);
  if (projection != nullptr) *projection = pr;
  // Far inside, the displacement cannot reach: skip the noise.
  if (pr.sd < -near_band_) return pr.sd + inward_band_;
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
  constexpr double h = 2e-3;
  const double ddu = (displacement(pr.u + h, p.z()) - displacement(pr.u - h, p.z())) / (2 * h);
  const double ddz = (displacement(pr.u, p.z() + h) - displacement(pr.u, p.z() - h)) / (2 * h);
  const Eigen::Vector2d g = pr.normal - ddu * pr.u_stretch * pr.tangent;
  const Eigen::Vector3d grad(g.x(), g.y(), -g.dot(axis_.slope(p.z())) - ddz);
  return grad.normalized();
}

std::optional<double> Wall::castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                    double max_range) const {
  const double speed = 1 + axis_.slopeBound();
  auto bisect = [&](double lo, double hi) {
    for (int i = 0; i < 60 && hi - lo > kBisectionTolerance; ++i) {
      const double mid = 0.5 * (lo + hi);
      (implicit(origin + mid * dir) < 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  CrossSection::Projection pr;
  double t = 0;
  double f = implicit(origin, &pr);
  if (f >= 0) return 0.0;  // the origin is in rock: the wall is right there
  for (int iter = 0; iter < 1000000; ++iter) {
    double step = 0;
    if (pr.sd < -near_band_) {
      // Far from the wall: the cross-section distance alone bounds the free path.
      step = (-pr.sd - inward_band_) / speed;
    } else {
      step = std::clamp(-f / lipschitz_, kMinStep, kMaxNearStep);
    }
    const double next = std::min(t + step, max_range);
    const Eigen::Vector3d p = origin + next * dir;
    // Above the collar the shaft is open: a ray that gets there escapes.
    if (p.z() > 0 && dir.z() >= 0) return std::nullopt;
    f = implicit(p, &pr);
    if (f >= 0) return bisect(t, next);
    if (next >= max_range) return std::nullopt;
    t = next;
  }
  return std::nullopt;
}

}  // namespace sw::sim
