#include "core/phantom/Phantom.h"

#include "PhantomTestSupport.h"
#include "core/geometry/Error.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <set>

namespace fm {
namespace {

using test::checkOptions;
using test::checkPhantom;
using test::hashVoxels;

PhantomOptions tiny(PhantomKind kind = PhantomKind::Patella) {
  PhantomOptions o;
  o.kind = kind;
  o.size = {40, 40, 24};
  return o;
}

std::size_t expectedFragments(PhantomKind kind) {
  switch (kind) {
    case PhantomKind::Patella:
      return 1;
    case PhantomKind::LongBone:
      return 3;
    case PhantomKind::Touching:
      return 2;
    case PhantomKind::Condyle:
      return 1;
    case PhantomKind::Mixed:
      return 4;
  }
  return 0;
}

TEST(Phantom, FrameAndSpacingAreWhatTheOptionsSay) {
  PhantomOptions o = tiny();
  o.spacingMm = {0.8, 0.6, 2.0};
  const Phantom p = makePhantom(o);
  for (const GridFrame* frame : {&p.ct.frame, &p.truth.frame, &p.tissue.frame}) {
    EXPECT_EQ(frame->spacing, o.spacingMm);
    EXPECT_TRUE(frame->direction.isIdentity());
    // Centred on the origin.
    EXPECT_NEAR(frame->toPhysical(19.5, 19.5, 11.5).norm(), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(frame->origin.z(), -11.5 * 2.0);
  }
  EXPECT_EQ(p.ct.size, o.size);
  EXPECT_EQ(p.truth.size, o.size);
  EXPECT_EQ(p.tissue.size, o.size);
  EXPECT_EQ(p.ct.voxels.size(), 40u * 40u * 24u);
  EXPECT_EQ(p.truth.voxels.size(), p.ct.voxels.size());
  EXPECT_EQ(p.tissue.voxels.size(), p.ct.voxels.size());
}

TEST(Phantom, SameOptionsGiveBitIdenticalVolumes) {
  for (PhantomKind kind : allPhantomKinds()) {
    PhantomOptions o = tiny(kind);
    o.size = {48, 44, 28};
    const Phantom a = makePhantom(o), b = makePhantom(o);
    EXPECT_EQ(hashVoxels(a.ct), hashVoxels(b.ct)) << toString(kind);
    EXPECT_EQ(hashVoxels(a.truth), hashVoxels(b.truth)) << toString(kind);
    EXPECT_EQ(hashVoxels(a.tissue), hashVoxels(b.tissue)) << toString(kind);
    o.seed = 2;
    const Phantom c = makePhantom(o);
    EXPECT_NE(hashVoxels(a.ct), hashVoxels(c.ct)) << toString(kind);
  }
}

TEST(Phantom, ThreadCountDoesNotChangeTheOutput) {
  PhantomOptions o = tiny(PhantomKind::LongBone);
  o.size = {64, 64, 40};
  const Phantom one = makePhantom(o);
  o.threads = 3;
  const Phantom three = makePhantom(o);
  EXPECT_EQ(hashVoxels(one.ct), hashVoxels(three.ct));
  EXPECT_EQ(hashVoxels(one.truth), hashVoxels(three.truth));
}

TEST(Phantom, PinnedOutputAcrossRunsAndBuilds) {
  // Golden hashes of the tiny default phantom: a change here changes every test input built on
  // the phantom. If the change is intended, update the numbers (printed on failure).
  const Phantom p = makePhantom(tiny());
  EXPECT_EQ(hashVoxels(p.truth), 15365461388663290971ull);
  EXPECT_EQ(hashVoxels(p.ct), 2394659551115970763ull);
}

TEST(Phantom, EachKindHasItsFragmentsWithPlausibleVolumes) {
  for (PhantomKind kind : allPhantomKinds()) {
    SCOPED_TRACE(std::string(toString(kind)));
    const Phantom& p = checkPhantom(kind);
    ASSERT_EQ(p.fragments.size(), expectedFragments(kind));
    const std::set<std::uint16_t> labels(p.truth.voxels.begin(), p.truth.voxels.end());
    EXPECT_EQ(labels.size(), expectedFragments(kind) + 1);  // with 0
    EXPECT_EQ(*labels.rbegin(), expectedFragments(kind));
    const double voxelMm3 = p.options.spacingMm.prod();
    for (const PhantomFragment& f : p.fragments) {
      SCOPED_TRACE(f.name);
      EXPECT_GT(f.expectedVolumeMm3, 500.0);
      const std::int64_t counted =
          std::count(p.truth.voxels.begin(), p.truth.voxels.end(), std::uint16_t(f.label));
      EXPECT_EQ(counted, f.voxels);
      EXPECT_NEAR(double(f.voxels) * voxelMm3 / f.expectedVolumeMm3, 1.0, 0.03);
    }
  }
}

TEST(Phantom, NaturalSizesOnAClinicalGrid) {
  // 128 x 128 x 64 (the default) leaves room for a patella at natural size: about 40 x 20 x 45 mm
  // (medio-lateral x antero-posterior x supero-inferior), a dome of about 15 cm3.
  const Phantom p = makePhantom(PhantomOptions{});
  EXPECT_DOUBLE_EQ(p.scale, 1.0);
  Eigen::AlignedBox3d box;
  for (int k = 0; k < p.truth.size[2]; ++k)
    for (int j = 0; j < p.truth.size[1]; ++j)
      for (int i = 0; i < p.truth.size[0]; ++i)
        if (p.truth.at(i, j, k) == 1) box.extend(p.truth.frame.toPhysical(i, j, k));
  const Vec3 size = box.sizes() + p.options.spacingMm;
  EXPECT_NEAR(size.x(), 40.0, 2.0);
  EXPECT_NEAR(size.y(), 20.0, 2.0);
  EXPECT_NEAR(size.z(), 45.0, 3.0);
  EXPECT_NEAR(p.fragments[0].expectedVolumeMm3, 17000.0, 3000.0);
}

TEST(Phantom, HuRangesPerTissue) {
  for (PhantomKind kind : {PhantomKind::Patella, PhantomKind::LongBone, PhantomKind::Condyle}) {
    SCOPED_TRACE(std::string(toString(kind)));
    PhantomOptions o = checkOptions(kind);
    o.noiseHu = 0.0;
    o.supersampling = 1;  // no partial volume: each voxel is its centre's tissue
    const Phantom p = makePhantom(o);
    std::map<Tissue, std::pair<float, float>> range;
    for (std::size_t v = 0; v < p.ct.voxels.size(); ++v) {
      auto [it, added] =
          range.try_emplace(Tissue(p.tissue.voxels[v]), p.ct.voxels[v], p.ct.voxels[v]);
      it->second.first = std::min(it->second.first, p.ct.voxels[v]);
      it->second.second = std::max(it->second.second, p.ct.voxels[v]);
      // Bone tissues only inside the truth, the rest only outside.
      const bool bone = p.tissue.voxels[v] >= std::uint8_t(Tissue::Cortical);
      ASSERT_EQ(bone, p.truth.voxels[v] != 0) << v;
    }
    ASSERT_EQ(range.size(), 5u);
    EXPECT_GT(range[Tissue::Cortical].first, 700.0f);
    EXPECT_LE(range[Tissue::Cortical].second, 1500.0f);
    EXPECT_GE(range[Tissue::SoftTissue].first, 0.0f);
    EXPECT_LE(range[Tissue::SoftTissue].second, 100.0f);
    EXPECT_LT(range[Tissue::Air].second, -900.0f);
    EXPECT_GE(range[Tissue::Marrow].first, -50.0f);
    EXPECT_LT(range[Tissue::Marrow].second, 200.0f);
    EXPECT_LE(range[Tissue::Trabecular].second, 400.0f);
  }
}

TEST(Phantom, NoiseHasTheRequestedSpread) {
  const Phantom& p = checkPhantom(PhantomKind::Patella);
  double sum = 0, sum2 = 0;
  std::int64_t n = 0;
  // Air voxels of the grid's corners, far from the body's partial-volume edge.
  for (int k = 0; k < p.ct.size[2]; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        const double v = p.ct.at(i, j, k);
        sum += v;
        sum2 += v * v;
        ++n;
      }
  const double mean = sum / n;
  EXPECT_NEAR(mean, -1000.0, 2.0);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), p.options.noiseHu, 0.1 * p.options.noiseHu);
}

TEST(Phantom, SupersamplingGivesPartialVolumeEdges) {
  PhantomOptions o = checkOptions(PhantomKind::Patella);
  o.noiseHu = 0.0;
  const Phantom smooth = makePhantom(o);
  o.supersampling = 1;
  const Phantom binary = makePhantom(o);
  // Between soft tissue and cortex: on the bone's edge only, and only with supersampling.
  const auto between = [](const Phantom& p) {
    return std::count_if(p.ct.voxels.begin(), p.ct.voxels.end(),
                         [](float v) { return v > 450.0f && v < 950.0f; });
  };
  EXPECT_EQ(between(binary), 0);
  EXPECT_GT(between(smooth), 500);
  // Same truth: labels come from voxel centres either way.
  EXPECT_EQ(hashVoxels(smooth.truth), hashVoxels(binary.truth));
}

TEST(Phantom, InvalidOptionsThrowInputError) {
  PhantomOptions o = tiny();
  o.size = {40, 4, 24};
  EXPECT_THROW(makePhantom(o), InputError);
  o = tiny();
  o.spacingMm.z() = 0.0;
  EXPECT_THROW(makePhantom(o), InputError);
  o = tiny();
  o.supersampling = 0;
  EXPECT_THROW(makePhantom(o), InputError);
  o = tiny();
  o.noiseHu = -1.0;
  EXPECT_THROW(makePhantom(o), InputError);
  o = tiny(PhantomKind::LongBone);
  o.longBoneFragments = 4;
  EXPECT_THROW(makePhantom(o), InputError);
}

TEST(Phantom, DescribeNamesKindGridAndFragments) {
  const Phantom& p = checkPhantom(PhantomKind::Mixed);
  const std::string text = describe(p);
  EXPECT_NE(text.find("'mixed'"), std::string::npos) << text;
  EXPECT_NE(text.find("160 x 160 x 80"), std::string::npos) << text;
  for (const PhantomFragment& f : p.fragments) EXPECT_NE(text.find(f.name), std::string::npos);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + std::ptrdiff_t(p.fragments.size()));
}

TEST(Phantom, LongBoneCanHaveTwoFragments) {
  PhantomOptions o = checkOptions(PhantomKind::LongBone);
  o.longBoneFragments = 2;
  const Phantom p = makePhantom(o);
  ASSERT_EQ(p.fragments.size(), 2u);
  EXPECT_GT(p.fragments[0].voxels, 1000);
  EXPECT_GT(p.fragments[1].voxels, 1000);
  EXPECT_EQ(test::labelContacts(p.truth, 0, 0), 0);
}

}  // namespace
}  // namespace fm
