#pragma once
/// @file TetraCone.h
/// One tetra-cone of the tetra-tree, in the tree's local frame (apex at the origin): the set of
/// directions a v1 + b v2 + c v3 with a, b, c >= 0.
///
/// Why integer vertices: the vertices are integer-valued vectors on the octahedron
/// |x| + |y| + |z| = kScale, so edge midpoints (the subdivision rule) are exact, and every face
/// plane has one canonical primitive integer normal that every cone with a face on that plane
/// shares bit for bit. Together with an exact sign (ExactSign.h) the point-in-cone test is exact:
/// siblings, parent and children, and a brute-force search over all leaves always agree.
///
/// Tie rule (one rule for the whole tree): a direction exactly on a face plane is treated as if
/// perturbed by (eps, eps^2, eps^3) in the local frame (symbolic perturbation). As each canonical
/// normal has its first nonzero component positive, that puts a tie on the normal's positive side.
/// The perturbed direction lies on no plane, so every direction (also the zero vector, the
/// apex) lies in exactly one cone of every level.
#include "core/geometry/Contours.h"

#include <array>

namespace fm {

class TetraCone {
 public:
  /// Subdivisions a root cone can take while its vertices stay integers.
  static constexpr int kMaxSubdivisions = 12;
  /// Octahedron "radius" of the integer vertices: 2^kMaxSubdivisions.
  static constexpr double kScale = 4096.0;

  /// An empty cone (all vertices zero); used only by the tree's root node, which is no cone.
  TetraCone() = default;

  /// The 8 root cones, the faces of the octahedron around the apex. Cone k lies on the side
  /// x < 0 if (k & 1), y < 0 if (k & 2), z < 0 if (k & 4), else on the positive side.
  static std::array<TetraCone, 8> octants();
  /// Index of the octant holding the local direction d (with the tie rule).
  static int octantOf(const Vec3& d) {
    return (d.x() < 0 ? 1 : 0) | (d.y() < 0 ? 2 : 0) | (d.z() < 0 ? 4 : 0);
  }

  /// Children by edge midpoints m12, m23, m31: (v1, m12, m31), (m12, v2, m23), (m31, m23, v3),
  /// (m12, m23, m31). Corner child i touches vertex i; child 3 is the central one.
  /// Precondition: this cone has been subdivided fewer than kMaxSubdivisions times.
  std::array<TetraCone, 4> children() const;
  /// Index (0..3) of the child holding d, for a d inside the parent of `kids` (its children()).
  /// Cheaper than testing all four: within the parent, corner child i is cut off by one plane,
  /// its face i; the three corners are disjoint under the tie rule, the rest is the centre.
  static int childOf(const std::array<TetraCone, 4>& kids, const Vec3& d) {
    for (int i = 0; i < 3; ++i) {
      if (kids[i].faceContains(i, d)) return i;
    }
    return 3;
  }

  /// Vertex i (0..2) in the local frame: integer-valued, on |x| + |y| + |z| = kScale.
  const Vec3& vertex(int i) const { return v_[i]; }
  Vec3 unitVertex(int i) const { return v_[i].normalized(); }
  /// Canonical primitive integer normal of face i, the face opposite vertex i.
  const Vec3& faceNormal(int i) const { return n_[i]; }
  /// +1 or -1: the side of faceNormal(i) the cone lies on.
  int faceInside(int i) const { return inside_[i]; }

  /// True when the local direction d is on the inner side of face i (tie rule applied).
  bool faceContains(int i, const Vec3& d) const;
  /// True when the local direction d lies in this cone (tie rule applied).
  bool contains(const Vec3& d) const {
    return faceContains(0, d) && faceContains(1, d) && faceContains(2, d);
  }

  /// Unit axis, local frame: the direction of the planar incentre of the triangle through the
  /// three unit vertex directions (chosen over the spherical incentre: closed form, and the two
  /// differ by a few degrees at most on these near-equilateral cones).
  Vec3 axis() const;
  /// Solid angle (sr) by Van Oosterom–Strackee.
  double solidAngle() const;

 private:
  TetraCone(const Vec3& v1, const Vec3& v2, const Vec3& v3);

  std::array<Vec3, 3> v_{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  std::array<Vec3, 3> n_{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  std::array<int, 3> inside_{1, 1, 1};
};

/// +1 or -1: the side of the plane through the origin with canonical normal n that holds d,
/// with the tree's tie rule (see the file comment).
int planeSide(const Vec3& n, const Vec3& d);

/// Solid angle (sr) of the cone spanned by a, b, c (Van Oosterom–Strackee); any lengths.
double solidAngle(const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace fm
