#include "tests/fuzz/WorkspaceHarness.h"

#include "core/geometry/Error.h"
#include "core/pipeline/Parameters.h"
#include "ui/Workspace.h"

#include <sys/mman.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace fm::fuzz {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw InvariantViolation(what);
}

/// loadWorkspace() takes a path: the bytes go into an in-memory file (no disk traffic per run),
/// reopened through /proc. One per process, rewritten for every input.
class MemoryFile {
 public:
  MemoryFile() : fd_(memfd_create("fragmesh-workspace", 0)) {
    if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "memfd_create");
  }
  ~MemoryFile() { close(fd_); }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;

  std::filesystem::path write(std::span<const std::uint8_t> bytes) {
    if (ftruncate(fd_, 0) != 0 ||
        pwrite(fd_, bytes.data(), bytes.size(), 0) != static_cast<ssize_t>(bytes.size()))
      throw std::system_error(errno, std::generic_category(), "writing the memory file");
    return "/proc/self/fd/" + std::to_string(fd_);
  }

 private:
  int fd_;
};

/// Where saveWorkspace() writes the round trip: a folder of its own (it writes a temporary file
/// beside the target and renames it), removed at exit.
class ScratchFolder {
 public:
  ScratchFolder()
      : path_(std::filesystem::temp_directory_path() /
              ("fragmesh-fuzz-workspace-" + std::to_string(getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

void checkRanges(const ui::Workspace& w) {
  for (const Parameter& p : parameters()) {
    const double v = p.get(w.options);
    require(v >= p.min && v <= p.max,
            std::string(p.key) + " loaded as " + std::to_string(v) + ", outside its range");
  }
}

void checkSame(const ui::Workspace& a, const ui::Workspace& b) {
  require(a.input == b.input && a.labels == b.labels, "input or labels changed on a round trip");
  require(a.layers == b.layers, "layers changed on a round trip");
  require(a.coneLevel == b.coneLevel, "cone_level changed on a round trip");
  for (const Parameter& p : parameters())
    require(p.get(a.options) == p.get(b.options),
            std::string(p.key) + " changed on a round trip: " + std::to_string(p.get(a.options)) +
                " -> " + std::to_string(p.get(b.options)));
  require(a.camera.has_value() == b.camera.has_value(), "the camera was lost on a round trip");
  if (a.camera)
    require(a.camera->position == b.camera->position &&
                a.camera->focalPoint == b.camera->focalPoint &&
                a.camera->viewUp == b.camera->viewUp && a.camera->viewAngle == b.camera->viewAngle,
            "the camera changed on a round trip");
}

}  // namespace

Outcome loadWorkspaceBytes(std::span<const std::uint8_t> bytes) {
  static MemoryFile file;
  static ScratchFolder scratch;
  ui::Workspace loaded;
  try {
    loaded = ui::loadWorkspace(file.write(bytes));
  } catch (const Error&) {
    return Outcome::Rejected;
  }
  checkRanges(loaded);
  // What the viewer saves it must be able to open again, unchanged.
  const std::filesystem::path saved = scratch.path() / "workspace.json";
  try {
    ui::saveWorkspace(loaded, saved);
    checkSame(loaded, ui::loadWorkspace(saved));
  } catch (const Error& e) {
    throw InvariantViolation(std::string("a loaded workspace does not save and load again: ") +
                             e.what());
  }
  return Outcome::Accepted;
}

}  // namespace fm::fuzz
