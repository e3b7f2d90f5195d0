#pragma once
// Deterministic random numbers for the simulator.
//
// std::normal_distribution and friends are implementation-defined, and std::mt19937 seeding
// from several values is clumsy, so the simulator uses its own small generators: splitmix64 to
// hash seeds and lattice coordinates, xoshiro256** for streams, and Box-Muller for Gaussians.
// Every frame gets its own stream seeded from (seed, campaign, frame index), so the output does
// not depend on how frames are scheduled on threads.

#include <cmath>
#include <cstdint>
#include <numbers>

namespace sw::sim {

// One step of splitmix64 (Steele, Lea, Flood 2014): a good 64-bit mixing function.
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Hashes a sequence of integers into one seed; order matters.
inline std::uint64_t hashSeed(std::uint64_t a, std::uint64_t b) {
  return splitmix64(splitmix64(a) ^ (b + 0x632BE59BD9B4E019ull + (a << 6) + (a >> 2)));
}
inline std::uint64_t hashSeed(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  return hashSeed(hashSeed(a, b), c);
}
inline std::uint64_t hashSeed(std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t d) {
  return hashSeed(hashSeed(a, b, c), d);
}

// Maps 64 random bits to [0, 1) with 53 bits of precision.
inline double unitFromBits(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

// xoshiro256** (Blackman, Vigna 2018), seeded through splitmix64.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    for (auto& s : s_) {
      seed = splitmix64(seed);
      s = seed;
    }
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  double uniform() { return unitFromBits(next()); }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  // Standard normal by the Box-Muller transform; the second value is not cached, so the stream
  // position after a call is always the same.
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1], so the log is finite
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  double normal(double sigma) { return sigma * normal(); }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4]{};
};

}  // namespace sw::sim
