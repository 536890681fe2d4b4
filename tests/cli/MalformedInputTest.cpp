// The malformed-input suite (issue 8): each case is generated here, run through fragmesh-cli, and
// must end with a non-zero exit code (or the documented partial result, 3) and a message naming
// the problem — never a crash, a hang, or a half-written file.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;

struct Result {
  int code = -1;
  bool signalled = false;
  std::string output;
};

Result run(const std::string& args, const std::string& shellPrefix = "") {
  Result r;
  // timeout: a hang is a failure too.
  const std::string command =
      shellPrefix + "timeout 120 " + std::string(FRAGMESH_CLI) + " " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe))
    r.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  r.signalled = !WIFEXITED(status) || WEXITSTATUS(status) == 124 || WEXITSTATUS(status) >= 128;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// A detached-header NRRD volume: header text + raw little-endian int16 data.
void writeNrrd(const fs::path& p, const std::string& sizes, const std::string& spacing,
               std::size_t dataBytes, const std::string& dimension = "3",
               const std::string& extra = "") {
  std::string header = "NRRD0004\ntype: short\ndimension: " + dimension + "\nsizes: " + sizes +
                       "\nspacings: " + spacing + "\nendian: little\nencoding: raw\n" + extra +
                       "\n";
  std::string data(dataBytes, '\0');
  writeText(p, header + data);
}

/// `info` of the first half of a phantom CT written to @p file (the format by its extension).
std::string infoOfHalf(const fs::path& file) {
  run("phantom --size 40 40 24 --out " + file.string());
  fs::resize_file(file, fs::file_size(file) / 2);
  return "info " + file.string();
}

struct Case {
  std::string name;
  std::function<std::string(const fs::path& dir)> make;  ///< builds the input, returns CLI args
  std::string expect;                                    ///< part of the message
  int code = 1;
  std::string shellPrefix = "";  ///< shell commands run before the CLI (limits)
};

std::vector<Case> cases() {
  const fs::path data = FRAGMESH_DATA_DIR;
  return {
      {"missing path", [](const fs::path& d) { return "info " + (d / "nope.nii.gz").string(); },
       "does not exist"},
      {"unknown extension",
       [](const fs::path& d) {
         writeText(d / "ct.jpg", "x");
         return "info " + (d / "ct.jpg").string();
       },
       "not a supported volume file"},
      {"empty folder",
       [](const fs::path& d) {
         fs::create_directory(d / "e");
         return "info " + (d / "e").string();
       },
       "no readable DICOM"},
      {"folder of non-DICOM files",
       [](const fs::path& d) {
         fs::create_directory(d / "txt");
         for (int i = 0; i < 5; ++i)
           writeText(d / "txt" / ("f" + std::to_string(i)), "not dicom " + std::to_string(i));
         return "info " + (d / "txt").string();
       },
       "no readable DICOM"},
      {"corrupt DICOM with a valid preamble",
       [](const fs::path& d) {
         fs::create_directory(d / "bad");
         for (int i = 0; i < 3; ++i)
           writeText(d / "bad" / ("x" + std::to_string(i) + ".dcm"),
                     std::string(128, '\0') + "DICM" + std::string(64, '\x7f'));
         return "info " + (d / "bad").string();
       },
       "DICOM"},
      // GDCM aborts the process on it (an assertion) unless it is read in a child first.
      {"DICOM marker with nothing after it",
       [](const fs::path& d) {
         fs::create_directory(d / "cut");
         writeText(d / "cut" / "x.dcm", std::string(128, '\0') + "DICM");
         return "info " + (d / "cut").string();
       },
       "damaged DICOM file ('x.dcm')"},
      {"empty .nii file",
       [](const fs::path& d) {
         writeText(d / "z.nii", "");
         return "info " + (d / "z.nii").string();
       },
       "z.nii"},
      {"gzip garbage",
       [](const fs::path& d) {
         writeText(d / "g.nii.gz", "\x1f\x8b garbage");
         return "info " + (d / "g.nii.gz").string();
       },
       "g.nii.gz"},
      {"2D image",
       [](const fs::path& d) {
         writeNrrd(d / "two.nrrd", "8 8", "1 1", 128, "2");
         return "info " + (d / "two.nrrd").string();
       },
       "2D"},
      {"single slice",
       [](const fs::path& d) {
         writeNrrd(d / "one.nrrd", "8 8 1", "1 1 1", 128);
         return "info " + (d / "one.nrrd").string();
       },
       "single 2D slice"},
      {"zero spacing",
       [](const fs::path& d) {
         writeNrrd(d / "zs.nrrd", "4 4 4", "1 0 1", 128);
         return "info " + (d / "zs.nrrd").string();
       },
       "spacing"},
      {"negative spacing",
       [](const fs::path& d) {
         writeNrrd(d / "ns.nrrd", "4 4 4", "1 1 -2", 128);
         return "info " + (d / "ns.nrrd").string();
       },
       "spacing"},
      {"NaN spacing",
       [](const fs::path& d) {
         writeNrrd(d / "nan.nrrd", "4 4 4", "1 nan 1", 128);
         return "info " + (d / "nan.nrrd").string();
       },
       "spacing"},
      {"non-orthogonal direction",
       [](const fs::path& d) {
         writeText(
             d / "shear.nrrd",
             "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 4 4\nspace: left-posterior-superior\n"
             "space directions: (1,0,0) (0.5,1,0) (0,0,1)\nendian: little\nencoding: raw\n\n" +
                 std::string(128, '\0'));
         return "info " + (d / "shear.nrrd").string();
       },
       "non-orthogonal"},
      {"NaN voxels",
       [](const fs::path& d) {
         std::string bytes;
         for (int i = 0; i < 64; ++i) {
           const float v = i == 5 ? std::nanf("") : 100.0f;
           bytes.append(reinterpret_cast<const char*>(&v), 4);
         }
         writeText(d / "nanvox.nrrd",
                   "NRRD0004\ntype: float\ndimension: 3\nsizes: 4 4 4\nspacings: 1 1 1\nendian: "
                   "little\nencoding: raw\n\n" +
                       bytes);
         return "info " + (d / "nanvox.nrrd").string();
       },
       "NaN"},
      {"4 GB header on a tiny file",
       [](const fs::path& d) {
         writeNrrd(d / "huge.nrrd", "2048 2048 1024", "1 1 1", 64);
         return "info " + (d / "huge.nrrd").string();
       },
       "huge.nrrd"},
      {"truncated data",
       [](const fs::path& d) {
         writeNrrd(d / "cut.nrrd", "16 16 16", "1 1 1", 1000);
         return "info " + (d / "cut.nrrd").string();
       },
       "cut.nrrd"},
      {"detached header with missing data file",
       [](const fs::path& d) {
         writeText(d / "v.mhd",
                   "ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nElementType = "
                   "MET_SHORT\nElementDataFile = v.raw\n");
         return "info " + (d / "v.mhd").string();
       },
       "v.mhd"},
      {"all-air study",
       [](const fs::path& d) {
         std::string bytes;
         for (int i = 0; i < 512; ++i) bytes += std::string("\x18\xfc", 2);  // -1000 as int16
         writeText(d / "air.nrrd",
                   "NRRD0004\ntype: short\ndimension: 3\nsizes: 8 8 8\nspacings: 1 1 1\nendian: "
                   "little\nencoding: raw\n\n" +
                       bytes);
         return "mesh " + (d / "air.nrrd").string() + " --quiet --out " + (d / "out").string();
       },
       "no bone"},
      {"label map with no label",
       [](const fs::path& d) {
         writeNrrd(d / "ct0.nrrd", "8 8 8", "1 1 1", 1024);
         writeNrrd(d / "lab0.nrrd", "8 8 8", "1 1 1", 1024);
         return "mesh " + (d / "ct0.nrrd").string() + " --labels " + (d / "lab0.nrrd").string() +
                " --quiet --out " + (d / "out").string();
       },
       "no label"},
      {"label map on another grid",
       [](const fs::path& d) {
         writeNrrd(d / "ct1.nrrd", "8 8 8", "1 1 1", 1024);
         writeNrrd(d / "lab1.nrrd", "8 8 4", "1 1 1", 512);
         return "mesh " + (d / "ct1.nrrd").string() + " --labels " + (d / "lab1.nrrd").string() +
                " --quiet --out " + (d / "out").string();
       },
       "not on the CT's grid"},
      {"label map with values out of range",
       [](const fs::path& d) {
         writeNrrd(d / "ct2.nrrd", "4 4 4", "1 1 1", 128);
         std::string bytes;
         for (int i = 0; i < 64; ++i) {
           const float v = i == 9 ? -7.0f : 0.0f;
           bytes.append(reinterpret_cast<const char*>(&v), 4);
         }
         writeText(d / "lab2.nrrd",
                   "NRRD0004\ntype: float\ndimension: 3\nsizes: 4 4 4\nspacings: 1 1 1\nendian: "
                   "little\nencoding: raw\n\n" +
                       bytes);
         return "mesh " + (d / "ct2.nrrd").string() + " --labels " + (d / "lab2.nrrd").string() +
                " --quiet --out " + (d / "out").string();
       },
       "not a label"},
      {"only a one-slice fragment",
       [](const fs::path& d) {
         writeNrrd(d / "ct3.nrrd", "8 8 4", "1 1 1", 512);
         std::string lab(512, '\0');
         for (int j = 2; j < 6; ++j)
           for (int i = 2; i < 6; ++i) lab[2 * (64 * 1 + 8 * j + i)] = 1;
         writeText(d / "lab3.nrrd",
                   "NRRD0004\ntype: short\ndimension: 3\nsizes: 8 8 4\nspacings: 1 1 1\nendian: "
                   "little\nencoding: raw\n\n" +
                       lab);
         return "mesh " + (d / "ct3.nrrd").string() + " --labels " + (d / "lab3.nrrd").string() +
                " --quiet --out " + (d / "out").string();
       },
       "single slice"},
      {"unknown phantom kind",
       [](const fs::path& d) { return "mesh phantom:skull --out " + (d / "o").string(); },
       "valid kinds"},
      {"option out of range",
       [](const fs::path& d) {
         return "mesh phantom:patella --tree-depth 99 --out " + (d / "o").string();
       },
       "Tree depth"},
      {"option not a number",
       [](const fs::path& d) {
         return "mesh phantom:patella --sewing-threshold wide --out " + (d / "o").string();
       },
       "number"},
      {"unknown export format",
       [](const fs::path& d) {
         return "mesh phantom:patella --format fbx --out " + (d / "o").string();
       },
       "--format"},
      {"unwritable output folder",
       [](const fs::path& d) {
         writeText(d / "file-not-folder", "x");
         return "mesh phantom:patella --quiet --out " + (d / "file-not-folder" / "sub").string();
       },
       "file-not-folder"},
      // A full disk, simulated: writes past the file size limit fail (EFBIG) the way they fail
      // with ENOSPC on a full disk, once SIGXFSZ is ignored (an ignored signal stays ignored
      // across exec). 100 blocks are far less than the patella's 400 kB STL.
      {"full disk while exporting",
       [](const fs::path& d) { return "mesh phantom:patella --quiet --out " + (d / "o").string(); },
       "File too large", 1, "trap '' XFSZ; ulimit -f 100; "},
      {"report into a missing folder",
       [](const fs::path& d) {
         return "mesh phantom:patella --quiet --out " + (d / "o").string() + " --report " +
                (d / "no" / "r.json").string();
       },
       "does not exist"},
      {"output over the input",
       [](const fs::path& d) {
         writeNrrd(d / "ct4.nrrd", "8 8 8", "1 1 1", 1024);
         return "segment " + (d / "ct4.nrrd").string() + " --threshold -1000 --out " +
                (d / "ct4.nrrd").string();
       },
       "ct4.nrrd"},
      {"unknown DICOM series",
       [data](const fs::path&) {
         return "info " + (data / "abdomen-dicom").string() + " --series 9.9.9";
       },
       "has no series"},
      {"missing subcommand", [](const fs::path&) { return std::string(); }, "subcommand"},
      {"contours of a label the study lacks",
       [](const fs::path& d) {
         return "contours phantom:patella --label 99 --out " + (d / "c.json").string();
       },
       "none of the labels asked for"},
      {"phantom past the machine's memory",
       [](const fs::path& d) {
         return "phantom --size 20000 20000 1000 --out " + (d / "p.mha").string();
       },
       "choose a smaller --size"},
      {"bench of a label the study lacks",
       [](const fs::path&) { return std::string("bench phantom:patella --label 99"); },
       "none of the labels asked for is in the label map (it holds 1)"},
      // ITK reads these without an error (a short gzip stream, a short compressed MetaImage
      // block), or aborts the process on them (a NaN in a NIfTI orientation).
      {"truncated .nii.gz", [](const fs::path& d) { return infoOfHalf(d / "ct.nii.gz"); },
       "truncated"},
      {"truncated compressed .mha", [](const fs::path& d) { return infoOfHalf(d / "ct.mha"); },
       "truncated"},
      {"NaN in a NIfTI orientation",
       [](const fs::path& d) {
         run("phantom --size 40 40 24 --out " + (d / "ct.nii").string());
         std::fstream f(d / "ct.nii", std::ios::in | std::ios::out | std::ios::binary);
         const std::int16_t sformCode = 1;
         const float srow[4] = {1, 0, 0, std::nanf("")};
         f.seekp(254);
         f.write(reinterpret_cast<const char*>(&sformCode), sizeof sformCode);
         f.seekp(280);
         f.write(reinterpret_cast<const char*>(srow), sizeof srow);
         return "info " + (d / "ct.nii").string();
       },
       "NaN or infinite"},
      // ITK reads these headers without complaint; what came after was misleading (an ITK
      // morphology error, "needs 13107199 MiB", "no voxel reaches the bone threshold").
      {"spacing far outside any CT's",
       [](const fs::path& d) {
         writeNrrd(d / "big.nrrd", "4 4 4", "1e30 1 1", 128);
         return "mesh " + (d / "big.nrrd").string() + " --out " + (d / "o").string();
       },
       "outside any CT's"},
      {"negative DimSize",
       [](const fs::path& d) {
         writeText(d / "n.mha",
                   "ObjectType = Image\nNDims = 3\nDimSize = 4 -4 4\nElementType = "
                   "MET_SHORT\nElementDataFile = LOCAL\n" +
                       std::string(128, '\0'));
         return "info " + (d / "n.mha").string();
       },
       "DimSize '4 -4 4'"},
      {"DimSize 0",
       [](const fs::path& d) {
         writeText(d / "z.mha",
                   "ObjectType = Image\nNDims = 3\nDimSize = 4 0 4\nElementType = "
                   "MET_SHORT\nElementDataFile = LOCAL\n");
         return "mesh " + (d / "z.mha").string() + " --out " + (d / "o").string();
       },
       "whole number of voxels"},
      {"segmentation to a mesh file name",
       [](const fs::path& d) {
         return "segment phantom:patella --out " + (d / "labels.stl").string();
       },
       "name it .nii.gz, .nii, .nrrd or .mha"},
      {"--series of a volume file",
       [](const fs::path& d) {
         writeNrrd(d / "v.nrrd", "4 4 4", "1 1 1", 128);
         return "info " + (d / "v.nrrd").string() + " --series 1.2.3";
       },
       "--series picks a series of a DICOM folder"},
      // ITK's MetaImage writer does not report a short write: the file is read back.
      {"full disk while writing a volume",
       [](const fs::path& d) { return "phantom --size 64 64 40 --out " + (d / "p.mha").string(); },
       "came out incomplete", 1, "trap '' XFSZ; ulimit -f 20; "},
  };
}

class MalformedInput : public ::testing::TestWithParam<std::size_t> {};

TEST_P(MalformedInput, FailsCleanlyWithAMessage) {
  const Case c = cases()[GetParam()];
  const fs::path dir = fs::temp_directory_path() / ("fragmesh-bad-" + std::to_string(::getpid()) +
                                                    "-" + std::to_string(GetParam()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  if (c.name == "unknown DICOM series" &&
      !fs::exists(fs::path(FRAGMESH_DATA_DIR) / "abdomen-dicom"))
    GTEST_SKIP() << "needs ../shared/data/abdomen-dicom";
  const Result r = run(c.make(dir), c.shellPrefix);
  EXPECT_FALSE(r.signalled) << c.name << ": crashed or hung\n" << r.output;
  EXPECT_NE(r.code, 0) << c.name << "\n" << r.output;
  if (c.code != 0) {
    EXPECT_TRUE(r.code == c.code || r.code == 3 || (c.expect == "subcommand" && r.code > 0))
        << c.name << " code " << r.code;
  }
  EXPECT_NE(r.output.find(c.expect), std::string::npos)
      << c.name << ": message should name '" << c.expect << "':\n"
      << r.output;
  // A mesh run that failed on its input leaves no output folder behind.
  if (c.name == "DimSize 0" || c.name == "spacing far outside any CT's") {
    EXPECT_FALSE(fs::exists(dir / "o")) << c.name;
  }
  // Nothing half-written: no temporary left anywhere under the case's folder, and a failed
  // export leaves no mesh file at all.
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".part"), std::string::npos) << e.path();
    if (c.name == "full disk while exporting" || c.name == "full disk while writing a volume") {
      EXPECT_FALSE(e.is_regular_file()) << e.path();
    }
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Cases, MalformedInput, ::testing::Range<std::size_t>(0, cases().size()),
                         [](const ::testing::TestParamInfo<std::size_t>& param) {
                           std::string name = cases()[param.param].name;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

TEST(MalformedInputSuite, HasAtLeastThirtyCases) {
  EXPECT_GE(cases().size(), 30u);
}

}  // namespace
