#pragma once
/// @file Shapes.h
/// The intact bones of the phantom as implicit solids in their own frame (mm): x lateral, y
/// posterior, z along the limb (proximal = +z), matching an axial CT of a leg in LPS. Slices are
/// perpendicular to z, so long axes run across slices as they do in clinical scans.
#include "core/geometry/Contours.h"

#include <Eigen/Geometry>

#include <limits>
#include <utility>

namespace fm {

using Box3 = Eigen::AlignedBox3d;

/// An intact bone: its outer surface and, optionally, its marrow-filled medullary canal.
class BoneShape {
 public:
  virtual ~BoneShape() = default;

  /// Signed distance estimate to the outer (periosteal) surface at q (bone frame, mm; < 0 inside).
  virtual double distance(const Vec3& q) const = 0;

  /// Signed distance to the medullary canal (mm; < 0 inside it); +infinity when the bone has none.
  virtual double canalDistance(const Vec3& /*q*/) const {
    return std::numeric_limits<double>::infinity();
  }

  /// A box (bone frame, mm) that contains the whole bone.
  virtual Box3 bounds() const = 0;
};

/// Patella: a rounded dome, triangular in the coronal view (wide base superior, apex inferior),
/// convex anteriorly (-y), flatter posteriorly with a median ridge between two articular facets.
class PatellaShape final : public BoneShape {
 public:
  /// @param[in] widthMm      medio-lateral extent (x)
  /// @param[in] heightMm     supero-inferior extent (z)
  /// @param[in] thicknessMm  antero-posterior extent (y)
  PatellaShape(double widthMm = 40.0, double heightMm = 45.0, double thicknessMm = 20.0);
  double distance(const Vec3& q) const override;
  Box3 bounds() const override;

 private:
  double rx_, rz_, ryAnterior_, ryPosterior_, width_;
};

/// Long bone along z: a slightly bowed cylindrical shaft with a medullary canal, blended into
/// bulbous ellipsoidal ends (the proximal one larger).
struct LongBoneParams {
  double lengthMm = 260.0;                 ///< tip-to-tip length along z
  double shaftRadiusMm = 12.5;             ///< outer radius of the diaphysis
  double canalRadiusMm = 7.5;              ///< radius of the medullary canal (marrow)
  double bowMm = 3.0;                      ///< anterior (-y) bow of the shaft at mid-length
  Vec3 proximalRadiiMm{24.0, 21.0, 19.0};  ///< semi-axes of the proximal (+z) end
  Vec3 distalRadiiMm{20.0, 18.0, 16.0};    ///< semi-axes of the distal (-z) end
};

class LongBoneShape final : public BoneShape {
 public:
  explicit LongBoneShape(const LongBoneParams& params = {});
  double distance(const Vec3& q) const override;
  double canalDistance(const Vec3& q) const override;
  Box3 bounds() const override;
  const LongBoneParams& params() const { return p_; }
  /// z range (bone frame, mm) where the shaft is a plain cylinder, clear of the ends' flare:
  /// fractures placed here cut the surface square, with no thin lips. Empty (first > second)
  /// when the bone is too short to have one.
  std::pair<double, double> plainShaft() const;

 private:
  Vec3 unbowed(const Vec3& q) const;

  LongBoneParams p_;
  double zProximal_, zDistal_;   ///< centres of the two ends
  double canalLow_, canalHigh_;  ///< z range of the canal's axis; empty when low > high
};

/// Distal femur: a short shaft flaring into the metaphysis and two condyle lobes that project
/// posteriorly and inferiorly, separated by a deep intercondylar notch (a real concavity: the
/// lowest slices cut the two condyles as two separate contours).
class CondyleShape final : public BoneShape {
 public:
  /// @param[in] shaftLengthMm  length of the shaft above the metaphysis (z from 10 mm up)
  explicit CondyleShape(double shaftLengthMm = 70.0);
  double distance(const Vec3& q) const override;
  double canalDistance(const Vec3& q) const override;
  Box3 bounds() const override;

 private:
  double shaftTop_;
};

}  // namespace fm
