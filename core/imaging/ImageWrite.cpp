#include "core/imaging/ImageWrite.h"

#include "core/geometry/Error.h"
#include "core/imaging/FileChecks.h"
#include "core/imaging/ImageIO.h"

#include <itkImageFileWriter.h>

#include <random>
#include <system_error>

namespace fm {
namespace fs = std::filesystem;
namespace {

template <typename Image>
void writeAtomically(const Image& image, const fs::path& path) {
  registerImageIo();
  checkImageTarget(path);
  const std::string name = path.filename().string();
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  // The temporary keeps the final extension: ITK picks the format from it.
  const auto dot = name.find('.');
  const std::string stem = name.substr(0, dot),
                    ext = dot == std::string::npos ? "" : name.substr(dot);
  std::random_device rd;
  const fs::path tmp = folder / ("." + stem + ".part" + std::to_string(rd() % 1000000) + ext);
  auto writer = itk::ImageFileWriter<Image>::New();
  writer->SetInput(&image);
  writer->SetFileName(tmp.string());
  writer->SetUseCompression(ext.ends_with(".gz") || ext == ".mha" || ext == ".nrrd");
  try {
    writer->Update();
  } catch (const itk::ExceptionObject& e) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw IoError("cannot write '" + path.string() + "': " + e.GetDescription());
  }
  // ITK's NIfTI and MetaImage writers do not report a short write (a full disk): the file
  // written is read back for what its header promises before it may replace anything.
  try {
    checkVolumeFile(tmp);
  } catch (const InputError&) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw IoError("cannot write '" + path.string() +
                  "': the file came out incomplete (is the disk full?); nothing was replaced");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError("cannot write '" + path.string() + "': " + ec.message());
  }
}

}  // namespace

void checkImageTarget(const fs::path& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".mhd")
    throw InputError("'" + path.string() +
                     "': write .mha instead of .mhd (one file, written atomically)");
  if (ext != ".nii" && ext != ".nii.gz" && ext != ".nrrd" && ext != ".mha")
    throw InputError("cannot write the volume '" + path.string() +
                     "': name it .nii.gz, .nii, .nrrd or .mha (the format follows the "
                     "extension)");
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(folder))
    throw IoError("cannot write '" + path.string() + "': folder '" + folder.string() +
                  "' does not exist");
  if (fs::is_directory(path)) throw IoError("cannot write '" + path.string() + "': it is a folder");
}

void writeImage(const HuImage& image, const fs::path& path) {
  writeAtomically(image, path);
}
void writeImage(const LabelImage& image, const fs::path& path) {
  writeAtomically(image, path);
}

}  // namespace fm
