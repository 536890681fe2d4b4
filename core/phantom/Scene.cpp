#include "core/phantom/Scene.h"

#include "core/phantom/Random.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fm {
namespace {

/// Pore field value below which trabecular bone gives way to marrow; sets the pore fraction.
constexpr double kPoreThreshold = 0.42;
/// Half-width of the pore wall's transition in field units: walls are soft, like real ones.
constexpr double kPoreBand = 0.03;
constexpr double kPoreCellMm = 2.6;
constexpr double kDensityCellMm = 9.0;

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

/// Signed distance from p to the fragment's solid: the bone, minus everything on the wrong side
/// of its fractures or within their gaps. Outside the bone the fractures are not evaluated: the
/// bone's own distance is then a lower bound, which is all the margin needs.
double fragmentDistance(const Scene& scene, const SceneFragment& f, const Vec3& local,
                        double boneDistance) {
  if (boneDistance > 0.0) return boneDistance;
  const SceneBone& bone = scene.bones[f.bone];
  const Vec3 q = local / bone.scale;
  double d = boneDistance;
  for (const PieceSide& keep : f.keep) {
    const FractureSurface& fs = bone.fractures[keep.fracture];
    const double gap = fs.halfGap(q, bone.scale);
    // The roughness moves the surface by at most roughnessMm off its plane: far from the plane
    // the constraint cannot be the maximum, and its noise need not be evaluated.
    const double plane = keep.side * fs.normal.dot(q - fs.point);
    if (gap - bone.scale * (plane - fs.roughnessMm) <= d) continue;
    d = std::max(d, gap - keep.side * bone.scale * fs.height(q));
  }
  return d;
}

/// A deterministic position in [0, 1)^3 within cell (i, j, k). Jittered sampling: a midpoint grid
/// is biased by up to half a cell times the area of a cut aligned with it; jitter is not.
Vec3 jitter(int i, int j, int k) {
  std::uint64_t h = mix64(static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull ^
                          static_cast<std::uint64_t>(j) * 0xC2B2AE3D27D4EB4Full ^
                          static_cast<std::uint64_t>(k) * 0x165667B19E3779F9ull);
  Vec3 u;
  for (int a = 0; a < 3; ++a) {
    u[a] = static_cast<double>(h >> 43) * 0x1.0p-21;  // 21 bits per coordinate
    h <<= 21;
  }
  return u;
}

}  // namespace

void measureFragments(Scene& scene, int samplesPerBone) {
  for (std::size_t b = 0; b < scene.bones.size(); ++b) {
    const SceneBone& bone = scene.bones[b];
    std::vector<SceneFragment*> pieces;
    for (SceneFragment& f : scene.fragments)
      if (f.bone == static_cast<int>(b)) pieces.push_back(&f);
    if (pieces.empty()) continue;

    const Box3 box = bone.shape->bounds();
    const Vec3 extent = box.sizes();
    const double h = std::cbrt(extent.prod() / std::max(samplesPerBone, 1));
    std::array<int, 3> n{};
    Vec3 cell;
    for (int a = 0; a < 3; ++a) {
      n[a] = std::max(1, static_cast<int>(std::ceil(extent[a] / h)));
      cell[a] = extent[a] / n[a];
    }
    const double s = bone.scale;
    const double cellVolume = cell.prod() * s * s * s;
    std::vector<Box3> local(pieces.size());
    std::vector<double> volume(pieces.size(), 0.0);
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const Vec3 q = box.min() + cell.cwiseProduct(Vec3(i, j, k) + jitter(i, j, k));
          const double d = s * bone.shape->distance(q);
          if (d > 0.0) continue;
          for (std::size_t p = 0; p < pieces.size(); ++p) {
            if (fragmentDistance(scene, *pieces[p], s * q, d) > 0.0) continue;
            volume[p] += cellVolume;
            local[p].extend(q);
            break;  // pieces of one bone are disjoint
          }
        }
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      SceneFragment& f = *pieces[p];
      f.volumeMm3 = volume[p];
      f.worldBounds.setEmpty();
      if (local[p].isEmpty()) continue;
      // A sample marks its whole cell; a thin feature between samples is within 1.5 cells.
      const Vec3 grow = 1.5 * cell;
      const Box3 grown(local[p].min() - grow, local[p].max() + grow);
      for (int c = 0; c < 8; ++c)
        f.worldBounds.extend(f.toWorld * (s * grown.corner(static_cast<Box3::CornerType>(c))));
    }
  }
}

SceneSampler::SceneSampler(const Scene& scene, const TissueHu& hu, std::uint64_t seed)
    : scene_(scene),
      hu_(hu),
      pores_(seed ^ 0x706F726573ull, kPoreCellMm, 2),
      density_(seed ^ 0x64656E73ull, kDensityCellMm, 2) {
  for (const SceneFragment& f : scene.fragments) fromWorld_.push_back(f.toWorld.inverse());
}

double SceneSampler::bodyDistance(const Vec3& p) const {
  const double a = scene_.bodySemiAxesMm.x(), b = scene_.bodySemiAxesMm.y();
  // sqrt rather than std::hypot: this runs for every voxel, and overflow cannot happen in mm.
  const double ux = p.x() / a, uy = p.y() / b;
  const double k0 = std::sqrt(ux * ux + uy * uy);
  const double k1 = std::sqrt(ux * ux / (a * a) + uy * uy / (b * b));
  if (k1 == 0.0) return -std::min(a, b);
  return k0 * (k0 - 1.0) / k1;
}

SceneSampler::BoneHit SceneSampler::nearestFragment(const Vec3& p,
                                                    const std::vector<int>& candidates) const {
  const double inf = std::numeric_limits<double>::infinity();
  BoneHit best{inf, 0.0, Vec3::Zero(), -1, inf};
  double nearest = inf;
  for (int index : candidates) {
    const SceneFragment& f = scene_.fragments[index];
    const SceneBone& bone = scene_.bones[f.bone];
    const Vec3 local = fromWorld_[index] * p;
    const double d = bone.scale * bone.shape->distance(local / bone.scale);
    const double df = fragmentDistance(scene_, f, local, d);
    nearest = std::min(nearest, std::abs(df));
    if (df < best.fragment) best = BoneHit{df, d, local, index, inf};
  }
  best.nearest = nearest;
  return best;
}

void SceneSampler::boneTissue(const BoneHit& hit, SceneSample& out) const {
  const SceneBone& bone = scene_.bones[scene_.fragments[hit.index].bone];
  const double density = density_(hit.local);
  const double marrowHu = hu_.marrowMin + (hu_.marrowMax - hu_.marrowMin) * density;
  const double cortexInner = hit.bone + scene_.cortexMm;
  out.margin = std::min(out.margin, std::abs(cortexInner));
  if (cortexInner > 0.0) {
    out.tissue = Tissue::Cortical;
    out.hu = hu_.cortexMin + (hu_.cortexMax - hu_.cortexMin) * density;
    return;
  }
  const double canal = bone.scale * bone.shape->canalDistance(hit.local / bone.scale);
  out.margin = std::min(out.margin, std::abs(canal));
  if (canal < 0.0) {
    out.tissue = Tissue::Marrow;
    out.hu = marrowHu;
    return;
  }
  const double n = pores_(hit.local);
  const double trabecularHu = hu_.trabecularMin + (hu_.trabecularMax - hu_.trabecularMin) *
                                                      smoothstep(kPoreThreshold, 0.75, n);
  const double wall = smoothstep(kPoreThreshold - kPoreBand, kPoreThreshold + kPoreBand, n);
  out.tissue = n < kPoreThreshold ? Tissue::Marrow : Tissue::Trabecular;
  out.hu = marrowHu + (trabecularHu - marrowHu) * wall;
}

SceneSample SceneSampler::sample(const Vec3& p, const std::vector<int>& candidates) const {
  SceneSample out;
  const double body = bodyDistance(p);
  out.margin = std::abs(body);
  if (!candidates.empty()) {
    const BoneHit hit = nearestFragment(p, candidates);
    out.margin = std::min(out.margin, hit.nearest);
    if (hit.fragment <= 0.0) {
      out.label = scene_.fragments[hit.index].label;
      boneTissue(hit, out);
      return out;
    }
  }
  out.tissue = body < 0.0 ? Tissue::SoftTissue : Tissue::Air;
  out.hu = body < 0.0 ? hu_.softTissue : hu_.air;
  return out;
}

}  // namespace fm
