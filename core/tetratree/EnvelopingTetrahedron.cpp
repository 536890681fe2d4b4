#include "core/tetratree/EnvelopingTetrahedron.h"

namespace fm {

EnvelopingTetrahedron envelopingTetrahedron(const TetraCone& cone, const TetraFrame& frame,
                                            double height) {
  EnvelopingTetrahedron t;
  t.apex = frame.apex;
  t.axis = frame.toWorldDirection(cone.axis()).normalized();
  t.height = height;
  for (int i = 0; i < 3; ++i) {
    t.edges[i] = frame.toWorldDirection(cone.unitVertex(i)).normalized();
    // axis·edge > 0: the incentre direction is strictly inside a cone narrower than a half-space.
    t.corners[i] = t.apex + t.edges[i] * (height / t.axis.dot(t.edges[i]));
  }
  return t;
}

bool EnvelopingTetrahedron::contains(const Vec3& p, double toleranceMm) const {
  const Vec3 q = p - apex;
  if (axis.dot(q) > height + toleranceMm) return false;
  for (int i = 0; i < 3; ++i) {
    // Lateral face i is spanned by the other two edges; orient its normal towards edge i.
    Vec3 n = edges[(i + 1) % 3].cross(edges[(i + 2) % 3]).normalized();
    if (n.dot(edges[i]) < 0) n = -n;
    if (n.dot(q) < -toleranceMm) return false;
  }
  return true;
}

}  // namespace fm
