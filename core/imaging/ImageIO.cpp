#include "core/imaging/ImageIO.h"

#include "core/geometry/Contours.h"
#include "core/geometry/Error.h"
#include "core/imaging/DicomSeriesReader.h"
#include "core/imaging/FileChecks.h"
#include "core/imaging/MemoryGuard.h"

#include <itkGDCMImageIOFactory.h>
#include <itkImageFileReader.h>
#include <itkImageIOFactory.h>
#include <itkImageRegionConstIterator.h>
#include <itkImageRegionIterator.h>
#include <itkMetaImageIOFactory.h>
#include <itkMinimumMaximumImageCalculator.h>
#include <itkNiftiImageIOFactory.h>
#include <itkNrrdImageIOFactory.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <mutex>
#include <sstream>

namespace fm {
namespace fs = std::filesystem;

void registerImageIo() {
  static std::once_flag once;
  std::call_once(once, [] {
    itk::GDCMImageIOFactory::RegisterOneFactory();
    itk::NiftiImageIOFactory::RegisterOneFactory();
    itk::NrrdImageIOFactory::RegisterOneFactory();
    itk::MetaImageIOFactory::RegisterOneFactory();
  });
}

std::string lowerExtension(const fs::path& path) {
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (name.ends_with(".nii.gz")) return ".nii.gz";
  const auto dot = name.rfind('.');
  return dot == std::string::npos ? std::string() : name.substr(dot);
}

namespace {

/// NRRD allows "nan" for an unknown spacing, which ITK silently replaces by 1 mm: refuse it, since
/// every length FragMesh reports would be wrong.
void refuseUnknownNrrdSpacing(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && !line.empty()) {
    std::string lower = line;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if ((lower.starts_with("spacings:") || lower.starts_with("space directions:")) &&
        lower.find("nan") != std::string::npos)
      throw InputError("'" + path.string() +
                       "' has an unknown (NaN) voxel spacing in its header ('" + line +
                       "'); set the real spacing in mm");
  }
}

/// Reads the header only, so bad geometry and oversized volumes are refused before allocation.
itk::ImageIOBase::Pointer readHeader(const fs::path& path) {
  registerImageIo();
  const std::string ext = lowerExtension(path);
  static const std::vector<std::string> known = {".nii", ".nii.gz", ".nrrd", ".nhdr",
                                                 ".mha", ".mhd",    ".dcm"};
  if (std::find(known.begin(), known.end(), ext) == known.end())
    throw InputError("'" + path.string() + "' is not a supported volume file (extension '" + ext +
                     "'); give a DICOM folder or a .nii, .nii.gz, .nrrd, .nhdr, .mha or .mhd file");
  checkVolumeFile(path);  // before ITK: it aborts on a NaN orientation, accepts a short file
  itk::ImageIOBase::Pointer io = itk::ImageIOFactory::CreateImageIO(
      path.c_str(), itk::ImageIOFactory::IOFileModeEnum::ReadMode);
  if (!io)
    throw InputError("'" + path.string() + "' could not be read as " + ext +
                     " (the file is corrupt, truncated or not of that format)");
  if (ext == ".nrrd" || ext == ".nhdr") refuseUnknownNrrdSpacing(path);
  io->SetFileName(path.string());
  try {
    io->ReadImageInformation();
  } catch (const itk::ExceptionObject& e) {
    throw InputError("'" + path.string() + "' has an unreadable header: " + e.GetDescription());
  }
  return io;
}

void checkGeometry(const itk::ImageIOBase& io, const fs::path& path) {
  const unsigned dims = io.GetNumberOfDimensions();
  if (dims < 3 || (dims >= 3 && io.GetDimensions(2) <= 1))
    throw InputError("'" + path.string() +
                     "' is a single 2D slice; FragMesh needs a 3D CT volume "
                     "(at least 2 slices)");
  if (dims > 3 && io.GetDimensions(3) > 1)
    throw InputError("'" + path.string() + "' is a " + std::to_string(dims) +
                     "D image (a time series?); give one 3D CT volume");
  if (io.GetNumberOfComponents() != 1)
    throw InputError("'" + path.string() + "' has " + std::to_string(io.GetNumberOfComponents()) +
                     " components per voxel (colour?); a CT volume has one");
  for (unsigned d = 0; d < 3; ++d) {
    const double s = io.GetSpacing(d);
    if (!std::isfinite(s) || s <= 0)
      throw InputError("'" + path.string() + "' has an invalid voxel spacing (" +
                       std::to_string(s) + " mm along axis " + std::to_string(d) +
                       "); fix the header's spacing");
    if (s < kMinSpacingMm || s > kMaxSpacingMm) {
      std::ostringstream msg;
      msg << "'" << path.string() << "' has a voxel spacing of " << s << " mm along axis " << d
          << ", outside any CT's (" << kMinSpacingMm << " to " << kMaxSpacingMm
          << " mm); fix the header's spacing (in mm)";
      throw InputError(msg.str());
    }
  }
  Eigen::Matrix3d dir;
  for (unsigned c = 0; c < 3; ++c) {
    const std::vector<double> col = io.GetDirection(c);
    for (unsigned r = 0; r < 3; ++r) dir(r, c) = r < col.size() ? col[r] : (r == c);
  }
  if (!dir.allFinite() ||
      ((dir.transpose() * dir) - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-4)
    throw InputError("'" + path.string() +
                     "' has a non-orthogonal direction matrix (sheared grid); "
                     "resample it to an orthogonal grid first");
}

/// Volumes with NaN or infinite voxels cannot be thresholded honestly: refuse them.
void checkFinite(const HuImage& image, const fs::path& path) {
  std::size_t bad = 0;
  itk::ImageRegionConstIterator<HuImage> it(&image, image.GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it) bad += !std::isfinite(it.Get());
  if (bad)
    throw InputError("'" + path.string() + "' holds " + std::to_string(bad) +
                     " NaN or infinite voxels; repair or re-export the volume");
}

/// @p io: the header, when the caller has read it already (each read checks the whole file).
template <typename Image>
typename Image::Pointer readVolume(const fs::path& path, const LoadOptions& options,
                                   itk::ImageIOBase::Pointer io = nullptr) {
  if (!fs::exists(path)) throw InputError("'" + path.string() + "' does not exist");
  if (!fs::is_regular_file(path)) throw InputError("'" + path.string() + "' is not a regular file");
  if (!io) io = readHeader(path);
  checkGeometry(*io, path);
  std::uint64_t voxels = 1;
  for (unsigned d = 0; d < 3; ++d) voxels *= io->GetDimensions(d);
  checkMemory(voxels * sizeof(typename Image::PixelType), options.maxBytes, path.string());
  // A header promising more voxels than the file holds was refused by readHeader's file checks.
  auto reader = itk::ImageFileReader<Image>::New();
  reader->SetFileName(path.string());
  reader->SetImageIO(io);
  try {
    reader->Update();
  } catch (const itk::ExceptionObject& e) {
    throw InputError("'" + path.string() +
                     "' could not be read (truncated or corrupt?): " + e.GetDescription());
  }
  typename Image::Pointer image = reader->GetOutput();
  image->DisconnectPipeline();
  return image;
}

}  // namespace

std::pair<float, float> valueRange(const HuImage& image) {
  auto calc = itk::MinimumMaximumImageCalculator<HuImage>::New();
  calc->SetImage(&image);
  // The whole grid: a pipeline leaves the image's requested region narrowed to what it last
  // read (the patella's range came out -77 HU instead of -1089).
  calc->SetRegion(image.GetLargestPossibleRegion());
  calc->Compute();
  return {calc->GetMinimum(), calc->GetMaximum()};
}

Study loadStudy(const fs::path& path, const LoadOptions& options) {
  registerImageIo();
  if (!fs::exists(path))
    throw InputError("'" + path.string() +
                     "' does not exist; give a DICOM folder or a volume file");
  if (fs::is_directory(path)) return readDicomStudy(path, options);
  if (lowerExtension(path) == ".dcm") return readDicomStudy(path.parent_path(), options);
  Study study;
  study.source = path;
  study.ct = readVolume<HuImage>(path, options);
  checkFinite(*study.ct, path);
  return study;
}

namespace {

/// Refuses a label map that is not on @p reference's grid.
template <typename Image>
void checkSameGrid(const Image& labels, const HuImage& reference, const fs::path& path) {
  const auto a = gridFrameOf(labels), b = gridFrameOf(reference);
  const auto sa = labels.GetLargestPossibleRegion().GetSize(),
             sb = reference.GetLargestPossibleRegion().GetSize();
  const double tol = 1e-3 * b.spacing.minCoeff();
  if (sa != sb || (a.spacing - b.spacing).cwiseAbs().maxCoeff() > tol ||
      (a.origin - b.origin).cwiseAbs().maxCoeff() > tol ||
      (a.direction - b.direction).cwiseAbs().maxCoeff() > 1e-4) {
    std::ostringstream msg;
    msg << "label map '" << path.string() << "' is not on the CT's grid (labels " << sa[0] << "x"
        << sa[1] << "x" << sa[2] << ", CT " << sb[0] << "x" << sb[1] << "x" << sb[2]
        << ", or a different spacing/origin/orientation); resample it onto the CT first";
    throw InputError(msg.str());
  }
}

}  // namespace

std::vector<fs::path> inputFiles(const fs::path& path, const Study* study,
                                 const fs::path& alongside) {
  std::vector<fs::path> files = alongside.empty() ? std::vector<fs::path>{} : inputFiles(alongside);
  files.push_back(path);
  if (study)
    for (const DicomSeries& series : study->allSeries)
      files.insert(files.end(), series.files.begin(), series.files.end());
  const std::string ext = lowerExtension(path);
  if ((ext == ".mhd" || ext == ".nhdr") && fs::is_regular_file(path)) {
    // The header's one data file ("ElementDataFile = x.raw", "data file: x.raw"); LOCAL data,
    // file lists and patterns name no single file.
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
      const bool meta = line.starts_with("ElementDataFile"),
                 nrrd = line.starts_with("data file:") || line.starts_with("datafile:");
      if (!meta && !nrrd) continue;
      std::string name = line.substr(line.find(meta ? '=' : ':') + 1);
      name.erase(0, name.find_first_not_of(" \t"));
      while (!name.empty() && (name.back() == ' ' || name.back() == '\r')) name.pop_back();
      if (!name.empty() && name != "LOCAL" && name.find(' ') == std::string::npos &&
          name.find('%') == std::string::npos && !name.starts_with("LIST"))
        files.push_back(fs::path(name).is_absolute() ? fs::path(name) : path.parent_path() / name);
      break;
    }
  }
  return files;
}

LabelImage::Pointer loadLabelMap(const fs::path& path, const HuImage* reference) {
  // Labels stored as 8- or 16-bit unsigned integers are read as they are: every value is a
  // label. Any other type goes through float and is checked voxel by voxel, at twice the
  // memory of the label image (a 320 M-voxel map: 1.2 GiB more at the study's peak).
  itk::ImageIOBase::Pointer header;
  if (fs::is_regular_file(path)) {
    header = readHeader(path);
    const itk::IOComponentEnum type = header->GetComponentType();
    if (type == itk::IOComponentEnum::UCHAR || type == itk::IOComponentEnum::USHORT) {
      LabelImage::Pointer labels = readVolume<LabelImage>(path, {}, header);
      if (reference) checkSameGrid(*labels, *reference, path);
      return labels;
    }
  }
  using FloatImage = itk::Image<float, 3>;
  FloatImage::Pointer raw = readVolume<FloatImage>(path, {}, header);
  if (reference) checkSameGrid(*raw, *reference, path);
  auto labels = LabelImage::New();
  labels->CopyInformation(raw);
  labels->SetRegions(raw->GetLargestPossibleRegion());
  labels->Allocate();
  itk::ImageRegionConstIterator<FloatImage> in(raw, raw->GetLargestPossibleRegion());
  itk::ImageRegionIterator<LabelImage> out(labels, labels->GetLargestPossibleRegion());
  for (; !in.IsAtEnd(); ++in, ++out) {
    const float v = in.Get();
    if (!std::isfinite(v) || v < -0.5f || v > 65535.5f)
      throw InputError("label map '" + path.string() + "' holds a value (" + std::to_string(v) +
                       ") that is not a label 0..65535");
    out.Set(static_cast<std::uint16_t>(std::lround(v)));
  }
  return labels;
}

}  // namespace fm
