#pragma once
// Portable draws from std::mt19937_64. The engine's output sequence is fixed
// by the standard, but std::*_distribution algorithms are not, so the
// simulation and every seeded algorithm use these to stay byte-identical
// across standard libraries.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace fpx::geometry {

/// splitmix64 (Steele, Lea, Flood 2014): advances `state` and returns a
/// well-mixed 64-bit value; used to derive independent generator seeds.
inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// Uniform in [0, 1): the top 53 bits of one engine output times 2^-53.
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Standard normal by Box-Muller (one of the pair; two engine outputs).
inline double normal01(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

/// Uniform integer in [0, n) by Lemire-free simple rejection (n > 0).
inline std::uint64_t uniform_index(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t x = rng();
  while (x >= limit) x = rng();
  return x % n;
}

}  // namespace fpx::geometry
