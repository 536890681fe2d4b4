#include "core/geometry/AtomicFile.h"

#include "core/geometry/Error.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>
#include <string>
#include <system_error>

namespace fm {
namespace {

namespace fs = std::filesystem;

std::string describe(int error) {
  switch (error) {
    case ENOSPC:
      return "the disk is full (" + std::string(std::strerror(error)) + ")";
    case EDQUOT:
      return "the disk quota is exceeded (" + std::string(std::strerror(error)) + ")";
    case EFBIG:
      return "the file would be larger than this file system or the process's file size limit "
             "allows (" +
             std::string(std::strerror(error)) + "): free space, or write elsewhere";
    case EACCES:
    case EPERM:
      return "permission denied: choose a folder you can write to";
    case EROFS:
      return "the file system is read-only";
    case ENOENT:
      return "the folder does not exist";
    case ENOTDIR:
      return "a part of the path is not a folder";
    case EISDIR:
      return "a folder of that name exists";
    default:
      return std::strerror(error);
  }
}

[[noreturn]] void fail(const fs::path& target, const std::string& what, int error) {
  throw IoError("cannot write " + target.string() + ": " + what + ": " + describe(error));
}

fs::path canonicalOrSelf(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? p.lexically_normal() : c;
}

// Owns the temporary file until it has been renamed into place.
class TempFile {
 public:
  TempFile(const fs::path& target) : target_(target) {
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string pattern = (folder / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
    fd_ = ::mkostemp(pattern.data(), O_CLOEXEC);
    if (fd_ < 0) fail(target, "cannot create a file in folder " + folder.string(), errno);
    path_ = pattern;
    // mkstemp creates the file private; a mesh is meant to be shared like any document.
    ::fchmod(fd_, 0644);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!path_.empty()) ::unlink(path_.c_str());
  }

  int fd() const { return fd_; }

  void closeOrThrow() {
    const int fd = fd_;
    fd_ = -1;
    if (::fsync(fd) != 0) {
      const int error = errno;
      ::close(fd);
      fail(target_, "cannot flush the data to disk", error);
    }
    if (::close(fd) != 0) fail(target_, "cannot finish writing", errno);
  }

  void renameOrThrow() {
    if (::rename(path_.c_str(), target_.c_str()) != 0) {
      fail(target_, "cannot replace the file", errno);
    }
    path_.clear();
  }

 private:
  fs::path target_;
  fs::path path_;
  int fd_ = -1;
};

void syncFolder(const fs::path& target) {
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // the rename is done; a folder that cannot be synced costs durability only
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

bool sameFile(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return (fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec)) ||
         canonicalOrSelf(a) == canonicalOrSelf(b);
}

void refuseProtectedTarget(const fs::path& target, const std::vector<fs::path>& protectedPaths) {
  for (const fs::path& p : protectedPaths) {
    if (sameFile(target, p)) {
      throw InputError("refusing to write " + target.string() + ": it is the input file " +
                       p.string() + "; choose another output name");
    }
  }
}

namespace {

/// @p bytes in a new temporary file beside @p target, flushed and closed, not yet renamed.
std::unique_ptr<TempFile> writeTemporary(const fs::path& target, std::string_view bytes,
                                         const AtomicWriteOptions& options) {
  refuseProtectedTarget(target, options.protectedPaths);
  auto temp = std::make_unique<TempFile>(target);
  const auto write = options.write ? options.write : [](int fd, const void* data, std::size_t n) {
    return ::write(fd, data, n);
  };
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = write(temp->fd(), bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(target, "writing failed", errno);
    if (n == 0) fail(target, "writing failed", ENOSPC);  // no progress: the device is full
    done += static_cast<std::size_t>(n);
  }
  temp->closeOrThrow();
  return temp;
}

}  // namespace

void writeFileAtomically(const fs::path& target, std::string_view bytes,
                         const AtomicWriteOptions& options) {
  writeTemporary(target, bytes, options)->renameOrThrow();
  syncFolder(target);
}

struct AtomicFileSet::Staged {
  fs::path target;
  std::unique_ptr<TempFile> temp;
};

AtomicFileSet::AtomicFileSet() = default;
AtomicFileSet::~AtomicFileSet() = default;  // each uncommitted TempFile unlinks itself

void AtomicFileSet::stage(const fs::path& target, std::string_view bytes,
                          const AtomicWriteOptions& options) {
  auto temp = writeTemporary(target, bytes, options);
  staged_.push_back(std::make_unique<Staged>(Staged{target, std::move(temp)}));
}

void AtomicFileSet::commit() {
  // Renamed first, then each folder synced once (syncFolder takes a file in it).
  std::vector<fs::path> folders, inFolder;
  for (const auto& s : staged_) {
    s->temp->renameOrThrow();
    if (std::find(folders.begin(), folders.end(), s->target.parent_path()) == folders.end()) {
      folders.push_back(s->target.parent_path());
      inFolder.push_back(s->target);
    }
  }
  for (const fs::path& file : inFolder) syncFolder(file);
  staged_.clear();
}

void writeFileAtomically(const fs::path& target, const std::function<void(std::ostream&)>& write,
                         const std::vector<fs::path>& protectedPaths) {
  std::ostringstream content;
  write(content);
  AtomicWriteOptions options;
  options.protectedPaths = protectedPaths;
  writeFileAtomically(target, content.str(), options);
}

}  // namespace fm
