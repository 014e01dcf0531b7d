#include "roughsphere/datasets/atomic_file.hpp"
#include "roughsphere/datasets/streamed_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/temporaries.hpp"
#include "roughsphere/datasets/write_lock.hpp"

namespace roughsphere::datasets {
namespace fs = std::filesystem;
namespace {

std::string exists_message() {
  return "file exists; not overwritten (pass --force to replace it)";
}

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Flushes the temporary file's data to the disk before it replaces anything, so that a crash
// right after the rename cannot leave an empty file under the target's name. A failure here is
// a failed write (EIO, or ENOSPC / EDQUOT reported late by a network or quota file system).
void sync_file(const fs::path& path, const std::string& target) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw DataError(target, 0, std::string("cannot write: ") + std::strerror(errno));
  const int failed = ::fsync(fd) != 0 ? errno : 0;
  ::close(fd);
  if (failed && failed != EINVAL && failed != EROFS)  // EINVAL: a file system without fsync
    throw DataError(target, 0, std::string("cannot write: ") + std::strerror(failed));
}

}  // namespace

TargetKind check_output_target(const fs::path& path) {
  const std::string target = path.string();
  if (target.empty()) throw DataError("''", 0, "an empty file name; give a file to write");
  const std::string name = path.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw DataError(target, 0, "names a folder, not a file to write; give a file name");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    if (err == ENOENT) {
      struct stat link {};
      // A dangling symbolic link: writing would replace the link, not create its target.
      if (::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode))
        throw DataError(target, 0, "is a symbolic link to a missing file; not replaced");
      return TargetKind::missing;
    }
    if (err == ELOOP) throw DataError(target, 0, "is a symbolic link loop; not replaced");
    throw DataError(target, 0, std::string("cannot check the output path: ") + std::strerror(err));
  }
  if (S_ISREG(st.st_mode)) return TargetKind::regular_file;
  if (S_ISDIR(st.st_mode)) return TargetKind::directory;
  throw DataError(target, 0, "is " + kind_of(st.st_mode) + "; only regular files are replaced");
}

void write_atomically(const fs::path& path, Overwrite overwrite,
                      const std::function<void(const fs::path& temporary)>& write) {
  const std::string target = path.string();
  const auto refuse_directory = [&] {
    throw DataError(target, 0, "is a directory; only regular files are replaced");
  };
  if (check_output_target(path) == TargetKind::directory) refuse_directory();
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code dir_error;
  if (!fs::is_directory(dir, dir_error))
    throw DataError(target, 0, "directory '" + dir.string() + "' does not exist");
  // Checked up front so the message names the folder and the reason, not a temporary file.
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw DataError(target, 0, "cannot write in the folder '" + dir.string() + "': " + std::strerror(errno));

  const WriteLock lock(path);  // re-entrant: a caller's read-modify-write may hold it already
  remove_stale_temporaries(dir);
  // Checked again under the lock: the target may have appeared, or changed kind, meanwhile.
  const TargetKind kind = check_output_target(path);
  if (kind == TargetKind::directory) refuse_directory();
  if (overwrite == Overwrite::refuse && kind != TargetKind::missing)
    throw DataError(target, 0, exists_message());

  const fs::path temporary = temporary_file_for(path);
  TemporaryGuard guard(temporary);
  std::error_code ignored;
  try {
    write(temporary);
    sync_file(temporary, target);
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
      // The last check of the kind: rename(2) would replace a device or FIFO entry too.
      if (check_output_target(path) == TargetKind::directory) refuse_directory();
      std::error_code ec;
      fs::rename(temporary, path, ec);
      if (ec) throw DataError(target, 0, "cannot replace: " + ec.message());
    }
  } catch (...) {
    fs::remove(temporary, ignored);
    throw;
  }
}

void write_bytes_to(const fs::path& file, const std::string& bytes, const std::string& target) {
  StreamedFile out(file, target);
  out.write(bytes);
  out.close();
}

void write_text_file(const fs::path& path, const std::string& text, Overwrite overwrite) {
  write_atomically(path, overwrite,
                   [&](const fs::path& temporary) { write_bytes_to(temporary, text, path.string()); });
}

}  // namespace roughsphere::datasets
