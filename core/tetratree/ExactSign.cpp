#include "core/tetratree/ExactSign.h"

#include <array>
#include <cmath>

namespace fm {

namespace {

/// Adds b to the nonoverlapping expansion h[0, m) (Shewchuk's Grow-Expansion with zero
/// elimination); the result is again nonoverlapping, so its sign is that of its last component.
int growExpansion(std::array<double, 6>& h, int m, double b) {
  double q = b;
  int k = 0;
  for (int i = 0; i < m; ++i) {
    const double s = q + h[i];
    const double bVirtual = s - q;
    const double aVirtual = s - bVirtual;
    const double err = (q - aVirtual) + (h[i] - bVirtual);
    q = s;
    if (err != 0.0) h[k++] = err;
  }
  if (q != 0.0) h[k++] = q;
  return k;
}

}  // namespace

int exactDotSign(const Vec3& a, const Vec3& b) {
  const double v = a.x() * b.x() + a.y() * b.y() + a.z() * b.z();
  // Rounding error of a 3-term dot product is below 3u * sum |a_i b_i| (u = 2^-53); the margin of
  // 8u keeps the filter safe whatever order the compiler sums in.
  const double magnitude =
      std::abs(a.x() * b.x()) + std::abs(a.y() * b.y()) + std::abs(a.z() * b.z());
  const double bound = 8.0 * 1.1102230246251565e-16 * magnitude;
  if (v > bound) return 1;
  if (v < -bound) return -1;
  // Near zero: every product is split exactly into p + e (fma), and the six terms are summed
  // exactly as an expansion.
  std::array<double, 6> h{};
  int m = 0;
  for (int i = 0; i < 3; ++i) {
    const double p = a[i] * b[i];
    const double e = std::fma(a[i], b[i], -p);
    m = growExpansion(h, m, p);
    m = growExpansion(h, m, e);
  }
  if (m == 0) return 0;
  return h[m - 1] > 0.0 ? 1 : -1;
}

}  // namespace fm
