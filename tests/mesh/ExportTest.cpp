// MeshIO.hh first: OpenMesh registers its readers and writers from this header.
#include <OpenMesh/Core/IO/MeshIO.hh>

#include "core/mesh/Export.h"

#include "core/mesh/MeshConversion.h"
#include "tests/mesh/MeshFixtures.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace fm {
namespace {

namespace fs = std::filesystem;

class Export : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::path(FRAGMESH_TEST_BINARY_DIR) /
        ("export_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const test::Surface s = test::cube();
    cloud_ = test::cloudOf(s.points);
    mesh_ = toOpenMesh(cloud_, s.soup);
  }

  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
  }

  static std::size_t tempFilesIn(const fs::path& dir) {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
      n += e.path().filename().string().find(".tmp-") != std::string::npos;
    }
    return n;
  }

  // Reads @p file with OpenMesh and checks that it holds the cube, in @p frame, to @p tolerance.
  void expectCube(const fs::path& file, Frame frame, double tolerance) {
    TriMesh read;
    ASSERT_TRUE(OpenMesh::IO::read_mesh(read, file.string())) << file;
    EXPECT_EQ(mesh_.n_vertices(), read.n_vertices()) << file;
    EXPECT_EQ(mesh_.n_faces(), read.n_faces()) << file;
    for (auto v : read.vertices()) {
      Vec3 p = toVec3(read.point(v));
      if (frame == Frame::Ras) p = Vec3(-p.x(), -p.y(), p.z());
      double best = HUGE_VAL;
      for (const ContourPoint& c : cloud_.points) best = std::min(best, (c.position - p).norm());
      EXPECT_LE(best, tolerance) << file << " vertex " << v.idx();
    }
  }

  fs::path dir_;
  PointCloud cloud_;
  TriMesh mesh_;
};

TEST_F(Export, RoundTripsThroughOpenMeshReaders) {
  for (Frame frame : {Frame::Lps, Frame::Ras}) {
    const std::string tag = frame == Frame::Lps ? "lps" : "ras";
    for (const char* ext : {".stl", ".ply", ".obj"}) {
      const fs::path file = dir_ / ("cube_" + tag + ext);
      ExportOptions options;
      options.frame = frame;
      exportMesh(mesh_, file, options);
      // STL stores float32; the cube's coordinates are exact in float, so all three are exact.
      expectCube(file, frame, 0.0);
      const std::string space = frame == Frame::Lps ? "SPACE=LPS" : "SPACE=RAS";
      EXPECT_NE(std::string::npos, slurp(file).find(space)) << file;
    }
  }
  EXPECT_EQ(0u, tempFilesIn(dir_));
}

TEST_F(Export, RasNegatesXAndY) {
  const std::string lps = encodeMesh(mesh_, MeshFormat::Obj, Frame::Lps);
  const std::string ras = encodeMesh(mesh_, MeshFormat::Obj, Frame::Ras);
  EXPECT_NE(std::string::npos, lps.find("\nv 2 2 2\n"));
  EXPECT_NE(std::string::npos, ras.find("\nv -2 -2 2\n"));
}

TEST_F(Export, StlHeaderIsNotMistakenForAscii) {
  const std::string stl = encodeMesh(mesh_, MeshFormat::Stl, Frame::Lps);
  EXPECT_EQ(84u + 50u * 12u, stl.size());
  EXPECT_NE(0, stl.compare(0, 5, "solid"));
  EXPECT_NE(std::string::npos, stl.substr(0, 80).find("SPACE=LPS"));
}

TEST_F(Export, PlyAndObjKeepDoubles) {
  // A coordinate that float32 cannot hold is written exactly by PLY (float64) and OBJ (17
  // digits). OpenMesh's readers narrow to float, so they only confirm it to float precision;
  // the exact value is decoded from the bytes.
  TriMesh mesh = mesh_;
  const auto v0 = OpenMesh::VertexHandle(0);
  const TriMesh::Point precise(0.1, -250.123456789012, 1200.75);
  mesh.set_point(v0, precise);
  for (const char* ext : {".ply", ".obj"}) {
    const fs::path file = dir_ / (std::string("precise") + ext);
    exportMesh(mesh, file);
    TriMesh read;
    ASSERT_TRUE(OpenMesh::IO::read_mesh(read, file.string()));
    EXPECT_LE((read.point(v0) - precise).norm(), 1e-4) << file;
  }
  const std::string ply = slurp(dir_ / "precise.ply");
  double xyz[3];
  std::memcpy(xyz, ply.data() + ply.find("end_header\n") + 11, sizeof xyz);
  EXPECT_EQ(precise, TriMesh::Point(xyz[0], xyz[1], xyz[2]));
  std::istringstream obj(slurp(dir_ / "precise.obj"));
  std::string line;
  while (std::getline(obj, line) && line.rfind("v ", 0) != 0) {
  }
  std::istringstream v(line.substr(2));
  TriMesh::Point parsed;
  v >> parsed[0] >> parsed[1] >> parsed[2];
  EXPECT_EQ(precise, parsed);
}

TEST_F(Export, PlyDeclaresProvenanceAndFrame) {
  const std::string ply = encodeMesh(mesh_, MeshFormat::Ply, Frame::Ras);
  for (const char* line :
       {"format binary_little_endian 1.0", "property double x", "property int point_id",
        "property int slice", "property int cone", "property int step", "comment SPACE=RAS"}) {
    EXPECT_NE(std::string::npos, ply.find(line)) << line;
  }
  // 8 vertices of 3 doubles and 2 ints; 12 faces of a count byte, 3 indices, cone and step.
  EXPECT_EQ(ply.find("end_header\n") + 11 + 8 * 32 + 12 * 21, ply.size());
}

TEST_F(Export, VtpHasPointAndCellDataAndTheFrame) {
  const fs::path file = dir_ / "cube.vtp";
  ExportOptions options;
  options.frame = Frame::Ras;
  exportMesh(mesh_, file, options);
  const std::string vtp = slurp(file);
  for (const char* text :
       {"type=\"PolyData\"", "NumberOfPoints=\"8\"", "NumberOfPolys=\"12\"", "Name=\"point_id\"",
        "Name=\"slice\"", "Name=\"cone\"", "Name=\"step\"", "Name=\"connectivity\"",
        "Name=\"offsets\"", "Name=\"SPACE\"", "82 65 83 0", "SPACE=RAS"}) {
    EXPECT_NE(std::string::npos, vtp.find(text)) << text;
  }
}

TEST_F(Export, UnknownExtensionIsAnInputError) {
  EXPECT_THROW(exportMesh(mesh_, dir_ / "cube.xyz"), InputError);
  ExportOptions options;
  options.format = MeshFormat::Stl;
  EXPECT_NO_THROW(exportMesh(mesh_, dir_ / "cube.xyz", options));
}

TEST_F(Export, MissingFolderFailsCleanly) {
  const fs::path file = dir_ / "no" / "such" / "folder" / "cube.stl";
  try {
    exportMesh(mesh_, file);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    const std::string what = e.what();
    EXPECT_NE(std::string::npos, what.find(file.string())) << what;
    EXPECT_NE(std::string::npos, what.find("does not exist")) << what;
  }
  EXPECT_FALSE(fs::exists(dir_ / "no"));
}

TEST_F(Export, FolderThatIsAFileFailsCleanly) {
  std::ofstream(dir_ / "plain.txt") << "not a folder";
  EXPECT_THROW(exportMesh(mesh_, dir_ / "plain.txt" / "cube.stl"), IoError);
  EXPECT_EQ(0u, tempFilesIn(dir_));
}

TEST_F(Export, UnwritableFolderFailsCleanly) {
  if (::geteuid() == 0) {
    // Root writes anywhere; /proc refuses new files even to root.
    EXPECT_THROW(exportMesh(mesh_, "/proc/fragmesh_cube.stl"), IoError);
    return;
  }
  const fs::path ro = dir_ / "readonly";
  fs::create_directory(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THROW(exportMesh(mesh_, ro / "cube.stl"), IoError);
  fs::permissions(ro, fs::perms::owner_all);
  EXPECT_EQ(0u, tempFilesIn(ro));
}

TEST_F(Export, FullDiskLeavesTheOldFileAndNoTempFile) {
  const fs::path file = dir_ / "cube.stl";
  std::ofstream(file) << "previous version";
  ExportOptions options;
  std::size_t budget = 500;  // the disk fills up after 500 bytes
  options.write = [&budget](int fd, const void* data, std::size_t n) -> ssize_t {
    if (budget == 0) {
      errno = ENOSPC;
      return -1;
    }
    const std::size_t now = std::min(n, budget);
    budget -= now;
    return ::write(fd, data, now);
  };
  try {
    exportMesh(mesh_, file, options);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    const std::string what = e.what();
    EXPECT_NE(std::string::npos, what.find("disk is full")) << what;
    EXPECT_NE(std::string::npos, what.find(file.string())) << what;
  }
  EXPECT_EQ("previous version", slurp(file));
  EXPECT_EQ(0u, tempFilesIn(dir_));
}

TEST_F(Export, FailedRenameRemovesTheTempFile) {
  // A folder where the file should go: everything is written, then the rename is refused.
  fs::create_directory(dir_ / "cube.stl");
  EXPECT_THROW(exportMesh(mesh_, dir_ / "cube.stl"), IoError);
  EXPECT_EQ(0u, tempFilesIn(dir_));
  EXPECT_TRUE(fs::is_directory(dir_ / "cube.stl"));
}

TEST_F(Export, ProtectedInputsAreRefused) {
  const fs::path input = dir_ / "study" / "ct.stl";
  fs::create_directories(input.parent_path());
  std::ofstream(input) << "the input";
  ExportOptions options;
  options.protectedPaths = {input};
  EXPECT_THROW(exportMesh(mesh_, input, options), InputError);
  EXPECT_THROW(exportMesh(mesh_, dir_ / "study" / ".." / "study" / "ct.stl", options), InputError);
  fs::create_hard_link(input, dir_ / "link.stl");
  EXPECT_THROW(exportMesh(mesh_, dir_ / "link.stl", options), InputError);
  try {
    exportMesh(mesh_, input, options);
  } catch (const InputError& e) {
    EXPECT_NE(std::string::npos, std::string(e.what()).find("input")) << e.what();
  }
  EXPECT_EQ("the input", slurp(input));
  EXPECT_NO_THROW(exportMesh(mesh_, dir_ / "study" / "mesh.stl", options));
  EXPECT_EQ(0u, tempFilesIn(dir_ / "study"));
}

// A run's meshes through one AtomicFileSet: nothing lands before commit(), and a full disk at
// the second file leaves both targets as they were (the old second one too) and no temporary.
TEST_F(Export, AStagedSetLandsTogetherOrNotAtAll) {
  const fs::path first = dir_ / "a.stl", second = dir_ / "b.ply";
  {
    AtomicFileSet set;
    ExportOptions options;
    options.stage = &set;
    exportMesh(mesh_, first, options);
    exportMesh(mesh_, second, options);
    EXPECT_EQ(2u, set.size());
    EXPECT_FALSE(fs::exists(first));
    EXPECT_FALSE(fs::exists(second));
    set.commit();
  }
  EXPECT_EQ(encodeMesh(mesh_, MeshFormat::Stl, Frame::Lps), slurp(first));
  EXPECT_EQ(encodeMesh(mesh_, MeshFormat::Ply, Frame::Lps), slurp(second));
  EXPECT_EQ(0u, tempFilesIn(dir_));

  std::ofstream(second) << "previous version";
  fs::remove(first);
  {
    AtomicFileSet set;
    ExportOptions options;
    options.stage = &set;
    exportMesh(mesh_, first, options);
    options.write = [](int, const void*, std::size_t) -> ssize_t {
      errno = ENOSPC;
      return -1;
    };
    EXPECT_THROW(exportMesh(mesh_, second, options), IoError);
    EXPECT_EQ(1u, set.size());
  }  // destroyed uncommitted: what was staged goes
  EXPECT_FALSE(fs::exists(first));
  EXPECT_EQ("previous version", slurp(second));
  EXPECT_EQ(0u, tempFilesIn(dir_));
}

TEST_F(Export, ExportReplacesAnExistingFile) {
  const fs::path file = dir_ / "cube.obj";
  std::ofstream(file) << "old";
  exportMesh(mesh_, file);
  EXPECT_EQ(encodeMesh(mesh_, MeshFormat::Obj, Frame::Lps), slurp(file));
  EXPECT_EQ(fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                fs::perms::others_read,
            fs::status(file).permissions());
}

}  // namespace
}  // namespace fm

namespace fm {
namespace {

TEST(ExportSoup, NonManifoldSoupCanBeWrittenForInspection) {
  const std::vector<Vec3> points = {Vec3(0, 0, 0),    Vec3(0, 0, 1),     Vec3(1, 0, 0),
                                    Vec3(-1, 0.5, 0), Vec3(-1, -0.5, 0), Vec3(9, 9, 9)};
  const PointCloud cloud = test::cloudOf(points);
  TriangleSoup soup = test::soupOf({{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  soup.step = {7, 8, 9};
  const std::filesystem::path file =
      std::filesystem::path(FRAGMESH_TEST_BINARY_DIR) / "export_soup_nonmanifold.obj";
  exportMesh(cloud, soup, file);
  // Counted in the text: OpenMesh's reader would duplicate vertices to fit the third face in.
  std::ifstream in(file);
  std::size_t vertices = 0, faces = 0;
  for (std::string line; std::getline(in, line);) {
    vertices += line.rfind("v ", 0) == 0;
    faces += line.rfind("f ", 0) == 0;
  }
  EXPECT_EQ(5u, vertices);  // the unused point 5 is left out
  EXPECT_EQ(3u, faces);
  const std::string ply =
      encodeMesh(toOpenMesh(cloud, test::soupOf({{0, 1, 2}})), MeshFormat::Ply, Frame::Lps);
  EXPECT_NE(std::string::npos, ply.find("element vertex 3"));
  soup.triangles[0][0] = 42;
  EXPECT_THROW(exportMesh(cloud, soup, file), InputError);
}

}  // namespace
}  // namespace fm
