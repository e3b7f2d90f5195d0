#include "core/sim/Noise.h"

#include <algorithm>
#include <cmath>

#include "core/sim/Random.h"

namespace sw::sim {
namespace {

// Maximum of d/dt of the quintic fade, reached at t = 1/2.
constexpr double kFadeSlope = 1.875;

double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

// A lattice value in [-1, 1].
double latticeValue(std::uint64_t seed, std::int64_t i, std::int64_t j) {
  const std::uint64_t h =
      hashSeed(seed, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j));
  return 2.0 * unitFromBits(h) - 1.0;
}

std::int64_t wrap(std::int64_t i, std::int64_t n) {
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
  double sum = 0;
  for (const Layer& l : layers_) {
    const double x = u / l.cell_u + l.offset_u, y = z / l.cell_z + l.offset_z;
    const double fx = std::floor(x), fy = std::floor(y);
    const auto i = static_cast<std::int64_t>(fx), j = static_cast<std::int64_t>(fy);
    const double tx = fade(x - fx), ty = fade(y - fy);
    const std::int64_t i0 = wrap(i, l.cells_u), i1 = wrap(i + 1, l.cells_u);
    const double v00 = latticeValue(l.seed, i0, j), v10 = latticeValue(l.seed, i1, j);
    const double v01 = latticeValue(l.seed, i0, j + 1), v11 = latticeValue(l.seed, i1, j + 1);
    const double a = v00 + (v10 - v00) * tx, b = v01 + (v11 - v01) * tx;
    sum += l.amplitude * (a + (b - a) * ty);
  }
  return sum;
}

CurveNoise::CurveNoise(std::uint64_t seed, double amplitude, double wavelength)
    : seed_(hashSeed(seed, 0xC0FE)), amplitude_(amplitude), wavelength_(wavelength) {
  Rng rng(seed_);
  offset_ = rng.uniform();
}

double CurveNoise::value(double x) const {
  if (amplitude_ == 0) return 0;
  const double s = x / wavelength_ + offset_;
  const double f = std::floor(s);
  const auto i = static_cast<std::int64_t>(f);
  const double v0 = latticeValue(seed_, i, 0), v1 = latticeValue(seed_, i + 1, 0);
  return amplitude_ * (v0 + (v1 - v0) * fade(s - f));
}

double CurveNoise::slopeBound() const { return 2.0 * amplitude_ * kFadeSlope / wavelength_; }

}  // namespace sw::sim
