// Deterministic random numbers: std::mt19937_64 is specified bit for bit by the standard,
// but the std distributions are not (libstdc++, libc++ and MSVC draw different numbers
// from the same engine), so the few we need are written here. Same seed => same numbers
// everywhere. Use these, never std::*_distribution, wherever a run must be reproducible
// (simulator noise and marbles, evaluation scenarios).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace marblebot {

// Uniform in [0, 1) with 53 random bits.
inline double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}

// Uniform integer in [0, n) without modulo bias (rejection of the short last bucket).
inline std::uint64_t uniformIndex(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t x = rng();
  while (x >= limit) x = rng();
  return x % n;
}

// Standard normal by Box-Muller (one of the pair; simplicity beats speed here).
inline double standardNormal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1], so log is finite
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// Independent streams from one run seed (splitmix64 of seed and stream number).
inline std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace marblebot
