#pragma once
// Counter-based random numbers for the plant's noise (docs/model.md §10): a value is a pure
// function of (seed, stream, index), so a noise sequence does not depend on the order in which it
// is drawn, on the integrator step or on the thread, and two runs with one seed see the same noise.
// The mixing function is SplitMix64 (Steele, Lea and Flood 2014), the generator Java's
// SplittableRandom and the seeding of xoshiro use; normal values come from the Box-Muller transform.

#include <cmath>
#include <cstdint>
#include <numbers>

namespace wmr {

/// 2^53: every seed below it is a whole number a double (and so a JSON file) holds exactly; the
/// bound of plant.seed and uncertainty.seed.
inline constexpr double kMaxSeed = 9007199254740992.0;
/// The largest whole seed below kMaxSeed (2^53 − 1: a double holds it exactly).
inline constexpr std::uint64_t kHighestSeed = static_cast<std::uint64_t>(kMaxSeed) - 1;

/// SplitMix64's finaliser: a bijection of 64-bit words with good avalanche.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// The index-th word of stream `stream` under `seed`.
constexpr std::uint64_t counterWord(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return mix64(mix64(seed * 0x9e3779b97f4a7c15ULL + stream) + index * 0x9e3779b97f4a7c15ULL);
}

/// A uniform double in (0, 1): the top 53 bits, offset by half a unit so that 0 never occurs.
constexpr double unitOpen(std::uint64_t word) {
  return (static_cast<double>(word >> 11) + 0.5) * 0x1.0p-53;
}

/// A standard normal value, N(0, 1), as a pure function of (seed, stream, index).
inline double standardNormal(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  const double u1 = unitOpen(counterWord(seed, stream, 2 * index));
  const double u2 = unitOpen(counterWord(seed, stream, 2 * index + 1));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace wmr
