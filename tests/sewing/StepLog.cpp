#include "tests/sewing/StepLog.h"

#include <gtest/gtest.h>

namespace fm::test {

void expectStepLogReplays(const SewingResult& result) {
  const TriangleSoup& soup = result.soup;
  ASSERT_EQ(soup.size(), soup.step.size());
  ASSERT_EQ(soup.size(), soup.cone.size());
  TriangleSoup replay;
  for (std::size_t s = 0; s < result.steps.size(); ++s) {
    const SewStep& step = result.steps[s];
    ASSERT_EQ(replay.size(), step.begin) << "step " << s << " does not start where the last ended";
    for (std::size_t t = step.begin; t < step.end; ++t) {
      EXPECT_EQ(static_cast<int>(s), soup.step[t]);
      EXPECT_EQ(static_cast<int>(step.node), soup.cone[t]);
      replay.add(soup.triangles[t], soup.cone[t], soup.step[t]);
    }
  }
  EXPECT_EQ(soup.triangles, replay.triangles);
  for (auto it = result.steps.rbegin(); it != result.steps.rend(); ++it) {
    ASSERT_EQ(it->end, replay.size());
    replay.triangles.resize(it->begin);
  }
  EXPECT_TRUE(replay.triangles.empty());
}

}  // namespace fm::test
