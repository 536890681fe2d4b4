#include "core/pipeline/Parameters.h"

#include "core/geometry/Error.h"

#include <gtest/gtest.h>

#include <set>

namespace fm {
namespace {

TEST(Parameters, KeysAndFlagsAreUnique) {
  std::set<std::string_view> keys, flags;
  for (const Parameter& p : parameters()) {
    EXPECT_TRUE(keys.insert(p.key).second) << p.key;
    EXPECT_TRUE(flags.insert(p.flag).second) << p.flag;
    EXPECT_EQ(findParameter(p.key), &p);
  }
  EXPECT_EQ(findParameter("no.such_key"), nullptr);
}

TEST(Parameters, DefaultsLieInTheirRange) {
  const PipelineOptions defaults;
  for (const Parameter& p : parameters()) {
    EXPECT_GE(p.get(defaults), p.min) << p.key;
    EXPECT_LE(p.get(defaults), p.max) << p.key;
  }
}

/// The stage a parameter claims is the one the pipeline actually re-runs from when it changes:
/// the table and the cache invalidation cannot disagree.
TEST(Parameters, EachParameterInvalidatesItsOwnStage) {
  for (const Parameter& p : parameters()) {
    PipelineOptions changed;
    const double v = p.get(changed);
    const double other =
        p.kind == ParameterKind::Flag ? 1 - v : (v + p.step <= p.max ? v + p.step : v - p.step);
    setParameter(changed, p, other);
    EXPECT_EQ(p.get(changed), other) << p.key;
    EXPECT_EQ(firstChangedStage(PipelineOptions{}, changed), index(p.stage)) << p.key;
  }
}

TEST(Parameters, OutOfRangeValuesAreRefusedWithTheirName) {
  PipelineOptions o;
  const Parameter& depth = *findParameter("tree.max_depth");
  try {
    setParameter(o, depth, 2.5);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Tree depth"), std::string::npos) << e.what();
  }
  EXPECT_THROW(setParameter(o, *findParameter("sewing.max_gap_mm"), -1), InputError);
  EXPECT_THROW(setParameter(o, *findParameter("segmentation.threshold_hu"), std::nan("")),
               InputError);
}

}  // namespace
}  // namespace fm
