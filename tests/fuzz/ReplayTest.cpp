/// Replays every seed of tests/fuzz/corpus and every fixed crash of tests/fuzz/regressions
/// through the fuzz targets' own bodies (Harness.h), one CTest test per file, so the normal GCC
/// build (and the ASan build) keeps them fixed without libFuzzer. Crashes not fixed yet live in
/// tests/fuzz/regressions/known/ and replay in the disabled KnownFuzzFailures suite.
#include "tests/fuzz/ContourHarness.h"
#if FRAGMESH_FUZZ_WORKSPACE
#include "tests/fuzz/WorkspaceHarness.h"
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

namespace fm::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kFuzzDir = FRAGMESH_FUZZ_DIR;

struct Input {
  std::string target;  ///< "fuzz_contours" or "fuzz_workspace"
  fs::path file;
};

// Test names and failures show the file, not the struct's bytes.
void PrintTo(const Input& input, std::ostream* os) {
  *os << input.file;
}

std::vector<Input> inputsUnder(const fs::path& root) {
  std::vector<Input> out;
  for (const char* target : {"fuzz_contours", "fuzz_workspace"}) {
    if (!FRAGMESH_FUZZ_WORKSPACE && std::string(target) == "fuzz_workspace") continue;
    const fs::path dir = root / target;
    if (!fs::is_directory(dir)) continue;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename() != "README.md")
        out.push_back({target, e.path()});
  }
  std::sort(out.begin(), out.end(), [](const Input& a, const Input& b) { return a.file < b.file; });
  return out;
}

std::vector<std::uint8_t> readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Outcome replay(const Input& input) {
  const std::vector<std::uint8_t> bytes = readBytes(input.file);
#if FRAGMESH_FUZZ_WORKSPACE
  if (input.target == "fuzz_workspace") return loadWorkspaceBytes(bytes);
#endif
  return meshContourBytes(bytes);
}

std::string testName(const testing::TestParamInfo<Input>& info) {
  std::string name = info.param.target.substr(5) + "_" + info.param.file.stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

void expectReplays(const Input& input) {
  try {
    const Outcome outcome = replay(input);
    SUCCEED() << input.file << ": " << toString(outcome);
  } catch (const InvariantViolation& e) {
    ADD_FAILURE() << input.file << ": " << e.what();
  }
}

class CorpusReplay : public testing::TestWithParam<Input> {};
TEST_P(CorpusReplay, HoldsEveryInvariant) {
  expectReplays(GetParam());
}
INSTANTIATE_TEST_SUITE_P(Seeds, CorpusReplay, testing::ValuesIn(inputsUnder(kFuzzDir / "corpus")),
                         testName);

class RegressionReplay : public testing::TestWithParam<Input> {};
TEST_P(RegressionReplay, HoldsEveryInvariant) {
  expectReplays(GetParam());
}
INSTANTIATE_TEST_SUITE_P(Fixed, RegressionReplay,
                         testing::ValuesIn(inputsUnder(kFuzzDir / "regressions")), testName);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(RegressionReplay);

// Crashes found by fuzzing whose fix is pending: each file's README line names the bug. Enable
// with --gtest_also_run_disabled_tests; move the file to regressions/<target>/ once fixed.
class KnownFuzzFailures : public testing::TestWithParam<Input> {};
TEST_P(KnownFuzzFailures, DISABLED_HoldsEveryInvariant) {
  expectReplays(GetParam());
}
INSTANTIATE_TEST_SUITE_P(Open, KnownFuzzFailures,
                         testing::ValuesIn(inputsUnder(kFuzzDir / "regressions" / "known")),
                         testName);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(KnownFuzzFailures);

// The fixed contour crashes, by what they were: broken frames and points are refused (they
// failed asserts in the sewing or the validators' exact predicates), a mesh with no triangle
// validates (the self-intersection box tree recursed for ever on it).
TEST(FuzzRegressions, ContourCrashesAreRefusedOrMeshed) {
  const fs::path dir = kFuzzDir / "regressions" / "fuzz_contours";
  auto outcome = [&](const char* name) { return meshContourBytes(readBytes(dir / name)); };
  EXPECT_EQ(Outcome::Rejected, outcome("nan_point"));
  EXPECT_EQ(Outcome::Rejected, outcome("zero_slice_spacing"));
  EXPECT_EQ(Outcome::Rejected, outcome("singular_direction"));
  EXPECT_EQ(Outcome::Rejected, outcome("coincident_points_degenerate_crossing"));
  EXPECT_EQ(Outcome::Accepted, outcome("empty_soup_self_intersection"));
}

TEST(FuzzCorpus, IsSmallAndReachesTheEngine) {
  const std::vector<Input> seeds = inputsUnder(kFuzzDir / "corpus");
  std::uintmax_t bytes = 0;
  std::size_t contours = 0, meshed = 0;
  for (const Input& s : seeds) {
    bytes += fs::file_size(s.file);
    if (s.target != "fuzz_contours") continue;
    ++contours;
    try {
      meshed += replay(s) == Outcome::Accepted;
    } catch (const InvariantViolation&) {
      // reported by CorpusReplay
    }
  }
  EXPECT_LT(bytes, 200u * 1024) << "keep the committed corpus small";
  EXPECT_GE(contours, 20u);
  // Seeds that the engine rejects test only the rejection; most must mesh.
  EXPECT_GE(meshed * 4, contours * 3) << meshed << " of " << contours << " contour seeds meshed";
}

}  // namespace
}  // namespace fm::fuzz
