#pragma once
// Exact comparison of two contour extractions (the parallel one against the serial one).
#include "core/geometry/Contours.h"

#include <gtest/gtest.h>

#include <vector>

namespace fm::test {

inline void expectSameContours(const std::vector<Contour>& a, const std::vector<Contour>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t c = 0; c < a.size(); ++c) {
    ASSERT_EQ(a[c].slice, b[c].slice) << "contour " << c;
    ASSERT_TRUE(a[c].grid == b[c].grid) << "contour " << c << " slice " << a[c].slice;
    ASSERT_TRUE(a[c].points == b[c].points) << "contour " << c << " slice " << a[c].slice;
  }
}

/// Same fragments, pieces, contours and points, in the same order, bit for bit.
inline void expectSameContours(const std::vector<FragmentContours>& a,
                               const std::vector<FragmentContours>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t f = 0; f < a.size(); ++f) {
    SCOPED_TRACE(testing::Message() << "label " << a[f].label << " piece " << a[f].piece);
    ASSERT_EQ(a[f].label, b[f].label);
    ASSERT_EQ(a[f].piece, b[f].piece);
    ASSERT_EQ(a[f].voxels, b[f].voxels);
    expectSameContours(a[f].contours, b[f].contours);
    expectSameContours(a[f].inner, b[f].inner);
  }
}

}  // namespace fm::test
