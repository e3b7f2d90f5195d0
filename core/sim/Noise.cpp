#include "core/sim/Noise.h"

#include <algorithm>
#include <cmath>

#include "core/sim/Random.h"

namespace sw::sim {
namespace {

// Maximum of d/dt of the quintic fade, reached at t = 1/2.
constexpr double kFadeSlope = 1.875;

double fade(double t) {
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

// A lattice value in [-1, 1]. One splitmix64 round over the combined coordinates: this is the
// innermost operation of the wall ray caster, so it is kept to a single mix.
double latticeValue(std::uint64_t seed, std::int64_t i, std::int64_t j) {
  const std::uint64_t key = seed ^ (static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull) ^
                            (static_cast<std::uint64_t>(j) * 0xC2B2AE3D27D4EB4Full);
  return 2.0 * unitFromBits(splitmix64(key)) - 1.0;
}

double fadeSlope(double t) {
  return 30.0 * t * t * (t * (t - 2.0) + 1.0);
}

std::int64_t wrap(std::int64_t i, std::int64_t n) {
  if (i >= 0 && i < n) return i;  // the usual case: u is already in [0, P)
  if (i >= n && i < 2 * n) return i - n;
  const std::int64_t r = i % n;
  return r < 0 ? r + n : r;
}

}  // namespace

SurfaceNoise::SurfaceNoise(std::uint64_t seed, double period_u_m,
                           const std::vector<NoiseOctave>& octaves) {
  std::uint64_t k = 0;
  for (const NoiseOctave& o : octaves) {
    ++k;
    if (o.amplitude_m <= 0) continue;
    Layer l;
    l.amplitude = o.amplitude_m;
    // An integer number of cells around the wall, so the noise is periodic in u.
    l.cells_u = std::max<std::int64_t>(1, std::llround(period_u_m / o.wavelength_u_m));
    l.cell_u = period_u_m / static_cast<double>(l.cells_u);
    l.cell_z = o.wavelength_z_m;
    l.inv_cell_u = 1 / l.cell_u;
    l.inv_cell_z = 1 / l.cell_z;
    l.seed = hashSeed(seed, 0x5E7F, k);
    // Random lattice offsets so that the octaves' lattice lines do not coincide.
    Rng rng(l.seed);
    l.offset_u = rng.uniform();
    l.offset_z = rng.uniform();
    // Bilinear blend of values in [-a, a]: the slope along one axis is at most 2a * fade' / cell.
    slope_u_ += 2.0 * l.amplitude * kFadeSlope / l.cell_u;
    slope_z_ += 2.0 * l.amplitude * kFadeSlope / l.cell_z;
    amplitude_ += l.amplitude;
    layers_.push_back(l);
  }
}

double SurfaceNoise::value(double u, double z) const {
  return valueAndSlope(u, z, nullptr, nullptr);
}

double SurfaceNoise::valueAndSlope(double u, double z, double* d_du, double* d_dz) const {
  double sum = 0, su = 0, sz = 0;
  for (const Layer& l : layers_) {
    const double x = u * l.inv_cell_u + l.offset_u, y = z * l.inv_cell_z + l.offset_z;
    const double fx = std::floor(x), fy = std::floor(y);
    const auto i = static_cast<std::int64_t>(fx), j = static_cast<std::int64_t>(fy);
    const double tx = fade(x - fx), ty = fade(y - fy);
    const std::int64_t i0 = wrap(i, l.cells_u), i1 = wrap(i + 1, l.cells_u);
    const double v00 = latticeValue(l.seed, i0, j), v10 = latticeValue(l.seed, i1, j);
    const double v01 = latticeValue(l.seed, i0, j + 1), v11 = latticeValue(l.seed, i1, j + 1);
    const double a = v00 + (v10 - v00) * tx, b = v01 + (v11 - v01) * tx;
    sum += l.amplitude * (a + (b - a) * ty);
    if (d_du != nullptr || d_dz != nullptr) {
      const double gx = ((v10 - v00) + ((v11 - v01) - (v10 - v00)) * ty) * fadeSlope(x - fx);
      su += l.amplitude * gx * l.inv_cell_u;
      sz += l.amplitude * (b - a) * fadeSlope(y - fy) * l.inv_cell_z;
    }
  }
  if (d_du != nullptr) *d_du = su;
  if (d_dz != nullptr) *d_dz = sz;
  return sum;
}

CurveNoise::CurveNoise(std::uint64_t seed, double amplitude, double wavelength)
    : seed_(hashSeed(seed, 0xC0FE)),
      amplitude_(amplitude),
      wavelength_(wavelength),
      inv_wavelength_(1 / wavelength) {
  Rng rng(seed_);
  offset_ = rng.uniform();
  if (amplitude_ == 0) return;
  table_first_ = static_cast<std::int64_t>(std::floor(-6000.0 / wavelength_)) - 1;
  const auto last = static_cast<std::int64_t>(std::ceil(100.0 / wavelength_)) + 2;
  for (std::int64_t i = table_first_; i <= last; ++i)
    table_.push_back({latticeValue(seed_, i, 0), latticeValue(seed_, i, 1)});
}

std::array<double, 2> CurveNoise::lattice(std::int64_t i) const {
  const std::int64_t k = i - table_first_;
  if (k >= 0 && k < static_cast<std::int64_t>(table_.size()))
    return table_[static_cast<std::size_t>(k)];
  return {latticeValue(seed_, i, 0), latticeValue(seed_, i, 1)};
}

double CurveNoise::value(double x) const {
  return value2(x)[0];
}

std::array<double, 2> CurveNoise::value2(double x) const {
  if (amplitude_ == 0) return {0, 0};
  const double s = x * inv_wavelength_ + offset_;
  const double f = std::floor(s);
  const auto i = static_cast<std::int64_t>(f);
  const std::array<double, 2> v0 = lattice(i), v1 = lattice(i + 1);
  const double t = fade(s - f);
  return {amplitude_ * (v0[0] + (v1[0] - v0[0]) * t), amplitude_ * (v0[1] + (v1[1] - v0[1]) * t)};
}

double CurveNoise::slopeBound() const {
  return 2.0 * amplitude_ * kFadeSlope / wavelength_;
}

}  // namespace sw::sim
