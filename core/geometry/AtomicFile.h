#pragma once
/// @file AtomicFile.h
/// Replace a file all at once or not at all: a crash, a full disk or a refused rename never
/// leaves a half-written mesh under the name the user asked for, nor a stray temporary file.
#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <string_view>
#include <vector>

namespace fm {

struct AtomicWriteOptions {
  /// Files that must never be replaced (the study's inputs). Compared as canonical paths (and as
  /// the same file when both exist), so "./a/../ct.nii" and hard links are recognised too.
  std::vector<std::filesystem::path> protectedPaths;
  /// The low-level write, with ::write's contract. Tests replace it to simulate a full disk.
  std::function<ssize_t(int fd, const void* data, std::size_t size)> write;
};

/// Writes @p bytes to @p target: into a new temporary file in the target's folder, flushed with
/// fsync, then renamed over @p target (atomic on POSIX file systems); the folder is synced after.
/// @throws InputError when @p target is one of options.protectedPaths.
/// @throws IoError naming @p target and the cause (folder missing or unwritable, disk full,
///   target is a folder, ...). The temporary file is removed and an existing @p target is left
///   as it was.
void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes,
                         const AtomicWriteOptions& options = {});

/// Several files replaced together: each is written to a temporary file beside its target and
/// flushed (as writeFileAtomically does), and only commit() renames them into place. A stage
/// that fails throws (as writeFileAtomically) and leaves every target as it was; the temporaries
/// of a set destroyed uncommitted are removed. So a full disk half-way through a run's meshes
/// leaves the folder as it was, not half of a new set beside half of an old one. (The disk must
/// hold the old set and the whole new one at once; a rename refused part-way through commit(),
/// which a full disk does not cause, leaves the files renamed before it in place.)
class AtomicFileSet {
 public:
  AtomicFileSet();
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;
  ~AtomicFileSet();

  /// @throws InputError, IoError as writeFileAtomically (nothing of this target is left).
  void stage(const std::filesystem::path& target, std::string_view bytes,
             const AtomicWriteOptions& options = {});
  /// Renames every staged file over its target, in staging order, and syncs their folders.
  /// @throws IoError on a rename refused (the files renamed before it stay in place).
  void commit();
  std::size_t size() const { return staged_.size(); }

 private:
  struct Staged;
  std::vector<std::unique_ptr<Staged>> staged_;
};

/// Whether @p a and @p b name one file: the same file when both exist (hard links, symlinks),
/// or the same canonical path ("./a/../ct.nii").
bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

/// @throws InputError when @p target names the same file as one of @p protectedPaths.
void refuseProtectedTarget(const std::filesystem::path& target,
                           const std::vector<std::filesystem::path>& protectedPaths);

/// Convenience for text formats: @p write streams the content, which is then written as above.
void writeFileAtomically(const std::filesystem::path& target,
                         const std::function<void(std::ostream&)>& write,
                         const std::vector<std::filesystem::path>& protectedPaths = {});

}  // namespace fm
