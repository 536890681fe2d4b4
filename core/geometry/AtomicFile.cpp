#include "core/geometry/AtomicFile.h"

#include "core/geometry/Error.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <system_error>

namespace fm {
namespace fs = std::filesystem;

void refuseToOverwrite(const fs::path& target, const std::vector<fs::path>& protectedPaths) {
  std::error_code ec;
  if (!fs::exists(target, ec)) return;
  for (const fs::path& p : protectedPaths) {
    if (fs::exists(p, ec) && fs::equivalent(target, p, ec))
      throw InputError("refusing to overwrite '" + target.string() +
                       "': it is one of the inputs; choose another output path");
  }
}

void writeFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& write,
                         const std::vector<fs::path>& protectedPaths) {
  refuseToOverwrite(path, protectedPaths);
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(folder))
    throw IoError("cannot write '" + path.string() + "': folder '" + folder.string() + "' does not exist");
  std::random_device rd;
  const fs::path tmp = folder / ("." + path.filename().string() + ".part" + std::to_string(rd() % 1000000));
  auto fail = [&](const std::string& why) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw IoError("cannot write '" + path.string() + "': " + why);
  };
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) fail(std::strerror(errno));
    try {
      write(out);
    } catch (...) {
      out.close();
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw;
    }
    out.flush();
    if (!out) fail("write failed (disk full?)");
  }
  // Flush to disk before the rename, so a crash cannot leave an empty file under the final name.
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    fail(why);
  }
  ::close(fd);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) fail(ec.message());
}

}  // namespace fm
