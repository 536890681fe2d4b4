#pragma once
/// @file Scene.h
/// The phantom's content in world millimetres: bones (implicit shapes, scaled and cut by fracture
/// surfaces) placed as fragments inside a soft-tissue body, and the point sampler that says what
/// tissue, which fragment and which HU lie at any world point. The voxel grid samples it.
#include "core/phantom/Fracture.h"
#include "core/phantom/Noise.h"
#include "core/phantom/Shapes.h"
#include "core/phantom/Tissue.h"

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace fm {

/// A bone as placed in the scene. Its fragments share its shape and fractures.
struct SceneBone {
  std::shared_ptr<const BoneShape> shape;
  double scale = 1.0;  ///< world mm per bone-frame mm (< 1 when the grid is too small for it)
  std::vector<FractureSurface> fractures;
};

/// Which side of one of its bone's fractures a fragment keeps.
struct PieceSide {
  int fracture = 0;  ///< index into SceneBone::fractures
  int side = 1;      ///< +1: the side the normal points to; -1: the other
};

struct SceneFragment {
  int label = 0;                ///< 1..n, its value in the truth label map
  std::string name;             ///< anatomical name, e.g. "tibia-proximal"
  int bone = 0;                 ///< index into Scene::bones
  std::vector<PieceSide> keep;  ///< empty: the whole bone
  /// Scaled bone frame (bone-frame mm times the bone's scale) -> world mm; includes the
  /// fragment's displacement. A rigid motion, so volumes are the same in both frames.
  Eigen::Isometry3d toWorld = Eigen::Isometry3d::Identity();
  Box3 worldBounds;        ///< world mm; filled by measureFragments
  double volumeMm3 = 0.0;  ///< filled by measureFragments
};

struct Scene {
  std::vector<SceneBone> bones;
  std::vector<SceneFragment> fragments;
  Vec2 bodySemiAxesMm{100.0, 80.0};  ///< elliptic soft-tissue cylinder along z around the origin
  double cortexMm = 2.0;             ///< thickness of the cortical shell (world mm)
};

/// Integrates each fragment's solid on a jittered grid (one deterministic sample per cell) of about
/// samplesPerBone points per bone (in the bone's box): sets volumeMm3 and a world box that contains
/// the fragment.
void measureFragments(Scene& scene, int samplesPerBone);

/// What the scene holds at one point.
struct SceneSample {
  Tissue tissue = Tissue::Air;
  int label = 0;        ///< fragment label, 0 outside every fragment
  double margin = 0.0;  ///< estimated distance (mm) to the nearest tissue boundary
  double hu = 0.0;      ///< noise-free HU
};

/// Evaluates the scene at world points. Stateless after construction: safe from many threads.
class SceneSampler {
 public:
  /// @param[in] scene  kept by reference; must outlive the sampler
  /// @param[in] seed   selects the tissue textures
  SceneSampler(const Scene& scene, const TissueHu& hu, std::uint64_t seed);

  /// Tissue, fragment, boundary margin and HU at p (world mm), looking only at the fragments
  /// listed (indices into scene.fragments whose box may contain p).
  SceneSample sample(const Vec3& p, const std::vector<int>& candidates) const;

 private:
  struct BoneHit {
    double fragment;  ///< signed distance to the fragment's solid (world mm)
    double bone;      ///< signed distance to the intact bone's outer surface (world mm)
    Vec3 local;       ///< p in the scaled bone frame (mm), where the textures live
    int index;        ///< into scene.fragments
    double nearest;   ///< smallest |distance| to any candidate's solid (world mm)
  };
  BoneHit nearestFragment(const Vec3& p, const std::vector<int>& candidates) const;
  double bodyDistance(const Vec3& p) const;
  /// Fills tissue, hu and the inner boundaries' part of margin for a point inside a fragment.
  void boneTissue(const BoneHit& hit, SceneSample& out) const;

  const Scene& scene_;
  std::vector<Eigen::Isometry3d> fromWorld_;  ///< per fragment: world -> scaled bone frame
  TissueHu hu_;
  ValueNoise pores_;    ///< trabecular pores: marrow where the field is low
  ValueNoise density_;  ///< slow variation of cortical and marrow density
};

}  // namespace fm
