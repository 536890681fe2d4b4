#include "core/imaging/DicomSeriesReader.h"

#include "core/geometry/Error.h"
#include "core/imaging/MemoryGuard.h"

#include <itkGDCMImageIO.h>
#include <itkGDCMSeriesFileNames.h>
#include <itkImageSeriesReader.h>
#include <itkMetaDataObject.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <sstream>
#include <thread>

namespace fm {
namespace fs = std::filesystem;

namespace {

std::string tag(const itk::MetaDataDictionary& dict, const std::string& key) {
  std::string value;
  itk::ExposeMetaData<std::string>(dict, key, value);
  while (!value.empty() && (value.back() == ' ' || value.back() == '\0')) value.pop_back();
  return value;
}

std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, '\\')) {
    try {
      out.push_back(std::stod(item));
    } catch (const std::exception&) {
      return {};
    }
  }
  return out;
}

itk::GDCMImageIO::Pointer headerOf(const std::string& file) {
  auto io = itk::GDCMImageIO::New();
  io->SetFileName(file);
  io->ReadImageInformation();
  return io;
}

/// Whether @p work kills the process: it is run in a child process first. Debian's GDCM is built
/// with its assertions on, and some damaged files (a "DICM" marker with nothing after it, a file
/// cut inside its first elements) make its reader abort the whole program instead of failing.
/// A child that cannot be started, or that is still running after a minute (a lock held by
/// another thread at the fork), gives false: the work then runs in-process as before.
bool crashesInAChild(const std::function<void()>& work) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return false;
  if (pid == 0) {
    if (const int null = ::open("/dev/null", O_WRONLY); null >= 0) ::dup2(null, STDERR_FILENO);
    try {
      work();
    } catch (...) {
    }
    ::_exit(0);
  }
  int status = 0;
  auto pause = std::chrono::microseconds(200);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return false;
    }
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(20000));
  }
  return WIFSIGNALED(status);
}

/// Refuses a folder holding a file that makes GDCM abort, naming the files.
void refuseFilesThatCrashGdcm(const fs::path& folder) {
  const auto scan = [&folder] {
    auto names = itk::GDCMSeriesFileNames::New();
    names->SetUseSeriesDetails(true);
    names->SetDirectory(folder.string());
    for (const std::string& uid : names->GetSeriesUIDs()) names->GetFileNames(uid);
  };
  if (!crashesInAChild(scan)) return;
  std::vector<std::string> bad;
  for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
    if (!e.is_regular_file()) continue;
    const std::string file = e.path().string();
    if (crashesInAChild([&file] {
          auto io = itk::GDCMImageIO::New();
          if (!io->CanReadFile(file.c_str())) return;
          io->SetFileName(file);
          io->ReadImageInformation();
        }))
      bad.push_back(e.path().filename().string());
  }
  std::string names;
  for (std::size_t i = 0; i < bad.size() && i < 3; ++i) names += (i ? ", '" : "'") + bad[i] + "'";
  if (bad.size() > 3) names += " and " + std::to_string(bad.size() - 3) + " more";
  throw InputError("folder '" + folder.string() + "' holds " +
                   (bad.empty() ? std::string("a damaged DICOM file")
                                : std::to_string(bad.size()) + " damaged DICOM file" +
                                      (bad.size() > 1 ? "s (" : " (") + names + ")") +
                   " that the DICOM library cannot read (truncated?); remove or replace " +
                   (bad.size() == 1 ? "it" : "them") + " and open the folder again");
}

}  // namespace

std::vector<DicomSeries> listDicomSeries(const fs::path& folder) {
  if (!fs::is_directory(folder)) throw InputError("'" + folder.string() + "' is not a folder");
  refuseFilesThatCrashGdcm(folder);
  auto names = itk::GDCMSeriesFileNames::New();
  names->SetUseSeriesDetails(true);  // split a series that mixes orientations or sizes
  names->SetDirectory(folder.string());
  std::vector<DicomSeries> all;
  for (const std::string& uid : names->GetSeriesUIDs()) {
    DicomSeries s;
    s.uid = uid;
    s.files = names->GetFileNames(uid);
    if (s.files.empty()) continue;
    try {
      auto io = headerOf(s.files.front());
      const auto& dict = io->GetMetaDataDictionary();
      s.description = tag(dict, "0008|103e");
      s.modality = tag(dict, "0008|0060");
    } catch (const itk::ExceptionObject&) {
      continue;  // listed by the scanner but unreadable: not a usable series
    }
    all.push_back(std::move(s));
  }
  if (all.empty())
    throw InputError("folder '" + folder.string() +
                     "' holds no readable DICOM image; give the folder of one CT series");
  std::stable_sort(all.begin(), all.end(), [](const DicomSeries& a, const DicomSeries& b) {
    return a.files.size() > b.files.size();
  });
  return all;
}

SliceLayout analyseSliceLayout(const std::vector<Vec3>& positions, const Vec3& normal) {
  SliceLayout layout;
  if (positions.size() < 2) return layout;
  std::vector<double> gaps;
  for (std::size_t i = 1; i < positions.size(); ++i)
    gaps.push_back((positions[i] - positions[i - 1]).dot(normal));
  std::vector<double> sorted = gaps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  layout.medianGapMm = sorted[sorted.size() / 2];
  for (double g : gaps)
    layout.maxDeviationMm = std::max(layout.maxDeviationMm, std::abs(g - layout.medianGapMm));
  layout.uneven = layout.maxDeviationMm > std::max(0.01, 0.01 * std::abs(layout.medianGapMm));
  const Vec3 axis = positions.back() - positions.front();
  const double along = std::abs(axis.dot(normal));
  const double across = (axis - axis.dot(normal) * normal).norm();
  layout.tiltDegrees = std::atan2(across, along) * 180.0 / std::numbers::pi;
  return layout;
}

namespace {

/// Rebuilds the volume on evenly spaced slices by linear interpolation between the two original
/// slices around each new position.
HuImage::Pointer resampleEvenly(const HuImage& in, const std::vector<double>& depth, double gap) {
  const auto size = in.GetLargestPossibleRegion().GetSize();
  const double span = depth.back() - depth.front();
  const auto slices = static_cast<std::size_t>(std::lround(span / gap)) + 1;
  auto out = HuImage::New();
  HuImage::SizeType outSize = size;
  outSize[2] = slices;
  out->SetRegions(outSize);
  out->SetOrigin(in.GetOrigin());
  out->SetDirection(in.GetDirection());
  auto spacing = in.GetSpacing();
  spacing[2] = span / static_cast<double>(slices - 1);
  out->SetSpacing(spacing);
  out->Allocate();
  const std::size_t plane = size[0] * size[1];
  const float* src = in.GetBufferPointer();
  float* dst = out->GetBufferPointer();
  std::size_t below = 0;
  for (std::size_t k = 0; k < slices; ++k) {
    const double t = depth.front() + spacing[2] * static_cast<double>(k);
    while (below + 2 < depth.size() && depth[below + 1] <= t) ++below;
    const double w = std::clamp((t - depth[below]) / (depth[below + 1] - depth[below]), 0.0, 1.0);
    const float* a = src + below * plane;
    const float* b = src + (below + 1) * plane;
    for (std::size_t i = 0; i < plane; ++i)
      dst[k * plane + i] = static_cast<float>((1 - w) * a[i] + w * b[i]);
  }
  return out;
}

}  // namespace

Study readDicomStudy(const fs::path& folder, const LoadOptions& options) {
  Study study;
  study.source = folder;
  study.allSeries = listDicomSeries(folder);
  const DicomSeries* chosen = &study.allSeries.front();
  if (options.seriesUid) {
    chosen = nullptr;
    for (const DicomSeries& s : study.allSeries) {
      if (s.uid == *options.seriesUid || s.uid.starts_with(*options.seriesUid)) {
        chosen = &s;
        break;
      }
    }
    if (!chosen) {
      std::ostringstream msg;
      msg << "folder '" << folder.string() << "' has no series '" << *options.seriesUid
          << "'; it holds:";
      for (const DicomSeries& s : study.allSeries)
        msg << "\n  " << s.uid << " (" << s.files.size() << " files)";
      throw InputError(msg.str());
    }
  }
  if (chosen->files.size() < 2)
    throw InputError("DICOM series " + chosen->uid + " in '" + folder.string() +
                     "' is a single slice; FragMesh needs a 3D CT series (at least 2 slices)");
  study.seriesUid = chosen->uid;
  study.seriesDescription = chosen->description;

  auto first = headerOf(chosen->files.front());
  checkMemory(static_cast<std::uint64_t>(first->GetDimensions(0)) * first->GetDimensions(1) *
                  chosen->files.size() * sizeof(float),
              options.maxBytes, folder.string());

  auto io = itk::GDCMImageIO::New();
  auto reader = itk::ImageSeriesReader<HuImage>::New();
  reader->SetImageIO(io);
  reader->SetFileNames(chosen->files);
  try {
    reader->Update();  // GDCMImageIO applies RescaleSlope/Intercept: the values are HU
  } catch (const itk::ExceptionObject& e) {
    throw InputError("DICOM series " + chosen->uid + " in '" + folder.string() +
                     "' could not be decoded (corrupt file or unsupported transfer syntax): " +
                     e.GetDescription());
  }
  HuImage::Pointer ct = reader->GetOutput();
  ct->DisconnectPipeline();

  // Slice positions, to detect uneven spacing and gantry tilt (ITK assumes an even stack).
  const auto* dicts = reader->GetMetaDataDictionaryArray();
  std::vector<Vec3> positions;
  for (const auto* dict : *dicts) {
    const auto ipp = numbers(tag(*dict, "0020|0032"));
    if (ipp.size() != 3) break;
    positions.emplace_back(ipp[0], ipp[1], ipp[2]);
  }
  if (positions.size() == chosen->files.size()) {
    const Vec3 normal = gridFrameOf(*ct).sliceNormal();
    const SliceLayout layout = analyseSliceLayout(positions, normal);
    if (layout.tiltDegrees > 0.5) {
      std::ostringstream msg;
      msg.precision(3);
      msg << "DICOM series " << chosen->uid << " was acquired with a gantry tilt of "
          << layout.tiltDegrees << " degrees; its voxels are sheared. Correct the tilt first "
          << "(e.g. 3D Slicer's DICOM import with 'Acquisition geometry regularization') and load "
             "the result";
      throw InputError(msg.str());
    }
    std::vector<double> depth;
    for (const Vec3& p : positions) depth.push_back((p - positions.front()).dot(normal));
    for (std::size_t i = 1; i < depth.size(); ++i)
      if (depth[i] - depth[i - 1] <= 1e-6)
        throw InputError("DICOM series " + chosen->uid + " has two slices at the same position (" +
                         std::to_string(depth[i]) + " mm); remove the duplicate files");
    // Keep the exact first position as the origin and an exact mean spacing.
    HuImage::PointType origin;
    for (int d = 0; d < 3; ++d) origin[d] = positions.front()[d];
    ct->SetOrigin(origin);
    if (layout.uneven) {
      ct = resampleEvenly(*ct, depth, layout.medianGapMm);
      study.resampled = true;
      std::ostringstream note;
      note << "slice spacing was uneven (gaps deviate up to " << layout.maxDeviationMm
           << " mm from " << layout.medianGapMm << " mm); resampled linearly to "
           << ct->GetSpacing()[2] << " mm";
      study.note = note.str();
    } else {
      auto spacing = ct->GetSpacing();
      spacing[2] = depth.back() / static_cast<double>(depth.size() - 1);
      ct->SetSpacing(spacing);
    }
  }
  study.ct = ct;
  return study;
}

}  // namespace fm
