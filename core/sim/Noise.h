#pragma once
// Smooth deterministic noise for the shaft wall and the trajectories.
//
// Value noise: random values on a lattice, blended with the quintic fade 6t^5 - 15t^4 + 10t^3,
// so the result is C2-continuous and its slope is bounded (the bound makes the wall ray caster's
// sphere tracing safe). Surface noise is periodic in u (arc length around the shaft) so the wall
// closes on itself; it is open in z.

#include <array>
#include <cstdint>
#include <vector>

namespace sw::sim {

struct NoiseOctave {
  double amplitude_m = 0;     // values lie in [-amplitude, amplitude]
  double wavelength_u_m = 1;  // lattice spacing along the wall (arc length)
  double wavelength_z_m = 1;  // lattice spacing along the shaft
};

// Sum of octaves of 2D value noise, periodic in u with period `period_u_m`.
class SurfaceNoise {
 public:
  SurfaceNoise() = default;
  SurfaceNoise(std::uint64_t seed, double period_u_m, const std::vector<NoiseOctave>& octaves);

  double value(double u, double z) const;  // metres
  // The value and its slopes d/du, d/dz (dimensionless); either pointer may be null.
  double valueAndSlope(double u, double z, double* d_du, double* d_dz) const;
  // Upper bound on |d value / du| and |d value / dz| (dimensionless slopes).
  double slopeBoundU() const { return slope_u_; }
  double slopeBoundZ() const { return slope_z_; }
  double amplitudeBound() const { return amplitude_; }

 private:
  struct Layer {
    double amplitude = 0;
    double cell_u = 1, cell_z = 1;
    double inv_cell_u = 1, inv_cell_z = 1;
    std::int64_t cells_u = 1;  // lattice cells around the wall; the lattice wraps after these
    double offset_u = 0, offset_z = 0;
    std::uint64_t seed = 0;
  };
  std::vector<Layer> layers_;
  double slope_u_ = 0, slope_z_ = 0, amplitude_ = 0;
};

// 1D value noise (one octave), used for axis meander, sway and attitude wobble; value2 gives
// two independent channels at once. The lattice values for x in [-6000, 100] are tabulated
// (the axis is evaluated at every ray-marching step); outside, they are hashed.
class CurveNoise {
 public:
  CurveNoise() = default;
  CurveNoise(std::uint64_t seed, double amplitude, double wavelength);
  double value(double x) const;  // channel 0
  std::array<double, 2> value2(double x) const;
  double slopeBound() const;

 private:
  std::array<double, 2> lattice(std::int64_t i) const;
  std::uint64_t seed_ = 0;
  double amplitude_ = 0, wavelength_ = 1, inv_wavelength_ = 1, offset_ = 0;
  std::int64_t table_first_ = 0;
  std::vector<std::array<double, 2>> table_;
};

}  // namespace sw::sim
