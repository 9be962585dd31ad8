#pragma once
// Seeded noise for the synthetic sensors: one generator per noise source, so the same seed gives the
// same bits and adding a sensor (or a noise source to a sensor) never changes another source's draws.
//
//   NoiseStream gyro(seed, "imu/gyro");      // its own std::mt19937_64, seeded from (seed, name)
//   double n = gyro.gaussian(0.01);          // N(0, 0.01^2)
//
// The distributions are written out here (not std::normal_distribution & co) so that their output
// depends only on std::mt19937_64 (fully specified by the standard) and the platform's libm, never on the
// standard library's distribution algorithms or their cached state. No std::random_device, no clocks.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string_view>

namespace coral::sensors {

// SplitMix64 finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// FNV-1a hash of a stream name (64-bit).
constexpr std::uint64_t fnv1a64(std::string_view s) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ull;
  }
  return h;
}

// Seed of the stream `name` of a run seeded with `seed`.
constexpr std::uint64_t streamSeed(std::uint64_t seed, std::string_view name) {
  return splitmix64(splitmix64(seed) ^ fnv1a64(name));
}

class NoiseStream {
 public:
  NoiseStream(std::uint64_t seed, std::string_view name) : gen_(streamSeed(seed, name)) {}

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Standard normal by Box-Muller (both values used: the second one is kept for the next call).
  double gaussian() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 2.0 * std::numbers::pi * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }
  // N(0, stddev^2). Draws nothing when stddev is 0 (a switched-off source leaves its stream untouched;
  // other sources have streams of their own, so they are not affected either way).
  double gaussian(double stddev) { return stddev > 0.0 ? stddev * gaussian() : 0.0; }
  // Exponential with mean 1.
  double exponential() { return -std::log(1.0 - uniform()); }
  // Bernoulli(p).
  bool bernoulli(double p) { return uniform() < p; }
  // Poisson(mean) by Knuth's multiplication method (fine for the small means of per-frame counts);
  // means above 30 use a rounded normal approximation.
  int poisson(double mean) {
    if (!(mean > 0.0)) return 0;
    if (mean > 30.0) {
      const double x = std::round(mean + std::sqrt(mean) * gaussian());
      return x < 0.0 ? 0 : static_cast<int>(x);
    }
    const double limit = std::exp(-mean);
    int k = 0;
    double p = uniform();
    while (p > limit) {
      ++k;
      p *= uniform();
    }
    return k;
  }

  std::mt19937_64& engine() { return gen_; }

 private:
  std::mt19937_64 gen_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace coral::sensors
