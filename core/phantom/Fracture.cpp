#include "core/phantom/Fracture.h"

#include <algorithm>

namespace fm {

void FractureSurface::prepare() {
  noise_ = ValueNoise(seed, roughnessCellMm, 2);
}

double FractureSurface::height(const Vec3& q) const {
  return normal.dot(q - point) - roughnessMm * (2.0 * noise_(q) - 1.0);
}

double FractureSurface::halfGap(const Vec3& q, double scale) const {
  const double hinge = hingeSlope * std::max(0.0, scale * hingeAxis.dot(q - point));
  return 0.5 * gapMm + hinge;
}

}  // namespace fm
