#include "roughsphere/datasets/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/model/input_limits.hpp"

namespace roughsphere::datasets {
namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string over_limit(std::uintmax_t size, std::uintmax_t limit) {
  return "is " + std::to_string(size) + " bytes, over the input file-size limit of " +
         std::to_string(limit) + " bytes (raise it with --max-file-size BYTES)";
}

}  // namespace

std::string read_input_file(const std::filesystem::path& path) {
  const std::string file = path.string();
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer, forever.
  const Descriptor fd(::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) {
    const int error = errno;
    throw DataError(file, 0, error == ENOENT ? std::string("no such file")
                                             : std::string("cannot open for reading: ") + std::strerror(error));
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0)
    throw DataError(file, 0, std::string("cannot stat: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode))
    throw DataError(file, 0, std::string("is ") + kind_of(st.st_mode) + ", not a regular file: only regular files are read");
  const std::uintmax_t limit = limits::value(limits::Kind::file_size);
  const auto size = static_cast<std::uintmax_t>(st.st_size);
  if (size > limit) throw DataError(file, 0, over_limit(size, limit));
  std::string bytes(static_cast<std::size_t>(size), '\0');
  std::size_t have = 0;
  // Bounded read: at most limit + 1 bytes, even if the file grows while it is read.
  for (;;) {
    if (have == bytes.size()) {
      if (bytes.size() > limit) throw DataError(file, 0, over_limit(bytes.size(), limit));
      bytes.resize(bytes.size() + 65536 > limit + 1 ? static_cast<std::size_t>(limit + 1)
                                                    : bytes.size() + 65536);
      if (have == bytes.size()) break;
    }
    const ssize_t n = ::read(fd.get(), bytes.data() + have, bytes.size() - have);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw DataError(file, 0, std::string("read error: ") + std::strerror(errno));
    if (n == 0) break;
    have += static_cast<std::size_t>(n);
  }
  if (have > limit) throw DataError(file, 0, over_limit(have, limit));
  bytes.resize(have);
  return bytes;
}

}  // namespace roughsphere::datasets
