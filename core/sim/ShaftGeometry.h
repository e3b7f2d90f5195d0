#pragma once
// The shaft wall of the simulator: a rounded-rectangle cross-section (a circle is the special
// case half_x = half_y = corner_radius) around a slightly inclined, meandering axis, displaced
// along its outward normal by low-frequency undulation, fine roughness and change bumps.
//
// Frames: the true world has z up and the collar at z = 0. The shaft-local cross-section at
// height z has its origin on the axis point c(z), x east and y north (the world's x and y,
// shifted). The wall is the level set f(p) = 0 of
//   f(p) = sd(q) - delta(u, z),   q = p.xy - c(p.z),
// where sd is the signed distance of q to the base cross-section (positive outside, metres),
// u the arc length of the closest base point clockwise from north (metres), and delta the
// outward displacement of the wall (metres; positive = further into the rock). f < 0 is shaft
// space, f > 0 rock. Seen from the axis every cross-section is star-shaped.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/sim/Noise.h"

namespace sw::sim {

class CrossSection {
 public:
  CrossSection() = default;
  CrossSection(double half_x, double half_y, double corner_radius);
  static CrossSection circle(double radius) { return {radius, radius, radius}; }

  struct Projection {
    double sd = 0;                                       // signed distance, positive outside
    double u = 0;                                        // arc length of the closest point, [0, P)
    Eigen::Vector2d normal = Eigen::Vector2d::UnitY();   // outward unit normal there
    Eigen::Vector2d tangent = Eigen::Vector2d::UnitX();  // unit direction of increasing u
    double u_stretch = 1;  // |grad u| at q (>1 inside a rounded corner)
  };
  Projection project(const Eigen::Vector2d& q) const;
  double signedDistance(const Eigen::Vector2d& q) const;  // project(q).sd, cheaper

  // The base boundary point at arc length u (wrapped into [0, P)) and its outward normal.
  Eigen::Vector2d boundaryPoint(double u, Eigen::Vector2d* normal = nullptr) const;

  double perimeter() const { return perimeter_; }
  double halfX() const { return half_x_; }
  double halfY() const { return half_y_; }
  double cornerRadius() const { return corner_radius_; }
  bool isCircle() const { return half_x_ == corner_radius_ && half_y_ == corner_radius_; }
  // Bound on |grad u| for points at most `band` metres inside the boundary (needs band < r).
  double uStretchBound(double band) const;
  // Arc length of the boundary point seen from the axis at `bearing` (radians, clockwise from
  // north).
  double uAtBearing(double bearing) const;

 private:
  double half_x_ = 1, half_y_ = 1, corner_radius_ = 1;
  double inner_x_ = 0, inner_y_ = 0;  // half sizes of the rectangle of corner centres
  double quarter_ = 0, perimeter_ = 0;
};

struct AxisParams {
  double inclination_rad = 0;          // tilt of the axis from vertical
  double inclination_bearing_rad = 0;  // bearing towards which the axis drifts with depth
  double meander_amplitude_m = 0;
  double meander_wavelength_m = 30;
};

// The axis centre c(z) (world x, y) of the cross-section at height z; c(0) = 0.
class ShaftAxis {
 public:
  ShaftAxis() = default;
  ShaftAxis(std::uint64_t seed, const AxisParams& params);
  Eigen::Vector2d center(double z) const;
  Eigen::Vector2d slope(double z) const;  // dc/dz
  Eigen::Vector3d tangentUp(double z) const;
  double slopeBound() const { return slope_bound_; }

 private:
  Eigen::Vector2d incline_per_m_ = Eigen::Vector2d::Zero();  // offset per metre of depth
  CurveNoise meander_;                                       // channel 0: x, channel 1: y
  Eigen::Vector2d meander_at_collar_ = Eigen::Vector2d::Zero();
  double slope_bound_ = 0;
};

// A smooth bump of the wall: raised-cosine profile over an elliptical footprint with a flat
// top, so the full displacement is reached over a real area.
struct WallBump {
  double u0 = 0, z0 = 0;              // centre: arc length (m) and height (m, world z)
  double half_u = 0.5, half_z = 0.5;  // half footprint along the wall and along z (m)
  double displacement_m = 0;          // outward (+, loss) or inward (-, gain)
  double flat_fraction = 0.5;         // fraction of the normalised radius with full displacement
  double profile(double du, double dz) const;                                 // in [0, 1]
  void profileSlope(double du, double dz, double* d_du, double* d_dz) const;  // per metre
  double slopeBoundU() const;
  double slopeBoundZ() const;
};

class Wall {
 public:
  Wall() = default;
  Wall(CrossSection section, ShaftAxis axis, SurfaceNoise texture, std::vector<WallBump> bumps);

  // f(p) as described above; also returns the projection when asked.
  double implicit(const Eigen::Vector3d& p_world,
                  CrossSection::Projection* projection = nullptr) const;
  double displacement(double u, double z) const;  // delta(u, z), metres outward
  // delta and its slopes d/du, d/dz (dimensionless).
  double displacementSlope(double u, double z, double* d_du, double* d_dz) const;
  // The wall point at arc length u and height z, and its outward base normal (world).
  Eigen::Vector3d surfacePoint(double u, double z, Eigen::Vector3d* base_normal = nullptr) const;
  // Outward unit normal of the (displaced) wall near p.
  Eigen::Vector3d normalAt(const Eigen::Vector3d& p_world) const;

  // First crossing of the wall along origin + t * dir (dir unit), t in (0, max_range]. The
  // origin must be in shaft space. Returns t (metres), exact to about 0.01 mm.
  std::optional<double> castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                double max_range) const;

  const CrossSection& section() const { return section_; }
  const ShaftAxis& axis() const { return axis_; }
  const std::vector<WallBump>& bumps() const { return bumps_; }
  // How far inside the base section the wall can reach (m).
  double inwardBand() const { return inward_band_; }
  // The largest inward reach the ray caster supports for this section and axis (the Lipschitz
  // band must stay inside the rounded corners, where the arc length stays continuous).
  static double maxInwardBand(const CrossSection& section, const ShaftAxis& axis);

 private:
  CrossSection section_;
  ShaftAxis axis_;
  SurfaceNoise texture_;
  std::vector<WallBump> bumps_;
  double inward_band_ = 0;
  double near_band_ = 0;       // points with sd >= -near_band_ are traced with the Lipschitz step
  double lipschitz_ = 1;       // bound on |grad f| within sd >= -(near_band_ + kMaxNearStep)
  double lipschitz_bump_ = 1;  // the same near a bump
  bool nearBump(double u, double z) const;
};

}  // namespace sw::sim
