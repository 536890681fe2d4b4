// The properties that make each kind a test of the pipeline: gaps that separate, contacts that
// do not, holes a threshold leaves, concavities that branch the contours.
#include "PhantomTestSupport.h"

#include <gtest/gtest.h>

#include <set>

namespace fm {
namespace {

using test::checkPhantom;
using test::components;
using test::labelContacts;

TEST(PhantomTopology, EachFragmentIsOneConnectedPiece) {
  for (PhantomKind kind : allPhantomKinds()) {
    const Phantom& p = checkPhantom(kind);
    for (const PhantomFragment& f : p.fragments) {
      const auto [id, count] = components(
          p.truth.size, [&](std::size_t v) { return p.truth.voxels[v] == f.label; }, 26);
      EXPECT_EQ(count, 1) << toString(kind) << " " << f.name;
    }
  }
}

TEST(PhantomTopology, LongBoneGapsSeparateTheFragments) {
  for (PhantomKind kind : {PhantomKind::LongBone, PhantomKind::Mixed}) {
    const Phantom& p = checkPhantom(kind);
    EXPECT_EQ(labelContacts(p.truth, 0, 0), 0) << toString(kind);
  }
}

TEST(PhantomTopology, TouchingFragmentsTouch) {
  const Phantom& p = checkPhantom(PhantomKind::Touching);
  ASSERT_EQ(p.fragments.size(), 2u);
  EXPECT_GT(labelContacts(p.truth, 1, 2), 50);
  // A bone threshold cannot tell them apart: one 26-connected component holds both labels.
  const auto [id, count] = components(
      p.ct.size, [&](std::size_t v) { return p.ct.voxels[v] >= 250.0f; }, 26);
  std::map<int, std::set<int>> labelsOf;
  for (std::size_t v = 0; v < id.size(); ++v)
    if (id[v] >= 0 && p.truth.voxels[v] != 0) labelsOf[id[v]].insert(p.truth.voxels[v]);
  bool joined = false;
  for (const auto& [component, labels] : labelsOf) joined |= labels.size() == 2;
  EXPECT_TRUE(joined);
  // ... and yet they are not simply glued everywhere: the hinge opens a gap on one side.
  std::int64_t voxels = 0;
  for (const PhantomFragment& f : p.fragments) voxels += f.voxels;
  EXPECT_LT(labelContacts(p.truth, 1, 2), voxels / 20);
}

TEST(PhantomTopology, ThresholdLeavesHolesInsideTheBone) {
  for (PhantomKind kind : {PhantomKind::Patella, PhantomKind::Condyle, PhantomKind::LongBone}) {
    SCOPED_TRACE(std::string(toString(kind)));
    const Phantom& p = checkPhantom(kind);
    // Below-threshold voxels that cannot reach the grid's border through below-threshold voxels
    // are holes a plain threshold leaves; hole filling must close them.
    const auto [id, count] = components(
        p.ct.size, [&](std::size_t v) { return p.ct.voxels[v] < 200.0f; }, 6);
    std::set<int> outside;
    const auto& s = p.ct.size;
    for (int k = 0; k < s[2]; ++k)
      for (int j = 0; j < s[1]; ++j)
        for (int i = 0; i < s[0]; ++i)
          if (i == 0 || j == 0 || k == 0 || i == s[0] - 1 || j == s[1] - 1 || k == s[2] - 1)
            if (id[p.ct.index(i, j, k)] >= 0) outside.insert(id[p.ct.index(i, j, k)]);
    std::int64_t holeVoxels = 0, holesInsideTruth = 0;
    std::set<int> holes;
    for (std::size_t v = 0; v < id.size(); ++v) {
      if (id[v] < 0 || outside.count(id[v])) continue;
      ++holeVoxels;
      holes.insert(id[v]);
      holesInsideTruth += p.truth.voxels[v] != 0;
    }
    EXPECT_GT(holes.size(), 10u);
    EXPECT_GT(holeVoxels, 100);
    EXPECT_EQ(holesInsideTruth, holeVoxels);  // every hole lies inside a fragment's outline
  }
}

TEST(PhantomTopology, CondyleSlicesBranchIntoTwoContours) {
  // The lowest slices cut the two condyles apart: one fragment, two 2D regions per slice.
  const Phantom& p = checkPhantom(PhantomKind::Condyle);
  const auto& s = p.truth.size;
  int branchingSlices = 0, slicesWithBone = 0;
  for (int k = 0; k < s[2]; ++k) {
    const std::array<int, 3> slice{s[0], s[1], 1};
    const std::size_t first = p.truth.index(0, 0, k);
    const auto [id, count] = components(
        slice, [&](std::size_t v) { return p.truth.voxels[first + v] == 1; }, 26);
    slicesWithBone += count > 0;
    branchingSlices += count >= 2;
  }
  EXPECT_GE(branchingSlices, 3);
  EXPECT_GT(slicesWithBone, branchingSlices + 10);
}

TEST(PhantomTopology, MixedBonesAreApart) {
  const Phantom& p = checkPhantom(PhantomKind::Mixed);
  std::set<std::string> names;
  for (const PhantomFragment& f : p.fragments) names.insert(f.name);
  EXPECT_TRUE(names.count("patella"));
  EXPECT_TRUE(names.count("femur-distal"));
  EXPECT_EQ(labelContacts(p.truth, 0, 0), 0);
  // Thresholding the bone gives at least one component per bone.
  const auto [id, count] = components(
      p.ct.size, [&](std::size_t v) { return p.ct.voxels[v] >= 250.0f; }, 26);
  std::map<int, std::set<int>> labelsOf;
  for (std::size_t v = 0; v < id.size(); ++v)
    if (id[v] >= 0 && p.truth.voxels[v] != 0) labelsOf[id[v]].insert(p.truth.voxels[v]);
  for (const auto& [component, labels] : labelsOf) EXPECT_EQ(labels.size(), 1u);
}

}  // namespace
}  // namespace fm
