#include "core/imaging/FileChecks.h"

#include "core/geometry/Error.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fm {
namespace fs = std::filesystem;
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string quoted(const fs::path& path) {
  return "'" + path.string() + "'";
}

[[noreturn]] void truncated(const fs::path& path, std::uint64_t need, std::uint64_t have) {
  throw InputError(quoted(path) + " is truncated: its header describes " + std::to_string(need) +
                   " bytes of voxels but the file holds only " + std::to_string(have) +
                   "; export the volume again");
}

/// The NIfTI-1 header fields the checks read, at their offsets in the 348-byte header.
struct NiftiHeader {
  std::array<std::uint8_t, 348> bytes{};
  bool swap = false;

  template <typename T>
  T at(std::size_t offset) const {
    T value;
    std::memcpy(&value, bytes.data() + offset, sizeof value);
    if (swap) {
      auto raw = std::bit_cast<std::array<std::uint8_t, sizeof(T)>>(value);
      std::reverse(raw.begin(), raw.end());
      value = std::bit_cast<T>(raw);
    }
    return value;
  }
  float real(std::size_t offset) const { return at<float>(offset); }
};

void requireFinite(const fs::path& path, const NiftiHeader& h, std::size_t from, int count,
                   const char* what) {
  for (int i = 0; i < count; ++i)
    if (!std::isfinite(h.real(from + 4 * static_cast<std::size_t>(i))))
      throw InputError(quoted(path) + " has a NaN or infinite value in its " + what +
                       "; fix the header (or export the volume again)");
}

}  // namespace

void checkNiftiFile(const fs::path& path) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file) return;  // unreadable: ITK says why
  struct Closer {
    gzFile f;
    ~Closer() {
      if (f) gzclose(f);
    }
  } closer{file};
  gzbuffer(file, 1 << 17);
  NiftiHeader h;
  if (gzread(file, h.bytes.data(), h.bytes.size()) != static_cast<int>(h.bytes.size()))
    throw InputError(quoted(path) + " is too short to be a NIfTI file (" +
                     std::string(gzdirect(file) ? "" : "after decompression, ") +
                     "under 348 bytes); export the volume again");
  if (h.at<std::int32_t>(0) != 348) {
    h.swap = true;
    if (h.at<std::int32_t>(0) != 348) return;  // NIfTI-2 or not NIfTI: left to ITK
  }
  // Orientation (the vnl matrix ITK builds from it aborts the process on a NaN), voxel size,
  // scaling.
  if (h.at<std::int16_t>(254) > 0) requireFinite(path, h, 280, 12, "sform orientation (srow)");
  if (h.at<std::int16_t>(252) > 0) requireFinite(path, h, 256, 6, "qform orientation");
  const int dims = h.at<std::int16_t>(40);
  for (int d = 1; d <= std::min(dims, 3); ++d) {
    const float s = h.real(76 + 4 * static_cast<std::size_t>(d));
    if (!std::isfinite(s) || s == 0)
      throw InputError(quoted(path) + " has an invalid voxel spacing (pixdim[" + std::to_string(d) +
                       "] = " + std::to_string(s) + "); fix the header's spacing");
  }
  requireFinite(path, h, 112, 2, "intensity scaling (scl_slope, scl_inter)");

  // The voxels: a single-file NIfTI ("n+1") holds vox_offset + voxels x bitpix / 8 bytes.
  if (std::memcmp(h.bytes.data() + 344, "n+1", 4) != 0) return;
  if (dims < 1 || dims > 7) return;
  std::uint64_t voxels = 1;
  for (int d = 1; d <= dims; ++d) {
    const int n = h.at<std::int16_t>(40 + 2 * static_cast<std::size_t>(d));
    if (n < 1) return;  // ITK refuses it with its own message
    voxels *= static_cast<std::uint64_t>(n);
  }
  const int bitpix = h.at<std::int16_t>(72);
  const float offset = h.real(108);
  if (bitpix <= 0 || !std::isfinite(offset) || offset < 0) return;
  const std::uint64_t need = static_cast<std::uint64_t>(offset) + voxels * (bitpix / 8);
  if (gzdirect(file)) {
    const std::uint64_t have = fs::file_size(path);
    if (have < need) truncated(path, need, have);
    return;
  }
  // Compressed: the whole stream is read, which also checks its CRC and length.
  std::uint64_t have = h.bytes.size();
  std::vector<char> buffer(1 << 20);
  int n = 0;
  while ((n = gzread(file, buffer.data(), static_cast<unsigned>(buffer.size()))) > 0) have += n;
  int error = Z_OK;
  const char* message = gzerror(file, &error);
  if (n < 0 || (error != Z_OK && error != Z_STREAM_END))
    throw InputError(quoted(path) + " is corrupt or truncated: its gzip stream fails (" +
                     std::string(message ? message : "read error") + "); export the volume again");
  const int closed = gzclose(file);
  closer.f = nullptr;
  if (closed != Z_OK)
    throw InputError(quoted(path) +
                     " is truncated: its gzip stream ends early; export the volume again");
  if (have < need) truncated(path, need, have);
}

void checkMetaImageFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;
  std::map<std::string, std::string> fields;  // lower-case key -> value
  std::string line;
  std::uint64_t headerBytes = 0;
  while (std::getline(in, line)) {
    headerBytes += line.size() + 1;
    if (headerBytes > (1 << 20)) break;  // no MetaImage header
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    key.erase(key.find_last_not_of(" \t") + 1);
    value.erase(0, value.find_first_not_of(" \t"));
    while (!value.empty() && (value.back() == '\r' || value.back() == ' ')) value.pop_back();
    key = lower(key);
    fields[key] = value;
    if (key == "elementdatafile") break;
  }
  for (const char* key : {"elementspacing", "elementsize", "offset", "origin", "position",
                          "transformmatrix", "rotation", "orientation", "centerofrotation"}) {
    auto it = fields.find(key);
    if (it == fields.end()) continue;
    std::istringstream values(it->second);
    std::string word;
    while (values >> word) {
      const std::string w = lower(word);
      if (w.find("nan") != std::string::npos || w.find("inf") != std::string::npos)
        throw InputError(quoted(path) + " has a NaN or infinite value in its header ('" +
                         it->first + " = " + it->second + "'); fix the header");
    }
  }
  const auto dataFile = fields.find("elementdatafile");
  const auto dimSize = fields.find("dimsize");
  const auto type = fields.find("elementtype");
  if (dataFile == fields.end())
    throw InputError(quoted(path) +
                     " has no complete MetaImage header (no ElementDataFile line: empty, "
                     "truncated or not a MetaImage file)");
  if (dimSize == fields.end() || type == fields.end()) return;
  if (fields.count("headersize")) return;  // data after a header of its own: left to ITK
  static const std::map<std::string, std::uint64_t> kBytes = {
      {"MET_CHAR", 1},      {"MET_UCHAR", 1},      {"MET_SHORT", 2}, {"MET_USHORT", 2},
      {"MET_INT", 4},       {"MET_UINT", 4},       {"MET_LONG", 4},  {"MET_ULONG", 4},
      {"MET_LONG_LONG", 8}, {"MET_ULONG_LONG", 8}, {"MET_FLOAT", 4}, {"MET_DOUBLE", 8}};
  const auto bytes = kBytes.find(type->second);
  if (bytes == kBytes.end()) return;
  std::uint64_t need = bytes->second;
  {
    std::istringstream sizes(dimSize->second);
    long long n = 0;
    int count = 0;
    while (sizes >> n) {
      if (n < 1)
        throw InputError(quoted(path) + " has DimSize '" + dimSize->second +
                         "' in its header: every size must be a whole number of voxels, 1 or "
                         "more; fix the header");
      need *= static_cast<std::uint64_t>(n);
      ++count;
    }
    if (count == 0) return;
  }
  if (auto c = fields.find("elementnumberofchannels"); c != fields.end()) {
    const long long channels = std::atoll(c->second.c_str());
    if (channels < 1) return;
    need *= static_cast<std::uint64_t>(channels);
  }
  fs::path data = path;
  std::uint64_t start = headerBytes;
  if (dataFile->second != "LOCAL") {
    const std::string& name = dataFile->second;
    if (name.starts_with("LIST") || name.find(' ') != std::string::npos ||
        name.find('%') != std::string::npos)
      return;
    data = fs::path(name).is_absolute() ? fs::path(name) : path.parent_path() / name;
    start = 0;
    std::error_code ec;
    if (!fs::is_regular_file(data, ec)) return;  // ITK names the missing data file
  }
  const std::uint64_t size = fs::file_size(data);
  const std::uint64_t stored = size > start ? size - start : 0;
  const auto compressed = fields.find("compresseddata");
  if (compressed == fields.end() || lower(compressed->second) != "true") {
    if (stored < need) truncated(path, need, stored);
    return;
  }
  // Compressed: the block is inflated to its end (zlib or gzip framing).
  std::ifstream block(data, std::ios::binary);
  block.seekg(static_cast<std::streamoff>(start));
  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) return;
  std::vector<unsigned char> input(1 << 20), output(1 << 20);
  std::uint64_t inflated = 0;
  int status = Z_OK;
  while (status != Z_STREAM_END) {
    block.read(reinterpret_cast<char*>(input.data()), static_cast<std::streamsize>(input.size()));
    const auto got = static_cast<unsigned>(block.gcount());
    if (got == 0) break;
    z.next_in = input.data();
    z.avail_in = got;
    while (z.avail_in > 0 && status != Z_STREAM_END) {
      z.next_out = output.data();
      z.avail_out = static_cast<unsigned>(output.size());
      status = inflate(&z, Z_NO_FLUSH);
      if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR) break;
      inflated += output.size() - z.avail_out;
      if (status == Z_BUF_ERROR && z.avail_in > 0) break;
    }
    if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR) break;
  }
  inflateEnd(&z);
  if (status != Z_STREAM_END)
    throw InputError(quoted(path) + " is corrupt or truncated: its compressed voxel data ends " +
                     "after " + std::to_string(inflated) + " of " + std::to_string(need) +
                     " bytes; export the volume again");
  if (inflated < need) truncated(path, need, inflated);
}

void checkVolumeFile(const fs::path& path) {
  const std::string name = lower(path.filename().string());
  if (name.ends_with(".nii") || name.ends_with(".nii.gz"))
    checkNiftiFile(path);
  else if (name.ends_with(".mha") || name.ends_with(".mhd"))
    checkMetaImageFile(path);
}

}  // namespace fm
