#include "core/imaging/ContourExtraction.h"

#include "core/geometry/InclusionTest.h"
#include "core/geometry/Simplify.h"
#include "core/imaging/Segmentation.h"

#include <itkContourExtractor2DImageFilter.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <climits>
#include <cmath>
#include <iterator>
#include <map>
#include <thread>

namespace fm {
namespace {

using Slice = itk::Image<std::uint8_t, 2>;

struct Box {
  std::array<long, 3> lo{LONG_MAX, LONG_MAX, LONG_MAX}, hi{-1, -1, -1};
  std::int64_t voxels = 0;
  void add(long i, long j, long k) {
    const long idx[3] = {i, j, k};
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], idx[d]), hi[d] = std::max(hi[d], idx[d]);
    ++voxels;
  }
};

/// The voxels of an image equal to one value inside their bounding box, as a 0/1 mask padded by
/// one empty voxel in i and j so every marching-squares contour closes.
struct LabelCrop {
  MaskImage::Pointer mask;
  std::array<long, 3> offset;  ///< index, in the source image, of the crop's voxel (0, 0, 0)
};

template <class Image>
LabelCrop cropValue(const Image& source, typename Image::PixelType value, const Box& box) {
  const auto full = source.GetLargestPossibleRegion().GetSize();
  LabelCrop crop;
  crop.offset = {box.lo[0] - 1, box.lo[1] - 1, box.lo[2]};
  MaskImage::SizeType size;
  size[0] = box.hi[0] - box.lo[0] + 3;
  size[1] = box.hi[1] - box.lo[1] + 3;
  size[2] = box.hi[2] - box.lo[2] + 1;
  crop.mask = MaskImage::New();
  crop.mask->SetRegions(size);
  crop.mask->Allocate(true);
  const typename Image::PixelType* src = source.GetBufferPointer();
  std::uint8_t* dst = crop.mask->GetBufferPointer();
  for (long k = box.lo[2]; k <= box.hi[2]; ++k)
    for (long j = box.lo[1]; j <= box.hi[1]; ++j)
      for (long i = box.lo[0]; i <= box.hi[0]; ++i)
        if (src[(k * full[1] + j) * full[0] + i] == value)
          dst[((k - crop.offset[2]) * size[1] + (j - crop.offset[1])) * size[0] +
              (i - crop.offset[0])] = 1;
  return crop;
}

/// The contours of one slice of a 0/1 image, in the slice's own continuous index.
std::vector<std::vector<Vec2>> marchingSquares(const Slice& slice) {
  auto extractor = itk::ContourExtractor2DImageFilter<Slice>::New();
  extractor->SetInput(&slice);
  extractor->SetContourValue(0.5);
  // Diagonal neighbours are one region, as in the pieces (sliceStackComponents).
  extractor->VertexConnectHighPixelsOn();
  extractor->Update();
  std::vector<std::vector<Vec2>> out;
  for (unsigned o = 0; o < extractor->GetNumberOfIndexedOutputs(); ++o) {
    const auto* path = extractor->GetOutput(o);
    const auto* vertices = path->GetVertexList();
    std::vector<Vec2> loop;
    loop.reserve(vertices->Size());
    for (unsigned v = 0; v < vertices->Size(); ++v) {
      const auto& c = vertices->ElementAt(v);
      loop.emplace_back(c[0], c[1]);
    }
    if (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();  // closed: first repeated
    if (loop.size() >= 3) out.push_back(std::move(loop));
  }
  return out;
}

}  // namespace

std::vector<Contour> keepOuterContours(std::vector<Contour> slice, std::vector<Contour>* inner) {
  // Larger loops first: a loop can only lie inside a larger one.
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t c = 0; c < slice.size(); ++c)
    order.emplace_back(-std::abs(signedArea(slice[c].grid)), c);
  std::sort(order.begin(), order.end());
  std::vector<Contour> kept;
  for (const auto& [negArea, c] : order) {
    bool nested = false;
    for (const Contour& outer : kept) {
      if (polygonInside(slice[c].grid, outer.grid)) {
        nested = true;
        break;
      }
    }
    if (nested) {
      if (inner) inner->push_back(std::move(slice[c]));
    } else {
      kept.push_back(std::move(slice[c]));
    }
  }
  return kept;
}

namespace {

using ComponentImage = itk::Image<std::uint32_t, 3>;

/// Connected components of a 0/1 mask as the meshing engine connects voxels: 8-connected within a
/// slice (marching squares joins diagonal pixels, VertexConnectHighPixels) and, between slices,
/// through faces only. Voxels touching across slices by an edge or a corner have contours whose
/// regions do not overlap in projection, so nothing is sewn between them: as one piece they
/// would give a mesh of several components. ITK's connected-component filters know only face
/// or full connectivity, hence this union-find (path halving) in one raster pass. The components
/// are numbered 1..n in the raster order of their first voxel; @p count receives n.
ComponentImage::Pointer sliceStackComponents(const MaskImage& mask, std::uint32_t& count) {
  const auto size = mask.GetLargestPossibleRegion().GetSize();
  const long nx = long(size[0]), ny = long(size[1]), nz = long(size[2]);
  const std::uint8_t* in = mask.GetBufferPointer();
  auto out = ComponentImage::New();
  out->SetRegions(mask.GetLargestPossibleRegion());
  out->Allocate(true);
  std::uint32_t* label = out->GetBufferPointer();
  std::vector<std::uint32_t> parent{0};  // node 0: background
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto join = [&](std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  };
  for (long k = 0; k < nz; ++k)
    for (long j = 0; j < ny; ++j)
      for (long i = 0; i < nx; ++i) {
        const long at = (k * ny + j) * nx + i;
        if (!in[at]) continue;
        std::uint32_t own = 0;
        auto link = [&](long n) {
          if (!label[n]) return;
          if (own)
            join(own, label[n]);
          else
            own = label[n];
        };
        if (i > 0) link(at - 1);
        if (j > 0) {
          link(at - nx);
          if (i > 0) link(at - nx - 1);
          if (i + 1 < nx) link(at - nx + 1);
        }
        if (k > 0) link(at - nx * ny);
        if (!own) {
          own = static_cast<std::uint32_t>(parent.size());
          parent.push_back(own);
        }
        label[at] = own;
      }
  // Every id points to a smaller one or to itself (a root: the smallest id of its set). So in id
  // order each entry's target is already renumbered when it is reached, and the roots are
  // numbered in the raster order of their component's first voxel.
  count = 0;
  for (std::uint32_t x = 1; x < parent.size(); ++x)
    parent[x] = parent[x] == x ? ++count : parent[parent[x]];
  const std::size_t n = std::size_t(nx) * std::size_t(ny) * std::size_t(nz);
  for (std::size_t v = 0; v < n; ++v)
    if (label[v]) label[v] = parent[label[v]];
  return out;
}

}  // namespace

std::vector<PieceMask> labelPieces(const LabelImage& labels, const ContourOptions& options) {
  const auto full = labels.GetLargestPossibleRegion().GetSize();
  std::map<int, Box> boxes;
  const std::uint16_t* l = labels.GetBufferPointer();
  for (long k = 0; k < long(full[2]); ++k)
    for (long j = 0; j < long(full[1]); ++j)
      for (long i = 0; i < long(full[0]); ++i, ++l)
        if (*l) boxes[*l].add(i, j, k);

  std::vector<PieceMask> result;
  for (const auto& [label, box] : boxes) {
    if (!options.labels.empty() &&
        std::find(options.labels.begin(), options.labels.end(), label) == options.labels.end())
      continue;
    LabelCrop crop = cropValue(labels, static_cast<std::uint16_t>(label), box);
    std::uint32_t count = 0;
    const ComponentImage::Pointer components = sliceStackComponents(*crop.mask, count);
    crop.mask = nullptr;  // only its offset is used from here: the label's box is held once
    const auto size = components->GetLargestPossibleRegion().GetSize();
    // Each piece gets its own tight crop: a label with many small pieces must not copy its whole
    // bounding box once per piece.
    std::vector<Box> boxOf(std::size_t(count) + 1);
    const std::uint32_t* src = components->GetBufferPointer();
    for (long k = 0; k < long(size[2]); ++k)
      for (long j = 0; j < long(size[1]); ++j)
        for (long i = 0; i < long(size[0]); ++i, ++src)
          if (*src) boxOf[*src].add(i, j, k);
    // The pieces as ITK's RelabelComponentImageFilter numbers them: the largest first, equal
    // sizes in their first voxel's order, those under minPieceVoxels dropped. (The filter
    // would hold a second image of the label's box.)
    std::vector<std::uint32_t> order;
    for (std::uint32_t c = 1; c <= count; ++c)
      if (boxOf[c].voxels >= std::max<std::int64_t>(1, options.minPieceVoxels)) order.push_back(c);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      return boxOf[a].voxels > boxOf[b].voxels;
    });
    for (std::size_t p = 0; p < order.size(); ++p) {
      const Box& b = boxOf[order[p]];
      PieceMask piece;
      piece.label = label;
      piece.piece = static_cast<int>(p);
      piece.voxels = b.voxels;
      LabelCrop own = cropValue(*components, order[p], b);
      piece.mask = own.mask;
      for (int d = 0; d < 3; ++d) piece.offset[d] = crop.offset[d] + own.offset[d];
      result.push_back(std::move(piece));
    }
  }
  return result;
}

namespace {

/// @p mask with the one-slice slots (ContourOptions::slotFillDepth) that hold one of @p seeds
/// filled, or null when none does; @p filledVoxels counts the voxels filled. A slot is an
/// 8-connected set of slot voxels of one slice; a seed holds it when the seed's 3 x 3
/// neighbourhood on its slice meets it.
MaskImage::Pointer fillSlots(const MaskImage& mask, int depth, std::span<const VoxelIndex> seeds,
                             std::int64_t& filledVoxels) {
  filledVoxels = 0;
  const auto size = mask.GetLargestPossibleRegion().GetSize();
  const long nx = long(size[0]), ny = long(size[1]), nz = long(size[2]), plane = nx * ny;
  if (depth <= 0 || nz < 3 || seeds.empty()) return nullptr;
  // Holes do not count as empty: only outer contours are meshed.
  const MaskImage::Pointer holesFilled = fillHolesPerSlice(mask);
  const std::uint8_t* f = holesFilled->GetBufferPointer();
  const long r = depth - 1;
  auto isSlot = [&](long i, long j, long k) {
    if (k < 1 || k + 1 >= nz || i < r || j < r || i + r >= nx || j + r >= ny) return false;
    const long at = k * plane + j * nx + i;
    if (f[at]) return false;
    for (long dj = -r; dj <= r; ++dj)
      for (long di = -r; di <= r; ++di)
        if (!f[at - plane + dj * nx + di] || !f[at + plane + dj * nx + di]) return false;
    return true;
  };
  std::vector<char> taken(std::size_t(plane * nz), 0);
  std::vector<VoxelIndex> stack;
  for (const VoxelIndex& seed : seeds)
    for (long dj = -1; dj <= 1; ++dj)
      for (long di = -1; di <= 1; ++di) stack.push_back({seed[0] + di, seed[1] + dj, seed[2]});
  std::vector<long> slots;
  while (!stack.empty()) {
    const auto [i, j, k] = stack.back();
    stack.pop_back();
    if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz) continue;
    const long at = k * plane + j * nx + i;
    if (taken[std::size_t(at)] || !isSlot(i, j, k)) continue;
    taken[std::size_t(at)] = 1;
    slots.push_back(at);
    for (long dj = -1; dj <= 1; ++dj)
      for (long di = -1; di <= 1; ++di)
        if (di || dj) stack.push_back({i + di, j + dj, k});
  }
  if (slots.empty()) return nullptr;
  auto out = MaskImage::New();
  out->CopyInformation(&mask);
  out->SetRegions(mask.GetLargestPossibleRegion());
  out->Allocate();
  std::copy_n(mask.GetBufferPointer(), plane * nz, out->GetBufferPointer());
  for (long at : slots) out->GetBufferPointer()[at] = 1;
  filledVoxels = std::int64_t(slots.size());
  return out;
}

/// The outer and inner contours of one slice of a piece.
struct SliceContours {
  std::vector<Contour> outer, inner;
};

SliceContours contoursOfSlice(const PieceMask& piece, std::size_t k, Slice& slice,
                              const GridFrame& frame, const ContourOptions& options) {
  const auto size = piece.mask->GetLargestPossibleRegion().GetSize();
  const std::size_t plane = size[0] * size[1];
  const std::uint8_t* src = piece.mask->GetBufferPointer() + k * plane;
  std::copy(src, src + plane, slice.GetBufferPointer());
  slice.Modified();
  const int sliceIndex = static_cast<int>(k + piece.offset[2]);
  std::vector<Contour> contours;
  for (std::vector<Vec2>& loop : marchingSquares(slice)) {
    Contour c;
    c.slice = sliceIndex;
    if (signedArea(loop) < 0) std::reverse(loop.begin(), loop.end());
    for (const Vec2& v : loop) {
      const Vec2 g(v.x() + double(piece.offset[0]), v.y() + double(piece.offset[1]));
      c.grid.push_back(g);
      c.points.push_back(frame.toPhysical(g.x(), g.y(), sliceIndex));
    }
    contours.push_back(std::move(c));
  }
  SliceContours out;
  for (Contour& c : keepOuterContours(std::move(contours), &out.inner))
    out.outer.push_back(options.simplifyToleranceMm > 0
                            ? simplifyContour(c, options.simplifyToleranceMm)
                            : std::move(c));
  return out;
}

}  // namespace

FragmentContours contoursOfPiece(const PieceMask& given, const GridFrame& frame,
                                 const ContourOptions& options, int threads,
                                 std::span<const VoxelIndex> slotSeeds) {
  FragmentContours fragment;
  fragment.label = given.label;
  fragment.piece = given.piece;
  fragment.voxels = given.voxels;
  fragment.frame = frame;
  PieceMask slotted = given;
  if (auto mask =
          fillSlots(*given.mask, options.slotFillDepth, slotSeeds, fragment.slotVoxelsFilled))
    slotted.mask = mask;
  const PieceMask& piece = slotted;
  const auto size = piece.mask->GetLargestPossibleRegion().GetSize();
  const std::size_t plane = size[0] * size[1];
  std::vector<std::size_t> slices;
  for (std::size_t k = 0; k < size[2]; ++k) {
    const std::uint8_t* src = piece.mask->GetBufferPointer() + k * plane;
    if (std::find(src, src + plane, 1) != src + plane) slices.push_back(k);
  }
  // Slices are independent: each worker takes the next one and writes its own result, and the
  // results are joined in slice order, so the output is the serial one whatever the schedule.
  std::vector<SliceContours> results(slices.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    auto slice = Slice::New();
    slice->SetRegions(Slice::SizeType{{size[0], size[1]}});
    slice->Allocate();
    for (std::size_t s = next++; s < slices.size(); s = next++)
      results[s] = contoursOfSlice(piece, slices[s], *slice, frame, options);
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers =
      std::min<std::size_t>(threads > 0 ? std::size_t(threads) : cores, slices.size());
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (SliceContours& r : results) {
    std::move(r.outer.begin(), r.outer.end(), std::back_inserter(fragment.contours));
    std::move(r.inner.begin(), r.inner.end(), std::back_inserter(fragment.inner));
  }
  return fragment;
}

std::vector<FragmentContours> extractContours(const LabelImage& labels,
                                              const ContourOptions& options, int threads) {
  const GridFrame frame = gridFrameOf(labels);
  std::vector<FragmentContours> result;
  for (const PieceMask& piece : labelPieces(labels, options))
    result.push_back(contoursOfPiece(piece, frame, options, threads));
  return result;
}

}  // namespace fm
