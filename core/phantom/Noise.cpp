#include "core/phantom/Noise.h"

#include "core/phantom/Random.h"

#include <cmath>

namespace fm {
namespace {

/// Value in [0, 1) at one lattice point.
double latticeValue(std::uint64_t seed, std::int64_t i, std::int64_t j, std::int64_t k) {
  std::uint64_t h = seed;
  h = mix64(h ^ static_cast<std::uint64_t>(i));
  h = mix64(h ^ static_cast<std::uint64_t>(j));
  h = mix64(h ^ static_cast<std::uint64_t>(k));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

/// Quintic fade: C2 at the lattice points, so the noise has no visible grid creases.
double fade(double t) {
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

double lerp(double a, double b, double t) {
  return a + (b - a) * t;
}

}  // namespace

ValueNoise::ValueNoise(std::uint64_t seed, double cellMm, int octaves)
    : seed_(mix64(seed)), cellMm_(cellMm), octaves_(octaves < 1 ? 1 : octaves) {}

double ValueNoise::octave(std::uint64_t seed, double x, double y, double z) const {
  const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const auto i = static_cast<std::int64_t>(fx), j = static_cast<std::int64_t>(fy),
             k = static_cast<std::int64_t>(fz);
  const double tx = fade(x - fx), ty = fade(y - fy), tz = fade(z - fz);
  double c[2][2];
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      c[dz][dy] = lerp(latticeValue(seed, i, j + dy, k + dz),
                       latticeValue(seed, i + 1, j + dy, k + dz), tx);
  return lerp(lerp(c[0][0], c[0][1], ty), lerp(c[1][0], c[1][1], ty), tz);
}

double ValueNoise::operator()(const Vec3& p) const {
  double sum = 0.0, weight = 0.0, amplitude = 1.0, frequency = 1.0 / cellMm_;
  std::uint64_t seed = seed_;
  for (int o = 0; o < octaves_; ++o) {
    sum += amplitude * octave(seed, p.x() * frequency, p.y() * frequency, p.z() * frequency);
    weight += amplitude;
    amplitude *= 0.5;
    frequency *= 2.0;
    seed = mix64(seed + 1);
  }
  return sum / weight;
}

}  // namespace fm
