#include "ui/ContourCrossings.h"

namespace fm::ui {

std::vector<PlaneCrossing> planeCrossings(std::span<const Contour> contours, CutPlane plane,
                                          double position) {
  // Coronal: the plane fixes the grid's y (j) and the view runs along x (i); sagittal the reverse.
  const int fixed = plane == CutPlane::Coronal ? 1 : 0, along = 1 - fixed;
  std::vector<PlaneCrossing> out;
  for (const Contour& c : contours) {
    const std::size_t n = c.grid.size();
    for (std::size_t e = 0; e < n; ++e) {
      const Vec2& a = c.grid[e];
      const Vec2& b = c.grid[(e + 1) % n];
      if ((a[fixed] < position) == (b[fixed] < position)) continue;
      const double t = (position - a[fixed]) / (b[fixed] - a[fixed]);
      out.push_back({a[along] + t * (b[along] - a[along]), c.slice});
    }
  }
  return out;
}

}  // namespace fm::ui
