#include "roughsphere/datasets/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "roughsphere/datasets/data_error.hpp"

namespace roughsphere::datasets {
namespace fs = std::filesystem;
namespace {

std::string exists_message() {
  return "file exists; not overwritten (pass --force to replace it)";
}

// Flushes the temporary file's data to the disk before it replaces anything, so that a crash
// right after the rename cannot leave an empty file under the target's name.
void sync_file(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void write_atomically(const fs::path& path, Overwrite overwrite,
                      const std::function<void(const fs::path& temporary)>& write) {
  const std::string target = path.string();
  if (overwrite == Overwrite::refuse && fs::exists(path)) throw DataError(target, 0, exists_message());
  if (fs::exists(path) && fs::is_directory(path))
    throw DataError(target, 0, "is a directory, not a file");
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(dir))
    throw DataError(target, 0, "directory '" + dir.string() + "' does not exist");
  // Checked up front so the message names the folder and the reason, not a temporary file.
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw DataError(target, 0, "cannot write in the folder '" + dir.string() + "': " + std::strerror(errno));

  const fs::path temporary =
      dir / ("." + path.filename().string() + "." + std::to_string(::getpid()) + ".tmp");
  std::error_code ignored;
  try {
    write(temporary);
    sync_file(temporary);
    if (overwrite == Overwrite::refuse) {
      // link(2) fails with EEXIST when the target appeared meanwhile: no race overwrites it.
      if (::link(temporary.c_str(), path.c_str()) == 0) {
        fs::remove(temporary, ignored);
      } else {
        const int err = errno;
        if (err == EEXIST) throw DataError(target, 0, exists_message());
        // A file system without hard links: fall back to check-then-rename.
        if (err != EPERM && err != EOPNOTSUPP && err != ENOSYS)
          throw DataError(target, 0, std::string("cannot create: ") + std::strerror(err));
        if (fs::exists(path)) throw DataError(target, 0, exists_message());
        std::error_code ec;
        fs::rename(temporary, path, ec);
        if (ec) throw DataError(target, 0, "cannot create: " + ec.message());
      }
    } else {
      std::error_code ec;
      fs::rename(temporary, path, ec);
      if (ec) throw DataError(target, 0, "cannot replace: " + ec.message());
    }
  } catch (...) {
    fs::remove(temporary, ignored);
    throw;
  }
}

void write_text_file(const fs::path& path, const std::string& text, Overwrite overwrite) {
  write_atomically(path, overwrite, [&](const fs::path& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw DataError(path.string(), 0, std::string("cannot write: ") + std::strerror(errno));
    out << text;
    out.close();
    if (!out) throw DataError(path.string(), 0, "cannot write (disk full or no permission?)");
  });
}

}  // namespace roughsphere::datasets
