// The CLI contract: exit codes, messages, the report's stable keys, outputs that never replace
// an input.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>

#include <sys/wait.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

namespace {
namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

Result cli(const std::string& args) {
  Result r;
  const std::string command = std::string(FRAGMESH_CLI) + " " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe))
    r.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fragmesh-cli-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(Cli, VersionAndHelp) {
  const Result v = cli("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.output.find("fragmesh-cli"), std::string::npos);
  const Result h = cli("mesh --help");
  EXPECT_EQ(h.code, 0);
  for (const char* flag :
       {"--sewing-threshold", "--two-to-two", "--cluster-distance", "--tree-depth", "--compare-mc"})
    EXPECT_NE(h.output.find(flag), std::string::npos) << flag;
}

TEST_F(Cli, MeshesThePatellaAndWritesTheReport) {
  const Result r =
      cli("mesh phantom:patella --quiet --out " + path("out") + " --report " + path("report.json"));
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(path("report.json"));
  const auto report = nlohmann::json::parse(in);
  ASSERT_EQ(report["pieces"].size(), 1u);
  const auto& piece = report["pieces"][0];
  for (const char* key : {"label", "piece", "voxels", "contour_points", "vertices", "triangles",
                          "closed", "manifold", "self_intersections", "components",
                          "vertices_off_contours", "volume_mm3", "mesh_file", "seconds"})
    EXPECT_TRUE(piece.contains(key)) << key;
  EXPECT_TRUE(piece["closed"].get<bool>());
  EXPECT_TRUE(piece["manifold"].get<bool>());
  EXPECT_EQ(piece["self_intersections"].get<int>(), 0);
  EXPECT_EQ(piece["vertices_off_contours"].get<int>(), 0);
  EXPECT_EQ(piece["vertices"], piece["contour_points"]);
  EXPECT_TRUE(fs::exists(piece["mesh_file"].get<std::string>()));
  EXPECT_TRUE(report.contains("totals"));
  // No temporary file is left behind by the atomic writes.
  for (const auto& e : fs::directory_iterator(path("out")))
    EXPECT_EQ(e.path().extension(), ".stl") << e.path();
}

// With --compare-mc each piece says how far it is from marching cubes each way and where, in
// the report's frame: the same points, x and y negated, in RAS.
TEST_F(Cli, ReportsWhereTheMeshIsFarthestFromMarchingCubes) {
  nlohmann::json mc[2];
  const char* frames[2] = {"lps", "ras"};
  for (int f = 0; f < 2; ++f) {
    const std::string name = std::string("mc-") + frames[f];
    const Result r =
        cli("mesh phantom:patella --quiet --compare-mc --frame " + std::string(frames[f]) +
            " --out " + path(name) + " --report " + path(name + ".json"));
    ASSERT_EQ(r.code, 0) << r.output;
    std::ifstream in(path(name + ".json"));
    mc[f] = nlohmann::json::parse(in)["pieces"][0]["mc"]["outer"];
  }
  for (const char* key :
       {"triangles", "volume_mm3", "voxel_volume_mm3", "hausdorff_mm", "mean_distance_mm",
        "mesh_to_mc_mm", "mc_to_mesh_mm", "farthest_on_mesh_mm", "farthest_on_mc_mm"})
    EXPECT_TRUE(mc[0].contains(key)) << key;
  EXPECT_EQ(mc[0]["hausdorff_mm"].get<double>(),
            std::max(mc[0]["mesh_to_mc_mm"].get<double>(), mc[0]["mc_to_mesh_mm"].get<double>()));
  EXPECT_GT(mc[0]["voxel_volume_mm3"].get<double>(), mc[0]["volume_mm3"].get<double>())
      << "marching cubes cuts the voxels' corners";
  for (const char* key : {"farthest_on_mesh_mm", "farthest_on_mc_mm"}) {
    const auto &lps = mc[0][key], &ras = mc[1][key];
    ASSERT_EQ(lps.size(), 3u);
    EXPECT_EQ(-lps[0].get<double>(), ras[0].get<double>()) << key;
    EXPECT_EQ(-lps[1].get<double>(), ras[1].get<double>()) << key;
    EXPECT_EQ(lps[2].get<double>(), ras[2].get<double>()) << key;
  }
}

// A piece whose sewing reaches its work limit is named on stderr, with the flag that raises it,
// and flagged in the report; under the default limit the patella's is not.
TEST_F(Cli, SaysWhenAPiecesSewingStoppedAtItsWorkLimit) {
  // The touching phantom's sewing makes about 150 tests per contour point.
  const Result r = cli("mesh phantom:touching --quiet --sewing-effort 1 --out " + path("out") +
                       " --report " + path("report.json"));
  EXPECT_NE(r.output.find("stopped at its work limit"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--sewing-effort"), std::string::npos) << r.output;
  std::ifstream in(path("report.json"));
  const auto report = nlohmann::json::parse(in);
  ASSERT_EQ(report["pieces"].size(), 1u);
  EXPECT_TRUE(report["pieces"][0]["sewing"]["work_limit_reached"].get<bool>());
  EXPECT_EQ(report["options"]["sewing.work_per_point"].get<double>(), 1.0);
  EXPECT_GE(report["pieces"][0]["sewing"]["crossing_tests"].get<std::size_t>(),
            report["pieces"][0]["contour_points"].get<std::size_t>());
  const Result d = cli("mesh phantom:patella --quiet --out " + path("out2") + " --report " +
                       path("report2.json"));
  ASSERT_EQ(d.code, 0) << d.output;
  EXPECT_EQ(d.output.find("work limit"), std::string::npos) << d.output;
  std::ifstream in2(path("report2.json"));
  EXPECT_FALSE(nlohmann::json::parse(in2)["pieces"][0]["sewing"]["work_limit_reached"].get<bool>());
}

TEST_F(Cli, BenchReportsTheMedianOfEachLatencysRuns) {
  // Values are timings: only their structure is checked, never their size.
  const Result r = cli("bench phantom:patella --repeat 3 --json " + path("bench.json"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("median of 3"), std::string::npos) << r.output;
  std::ifstream in(path("bench.json"));
  const auto bench = nlohmann::json::parse(in);
  for (const char* key : {"resew", "repatch", "recluster", "remesh_from_contours"}) {
    std::vector<double> runs = bench["latency_runs_seconds"][key].get<std::vector<double>>();
    ASSERT_EQ(runs.size(), 3u) << key;
    std::sort(runs.begin(), runs.end());
    EXPECT_GT(runs[0], 0.0) << key;
    EXPECT_EQ(bench["latency_seconds"][key].get<double>(), runs[1]) << key;
  }
  EXPECT_NE(cli("bench phantom:patella --repeat 0").code, 0);
}

TEST_F(Cli, BadInputGivesAClearMessageAndExitCode1) {
  Result r = cli("info " + path("missing.nii.gz"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
  r = cli("mesh phantom:femur --out " + path("o"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("patella"), std::string::npos) << "lists the valid kinds: " << r.output;
  r = cli("mesh phantom:patella --out " + path("o") + " --sewing-threshold -3");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("Sewing threshold"), std::string::npos) << r.output;
  r = cli("mesh phantom:patella --out " + path("o") + " --threshold 5000");
  EXPECT_EQ(r.code, 1);
}

TEST_F(Cli, NeverWritesOverAnInput) {
  ASSERT_EQ(cli("phantom --kind patella --size 40 40 24 --out " + path("ct.nii.gz")).code, 0);
  const auto before = fs::file_size(path("ct.nii.gz"));
  const Result r = cli("segment " + path("ct.nii.gz") + " --out " + path("ct.nii.gz"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("refusing to write"), std::string::npos) << r.output;
  EXPECT_EQ(fs::file_size(path("ct.nii.gz")), before);
}

// A file the input stands for but does not name: the raw data of a .mhd header, here with the
// name an export would take in the same folder, and reports naming it or a mesh of the run.
TEST_F(Cli, NeverWritesOverTheDataFileOfAHeaderNorAnExportOfTheRun) {
  {
    std::ofstream header(path("ct.mhd"));
    header << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
              "ElementSpacing = 1 1 1\nDimSize = 40 40 20\nElementType = MET_SHORT\n"
              "ElementDataFile = fragment-001-0.stl\n";
    std::ofstream raw(path("fragment-001-0.stl"), std::ios::binary);
    for (int z = 0; z < 20; ++z)
      for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
          const int d2 = (z - 10) * (z - 10) + (y - 20) * (y - 20) + (x - 20) * (x - 20);
          const std::int16_t v = d2 <= 64 ? 1000 : 0;
          raw.write(reinterpret_cast<const char*>(&v), sizeof v);
        }
  }
  const auto before = fs::file_size(path("fragment-001-0.stl"));
  Result r = cli("mesh " + path("ct.mhd") + " --quiet --min-fragment 0 --out " + dir_.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("refusing to write"), std::string::npos) << r.output;
  EXPECT_EQ(fs::file_size(path("fragment-001-0.stl")), before);
  r = cli("mesh " + path("ct.mhd") + " --quiet --min-fragment 0 --out " + path("out") +
          " --report " + path("fragment-001-0.stl"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_EQ(fs::file_size(path("fragment-001-0.stl")), before);
  EXPECT_FALSE(fs::exists(path("out/fragment-001-0.stl")));  // refused before any meshing

  r = cli("mesh phantom:patella --quiet --out " + path("o") + " --report " +
          path("o/fragment-001-0.stl"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("choose another report name"), std::string::npos) << r.output;
  r = cli("phantom --size 40 40 24 --out " + path("p.mha") + " --labels-out " + path("p.mha"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("give them different files"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("p.mha")));
}

}  // namespace
