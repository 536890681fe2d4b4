#include "core/phantom/Phantom.h"

#include "core/geometry/Contours.h"
#include "core/geometry/Error.h"
#include "core/phantom/Random.h"
#include "core/phantom/Scene.h"
#include "core/phantom/SceneLayout.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <thread>

namespace fm {
namespace {

void validate(const PhantomOptions& o) {
  for (int a = 0; a < 3; ++a) {
    if (o.size[a] < 8)
      throw InputError("phantom size must be at least 8 voxels along each axis, got " +
                       std::to_string(o.size[0]) + "x" + std::to_string(o.size[1]) + "x" +
                       std::to_string(o.size[2]));
    if (!(o.spacingMm[a] >= kMinSpacingMm && o.spacingMm[a] <= kMaxSpacingMm))
      throw InputError("phantom voxel spacing must be between " + std::to_string(kMinSpacingMm) +
                       " and " + std::to_string(kMaxSpacingMm) + " mm, got " +
                       std::to_string(o.spacingMm[a]));
  }
  if (!(o.noiseHu >= 0.0)) throw InputError("phantom noise must be >= 0 HU");
  if (o.supersampling < 1 || o.supersampling > 8)
    throw InputError("phantom supersampling must be 1..8 samples per axis, got " +
                     std::to_string(o.supersampling));
}

/// Fills one slice. Everything a slice needs is read-only and shared, and its noise comes from
/// its own stream: slices can be made in any order, by any thread, with the same result.
class SliceRasterizer {
 public:
  SliceRasterizer(const Scene& scene, const PhantomOptions& options, const GridFrame& frame)
      : scene_(scene), sampler_(scene, options.hu, options.seed), options_(options), frame_(frame) {
    const Vec3 h = 0.5 * frame.spacing;
    // Samples spread over the whole voxel, so candidate boxes grow by half its diagonal.
    const double reach = h.norm() + 0.5;
    for (const SceneFragment& f : scene.fragments) {
      Box3 b = f.worldBounds;
      if (!b.isEmpty()) b = Box3(b.min().array() - reach, b.max().array() + reach);
      boxes_.push_back(b);
    }
    // The distance estimates are not exact: supersample a little beyond the voxel's reach.
    threshold_ = 1.5 * h.norm();
    const int n = options.supersampling;
    for (int c = 0; c < n; ++c)
      for (int b = 0; b < n; ++b)
        for (int a = 0; a < n; ++a)
          offsets_.push_back(Vec3((a + 0.5) / n - 0.5, (b + 0.5) / n - 0.5, (c + 0.5) / n - 0.5)
                                 .cwiseProduct(frame.spacing));
  }

  void run(int k, Phantom& out) const {
    const int nx = out.ct.size[0], ny = out.ct.size[1];
    // The phantom's grid has identity direction, so a voxel's position is separable in i, j, k.
    const Vec3& o = frame_.origin;
    const Vec3& h = frame_.spacing;
    const double z = o.z() + h.z() * k;
    std::vector<int> inSlice, inRow, candidates;
    for (int f = 0; f < static_cast<int>(boxes_.size()); ++f)
      if (!boxes_[f].isEmpty() && z >= boxes_[f].min().z() && z <= boxes_[f].max().z())
        inSlice.push_back(f);
    for (int j = 0; j < ny; ++j) {
      const double y = o.y() + h.y() * j;
      inRow.clear();
      for (int f : inSlice)
        if (y >= boxes_[f].min().y() && y <= boxes_[f].max().y()) inRow.push_back(f);
      for (int i = 0; i < nx; ++i) {
        const Vec3 p(o.x() + h.x() * i, y, z);
        candidates.clear();
        for (int f : inRow)
          if (p.x() >= boxes_[f].min().x() && p.x() <= boxes_[f].max().x()) candidates.push_back(f);
        const SceneSample centre = sampler_.sample(p, candidates);
        const std::size_t v = out.ct.index(i, j, k);
        out.truth.voxels[v] = static_cast<std::uint16_t>(centre.label);
        out.tissue.voxels[v] = static_cast<std::uint8_t>(centre.tissue);
        double hu = centre.hu;
        if (offsets_.size() > 1 && centre.margin < threshold_) {
          hu = 0.0;
          for (const Vec3& offset : offsets_) hu += sampler_.sample(p + offset, candidates).hu;
          hu /= static_cast<double>(offsets_.size());
        }
        out.ct.voxels[v] = static_cast<float>(hu);
      }
    }
    if (options_.noiseHu > 0.0) {
      GaussianSource gauss(mixSeed(options_.seed, static_cast<std::uint64_t>(k)));
      const std::size_t first = out.ct.index(0, 0, k), last = first + std::size_t(nx) * ny;
      for (std::size_t v = first; v < last; ++v)
        out.ct.voxels[v] += static_cast<float>(options_.noiseHu * gauss.next());
    }
  }

 private:
  const Scene& scene_;
  SceneSampler sampler_;
  const PhantomOptions& options_;
  GridFrame frame_;
  std::vector<Box3> boxes_;
  std::vector<Vec3> offsets_;
  double threshold_ = 0.0;
};

template <typename T>
void allocate(VoxelGrid<T>& grid, const std::array<int, 3>& size, const GridFrame& frame) {
  grid.size = size;
  grid.frame = frame;
  grid.voxels.assign(grid.count(), T{});
}

}  // namespace

Phantom makePhantom(const PhantomOptions& options) {
  validate(options);
  const Scene scene = buildScene(options);

  GridFrame frame;
  frame.spacing = options.spacingMm;
  for (int a = 0; a < 3; ++a) frame.origin[a] = -0.5 * (options.size[a] - 1) * frame.spacing[a];

  Phantom out;
  out.options = options;
  out.scale = scene.bones.empty() ? 1.0 : scene.bones.front().scale;
  allocate(out.ct, options.size, frame);
  allocate(out.truth, options.size, frame);
  allocate(out.tissue, options.size, frame);

  const SliceRasterizer rasterizer(scene, options, frame);
  const int slices = options.size[2];
  const int threads = std::clamp(
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency()),
      1, slices);
  if (threads == 1) {
    for (int k = 0; k < slices; ++k) rasterizer.run(k, out);
  } else {
    std::atomic<int> next{0};
    std::vector<std::jthread> workers;
    for (int t = 0; t < threads; ++t)
      workers.emplace_back([&] {
        for (int k = next++; k < slices; k = next++) rasterizer.run(k, out);
      });
  }

  for (const SceneFragment& f : scene.fragments)
    out.fragments.push_back({f.label, f.name, f.volumeMm3, 0});
  for (std::uint16_t label : out.truth.voxels)
    if (label > 0 && label <= out.fragments.size()) ++out.fragments[label - 1].voxels;
  return out;
}

std::string describe(const Phantom& phantom) {
  const PhantomOptions& o = phantom.options;
  const Vec3& s = o.spacingMm;
  const double voxelMm3 = s.prod();
  std::string text;
  char line[256];
  std::snprintf(line, sizeof line,
                "phantom '%s': %d x %d x %d voxels of %.3g x %.3g x %.3g mm, seed %llu, noise %.3g "
                "HU, bones at %.0f%% of natural size\n",
                std::string(toString(o.kind)).c_str(), o.size[0], o.size[1], o.size[2], s.x(),
                s.y(), s.z(), static_cast<unsigned long long>(o.seed), o.noiseHu,
                100.0 * phantom.scale);
  text += line;
  for (const PhantomFragment& f : phantom.fragments) {
    std::snprintf(line, sizeof line,
                  "  label %d  %-16s expected %9.0f mm3, voxels %9lld (%9.0f mm3)\n", f.label,
                  f.name.c_str(), f.expectedVolumeMm3, static_cast<long long>(f.voxels),
                  static_cast<double>(f.voxels) * voxelMm3);
    text += line;
  }
  return text;
}

}  // namespace fm
