#include "core/imaging/ImageIO.h"

#include "LabelMaps.h"
#include "core/geometry/Error.h"
#include "core/imaging/DicomSeriesReader.h"
#include "core/imaging/ImageWrite.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>

namespace fm {
namespace {
namespace fs = std::filesystem;

class ImageIOTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fragmesh-io-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  HuImage::Pointer volume() const {
    HuGrid grid;
    grid.size = {6, 5, 4};
    grid.frame.spacing = Vec3(0.7, 0.8, 2.5);
    grid.frame.origin = Vec3(-10, 20, 5);
    // A rotation about z: orientation must survive the round trip.
    grid.frame.direction << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    for (std::size_t v = 0; v < grid.count(); ++v) grid.voxels.push_back(float(v) - 40.0f);
    return toItkImage(grid);
  }
  fs::path dir_;
};

void expectSameGrid(const HuImage& a, const HuImage& b) {
  EXPECT_EQ(a.GetLargestPossibleRegion().GetSize(), b.GetLargestPossibleRegion().GetSize());
  const GridFrame fa = gridFrameOf(a), fb = gridFrameOf(b);
  EXPECT_LT((fa.spacing - fb.spacing).norm(), 1e-5);
  EXPECT_LT((fa.origin - fb.origin).norm(), 1e-4);
  EXPECT_LT((fa.direction - fb.direction).norm(), 1e-5);
}

TEST_F(ImageIOTest, RoundTripsKeepGeometryAndValues) {
  const auto ct = volume();
  for (const char* name : {"ct.nii.gz", "ct.nii", "ct.nrrd", "ct.mha"}) {
    SCOPED_TRACE(name);
    writeImage(*ct, dir_ / name);
    const Study s = loadStudy(dir_ / name);
    expectSameGrid(*ct, *s.ct);
    const auto [lo, hi] = valueRange(*s.ct);
    EXPECT_FLOAT_EQ(lo, -40.0f);
    EXPECT_FLOAT_EQ(hi, 119.0f - 40.0f);
  }
  // Nothing but the outputs is left in the folder: the writes were atomic (temp + rename).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 4);
}

TEST_F(ImageIOTest, ClearErrorsForUnusableInput) {
  auto message = [](const fs::path& p) {
    try {
      loadStudy(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(dir_ / "missing.nii").find("does not exist"), std::string::npos);
  std::ofstream(dir_ / "notes.txt") << "hello";
  EXPECT_NE(message(dir_ / "notes.txt").find("not a supported volume file"), std::string::npos);
  std::ofstream(dir_ / "junk.nii.gz") << "not gzip at all";
  EXPECT_NE(message(dir_ / "junk.nii.gz"), "no error");
  fs::create_directories(dir_ / "empty");
  EXPECT_NE(message(dir_ / "empty").find("no readable DICOM"), std::string::npos);

  // A truncated file: the header promises more voxels than the file holds.
  writeImage(*volume(), dir_ / "full.nii");
  fs::copy_file(dir_ / "full.nii", dir_ / "cut.nii");
  fs::resize_file(dir_ / "cut.nii", fs::file_size(dir_ / "full.nii") - 100);
  EXPECT_NE(message(dir_ / "cut.nii").find("truncated"), std::string::npos);
}

TEST_F(ImageIOTest, SingleSliceAndNaNVoxelsAreRefused) {
  HuGrid one;
  one.size = {4, 4, 1};
  one.voxels.assign(16, 100.0f);
  writeImage(*toItkImage(one), dir_ / "one.nii.gz");
  EXPECT_THROW(
      {
        try {
          loadStudy(dir_ / "one.nii.gz");
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("single 2D slice"), std::string::npos) << e.what();
          throw;
        }
      },
      InputError);
  HuGrid nan;
  nan.size = {3, 3, 2};
  nan.voxels.assign(18, 0.0f);
  nan.voxels[4] = std::numeric_limits<float>::quiet_NaN();
  writeImage(*toItkImage(nan), dir_ / "nan.nrrd");
  EXPECT_THROW(loadStudy(dir_ / "nan.nrrd"), InputError);
}

TEST_F(ImageIOTest, LabelMapsMustShareTheGrid) {
  const auto ct = volume();
  LabelGrid labels;
  labels.size = {6, 5, 4};
  labels.frame = gridFrameOf(*ct);
  labels.voxels.assign(120, 0);
  labels.voxels[7] = 3;
  writeImage(*toItkImage(labels), dir_ / "labels.nii.gz");
  const auto loaded = loadLabelMap(dir_ / "labels.nii.gz", ct.GetPointer());
  EXPECT_EQ(loaded->GetBufferPointer()[7], 3);
  labels.size = {6, 5, 3};
  labels.voxels.resize(90);
  writeImage(*toItkImage(labels), dir_ / "small.nii.gz");
  EXPECT_THROW(loadLabelMap(dir_ / "small.nii.gz", ct.GetPointer()), InputError);
}

TEST_F(ImageIOTest, LabelMapsOfAnyStoredTypeLoadAlike) {
  // 16-bit unsigned labels are read as stored; float ones through the checked conversion.
  const auto ct = volume();
  LabelGrid labels;
  labels.size = {6, 5, 4};
  labels.frame = gridFrameOf(*ct);
  HuGrid asFloat;
  asFloat.size = labels.size;
  asFloat.frame = labels.frame;
  for (std::size_t v = 0; v < 120; ++v) {
    labels.voxels.push_back(static_cast<std::uint16_t>(v % 7 == 0 ? 300 + v : v % 3));
    asFloat.voxels.push_back(static_cast<float>(labels.voxels.back()));
  }
  writeImage(*toItkImage(labels), dir_ / "u16.nii.gz");
  writeImage(*toItkImage(asFloat), dir_ / "float.nii.gz");
  const auto a = loadLabelMap(dir_ / "u16.nii.gz", ct.GetPointer());
  const auto b = loadLabelMap(dir_ / "float.nii.gz", ct.GetPointer());
  EXPECT_TRUE(
      std::equal(a->GetBufferPointer(), a->GetBufferPointer() + 120, b->GetBufferPointer()));
  EXPECT_EQ(a->GetBufferPointer()[7], 307);
  EXPECT_LT((gridFrameOf(*a).origin - gridFrameOf(*ct).origin).norm(), 1e-4);
  asFloat.voxels[5] = -3.0f;  // not a label
  writeImage(*toItkImage(asFloat), dir_ / "negative.nii.gz");
  EXPECT_THROW(loadLabelMap(dir_ / "negative.nii.gz", ct.GetPointer()), InputError);
}

TEST_F(ImageIOTest, NeverOverwritesWithAHalfFile) {
  EXPECT_THROW(writeImage(*volume(), dir_ / "no-such-folder" / "ct.nii.gz"), IoError);
  EXPECT_THROW(writeImage(*volume(), dir_ / "ct.mhd"), InputError);
}

TEST(SliceLayout, DetectsUnevenSpacingAndTilt) {
  const Vec3 z(0, 0, 1);
  const SliceLayout even = analyseSliceLayout({{0, 0, 0}, {0, 0, 2}, {0, 0, 4}, {0, 0, 6}}, z);
  EXPECT_FALSE(even.uneven);
  EXPECT_DOUBLE_EQ(even.medianGapMm, 2.0);
  EXPECT_NEAR(even.tiltDegrees, 0.0, 1e-12);
  const SliceLayout gap = analyseSliceLayout({{0, 0, 0}, {0, 0, 2}, {0, 0, 5}, {0, 0, 7}}, z);
  EXPECT_TRUE(gap.uneven);
  EXPECT_DOUBLE_EQ(gap.maxDeviationMm, 1.0);
  const SliceLayout tilted = analyseSliceLayout({{0, 0, 0}, {0, 1, 2}, {0, 2, 4}}, z);
  EXPECT_NEAR(tilted.tiltDegrees, std::atan2(1.0, 2.0) * 180 / M_PI, 1e-9);
}

}  // namespace
}  // namespace fm
