#include "core/imaging/Segmentation.h"

#include "core/geometry/Error.h"
#include "core/imaging/FragmentSeparation.h"

#include <itkBinaryFillholeImageFilter.h>
#include <itkBinaryThresholdImageFilter.h>
#include <itkConnectedComponentImageFilter.h>
#include <itkRegionOfInterestImageFilter.h>
#include <itkSliceBySliceImageFilter.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

namespace fm {
namespace {

double voxelVolume(const itk::ImageBase<3>& image) {
  const auto s = image.GetSpacing();
  return s[0] * s[1] * s[2];
}

/// The bounding region of the voxels >= threshold, grown by one voxel (clipped to the image).
bool boneRegion(const HuImage& ct, float threshold, HuImage::RegionType& region) {
  const auto size = ct.GetLargestPossibleRegion().GetSize();
  long lo[3] = {long(size[0]), long(size[1]), long(size[2])}, hi[3] = {-1, -1, -1};
  const float* v = ct.GetBufferPointer();
  for (long k = 0; k < long(size[2]); ++k)
    for (long j = 0; j < long(size[1]); ++j)
      for (long i = 0; i < long(size[0]); ++i, ++v) {
        if (!(*v >= threshold)) continue;
        const long idx[3] = {i, j, k};
        for (int d = 0; d < 3; ++d)
          lo[d] = std::min(lo[d], idx[d]), hi[d] = std::max(hi[d], idx[d]);
      }
  if (hi[0] < 0) return false;
  HuImage::IndexType start;
  HuImage::SizeType extent;
  for (int d = 0; d < 3; ++d) {
    start[d] = std::max(0L, lo[d] - 1);
    extent[d] =
        static_cast<itk::SizeValueType>(std::min(long(size[d]) - 1, hi[d] + 1) - start[d] + 1);
  }
  region = HuImage::RegionType(start, extent);
  return true;
}

MaskImage::Pointer boneMask(const HuImage& ct, const SegmentationOptions& options) {
  auto threshold = itk::BinaryThresholdImageFilter<HuImage, MaskImage>::New();
  threshold->SetInput(&ct);
  threshold->SetLowerThreshold(static_cast<float>(options.thresholdHu));
  threshold->SetInsideValue(1);
  threshold->SetOutsideValue(0);
  threshold->Update();
  if (!options.fillHolesPerSlice) return threshold->GetOutput();
  return fillHolesPerSlice(*threshold->GetOutput());
}

}  // namespace

MaskImage::Pointer fillHolesPerSlice(const MaskImage& mask) {
  using Slice = itk::Image<std::uint8_t, 2>;
  auto fill = itk::BinaryFillholeImageFilter<Slice>::New();
  fill->SetForegroundValue(1);
  fill->SetFullyConnected(false);
  auto bySlice = itk::SliceBySliceImageFilter<MaskImage, MaskImage>::New();
  bySlice->SetInput(&mask);
  bySlice->SetFilter(fill);
  bySlice->SetDimension(2);
  bySlice->Update();
  return bySlice->GetOutput();
}

namespace {

/// Merges fragments below the minimum size into the neighbour they share most faces with, then
/// renumbers 1..n by size. Works in place on @p labels.
std::vector<FragmentInfo> mergeSmallAndRelabel(LabelImage& labels, std::int64_t minVoxels) {
  std::vector<FragmentInfo> sizes = labelSizes(labels);
  std::map<int, std::int64_t> count;
  for (const auto& f : sizes) count[f.label] = f.voxels;
  const auto size = labels.GetLargestPossibleRegion().GetSize();
  const std::size_t sx = size[0], sxy = size[0] * size[1], n = sxy * size[2];
  std::uint16_t* l = labels.GetBufferPointer();
  std::map<int, std::map<int, std::int64_t>> contact;  // small label -> neighbour -> faces
  for (std::size_t idx = 0; idx < n; ++idx) {
    const int a = l[idx];
    if (!a || count[a] >= minVoxels) continue;
    const std::size_t i = idx % sx, j = (idx / sx) % size[1], k = idx / sxy;
    const std::pair<bool, std::size_t> nb[6] = {{i > 0, idx - 1},   {i + 1 < size[0], idx + 1},
                                                {j > 0, idx - sx},  {j + 1 < size[1], idx + sx},
                                                {k > 0, idx - sxy}, {k + 1 < size[2], idx + sxy}};
    for (const auto& [ok, m] : nb)
      if (ok && l[m] && l[m] != a) ++contact[a][l[m]];
  }
  std::map<int, int> target;  // final old label -> kept old label (or 0)
  for (const auto& [label, voxels] : count) {
    if (voxels >= minVoxels) continue;
    int best = 0;
    std::int64_t bestFaces = 0;
    for (const auto& [other, faces] : contact[label])
      if (count[other] >= minVoxels && faces > bestFaces) best = other, bestFaces = faces;
    target[label] = best;
  }
  std::map<int, std::int64_t> merged;
  for (const auto& [label, voxels] : count) {
    const int to = target.count(label) ? target[label] : label;
    if (to) merged[to] += voxels;
  }
  std::vector<std::pair<std::int64_t, int>> order;
  for (const auto& [label, voxels] : merged) order.emplace_back(-voxels, label);
  std::sort(order.begin(), order.end());
  std::map<int, std::uint16_t> renumber;
  for (std::size_t r = 0; r < order.size(); ++r)
    renumber[order[r].second] = static_cast<std::uint16_t>(r + 1);
  std::vector<std::uint16_t> lut(65536, 0);
  for (const auto& [label, voxels] : count) {
    const int to = target.count(label) ? target[label] : label;
    lut[label] = to ? renumber[to] : 0;
  }
  for (std::size_t idx = 0; idx < n; ++idx) l[idx] = lut[l[idx]];
  return labelSizes(labels);
}

}  // namespace

std::vector<FragmentInfo> labelSizes(const LabelImage& labels) {
  std::vector<std::int64_t> count(65536, 0);
  const std::size_t n = labels.GetLargestPossibleRegion().GetNumberOfPixels();
  const std::uint16_t* l = labels.GetBufferPointer();
  for (std::size_t i = 0; i < n; ++i) ++count[l[i]];
  const double vv = voxelVolume(labels);
  std::vector<FragmentInfo> out;
  for (int label = 1; label < 65536; ++label)
    if (count[label]) out.push_back({label, count[label], count[label] * vv});
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.voxels > b.voxels; });
  return out;
}

Segmentation segmentFragments(const HuImage& ct, const SegmentationOptions& options) {
  HuImage::RegionType region;
  if (!boneRegion(ct, static_cast<float>(options.thresholdHu), region)) {
    std::ostringstream msg;
    msg << "no voxel reaches the bone threshold of " << options.thresholdHu
        << " HU: the study holds no bone at this threshold (is it a CT in HU?); lower --threshold "
           "or give a label map with --labels";
    throw InputError(msg.str());
  }
  auto roi = itk::RegionOfInterestImageFilter<HuImage, HuImage>::New();
  roi->SetInput(&ct);
  roi->SetRegionOfInterest(region);
  roi->Update();
  MaskImage::Pointer mask = boneMask(*roi->GetOutput(), options);

  LabelImage::Pointer cropped;
  if (options.separationContact > 0) {
    cropped = separateFragments(*mask, options.separationContact);
  } else {
    auto components = itk::ConnectedComponentImageFilter<MaskImage, LabelImage>::New();
    components->SetInput(mask);
    components->SetFullyConnected(true);
    components->Update();
    cropped = components->GetOutput();
  }
  const auto minVoxels =
      static_cast<std::int64_t>(std::ceil(options.minFragmentMm3 / voxelVolume(ct)));
  Segmentation result;
  std::vector<FragmentInfo> sizes =
      mergeSmallAndRelabel(*cropped, std::max<std::int64_t>(1, minVoxels));
  if (sizes.empty()) {
    std::ostringstream msg;
    msg << "the bone at " << options.thresholdHu << " HU holds no fragment of at least "
        << options.minFragmentMm3 << " mm³; lower --min-fragment or --threshold";
    throw InputError(msg.str());
  }

  // Paste the cropped labels back onto the CT's full grid.
  result.labels = LabelImage::New();
  result.labels->CopyInformation(&ct);
  result.labels->SetRegions(ct.GetLargestPossibleRegion());
  result.labels->Allocate(true);
  const auto full = ct.GetLargestPossibleRegion().GetSize();
  const auto sub = region.GetSize();
  const auto start = region.GetIndex();
  const std::uint16_t* src = cropped->GetBufferPointer();
  std::uint16_t* dst = result.labels->GetBufferPointer();
  for (std::size_t k = 0; k < sub[2]; ++k)
    for (std::size_t j = 0; j < sub[1]; ++j) {
      const std::size_t from = (k * sub[1] + j) * sub[0];
      const std::size_t to = ((k + start[2]) * full[1] + (j + start[1])) * full[0] + start[0];
      std::copy(src + from, src + from + sub[0], dst + to);
    }
  result.fragments = std::move(sizes);
  return result;
}

std::vector<DiceMatch> compareWithTruth(const LabelImage& labels, const LabelImage& truth) {
  if (labels.GetLargestPossibleRegion().GetSize() != truth.GetLargestPossibleRegion().GetSize())
    throw InputError("the ground-truth label map is not on the segmentation's grid");
  std::map<std::pair<int, int>, std::int64_t> overlap;
  std::map<int, std::int64_t> autoCount, truthCount;
  const std::size_t n = labels.GetLargestPossibleRegion().GetNumberOfPixels();
  const std::uint16_t* a = labels.GetBufferPointer();
  const std::uint16_t* t = truth.GetBufferPointer();
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i]) ++autoCount[a[i]];
    if (t[i]) ++truthCount[t[i]];
    if (a[i] && t[i]) ++overlap[{t[i], a[i]}];
  }
  const double vv = voxelVolume(truth);
  // Candidate pairs by decreasing Dice (ties by label, so the matching is deterministic).
  std::vector<std::tuple<double, int, int>> pairs;
  for (const auto& [key, c] : overlap)
    pairs.emplace_back(2.0 * c / double(truthCount[key.first] + autoCount[key.second]), key.first,
                       key.second);
  std::sort(pairs.begin(), pairs.end(), [](const auto& x, const auto& y) {
    return std::get<0>(x) != std::get<0>(y) ? std::get<0>(x) > std::get<0>(y) : x < y;
  });
  std::map<int, DiceMatch> byTruth;
  for (const auto& [tl, tc] : truthCount) byTruth[tl] = DiceMatch{tl, 0, 0.0, tc * vv};
  std::set<int> taken;
  for (const auto& [dice, tl, al] : pairs) {
    DiceMatch& m = byTruth[tl];
    if (m.matchedLabel || taken.count(al)) continue;
    m.matchedLabel = al;
    m.dice = dice;
    taken.insert(al);
  }
  std::vector<DiceMatch> out;
  for (const auto& [tl, m] : byTruth) out.push_back(m);
  return out;
}

}  // namespace fm
