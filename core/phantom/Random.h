#pragma once
/// @file Random.h
/// Portable random numbers for the phantom. std::mt19937_64 is fully specified by the standard,
/// but std::uniform_real_distribution and std::normal_distribution are not (their output differs
/// between standard libraries), so the phantom converts raw engine words itself: the same seed
/// gives the same volume with any conforming library.
#include <cstdint>
#include <random>

namespace fm {

/// Mixes a 64-bit value into a well-spread 64-bit value (SplitMix64 finaliser). Used to derive
/// independent seeds (per slice, per noise field) from the user's one seed.
/// @param[in] x  any value
/// @return a value whose bits depend on every bit of x
std::uint64_t mix64(std::uint64_t x);

/// Combines a seed with a stream number into a new seed: mixSeed(s, a) != mixSeed(s, b) for a != b
/// (with overwhelming probability), so streams do not overlap in practice.
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream);

/// Uniform double in [0, 1) from the top 53 bits of one engine word.
double uniform01(std::mt19937_64& engine);

/// Standard normal variates by the Box-Muller transform, two per pair of engine words (the second
/// is cached). Deterministic given the engine's state.
class GaussianSource {
 public:
  explicit GaussianSource(std::uint64_t seed) : engine_(seed) {}

  /// One N(0, 1) variate.
  double next();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

}  // namespace fm
